// The outcome detectors (solver/stability/), each provoked on a tiny scene and left alone on a
// quiet one:
//   leaked      a particle fired through a thin plate (2 dx thick) leaks; one that goes in and is
//               pushed back out the same face, or cuts across the plate's corner, does not;
//   penetrated  the first particle the run's check flags is the one recorded, with its place;
//   lost        the first particle leaving the domain, before it is removed;
//   clumped     a lattice forced to pair (every other column moved 0.7 dx towards its neighbour)
//               has every particle paired (0.3 dx from one neighbour, >= 0.7 dx from the next);
//               the plain lattice none, nor a lattice squeezed to 0.4 dx along x (no pairs);
//   noisy       a chequerboard density on a lattice gives a pressure noise of the order of the
//               perturbation's pressure; a uniform lattice gives none;
//   energy_growth  velocities pumped up between two output times fire it, at the second time
//               and at the fastest particle; velocities that decay do not;
//   blew_up     the place and time the run reports; and the verdict is the most severe seen.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/scene.hpp"
#include "model/case.hpp"
#include "particles/neighbour_grid.hpp"
#include "stability/energy_growth.hpp"
#include "stability/leak_tracker.hpp"
#include "stability/outcome_monitor.hpp"
#include "stability/pairing.hpp"
#include "stability/pressure_noise.hpp"

namespace {

using namespace nappe;

constexpr double kDx = 0.01, kRho0 = 1000.0;

// A square lattice of n x n fluid particles at spacing dx from (x0, y0).
Particles lattice(int n, double x0 = 0.0, double y0 = 0.0) {
  Particles ps;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) ps.add(Kind::fluid, x0 + i * kDx, y0 + j * kDx, 0, 0, kRho0, kRho0 * kDx * kDx);
  return ps;
}

NeighbourGrid grid_of(Particles& ps, double h) {
  NeighbourGrid g;
  g.rebuild(ps, 3.0 * h + 0.5 * h);
  return g;
}

// Moves particle 0 along a straight path in steps of 0.1 dx, flagging it as the run's
// penetration check does, and reports whether the tracker saw it leak.
bool fired(const std::vector<Polygon>& solids, Vec2 from, Vec2 to) {
  Particles ps;
  ps.add(Kind::fluid, from[0], from[1], 0, 0, kRho0, 0.1);
  LeakTracker tracker;
  const int steps = int(std::ceil(std::hypot(to[0] - from[0], to[1] - from[1]) / (0.1 * kDx)));
  for (int s = 1; s <= steps; ++s) {
    const double f = double(s) / steps;
    ps.x[0] = from[0] + f * (to[0] - from[0]);
    ps.y[0] = from[1] + f * (to[1] - from[1]);
    for (const auto& p : solids)
      if (p.contains(ps.x[0], ps.y[0])) ps.penetrated[0] = 1;
    if (tracker.step(ps, solids) == 0) return true;
  }
  return false;
}

TEST(OutcomeDetectors, LeakedThroughAThinPlateButNotPushedBackNorAcrossACorner) {
  const std::vector<Polygon> plate{Polygon::rectangle(0.0, 0.0, 2 * kDx, 0.3)};  // 2 dx thick
  EXPECT_TRUE(fired(plate, {-0.02, 0.1}, {0.04, 0.1})) << "through the plate: in by x = 0, out by x = 2 dx";
  // In through the upstream face and back out of it (a V-shaped path: two straight legs).
  Particles ps;
  ps.add(Kind::fluid, -0.01, 0.1, 0, 0, kRho0, 0.1);
  LeakTracker tracker;
  bool leaked = false;
  for (double x : {-0.005, 0.002, 0.005, 0.002, -0.003, -0.01}) {
    ps.x[0] = x;
    if (plate[0].contains(x, 0.1)) ps.penetrated[0] = 1;
    leaked = leaked || tracker.step(ps, plate) != LeakTracker::npos;
  }
  EXPECT_FALSE(leaked) << "pushed back out of the face it came in by";
  EXPECT_FALSE(fired(plate, {-0.003, 0.295}, {0.005, 0.303}))
      << "across the crest's corner: top face and upstream face";
  EXPECT_FALSE(fired(plate, {-0.02, 0.4}, {0.04, 0.4})) << "over the plate, never inside";
}

TEST(OutcomeDetectors, NearestFaceNormalIsOutward) {
  const Polygon r = Polygon::rectangle(0.0, 0.0, 1.0, 1.0);
  const Vec2 left = nearest_face_normal(r, 0.05, 0.5), top = nearest_face_normal(r, 0.5, 0.97);
  EXPECT_NEAR(left[0], -1.0, 1e-12);
  EXPECT_NEAR(left[1], 0.0, 1e-12);
  EXPECT_NEAR(top[1], 1.0, 1e-12);
}

TEST(OutcomeDetectors, ClumpedWhenTheLatticePairs) {
  Particles ps = lattice(10);
  NeighbourGrid g = grid_of(ps, kDx);
  EXPECT_EQ(pairing(ps, g, 0.5 * kDx).share, 0.0);
  EXPECT_NEAR(pairing(ps, g, 0.5 * kDx).nearest, kDx, 1e-12);
  Particles paired = lattice(10);
  for (std::size_t a = 0; a < paired.size(); ++a)
    if (std::lround(paired.x[a] / kDx) % 2 == 1) paired.x[a] -= 0.7 * kDx;  // 0.3 dx from its left neighbour
  NeighbourGrid gp = grid_of(paired, kDx);
  const Pairing p = pairing(paired, gp, 0.5 * kDx);
  EXPECT_EQ(p.share, 1.0);
  EXPECT_NEAR(p.nearest, 0.3 * kDx, 1e-12);
  Particles squeezed = lattice(10);
  for (std::size_t a = 0; a < squeezed.size(); ++a) squeezed.x[a] *= 0.4;  // strained, as the elliptical drop
  NeighbourGrid gs = grid_of(squeezed, kDx);
  EXPECT_EQ(pairing(squeezed, gs, 0.5 * kDx).share, 0.0) << "a squeezed lattice has no pairs";
}

TEST(OutcomeDetectors, NoisyOnAChequerboardNotOnAUniformLattice) {
  const TaitEOS eos{kRho0, 20.0, 7.0};
  Particles ps = lattice(12);
  NeighbourGrid g = grid_of(ps, kDx);
  EXPECT_LT(pressure_noise(ps, g, kernel_named("wendland_c2"), 1.5 * kDx, eos).rms, 1e-9);
  const double amp = 0.01;  // rho = rho0 (1 +- 1 %)
  for (std::size_t a = 0; a < ps.size(); ++a)
    ps.rho[a] = kRho0 * (1 + ((std::lround(ps.x[a] / kDx) + std::lround(ps.y[a] / kDx)) % 2 ? amp : -amp));
  const double p_amp = eos.tait_pressure(kRho0 * (1 + amp));
  const PressureNoise n = pressure_noise(ps, g, kernel_named("wendland_c2"), 1.5 * kDx, eos);
  EXPECT_GT(n.rms, 0.3 * p_amp) << "a chequerboard departs from its smoothed field by a share of its own amplitude";
  EXPECT_LT(n.rms, 2.0 * p_amp);
}

TEST(OutcomeDetectors, SpecificMechanicalEnergy) {
  Particles ps;
  ps.add(Kind::fluid, 0.0, 2.0, 3.0, 4.0, kRho0, 1.0);
  ps.add(Kind::fluid, 0.0, 0.0, 0.0, 0.0, kRho0, 3.0);
  ps.add(Kind::wall_dummy, 0.0, 5.0, 9.0, 9.0, kRho0, 7.0);  // walls do not count
  EXPECT_NEAR(specific_mechanical_energy(ps, 10.0), (1.0 * (12.5 + 20.0)) / 4.0, 1e-12);
}

// The monitor on a synthetic run: a case, a scene with one thin plate, a ProbeContext.
struct TinyRun {
  Case c;
  Scene scene;
  SchemeParams sp;
  TaitEOS eos{kRho0, 20.0, 7.0};
  NeighbourGrid grid;
  TinyRun() {
    c.dx = kDx;
    c.gravity = 0.0;
    c.u_max = 2.0;  // e_ref = 2 J/kg, p_ref = 2000 Pa
    c.kernel = kernel_named("wendland_c2");
    c.h_over_dx = 1.5;
    sp.kernel = c.kernel;
    sp.h = 1.5 * kDx;
    scene.solids = {Polygon::rectangle(0.5, 0.0, 0.52, 0.3)};
    scene.domain = {-1, -1, 2, 2};
    scene.particles = lattice(6);
    grid.rebuild(scene.particles, 3.5 * sp.h);
  }
  ProbeContext at(double t) { return ProbeContext{c, scene, scene.particles, grid, sp, eos, t, 0, nullptr}; }
};

TEST(OutcomeDetectors, MonitorQuietRunIsStable) {
  TinyRun run;
  OutcomeMonitor m(run.c);
  std::vector<double> row;
  for (double t : {0.0, 0.1, 0.2}) {
    m.after_step(run.at(t));
    m.sample(run.at(t), row);
  }
  EXPECT_TRUE(row.empty()) << "the monitor adds no probes.csv column";
  EXPECT_EQ(m.verdict(), Outcome::stable);
  EXPECT_EQ(m.to_json()["verdict"], "stable");
}

TEST(OutcomeDetectors, MonitorEnergyGrowthAtTheTimeAndPlaceItGrew) {
  TinyRun run;
  Particles& ps = run.scene.particles;
  for (std::size_t a = 0; a < ps.size(); ++a) ps.u[a] = 0.5;
  OutcomeMonitor m(run.c);
  std::vector<double> row;
  m.sample(run.at(0.0), row);
  for (std::size_t a = 0; a < ps.size(); ++a) ps.u[a] = 0.4;  // decays: no growth
  m.sample(run.at(0.1), row);
  EXPECT_FALSE(m.sighting(Outcome::energy_growth).seen);
  for (std::size_t a = 0; a < ps.size(); ++a) ps.u[a] = 0.8;  // (0.32 - 0.125) / 2 = 0.0975 > 0.05
  ps.u[7] = 1.0;
  m.sample(run.at(0.2), row);
  const Sighting& s = m.sighting(Outcome::energy_growth);
  ASSERT_TRUE(s.seen);
  EXPECT_DOUBLE_EQ(s.t, 0.2);
  EXPECT_EQ(s.particle, ps.id[7]);
  EXPECT_DOUBLE_EQ(s.x, ps.x[7]);
  EXPECT_EQ(m.verdict(), Outcome::energy_growth);
}

// An open system (an inlet brings energy in, a sink takes fallen water out): the same pumped-up
// velocities are not an energy_growth, which is not watched there.
TEST(OutcomeDetectors, MonitorOpenSystemDoesNotWatchEnergy) {
  TinyRun run;
  run.c.boundaries.push_back(TypedTable{"sink", "tailwater", {}, {}});
  Particles& ps = run.scene.particles;
  OutcomeMonitor m(run.c);
  std::vector<double> row;
  for (std::size_t a = 0; a < ps.size(); ++a) ps.u[a] = 0.5;
  m.sample(run.at(0.0), row);
  for (std::size_t a = 0; a < ps.size(); ++a) ps.u[a] = 0.8;
  m.sample(run.at(0.2), row);
  EXPECT_FALSE(m.sighting(Outcome::energy_growth).seen);
  EXPECT_EQ(m.verdict(), Outcome::stable);
  EXPECT_FALSE(m.to_json()["thresholds"]["energy_growth_watched"].get<bool>());
}

TEST(OutcomeDetectors, MonitorPenetratedLeakedLostBlewUpAndTheMostSevere) {
  TinyRun run;
  Particles& ps = run.scene.particles;
  OutcomeMonitor m(run.c);
  // Particle 3 is fired through the plate (x 0.5 to 0.52) in steps of 0.1 dx.
  for (int s = 0; s <= 60; ++s) {
    ps.x[3] = 0.4905 + 0.001 * s;
    ps.y[3] = 0.1;
    if (run.scene.inside_solid(ps.x[3], ps.y[3])) ps.penetrated[3] = 1;
    m.after_step(run.at(0.001 * s));
  }
  const Sighting& pen = m.sighting(Outcome::penetrated);
  ASSERT_TRUE(pen.seen);
  EXPECT_NEAR(pen.t, 0.010, 1e-12);  // first inside at x = 0.5005
  EXPECT_NEAR(pen.x, 0.5005, 1e-12);
  const Sighting& leak = m.sighting(Outcome::leaked);
  ASSERT_TRUE(leak.seen);
  EXPECT_NEAR(leak.t, 0.030, 1e-12);  // first outside again, past the far face, at x = 0.5205
  EXPECT_NEAR(leak.x, 0.5205, 1e-12);
  EXPECT_EQ(m.verdict(), Outcome::leaked);

  std::vector<std::uint8_t> keep(ps.size(), 1);
  keep[5] = 0;
  m.note_lost(ps, keep, 0.07);
  EXPECT_TRUE(m.sighting(Outcome::lost).seen);
  EXPECT_EQ(m.sighting(Outcome::lost).particle, ps.id[5]);
  EXPECT_EQ(m.verdict(), Outcome::leaked) << "leaked is more severe than lost";
  m.note_blow_up(0.08, 1.0, 2.0, 17);
  EXPECT_EQ(m.verdict(), Outcome::blew_up);
  const auto j = m.to_json();
  EXPECT_EQ(j["first_seen"]["blew_up"]["particle"], 17);
  EXPECT_EQ(j["first_seen"]["noisy"], nullptr);

  OutcomeMonitor resumed(run.c);  // checkpoint state round trip
  resumed.load_state(m.save_state());
  EXPECT_EQ(resumed.to_json(), j);
}

}  // namespace
