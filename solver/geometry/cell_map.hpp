#pragma once
// The scene on a lattice of square cells of side dx (centres on the particle
// lattice), for two questions asked of every particle or wall point:
//  - is a fluid particle inside a solid? A cell wholly outside every solid (its
//  centre more
//    than half its diagonal from them) or wholly inside one answers at once;
//    only a cell that a solid's boundary crosses asks the polygons (the run's
//    penetration check, every step);
//  - can the fluid reach a wall point? The cells the fluid can reach are a
//  flood fill from the
//    cells of the fluid particles at the start, through cells outside every
//    solid (centre at least dx/2 from them) within the domain box and below a
//    ceiling: the top of the highest solid, or the fluid's highest energy head
//    (y + p/(rho0 g) + |u|^2/(2g) at the start) plus a kernel support and dx,
//    whichever is higher. The fluid can rise no higher than its head without a
//    wall to run up, and a wall lets it rise no higher than the wall's top: the
//    outside faces of a flume or a tank (which the fluid could reach only by
//    going over the walls) are not reached. A wall point is needed where a
//    fluid particle in a reached cell can have it within the kernel support
//    (scene.cpp keeps only those).
// A map that would exceed kMaxCells is not built (a huge domain at a small dx):
// every cell then answers "boundary" and "reached", and the scene is modelled
// as before (every face has walls).
#include <cstdint>
#include <limits>
#include <vector>

#include "model/polygon.hpp"

namespace nappe {

class CellMap {
 public:
  static constexpr double kMaxCells = 5e7;
  CellMap() = default;
  // domain: xmin ymin xmax ymax; (ox, oy): the lattice origin; seeds: the
  // fluid's positions; ceiling: no cell above it is reached.
  CellMap(const std::vector<Polygon> &solids, const double domain[4], double dx, double ox, double oy,
          const std::vector<double> &seed_x, const std::vector<double> &seed_y, double ceiling);

  bool built() const { return !state_.empty(); }
  // Whether (x, y) lies strictly inside a solid; asks the polygons only in
  // boundary cells.
  bool inside_solid(const std::vector<Polygon> &solids, double x, double y) const;
  // Whether a reached cell's centre c lies within `radius` of (x, y), and ahead of it along n:
  // (c - (x, y)).n > ahead (any where ahead is -infinity).
  bool reached_within(double x, double y, double radius, const Vec2 &n = {0.0, 0.0},
                      double ahead = -std::numeric_limits<double>::infinity()) const;
  std::size_t reached_cells() const { return n_reached_; }

 private:
  enum State : std::uint8_t { outside = 0, inside = 1, boundary = 2 };
  long cell(double x, double y) const;  // -1 off the map
  void classify(const std::vector<Polygon> &solids);
  void flood(const std::vector<double> &seed_x, const std::vector<double> &seed_y, double ceiling);
  double x0_ = 0, y0_ = 0, dx_ = 1;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint8_t> passable_, reached_;
  std::size_t n_reached_ = 0;
};

}  // namespace nappe
