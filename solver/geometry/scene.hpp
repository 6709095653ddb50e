#pragma once
// From a case's polygons to particles: the wall layers (interface layer on the surface,
// dummy layers behind it on the particle lattice) and the fluid lattice, at rest in
// hydrostatic equilibrium (docs/method.md sections 3-4).
#include <array>
#include <string>
#include <vector>

#include "geometry/cell_map.hpp"
#include "model/case.hpp"
#include "particles/particles.hpp"
#include "physics/tait_eos.hpp"

namespace nappe {

struct Scene {
  Particles particles;
  std::vector<Polygon> solids;
  std::vector<double> water_eta;   // effective free surface of each water region
  std::array<double, 4> domain{};  // xmin ymin xmax ymax
  double dx = 0, h = 0, support = 0;
  int dummy_layers = 0;
  CellMap cells;             // inside/outside by cell, and where the fluid can reach
  double reach_ceiling = 0;  // no cell above it is reached (geometry/cell_map.hpp)
  bool periodic_x = false;   // domain.periodic_x: x wraps on [domain[0], domain[2])

  // Whether (x, y) lies inside a solid (strictly, by more than `margin`).
  bool inside_solid(double x, double y, double margin = 0.0) const;
  // The same with margin 0, by cell (the run's penetration check): the polygons are asked only
  // in the cells that a solid's boundary crosses.
  bool penetrated(double x, double y) const { return cells.inside_solid(solids, x, y); }
  // Distance from (x, y) to the nearest solid surface (infinity without solids).
  double distance_to_solid(double x, double y) const;
  // A periodic x: the strip the particles are built in, [domain[0], domain[2]) (a solid or water
  // region reaching past it is cut there: its image across the seam stands for the rest).
  bool outside_strip(double x) const { return periodic_x && (x < domain[0] - 1e-9 * dx || x >= domain[2] - 1e-9 * dx); }
  // A periodic x: fluid that left the strip across one side comes back across the other.
  void wrap_x(Particles& ps) const;
  bool in_domain(double x, double y) const {
    return x >= domain[0] && x <= domain[2] && y >= domain[1] && y <= domain[3];
  }
};

// Estimated particle count, computed from areas and perimeters before anything is allocated.
double estimate_particle_count(const Case& c);

// Throws CaseError (naming the case file and the region) when the geometry cannot be built.
Scene build_scene(const Case& c, const TaitEOS& eos);

}  // namespace nappe
