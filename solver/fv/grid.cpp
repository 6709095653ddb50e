// The FV lattice of a case (grid.hpp): mesh box, solid cells by cell centre, a flood fill
// from the open top that drops sealed pockets, and the initial water by cell centre.
#include "fv/grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "boundaries/open_boundary.hpp"
#include "io/limits.hpp"
#include "model/case_error.hpp"

namespace nappe::fv {

namespace {

// Cell centres that fall exactly on a polygon edge (a plate face on a cell centre) are
// classified by a point nudged by a tiny fixed offset, so the answer does not depend on
// rounding.
bool inside(const Polygon& p, double x, double y, double dx) { return p.contains(x + 1e-7 * dx, y + 1.3e-7 * dx); }

}  // namespace

int Grid::column(double x) const { return std::clamp(int(std::floor((x - x0) / dx)), 0, nx - 1); }
int Grid::row(double y) const { return std::clamp(int(std::floor((y - y0) / dx)), 0, ny - 1); }

std::size_t Grid::fluid_cells() const { return std::size_t(std::count(fluid.begin(), fluid.end(), 1)); }

bool Grid::has_outlet() const { return std::find(outflow.begin(), outflow.end(), 1) != outflow.end(); }

namespace {

// The bounding box [x0, y0, x1, y1] of some polygons.
template <class Items, class ShapeOf> std::array<double, 4> bounds_of(const Items& items, ShapeOf shape_of) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> b{inf, inf, -inf, -inf};
  for (const auto& it : items) {
    double a, c, e, f;
    shape_of(it).bounds(a, c, e, f);
    b = {std::min(b[0], a), std::min(b[1], c), std::max(b[2], e), std::max(b[3], f)};
  }
  return b;
}

}  // namespace

const TypedTable* inlet_of(const Case& c) {
  const TypedTable* in = nullptr;
  for (std::size_t k = 0; k < c.boundaries.size(); ++k) {
    const TypedTable& b = c.boundaries[k];
    if (type_of(b).role != BoundaryRole::inlet) continue;
    if (in)
      throw CaseError(
          fmt::format("{}: key 'boundary[{}]': nappe fv writes one inlet; this case has more", c.source_path, k));
    if (b.get_str("mode") != "discharge")
      throw CaseError(
          fmt::format("{}: key 'boundary[{}].mode': nappe fv writes an inlet of prescribed discharge "
                      "only; found \"{}\", allowed: discharge",
                      c.source_path, k, b.get_str("mode")));
    in = &b;
  }
  return in;
}

namespace {

// The box the mesh covers: the case's domain (automatic: as the SPH scene, the bounding box of
// everything plus 10 %), inside the solids' bounding box but for its top, which is `top` if
// given. With open boundaries the solids bound only the bottom (the channel is open at both
// ends), and an inlet's line x1 is the left side.
std::array<double, 4> mesh_box(const Case& c, double top) {
  std::array<double, 4> box{c.domain[0], c.domain[1], c.domain[2], c.domain[3]};
  const auto solid_shape = [](const SolidRegion& s) -> const Polygon& { return s.shape; };
  if (c.domain_auto) {
    const auto bs = bounds_of(c.solids, solid_shape);
    const auto bw = bounds_of(c.water, [](const WaterRegion& w) -> const Polygon& { return w.shape; });
    const double X0 = std::min(bs[0], bw[0]), Y0 = std::min(bs[1], bw[1]), X1 = std::max(bs[2], bw[2]),
                 Y1 = std::max(bs[3], bw[3]);
    const double px = 0.1 * (X1 - X0), py = 0.1 * (Y1 - Y0);
    box = {X0 - px, Y0 - py, X1 + px, Y1 + py};
  }
  if (!c.solids.empty()) {
    const auto b = bounds_of(c.solids, solid_shape);
    box[1] = std::max(box[1], b[1]);
    if (c.boundaries.empty()) box = {std::max(box[0], b[0]), box[1], std::min(box[2], b[2]), box[3]};
  }
  if (const TypedTable* in = inlet_of(c)) box[0] = std::max(box[0], in->get_vec("rect")[2]);
  if (std::isfinite(top)) box[3] = top;
  return box;
}

// Whether the cell centre (x, y) lies in a sink's or an outlet's region.
bool in_outflow(const Case& c, double x, double y) {
  for (const auto& b : c.boundaries) {
    if (const BoundaryRole role = type_of(b).role; role != BoundaryRole::outlet && role != BoundaryRole::sink) continue;
    const auto r = b.get_vec("rect");
    if (x >= r[0] && x < r[2] && y >= r[1] && y < r[3]) return true;
  }
  return false;
}

// The cells reached from the top row through open cells (4-neighbours): the fluid the mesh holds.
std::vector<char> flood_from_top(const Grid& g, const std::vector<char>& open) {
  std::vector<char> fluid(open.size(), 0);
  std::vector<std::pair<int, int>> stack;
  for (int i = 0; i < g.nx; ++i)
    if (open[g.index(i, g.ny - 1)]) {
      fluid[g.index(i, g.ny - 1)] = 1;
      stack.emplace_back(i, g.ny - 1);
    }
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= g.nx || q[1] >= g.ny) continue;
      const std::size_t k = g.index(q[0], q[1]);
      if (open[k] && !fluid[k]) {
        fluid[k] = 1;
        stack.emplace_back(q[0], q[1]);
      }
    }
  }
  return fluid;
}

}  // namespace

Grid make_grid(const Case& c, double dx, double top) {
  const auto [bx0, by0, bx1, by1] = mesh_box(c, top);
  // Cell faces on the case's lattice (lattice_origin + k dx), so that walls, floor, plate face
  // and crest on that lattice are cell faces; the box is rounded inwards (what is cut off
  // lies in a solid or outside all of them).
  const double ox = c.lattice_origin[0], oy = c.lattice_origin[1], eps = 1e-6;
  Grid g;
  g.dx = dx;
  g.x0 = ox + std::ceil((bx0 - ox) / dx - eps) * dx;
  g.y0 = oy + std::ceil((by0 - oy) / dx - eps) * dx;
  const double nx = std::floor((bx1 - g.x0) / dx + eps), ny = std::floor((by1 - g.y0) / dx + eps);
  if (!(nx * ny <= limits::kMaxFvCells))  // before the casts to int and the allocation
    throw CaseError(
        fmt::format("{}: key 'discretisation.dx': dx = {:g} m gives a {:.3g} x {:.3g} lattice for the FV mesh, "
                    "more than the {:g} cells allowed: use a larger dx",
                    c.source_path, dx, nx, ny, limits::kMaxFvCells));
  g.nx = std::max(1, int(nx));
  g.ny = std::max(1, int(ny));
  const std::size_t n = std::size_t(g.nx) * std::size_t(g.ny);
  std::vector<char> open(n, 1);
  g.water.assign(n, 0);
  g.outflow.assign(n, 0);
  g.inlet = inlet_of(c) != nullptr;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.xc(i), y = g.yc(j);
      for (const auto& s : c.solids)
        if (inside(s.shape, x, y, dx)) open[g.index(i, j)] = 0;
      if (open[g.index(i, j)] && in_outflow(c, x, y)) {
        open[g.index(i, j)] = 0;
        g.outflow[g.index(i, j)] = 1;
      }
      if (!open[g.index(i, j)]) continue;
      for (const auto& w : c.water) {
        const bool in = w.is_circle ? std::hypot(x - w.cx, y - w.cy) < w.radius : inside(w.shape, x, y, dx);
        if (in) g.water[g.index(i, j)] = 1;
      }
    }
  g.fluid = flood_from_top(g, open);
  for (std::size_t k = 0; k < n; ++k)
    if (!g.fluid[k]) g.water[k] = 0;
  return g;
}

std::vector<std::size_t> solid_cell_counts(const Case& c, const Grid& g) {
  std::vector<std::size_t> counts(c.solids.size(), 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (std::size_t s = 0; s < c.solids.size(); ++s)
        if (inside(c.solids[s].shape, g.xc(i), g.yc(j), g.dx)) ++counts[s];
  return counts;
}

}  // namespace nappe::fv
