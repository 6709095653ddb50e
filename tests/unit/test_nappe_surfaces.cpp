// The surfaces of the topmost body of fluid per bin of dx (probes/measures.hpp,
// topmost_body_surfaces; the jet_profile and steady_nappe_profile probes): a column standing on
// the floor gives its bottom and top, dx/2 beyond the outermost particles; over a pool, a sheet
// more than 2.5 dx above it is the topmost body and the pool is not; buffer particles of an
// open boundary (zone > 0), wall particles and fluid outside [x0, x1) count for nothing; bins
// without fluid are left out.
#include <gtest/gtest.h>

#include "geometry/scene.hpp"
#include "model/case.hpp"
#include "particles/neighbour_grid.hpp"
#include "probes/measures.hpp"

namespace {

using namespace nappe;

constexpr double kDx = 0.01;

struct World {
  Case c;
  Scene scene;
  NeighbourGrid grid;
  SchemeParams sp;
  TaitEOS eos{};
  World() { c.dx = kDx; }
  ProbeContext ctx() const { return {c, scene, scene.particles, grid, sp, eos}; }
};

TEST(NappeSurfaces, ColumnSheetOverPoolAndWhatDoesNotCount) {
  World w;
  Particles& ps = w.scene.particles;
  const double x0 = 0.0;
  for (int j = 0; j < 5; ++j) ps.add(Kind::fluid, x0 + 0.5 * kDx, j * kDx, 0, 0, 1000, 0.1);    // bin 0: a column
  for (int j = 0; j < 3; ++j) ps.add(Kind::fluid, x0 + 1.4 * kDx, j * kDx, 0, 0, 1000, 0.1);    // bin 1: a pool
  for (int j = 10; j < 13; ++j) ps.add(Kind::fluid, x0 + 1.6 * kDx, j * kDx, 0, 0, 1000, 0.1);  // and a sheet
  ps.insert(99, 1, x0 + 2.5 * kDx, 0.5, 0, 0, 1000, 0.1);          // bin 2: a buffer particle only
  ps.add(Kind::wall_dummy, x0 + 3.5 * kDx, 0.3, 0, 0, 1000, 0.1);  // bin 3: a wall particle only
  ps.add(Kind::fluid, x0 + 4.5 * kDx, 0.7, 0, 0, 1000, 0.1);       // outside [x0, x1)
  const auto bins = topmost_body_surfaces(w.ctx(), x0, x0 + 4 * kDx);
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_NEAR(bins[0].x, x0 + 0.5 * kDx, 1e-12);
  EXPECT_NEAR(bins[0].lower, -0.5 * kDx, 1e-12);
  EXPECT_NEAR(bins[0].upper, 4.5 * kDx, 1e-12);
  EXPECT_NEAR(bins[1].x, x0 + 1.5 * kDx, 1e-12);
  EXPECT_NEAR(bins[1].lower, 9.5 * kDx, 1e-12);  // the sheet's bottom, not the pool's
  EXPECT_NEAR(bins[1].upper, 12.5 * kDx, 1e-12);
}

}  // namespace
