#pragma once
// The finite-volume lattice of a case: square cells of size dx over a box, each cell either
// solid (its centre lies in a solid polygon), outflow (its centre lies in a sink or outlet
// region: left out of the mesh, its faces with fluid cells are the patch `outlet`), fluid
// (kept in the OpenFOAM mesh) or cut off (not connected to the open top, so left out of the
// mesh too). With an inlet, the mesh starts at the inlet line: its left face is the patch
// `inlet`. The same lattice, with the volume fraction alpha sampled back onto it, is what
// every FV measurement reads.
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "model/case.hpp"

namespace nappe::fv {

struct Grid {
  double x0 = 0, y0 = 0, dx = 0;  // lower-left corner and cell size
  int nx = 0, ny = 0;
  std::vector<char> fluid;    // nx*ny: 1 = the cell is in the mesh
  std::vector<char> water;    // nx*ny: 1 = the cell centre lies in a water region at t = 0
  std::vector<char> outflow;  // nx*ny: 1 = the cell centre lies in a sink or outlet region
  bool inlet = false;         // the left face (x = x0) is the inlet patch

  std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(nx) + std::size_t(i); }
  double xc(int i) const { return x0 + (i + 0.5) * dx; }
  double yc(int j) const { return y0 + (j + 0.5) * dx; }
  double x1() const { return x0 + nx * dx; }
  double y1() const { return y0 + ny * dx; }
  // Column / row holding x / y (clamped to the lattice).
  int column(double x) const;
  int row(double y) const;
  bool is_fluid(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny && fluid[index(i, j)]; }
  std::size_t fluid_cells() const;
  bool has_outlet() const;
};

// The mesh box: x range and bottom from the solids' bounding box (clipped to the case's
// domain, or of the SPH's automatic domain, the bounding box of everything plus 10 %; the
// domain itself when there are no solids), top at `top` (the domain top when
// top is NaN), rounded inwards to faces on the case's lattice_origin + k dx (cells are
// square). A scene with open boundaries is a channel that the solids do not close: its x range
// is the domain's, from the inlet line x1 when there is an inlet (one at most: more is a
// CaseError, as is an inlet in level mode, which has no FV counterpart here).
// Cells whose centre lies in a solid are removed, and so are fluid cells that cannot be
// reached from the top row (sealed pockets would leave the pressure undetermined).
Grid make_grid(const Case& c, double dx, double top = NAN);

// The case's inlet (nullptr without one). One inlet, in discharge mode: the FV patch
// (variableHeightFlowRateInletVelocity) prescribes a flow rate; a constant-head tank would need
// another pair of conditions, not written here. Throws CaseError otherwise.
const TypedTable* inlet_of(const Case& c);

// Per solid: how many cells it removed (a solid thinner than a cell can vanish).
std::vector<std::size_t> solid_cell_counts(const Case& c, const Grid& g);

}  // namespace nappe::fv
