// Time integration (docs/method.md section 5, eqs. 13-14): the observed order of accuracy of the
// integrators on ODEs with known solutions, through a custom RateFn on a one-particle store:
//   x, u:   harmonic oscillator  dx/dt = u,  du/dt = -w1^2 x      (force depends on x only)
//   y, v:   damped oscillator    dy/dt = v,  dv/dt = -w2^2 y - 2 z v   (force depends on v too)
//   rho:    decay                drho/dt = -lambda rho
// Errors at T = 1 s for dt, dt/2, dt/4 give p = log2(e(dt)/e(dt/2)): every integrator of the
// registry must show the order it declares, within 0.2 (RK4 4, predictor-corrector and
// symplectic 2), on every channel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>

#include "integrators/integrators.hpp"

namespace nappe {
// An integrator by its name, in test names and messages (gtest_discover_tests names a
// parameterised test by the printed value).
inline void PrintTo(const IntegratorModel* m, std::ostream* os) { *os << m->name; }
}  // namespace nappe

namespace {

using namespace nappe;

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

constexpr double w1 = 2.0, w2 = 3.0, z = 0.4, lambda = 1.5, T = 1.0;

// The ODE as a RateFn: reads only the state of ps, as evaluate_rates does.
void ode_rates(Particles& ps, Rates& r) {
  r.resize(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    r.dx[i] = ps.u[i];
    r.du[i] = -w1 * w1 * ps.x[i];
    r.dy[i] = ps.v[i];
    r.dv[i] = -w2 * w2 * ps.y[i] - 2.0 * z * ps.v[i];
    r.drho[i] = -lambda * ps.rho[i];
  }
}

// Exact solution from x(0) = 1, u(0) = 0.5, y(0) = 0.7, v(0) = -0.3, rho(0) = 1000.
struct Exact {
  double x, u, y, v, rho;
};
Exact exact(double t) {
  Exact e;
  e.x = std::cos(w1 * t) + 0.5 / w1 * std::sin(w1 * t);
  e.u = -w1 * std::sin(w1 * t) + 0.5 * std::cos(w1 * t);
  const double wd = std::sqrt(w2 * w2 - z * z), y0 = 0.7, v0 = -0.3;
  const double B = (v0 + z * y0) / wd, ez = std::exp(-z * t);
  e.y = ez * (y0 * std::cos(wd * t) + B * std::sin(wd * t));
  e.v = -z * e.y + ez * (-y0 * wd * std::sin(wd * t) + B * wd * std::cos(wd * t));
  e.rho = 1000.0 * std::exp(-lambda * t);
  return e;
}

// Channel errors at T: (|x| + |u|/w1, |y| + |v|/w2, |rho| / rho(0)).
std::array<double, 3> errors(Integrator& integ, int steps) {
  Particles ps;
  ps.add(Kind::fluid, 1.0, 0.7, 0.5, -0.3, 1000.0, 1.0);
  const RateFn f = ode_rates;
  const double dt = T / steps;
  for (int s = 0; s < steps; ++s) integ.step(ps, dt, f);
  const Exact e = exact(T);
  return {std::abs(ps.x[0] - e.x) + std::abs(ps.u[0] - e.u) / w1,
          std::abs(ps.y[0] - e.y) + std::abs(ps.v[0] - e.v) / w2, std::abs(ps.rho[0] - e.rho) / 1000.0};
}

void expect_order(std::string_view name, int base_steps, double p_lo, double p_hi) {
  const char* names[3] = {"x/u (oscillator)", "y/v (damped)", "rho (decay)"};
  std::array<std::array<double, 3>, 3> e{};
  for (int k = 0; k < 3; ++k) {
    auto integ = make_integrator(*integrators().find(name));
    e[k] = errors(*integ, base_steps << k);
  }
  for (int c = 0; c < 3; ++c) {
    const double p1 = std::log2(e[0][c] / e[1][c]), p2 = std::log2(e[1][c] / e[2][c]);
    char line[200];
    std::snprintf(line, sizeof line, "%s %s: e = %.3e %.3e %.3e, p = %.3f %.3f", std::string(name).c_str(), names[c],
                  e[0][c], e[1][c], e[2][c], p1, p2);
    std::printf("%s\n", line);
    ::testing::Test::RecordProperty(std::string(name) + "_order_channel" + std::to_string(c), sci(p2));
    EXPECT_GT(e[2][c], 1e-13) << line << " (errors at round-off: the order is meaningless)";
    EXPECT_TRUE(p1 > p_lo && p1 < p_hi && p2 > p_lo && p2 < p_hi) << line;
  }
}

// Every registered integrator shows the order it declares (IntegratorModel::order).
class ObservedOrder : public ::testing::TestWithParam<const IntegratorModel*> {};

// dt = 1/20 .. 1/80 s for fourth order (w dt <= 0.15, errors 1e-6 .. 1e-9), 1/40 .. 1/160 s for
// second: far above round-off.
TEST_P(ObservedOrder, IsTheDeclaredOrder) {
  const IntegratorModel& m = *GetParam();
  expect_order(m.name, m.order >= 4 ? 20 : 40, m.order - 0.2, m.order + 0.2);
}

// The registry is read when the tests are listed, after start-up (every integrator added).
// The ctest names end in the integrator's name (PrintTo below).
INSTANTIATE_TEST_SUITE_P(Registered, ObservedOrder, ::testing::ValuesIn(integrators().all()));

TEST(IntegratorOrder, EvaluationsPerStep) {
  for (const IntegratorModel* m : integrators().all()) {
    auto integ = make_integrator(*m);
    int calls = 0;
    Particles ps;
    ps.add(Kind::fluid, 1.0, 0.7, 0.5, -0.3, 1000.0, 1.0);
    integ->step(ps, 0.01, [&](Particles& p, Rates& r) {
      ++calls;
      ode_rates(p, r);
    });
    EXPECT_EQ(calls, integ->evaluations_per_step()) << m->name;
    // restore_start gives back the state at the start of the step.
    integ->restore_start(ps);
    EXPECT_EQ(ps.x[0], 1.0) << m->name;
    EXPECT_EQ(ps.y[0], 0.7) << m->name;
    EXPECT_EQ(ps.u[0], 0.5) << m->name;
    EXPECT_EQ(ps.v[0], -0.3) << m->name;
    EXPECT_EQ(ps.rho[0], 1000.0) << m->name;
  }
}

TEST(IntegratorOrder, SymplecticDriftsAParticleStartingFromRest) {
  // Kick-drift-kick from x = 1, u = 0 under du/dt = -w1^2 x: the drift uses the half-step
  // velocity u_half = -w1^2 dt / 2, so x1 = 1 - w1^2 dt^2 / 2 (a fluid particle at rest at the
  // start of a step must still move: every case starts at rest).
  Symplectic integ;
  Particles ps;
  ps.add(Kind::fluid, 1.0, 0.0, 0.0, 0.0, 1000.0, 1.0);
  const double dt = 0.01;
  integ.step(ps, dt, ode_rates);
  EXPECT_NEAR(ps.x[0], 1.0 - 0.5 * w1 * w1 * dt * dt, 1e-15) << "the particle did not drift in its first step";
  EXPECT_NEAR(ps.u[0], -0.5 * w1 * w1 * dt * (1.0 + (1.0 - 0.5 * w1 * w1 * dt * dt)), 1e-15);
}

TEST(IntegratorOrder, WallParticlesStayFixed) {
  // Walls have zero rates (evaluate_rates leaves them 0): no integrator may move them.
  for (const IntegratorModel* m : integrators().all()) {
    const std::string& name = m->name;
    auto integ = make_integrator(*m);
    Particles ps;
    ps.add(Kind::wall_interface, 0.3, 0.4, 0.0, 0.0, 1000.0, 1.0);
    ps.add(Kind::fluid, 1.0, 0.7, 0.5, -0.3, 1000.0, 1.0);
    const RateFn f = [](Particles& p, Rates& r) {
      ode_rates(p, r);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] != Kind::fluid) r.dx[i] = r.dy[i] = r.du[i] = r.dv[i] = r.drho[i] = 0.0;
    };
    for (int s = 0; s < 10; ++s) integ->step(ps, 0.01, f);
    EXPECT_EQ(ps.x[0], 0.3) << name;
    EXPECT_EQ(ps.y[0], 0.4) << name;
    EXPECT_EQ(ps.rho[0], 1000.0) << name;
    EXPECT_NE(ps.x[1], 1.0) << name;
  }
}

}  // namespace
