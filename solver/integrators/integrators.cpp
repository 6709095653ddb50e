// Classical four-stage Runge-Kutta, paper eqs. 13-14:
//   k1 = L(U0), k2 = L(U0 + dt/2 k1), k3 = L(U0 + dt/2 k2), k4 = L(U0 + dt k3)
//   U1 = U0 + dt/6 (k1 + 2 k2 + 2 k3 + k4)
#include "integrators/integrators.hpp"

#include "exec/thread_team.hpp"

namespace nappe {

namespace {
// ps = base + s * k, for every state field
void axpy_state(Particles& ps, const StateCopy& base, double s, const Rates& k) {
  parallel_for(ps.size(), [&](std::size_t i) {
    ps.x[i] = base.x[i] + s * k.dx[i];
    ps.y[i] = base.y[i] + s * k.dy[i];
    ps.u[i] = base.u[i] + s * k.du[i];
    ps.v[i] = base.v[i] + s * k.dv[i];
    ps.rho[i] = base.rho[i] + s * k.drho[i];
  });
}
// RK4's two updates after a stage, in one pass over the particles: the weighted sum of the
// stages, acc = (first ? 0 : acc) + w k, then the state at which the next stage is evaluated,
// ps = base + s k (last: ps = base + s acc, the step's end).
void accumulate_and_step(Particles& ps, Rates& acc, double w, const Rates& k, bool first, const StateCopy& base,
                         double s, bool last) {
  acc.resize(k.dx.size());
  const auto add = [&](std::vector<double>& a, const std::vector<double>& r, std::size_t i) {
    a[i] = first ? w * r[i] : a[i] + w * r[i];
  };
  parallel_for(ps.size(), [&](std::size_t i) {
    add(acc.dx, k.dx, i);
    add(acc.dy, k.dy, i);
    add(acc.du, k.du, i);
    add(acc.dv, k.dv, i);
    add(acc.drho, k.drho, i);
    const Rates& r = last ? acc : k;
    ps.x[i] = base.x[i] + s * r.dx[i];
    ps.y[i] = base.y[i] + s * r.dy[i];
    ps.u[i] = base.u[i] + s * r.du[i];
    ps.v[i] = base.v[i] + s * r.dv[i];
    ps.rho[i] = base.rho[i] + s * r.drho[i];
  });
}
}  // namespace

void RK4::step(Particles& ps, double dt, const RateFn& rates) {
  start_.save(ps);
  rates(ps, k_);
  accumulate_and_step(ps, acc_, 1.0, k_, true, start_, 0.5 * dt, false);
  rates(ps, k_);
  accumulate_and_step(ps, acc_, 2.0, k_, false, start_, 0.5 * dt, false);
  rates(ps, k_);
  accumulate_and_step(ps, acc_, 2.0, k_, false, start_, dt, false);
  rates(ps, k_);
  accumulate_and_step(ps, acc_, 1.0, k_, false, start_, dt / 6.0, true);
}

// Predictor-corrector (Monaghan 1989): U* = U0 + dt/2 L(U0); U** = U0 + dt/2 L(U*);
// U1 = 2 U** - U0. Second order, two evaluations per step.
void PredictorCorrector::step(Particles& ps, double dt, const RateFn& rates) {
  start_.save(ps);
  rates(ps, k_);
  axpy_state(ps, start_, 0.5 * dt, k_);
  rates(ps, k_);
  axpy_state(ps, start_, 0.5 * dt, k_);
  parallel_for(ps.size(), [&](std::size_t i) {
    ps.x[i] = 2.0 * ps.x[i] - start_.x[i];
    ps.y[i] = 2.0 * ps.y[i] - start_.y[i];
    ps.u[i] = 2.0 * ps.u[i] - start_.u[i];
    ps.v[i] = 2.0 * ps.v[i] - start_.v[i];
    ps.rho[i] = 2.0 * ps.rho[i] - start_.rho[i];
  });
}

// Symplectic velocity Verlet written for rates that depend on u and rho as well as x
// (in SPH they always do), second order on all of x, u and rho:
//   a0, D0 = L(U0);  x1 = x0 + dt (u0 + dt/2 a0)
//   a1, D1 = L(x1, u0 + dt a0, rho0 + dt D0)
//   u1 = u0 + dt/2 (a0 + a1),  rho1 = rho0 + dt/2 (D0 + D1)
// With a force of x only this is exactly kick-drift-kick. Two evaluations per step (rates are
// not carried across the per-step re-sort).
void Symplectic::step(Particles& ps, double dt, const RateFn& rates) {
  start_.save(ps);
  rates(ps, k0_);
  parallel_for(ps.size(), [&](std::size_t i) {
    if (ps.kind[i] == Kind::fluid) {
      ps.x[i] += dt * (start_.u[i] + 0.5 * dt * k0_.du[i]);
      ps.y[i] += dt * (start_.v[i] + 0.5 * dt * k0_.dv[i]);
    }
    ps.u[i] += dt * k0_.du[i];
    ps.v[i] += dt * k0_.dv[i];
    ps.rho[i] += dt * k0_.drho[i];
  });
  rates(ps, k_);
  parallel_for(ps.size(), [&](std::size_t i) {
    ps.u[i] = start_.u[i] + 0.5 * dt * (k0_.du[i] + k_.du[i]);
    ps.v[i] = start_.v[i] + 0.5 * dt * (k0_.dv[i] + k_.dv[i]);
    ps.rho[i] = start_.rho[i] + 0.5 * dt * (k0_.drho[i] + k_.drho[i]);
  });
}

// Default CFL numbers: about 0.75 of the critical CFL measured by bisection on the tank
// (verification/hydrostatic_tank/study_cfl.toml: rk4 1.36, predictor_corrector 1.07,
// symplectic 0.97), rounded down to 0.05 (see README "Time step").
namespace {
template <class I> std::unique_ptr<Integrator> make() { return std::make_unique<I>(); }

const IntegratorModel kRK4{.name = "rk4",
                           .doc = "classical fourth-order Runge-Kutta (the paper's)",
                           .is_default = true,
                           .default_cfl = 1.0,
                           .order = 4,
                           .make = &make<RK4>};
const IntegratorModel kPC{.name = "predictor_corrector",
                          .doc = "predictor-corrector (Monaghan 1989), second order",
                          .default_cfl = 0.8,
                          .order = 2,
                          .make = &make<PredictorCorrector>};
const IntegratorModel kSymplectic{.name = "symplectic",
                                  .doc = "symplectic velocity Verlet, second order",
                                  .default_cfl = 0.7,
                                  .order = 2,
                                  .make = &make<Symplectic>};
const Registrar<IntegratorModel> reg_rk4{kRK4}, reg_pc{kPC}, reg_symplectic{kSymplectic};
}  // namespace

const IntegratorModel& default_integrator_model() { return integrators().default_entry(); }

}  // namespace nappe
