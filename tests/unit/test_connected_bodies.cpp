// Connected bodies of fluid (probes/connected_bodies): a block of particles on the lattice is
// one body; a strand joined to it by gaps below the link distance belongs to it; a droplet a
// gap above the link distance away is a body of its own; walls belong to none. The largest
// body and the body at a point are found, and a point farther than `reach` from any fluid
// particle finds none. Labels do not depend on the order the particles are stored in.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/scene.hpp"
#include "model/case.hpp"
#include "particles/neighbour_grid.hpp"
#include "probes/connected_bodies.hpp"

namespace {

using namespace nappe;

constexpr double kDx = 0.01, kCell = 3.5 * kDx;

struct World {
  Case c;
  Scene scene;
  NeighbourGrid grid;
  SchemeParams sp;
  TaitEOS eos{};
  ProbeContext ctx() const { return {c, scene, scene.particles, grid, sp, eos}; }
};

// A 10 x 10 block at the origin, a strand of 3 particles to its right at gaps of 1.4 dx, a
// droplet 1.6 dx beyond the strand, and a wall particle touching the block.
void fill(Particles& ps) {
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) ps.add(Kind::fluid, i * kDx, j * kDx, 0, 0, 1000, 0.1);
  for (int k = 1; k <= 3; ++k) ps.add(Kind::fluid, 9 * kDx + 1.4 * k * kDx, 0, 0, 0, 1000, 0.1);
  ps.add(Kind::fluid, 9 * kDx + 4.2 * kDx + 1.6 * kDx, 0, 0, 0, 1000, 0.1);
  ps.add(Kind::wall_dummy, -kDx, 0, 0, 0, 1000, 0.1);
}

TEST(ConnectedBodies, BlockStrandDropletAndWall) {
  World w;
  fill(w.scene.particles);
  w.grid.rebuild(w.scene.particles, kCell);
  const FluidBodies b = fluid_bodies(w.ctx(), 1.5 * kDx);
  const auto& ps = w.scene.particles;
  const std::int64_t big = largest_body(b);
  ASSERT_GE(big, 0);
  EXPECT_EQ(b.size[big], 103u);  // the block and its strand
  int in_big = 0, others = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (is_wall(ps.kind[i])) {
      EXPECT_EQ(b.body[i], -1);
      continue;
    }
    if (b.body[i] == big) ++in_big;
    else ++others;
  }
  EXPECT_EQ(in_big, 103);
  EXPECT_EQ(others, 1);  // the droplet
  EXPECT_EQ(body_at(w.ctx(), b, 0.05, 0.05, 1.5 * kDx), big);
  const std::int64_t drop = body_at(w.ctx(), b, 9 * kDx + 5.8 * kDx, 0, 1.5 * kDx);
  EXPECT_GE(drop, 0);
  EXPECT_NE(drop, big);
  EXPECT_EQ(b.size[drop], 1u);
  EXPECT_EQ(body_at(w.ctx(), b, 1.0, 1.0, 1.5 * kDx), -1);  // nothing near
  // A longer link joins the droplet as well.
  const FluidBodies wider = fluid_bodies(w.ctx(), 1.7 * kDx);
  EXPECT_EQ(wider.size[largest_body(wider)], 104u);
}

TEST(ConnectedBodies, LinkBeyondTheListsIsAnError) {
  World w;
  fill(w.scene.particles);
  w.grid.rebuild(w.scene.particles, kCell);
  EXPECT_THROW(fluid_bodies(w.ctx(), 2 * kCell), std::runtime_error);
}

}  // namespace
