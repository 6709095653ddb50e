// Insertion and removal in the particle store and the open boundaries that use them
// (solver/particles/, solver/boundaries/): counts, masses, identities, the mass ledger, the
// order of the store (deterministic: no thread count enters), the restart file with a changed
// count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "input/case_file.hpp"
#include "run/checkpoint.hpp"

namespace {

using namespace nappe;

// A channel floor y <= 0 from x = -1 to 1, water 0 <= x <= 0.5, an inlet buffer [-0.1, 0] and a
// sink [0.6, 1]; dx = 0.02 (support 0.06 m).
const char* kCase = R"(
name = "channel"
[discretisation]
dx = 0.02
[domain]
box = [-1.0, -0.2, 1.2, 1.0]
[[solid]]
rect = [-1.0, -0.1, 1.0, 0.0]
[[water]]
rect = [0.0, 0.0, 0.5, 0.2]
[[boundary]]
type = "inlet"
rect = [-0.1, 0.0, 0.0, 0.5]
q = 0.05
level = 0.21
[[boundary]]
type = "sink"
rect = [0.6, 0.0, 1.0, 0.5]
)";

struct Channel {
  Case c = parse_case_string(kCase, "channel.toml");
  TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
  MassLedger ledger;
  std::vector<std::unique_ptr<OpenBoundary>> bs = make_open_boundaries(c);
  BoundaryContext ctx() { return BoundaryContext{c, eos, 0.06, ledger}; }
};

std::size_t in_zone(const Particles& ps, std::uint8_t z) {
  return static_cast<std::size_t>(std::count(ps.zone.begin(), ps.zone.end(), z));
}

TEST(ParticleStore, InsertAppendsWithItsIdentityAndZone_CompactKeepsTheOrder) {
  Particles ps;
  for (int i = 0; i < 5; ++i) ps.add(Kind::fluid, i, 0, 0, 0, 1000, 1);
  const std::size_t k = ps.insert(42, 3, 9.0, 1.0, 0.5, 0, 1001, 2);
  EXPECT_EQ(k, 5u);
  EXPECT_EQ(ps.size(), 6u);
  EXPECT_EQ(ps.id[5], 42u);
  EXPECT_EQ(ps.zone[5], 3);
  EXPECT_EQ(ps.kind[5], Kind::fluid);
  for_each_field(ps, [](const char* name, const auto& f) { EXPECT_EQ(f.size(), 6u) << name; });
  ps.compact({1, 0, 1, 0, 1, 1});
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps.id, (std::vector<std::uint32_t>{0, 2, 4, 42}));
  EXPECT_EQ(ps.zone, (std::vector<std::uint8_t>{0, 0, 0, 3}));
  ps.permute({3, 0, 1, 2});
  EXPECT_EQ(ps.id[0], 42u);
  EXPECT_EQ(ps.zone[0], 3);
  EXPECT_EQ(ps.m[0], 2.0);
  for_each_field(ps, [](const char* name, const auto& f) { EXPECT_EQ(f.size(), 4u) << name; });
}

TEST(ParticleStore, FieldsInTheRestartFilesOrder) {
  // for_each_field visits every field once, the state first, in the order the restart file
  // holds them (run/checkpoint.cpp): another order is another restart format.
  Particles ps;
  ps.add(Kind::wall_dummy, 1, 2, 3, 4, 1000, 5, 0.6, 0.8);
  std::vector<std::string> names;
  std::set<const void*> fields;
  for_each_field(ps, [&](const char* name, const auto& f) {
    names.emplace_back(name);
    fields.insert(&f);
    EXPECT_EQ(f.size(), 1u) << name;
  });
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "u", "v", "rho", "m", "p", "nx", "ny", "gate_shift", "kind",
                                             "id", "penetrated", "zone"}));
  EXPECT_EQ(fields.size(), names.size());
  for (std::size_t k = 0; k < kStateFields.size(); ++k) EXPECT_EQ(names[k], kStateFields[k].name);
  EXPECT_EQ(ps.x[0], 1);
  EXPECT_EQ(ps.rho[0], 1000);
  EXPECT_EQ(ps.m[0], 5);
  EXPECT_EQ(ps.p[0], 0);
  EXPECT_EQ(ps.ny[0], 0.8);
  EXPECT_EQ(ps.kind[0], Kind::wall_dummy);
  EXPECT_EQ(ps.id[0], 0u);
  EXPECT_EQ(ps.penetrated[0], 0);
  EXPECT_EQ(ps.zone[0], 0);
}

TEST(Inlet, PopulatesColumnsOfRowsAtTheLevelWithHydrostaticDensity) {
  Channel ch;
  Particles ps;
  ch.ledger.next_id = 100;
  ch.bs[0]->populate(ps, ch.ctx());
  // 0.1 m / 0.02 = 5 columns; level 0.21 = (N + 1/2) dx above the bed: N = 10 rows.
  ASSERT_EQ(ps.size(), 50u);
  EXPECT_EQ(in_zone(ps, 1), 50u);
  EXPECT_EQ(ch.ledger.next_id, 150u);
  EXPECT_EQ(ch.ledger.mass_in, 0.0);  // the buffer is not the domain
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_LT(ps.x[i], 0.0);
    EXPECT_GE(ps.x[i], -0.1 - 1e-12);
    EXPECT_NEAR(ps.u[i], 0.05 / (10 * 0.02), 1e-15);  // U = q / (N dx)
    const double rho = ch.eos.tait_density(ch.c.rho0 * ch.c.gravity * (0.21 - ps.y[i]));
    EXPECT_DOUBLE_EQ(ps.rho[i], rho);
    EXPECT_DOUBLE_EQ(ps.m[i], rho * 0.02 * 0.02);
  }
}

TEST(Inlet, AColumnThatCrossesJoinsTheDomainAndIsReplacedOneBufferLengthBehind) {
  Channel ch;
  Particles ps;
  ch.ledger.next_id = 1000;  // above the identities add() gives the domain particles below
  ch.bs[0]->populate(ps, ch.ctx());
  const std::size_t n0 = ps.size();
  double crossed_mass = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (std::abs(ps.x[i] + 0.02) < 1e-9) {  // the first column, moved onto the inlet line
      ps.x[i] = 0.0005;
      crossed_mass += ps.m[i];
    }
  // An empty domain beside the inlet measures no level: the depth would fall, with hysteresis
  // of 3/4 row. Give it fluid at the buffer's level (10 rows) so that only the crossing acts.
  for (int col = 0; col < 8; ++col)
    for (int row = 1; row <= 10; ++row) ps.add(Kind::fluid, 0.02 + col * 0.02, row * 0.02, 0, 0, 1000, 0.4);
  ASSERT_TRUE(ch.bs[0]->exchange(ps, ch.ctx()));
  EXPECT_EQ(in_zone(ps, 1), n0);  // the buffer is whole again
  EXPECT_DOUBLE_EQ(ch.ledger.mass_in, crossed_mass);
  std::size_t behind = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.zone[i] == 1 && std::abs(ps.x[i] - (0.0005 - 0.1)) < 1e-12) ++behind;
  EXPECT_EQ(behind, 10u);
  std::set<std::uint32_t> ids(ps.id.begin(), ps.id.end());
  EXPECT_EQ(ids.size(), ps.size());                // identities never reused
  EXPECT_FALSE(ch.bs[0]->exchange(ps, ch.ctx()));  // nothing more to do
}

TEST(Inlet, ImposesTheBufferVelocityAndHoldsItsState) {
  Channel ch;
  Particles ps;
  ch.bs[0]->populate(ps, ch.ctx());
  ps.add(Kind::fluid, 0.1, 0.1, 0, 0, 1000, 0.4);  // a domain particle: left alone
  Rates r;
  r.resize(ps.size());
  std::fill(r.du.begin(), r.du.end(), 7.0);
  impose_open_boundaries(ch.bs, ps, r);
  EXPECT_DOUBLE_EQ(r.dx[0], 0.05 / 0.2);
  EXPECT_EQ(r.du[0], 0.0);
  EXPECT_EQ(r.drho[0], 0.0);
  EXPECT_EQ(r.du.back(), 7.0);
}

TEST(Sink, RemovesTheDomainFluidInsideAndBooksIt) {
  Channel ch;
  Particles ps;
  ps.add(Kind::fluid, 0.7, 0.1, 0, 0, 1000, 0.4);        // inside the sink
  ps.add(Kind::fluid, 0.3, 0.1, 0, 0, 1000, 0.4);        // upstream of it
  ps.add(Kind::fluid, 0.8, 0.2, 0, 0, 1010, 0.5);        // inside
  ps.add(Kind::wall_dummy, 0.7, 0.05, 0, 0, 1000, 0.4);  // walls are not fluid
  ASSERT_TRUE(ch.bs[1]->exchange(ps, ch.ctx()));
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps.id, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_DOUBLE_EQ(ch.ledger.mass_out, 0.9);
  EXPECT_DOUBLE_EQ(ch.ledger.volume_out, 0.4 / 1000 + 0.5 / 1010);
}

TEST(Outlet, FluidEnteringLeavesTheDomainKeepsItsStateAndIsRemovedWhenItLeavesTheBuffer) {
  Case c = parse_case_string(std::string(kCase) + "[[boundary]]\ntype = \"outlet\"\nrect = [0.5, 0.0, 0.6, 0.5]\n",
                             "channel.toml");
  TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
  MassLedger ledger;
  const auto bs = make_open_boundaries(c);
  const BoundaryContext ctx{c, eos, 0.06, ledger};
  Particles ps;
  ps.add(Kind::fluid, 0.45, 0.1, 0.3, 0, 1000, 0.4);     // upstream of the outlet line
  ps.add(Kind::fluid, 0.52, 0.1, 0.3, -0.1, 1005, 0.4);  // just crossed it
  EXPECT_FALSE(bs[2]->exchange(ps, ctx));                // nothing removed yet
  EXPECT_EQ(ps.zone, (std::vector<std::uint8_t>{0, 3}));
  EXPECT_DOUBLE_EQ(ledger.mass_out, 0.4);
  EXPECT_DOUBLE_EQ(ledger.volume_out, 0.4 / 1005);
  Rates r;
  r.resize(ps.size());
  std::fill(r.du.begin(), r.du.end(), 7.0);
  impose_open_boundaries(bs, ps, r);
  EXPECT_DOUBLE_EQ(r.dx[1], 0.3);  // held: it moves on with the velocity it crossed with
  EXPECT_DOUBLE_EQ(r.dy[1], -0.1);
  EXPECT_EQ(r.du[1], 0.0);
  EXPECT_EQ(r.drho[1], 0.0);
  EXPECT_EQ(r.du[0], 7.0);
  ps.x[1] = 0.61;  // past the buffer's end
  EXPECT_TRUE(bs[2]->exchange(ps, ctx));
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_DOUBLE_EQ(ledger.mass_out, 0.4);  // booked once, when it left the domain
}

TEST(Checkpoint, RoundTripsAChangedParticleCountWithZonesLedgerAndBoundaryState) {
  Channel ch;
  Checkpoint ck;
  ch.bs[0]->populate(ck.particles, ch.ctx());
  ck.particles.compact(std::vector<std::uint8_t>(ck.particles.size(), 1));
  ck.particles.zone[3] = 0;
  ck.counters.flows = {1.5, 0.25, 2.5e-4, 0.125, 77};
  ck.boundary_states = {ch.bs[0]->save_state(), {}};
  const std::string path = (std::filesystem::temp_directory_path() / "nappe_ob_restart.bin").string();
  write_checkpoint(path, ck);
  const Checkpoint back = read_checkpoint(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.particles.zone, ck.particles.zone);
  EXPECT_EQ(back.particles.id, ck.particles.id);
  EXPECT_EQ(back.particles.x, ck.particles.x);
  EXPECT_EQ(back.counters.flows.mass_in, 1.5);
  EXPECT_EQ(back.counters.flows.volume_out, 2.5e-4);
  EXPECT_EQ(back.counters.flows.next_id, 77u);
  EXPECT_EQ(back.boundary_states, ck.boundary_states);
}

}  // namespace
