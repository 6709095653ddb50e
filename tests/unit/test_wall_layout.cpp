// Where the scene puts wall and fluid particles (solver/geometry/scene.cpp), in both wall
// layouts (docs/method.md section 4): the paper's, the interface layer on the surface and the
// fluid dx off it; and discretisation.walls_half_inside (Adami et al. 2012), every wall layer
// half a spacing deeper and the fluid dx/2 off the surface, so that the water drawn is the
// water's volume: a still tank of depth H holds H/dx rows whose cells end on the floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "model/case_error.hpp"
#include "physics/tait_eos.hpp"

namespace {

using namespace nappe;

// A tank 1 m wide with side walls 0.2 m thick and its floor `floor` thick (m), water 0.5 m deep,
// dx = 0.05; `extra` goes into [discretisation].
std::string tank(const std::string& extra, double floor = 0.2) {
  const std::string bed = std::to_string(-floor);
  return R"(
name = "tank"
[discretisation]
dx = 0.05
)" + extra +
         R"(
[domain]
box = [-0.3, -0.3, 1.3, 1.0]
[[solid]]
polygon = [[-0.2, )" +
         bed + "], [1.2, " + bed + R"(], [1.2, 0.8], [1.0, 0.8], [1.0, 0.0], [0.0, 0.0], [0.0, 0.8], [-0.2, 0.8]]
[[water]]
rect = [0.0, 0.0, 1.0, 0.5]
)";
}

Scene scene_of(const std::string& text) {
  const Case c = parse_case_string(text, "tank.toml");
  const TaitEOS eos{c.rho0, c.effective_c0(), c.gamma};
  return build_scene(c, eos);
}

// Heights of the particles of kind k under the water (0.1 < x < 0.9), sorted and unique.
std::vector<double> rows(const Scene& s, Kind k) {
  std::vector<double> ys;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.kind[i] == k && s.particles.x[i] > 0.1 && s.particles.x[i] < 0.9)
      ys.push_back(std::round(s.particles.y[i] * 1e6) / 1e6);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  return ys;
}

TEST(WallLayout, OnTheSurfaceTheInterfaceLayerIsOnTheFloorAndTheFluidDxAboveIt) {
  const Scene s = scene_of(tank(""));
  EXPECT_EQ(rows(s, Kind::wall_interface), (std::vector<double>{0.0}));
  EXPECT_EQ(rows(s, Kind::wall_dummy), (std::vector<double>{-0.1, -0.05}));
  const std::vector<double> fluid = rows(s, Kind::fluid);
  ASSERT_FALSE(fluid.empty());
  EXPECT_DOUBLE_EQ(fluid.front(), 0.05);
  EXPECT_DOUBLE_EQ(fluid.back(), 0.5);  // 10 rows, their cells from dx/2 to H + dx/2
  EXPECT_EQ(fluid.size(), 10u);
}

TEST(WallLayout, HalfInsideEveryLayerIsHalfASpacingDeeperAndTheFluidCellsEndOnTheFloor) {
  const Scene s = scene_of(tank("walls_half_inside = true\n"));
  EXPECT_EQ(rows(s, Kind::wall_interface), (std::vector<double>{-0.025}));
  EXPECT_EQ(rows(s, Kind::wall_dummy), (std::vector<double>{-0.125, -0.075}));
  const std::vector<double> fluid = rows(s, Kind::fluid);
  ASSERT_FALSE(fluid.empty());
  EXPECT_DOUBLE_EQ(fluid.front(), 0.025);
  EXPECT_DOUBLE_EQ(fluid.back(), 0.475);  // 10 rows, their cells from 0 to H
  EXPECT_EQ(fluid.size(), 10u);
  // Each wall particle under the water carries the floor's outward normal (a dummy the normal of
  // its nearest interface point, not of the floor's underside); the corner's inner point (dx/2
  // inside both the floor and the left wall) the mean of theirs.
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (s.particles.kind[i] == Kind::fluid) continue;
    const double x = s.particles.x[i], y = s.particles.y[i], nx = s.particles.nx[i], ny = s.particles.ny[i];
    EXPECT_NEAR(std::hypot(nx, ny), 1.0, 1e-12);
    if (x > 0.1 && x < 0.9 && y > -0.15 && y < 0) { EXPECT_DOUBLE_EQ(ny, 1.0) << x << " " << y; }
    if (std::abs(x + 0.025) < 1e-9 && std::abs(y + 0.025) < 1e-9) {
      EXPECT_NEAR(nx, std::sqrt(0.5), 1e-12);  // the left wall faces +x, the floor +y
      EXPECT_NEAR(ny, std::sqrt(0.5), 1e-12);
    }
  }
}

// The floor's particles in the column x = 0.475 that face up (the water's side): their heights
// and gate shifts.
struct FloorLayers {
  std::vector<double> up_y, up_shift;
};
FloorLayers floor_layers(const Scene& s) {
  FloorLayers f;
  const Particles& ps = s.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::fluid || std::abs(ps.x[i] - 0.475) > 1e-9 || ps.ny[i] < 0.5) continue;
    f.up_y.push_back(std::round(ps.y[i] * 1e6) / 1e6);
    f.up_shift.push_back(std::round(ps.gate_shift[i] * 1e6) / 1e6);
  }
  return f;
}

TEST(WallLayout, HalfInsideAThinFloorGetsTheWatersLayersToTheKernelsDepthWithTheirDepthsAsGateShifts) {
  // A floor 2 dx thick holds two rows; the nearest-edge pass gives the upper one to the water's
  // side and the lower one to the underside. The water's side gets the lower one again and a row
  // below the floor, each with its depth as its gate shift, so that fluid under the floor would
  // not see them.
  const FloorLayers f = floor_layers(scene_of(tank("walls_half_inside = true\n", 0.1)));
  std::vector<std::size_t> order(f.up_y.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f.up_y[a] > f.up_y[b]; });
  ASSERT_EQ(order.size(), 3u);
  EXPECT_DOUBLE_EQ(f.up_y[order[0]], -0.025);
  EXPECT_DOUBLE_EQ(f.up_shift[order[0]], 0.0);
  EXPECT_DOUBLE_EQ(f.up_y[order[1]], -0.075);
  EXPECT_DOUBLE_EQ(f.up_shift[order[1]], 0.075);
  EXPECT_DOUBLE_EQ(f.up_y[order[2]], -0.125);
  EXPECT_DOUBLE_EQ(f.up_shift[order[2]], 0.125);
  // A floor deeper than the layers reach (4 dx; they reach 3 dx): the nearest-edge pass serves the
  // water alone.
  const FloorLayers thick = floor_layers(scene_of(tank("walls_half_inside = true\n", 0.2)));
  EXPECT_EQ(thick.up_y.size(), 3u);
  for (double g : thick.up_shift) EXPECT_EQ(g, 0.0);
}

TEST(WallLayout, HalfInsideRefusesAWallWhoseDensityEvolves) {
  try {
    scene_of(tank("walls_half_inside = true\n[scheme]\nwall = \"dynamic\"\n"));
    FAIL() << "accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("discretisation.walls_half_inside"), std::string::npos) << e.what();
  }
}

}  // namespace
