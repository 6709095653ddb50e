#include "geometry/cell_map.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace nappe {

CellMap::CellMap(const std::vector<Polygon> &solids, const double domain[4], double dx, double ox, double oy,
                 const std::vector<double> &seed_x, const std::vector<double> &seed_y, double ceiling) {
  dx_ = dx;
  // Centres on the lattice, one cell beyond the domain box on every side.
  x0_ = ox + (std::floor((domain[0] - ox) / dx) - 1) * dx;
  y0_ = oy + (std::floor((domain[1] - oy) / dx) - 1) * dx;
  const double nxd = std::ceil((domain[2] - x0_) / dx) + 2, nyd = std::ceil((domain[3] - y0_) / dx) + 2;
  if (!(nxd * nyd <= kMaxCells)) return;  // not built: every question goes to the polygons
  nx_ = static_cast<long>(nxd);
  ny_ = static_cast<long>(nyd);
  state_.assign(static_cast<std::size_t>(nx_ * ny_), outside);
  passable_.assign(state_.size(), 1);
  classify(solids);
  flood(seed_x, seed_y, ceiling);
}

long CellMap::cell(double x, double y) const {
  const double fi = std::floor((x - x0_) / dx_ + 0.5), fj = std::floor((y - y0_) / dx_ + 0.5);
  if (!(fi >= 0 && fj >= 0 && fi < double(nx_) && fj < double(ny_))) return -1;
  return static_cast<long>(fj) * nx_ + static_cast<long>(fi);
}

// Every cell near a solid, by its centre's distance d to the solid's boundary
// against half the cell's diagonal: inside (contained, d beyond it), boundary
// (d within it), else untouched. Passable for the flood: outside every solid
// with d >= dx/2.
void CellMap::classify(const std::vector<Polygon> &solids) {
  const double half_diagonal = dx_ * std::sqrt(0.5);
  for (const auto &p : solids) {
    double bx0, by0, bx1, by1;
    p.bounds(bx0, by0, bx1, by1);
    const long i0 = std::max(0L, static_cast<long>(std::floor((bx0 - x0_) / dx_)) - 1);
    const long i1 = std::min(nx_ - 1, static_cast<long>(std::ceil((bx1 - x0_) / dx_)) + 1);
    const long j0 = std::max(0L, static_cast<long>(std::floor((by0 - y0_) / dx_)) - 1);
    const long j1 = std::min(ny_ - 1, static_cast<long>(std::ceil((by1 - y0_) / dx_)) + 1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const double x = x0_ + i * dx_, y = y0_ + j * dx_;
        const std::size_t c = static_cast<std::size_t>(j * nx_ + i);
        const bool in = p.contains(x, y);
        const double d = p.distance_to_boundary(x, y);
        if (in || d < 0.5 * dx_) passable_[c] = 0;
        if (state_[c] == inside) continue;
        if (in && d > half_diagonal) state_[c] = inside;
        else if (d <= half_diagonal) state_[c] = boundary;
      }
  }
}

// Breadth-first over the eight neighbours of each cell, from the fluid's cells.
void CellMap::flood(const std::vector<double> &seed_x, const std::vector<double> &seed_y, double ceiling) {
  reached_.assign(state_.size(), 0);
  std::deque<long> todo;
  const auto visit = [&](long c) {
    if (c < 0 || reached_[c] || !passable_[c]) return;
    const long row = c / nx_;
    if (y0_ + double(row) * dx_ > ceiling) return;
    reached_[c] = 1;
    ++n_reached_;
    todo.push_back(c);
  };
  for (std::size_t k = 0; k < seed_x.size(); ++k) visit(cell(seed_x[k], seed_y[k]));
  while (!todo.empty()) {
    const long c = todo.front();
    todo.pop_front();
    const long i = c % nx_, j = c / nx_;
    for (long b = -1; b <= 1; ++b)
      for (long a = -1; a <= 1; ++a)
        if ((a || b) && i + a >= 0 && i + a < nx_ && j + b >= 0 && j + b < ny_) visit((j + b) * nx_ + i + a);
  }
}

bool CellMap::inside_solid(const std::vector<Polygon> &solids, double x, double y) const {
  const long c = built() ? cell(x, y) : -1;
  if (c >= 0 && state_[c] != boundary) return state_[c] == inside;
  for (const auto &p : solids) {
    double x0, y0, x1, y1;
    p.bounds(x0, y0, x1, y1);
    if (x <= x0 || x >= x1 || y <= y0 || y >= y1) continue;
    if (p.contains(x, y) && p.distance_to_boundary(x, y) > 0.0) return true;
  }
  return false;
}

bool CellMap::reached_within(double x, double y, double radius, const Vec2 &n, double ahead) const {
  if (!built()) return true;
  const long r = static_cast<long>(std::ceil(radius / dx_));
  const double fi = std::floor((x - x0_) / dx_ + 0.5), fj = std::floor((y - y0_) / dx_ + 0.5);
  const long ci = static_cast<long>(fi), cj = static_cast<long>(fj);
  for (long j = std::max(0L, cj - r); j <= std::min(ny_ - 1, cj + r); ++j)
    for (long i = std::max(0L, ci - r); i <= std::min(nx_ - 1, ci + r); ++i) {
      const double ddx = x0_ + i * dx_ - x, ddy = y0_ + j * dx_ - y;
      if (reached_[static_cast<std::size_t>(j * nx_ + i)] && ddx * ddx + ddy * ddy <= radius * radius &&
          ddx * n[0] + ddy * n[1] > ahead)
        return true;
    }
  return false;
}

}  // namespace nappe
