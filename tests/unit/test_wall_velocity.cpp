// The dummy particles' velocity in the laminar viscosity (walls/adami_dummy_pressure.hpp; Adami,
// Hu & Adams 2012 eqs. 22-23): with sp.wall_velocity_extrapolated each wall particle carries
// 2 u_wall - (the fluid's velocity interpolated there), u_wall = 0, so that a uniform stream
// past a wall at rest gives -U at every wetted wall particle and the velocity vanishes midway
// between the fluid and the wall; without it the walls keep their own velocity (zero) and no
// extrapolated field is kept.
#include <gtest/gtest.h>

#include <cmath>

#include "particles/neighbour_grid.hpp"
#include "physics/rates.hpp"
#include "walls/wall_model.hpp"

namespace {

using namespace nappe;

struct Channel {
  SchemeParams sp;
  TaitEOS eos;
  Particles ps;
};

// Three wall rows under six fluid rows, 20 columns, dx = h = 0.01; the fluid moves at (U, 0).
Channel channel(double U, bool extrapolated) {
  Channel c;
  c.sp.kernel = KernelKind{0};
  c.sp.wall = wall_models().find("dummy");
  c.sp.density = DensityKind{0};
  c.sp.dx = c.sp.h = 0.01;
  c.sp.c0 = 20.0;
  c.sp.gy = 0.0;
  c.sp.nu = 1e-3;
  c.sp.wall_gate = 0.75 * c.sp.dx;
  c.sp.wall_velocity_extrapolated = extrapolated;
  c.eos = TaitEOS{c.sp.rho0, c.sp.c0, c.sp.gamma};
  const double dx = c.sp.dx, m = c.sp.rho0 * dx * dx;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 3; ++j)
      c.ps.add(j == 0 ? Kind::wall_interface : Kind::wall_dummy, i * dx, -(j + 0.5) * dx, 0, 0, c.sp.rho0, m, 0, 1);
    for (int j = 0; j < 6; ++j) c.ps.add(Kind::fluid, i * dx, (j + 0.5) * dx, U, 0, c.sp.rho0, m);
  }
  return c;
}

TEST(WallVelocity, ExtrapolatedIsMinusTheStreamAtEveryWettedWallParticle) {
  Channel c = channel(0.3, true);
  NeighbourGrid grid;
  grid.rebuild(c.ps, 3.2 * c.sp.h);
  StageFields sf;
  update_wall_state(c.ps, grid, c.sp, c.eos, sf);
  ASSERT_EQ(sf.wall_u.size(), c.ps.size());
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    if (c.ps.kind[i] == Kind::fluid) continue;
    // The third row, 3 h below the first fluid row, has no fluid within the support: 0.
    const double expected = c.ps.y[i] > -0.02 ? -0.3 : 0.0;
    EXPECT_NEAR(sf.wall_u[i], expected, 1e-12) << c.ps.y[i];
    EXPECT_NEAR(sf.wall_v[i], 0.0, 1e-12) << c.ps.y[i];
    EXPECT_EQ(c.ps.u[i], 0.0);  // the wall itself stays at rest
  }
}

TEST(WallVelocity, TheExtrapolatedWallDragsTheFirstRowHarderThanAWallAtRest) {
  // In a uniform stream only the walls' laminar terms act on the first row (the fluid pairs have
  // u_i - u_j = 0, the pressure is zero), each proportional to u_i - u_j: with u_j = -U the row
  // sees twice the relative velocity it sees against u_j = 0, so twice the deceleration.
  double du[2];
  for (int k = 0; k < 2; ++k) {
    Channel c = channel(0.3, k == 1);
    NeighbourGrid grid;
    grid.rebuild(c.ps, 3.2 * c.sp.h);
    StageFields sf;
    Rates r;
    evaluate_rates(c.ps, grid, c.sp, c.eos, sf, r);
    std::size_t i = 0;  // column 10, the first fluid row (the grid sorted the store)
    while (i < c.ps.size() && !(c.ps.kind[i] == Kind::fluid && c.ps.y[i] == 0.005 && c.ps.x[i] == 0.1)) ++i;
    ASSERT_LT(i, c.ps.size());
    du[k] = r.du[i];
    if (k == 0) { EXPECT_TRUE(sf.wall_u.empty()); }
  }
  EXPECT_LT(du[0], 0.0);
  EXPECT_NEAR(du[1], 2.0 * du[0], 1e-9 * std::abs(du[0]));
}

}  // namespace
