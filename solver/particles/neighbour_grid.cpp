#include "particles/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nappe {

void NeighbourGrid::rebuild(Particles& ps, double cell_size) {
  const std::size_t n = ps.size();
  cell_ = cell_size;
  inv_cell_ = 1.0 / cell_size;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  if (n) {
    auto [a, b] = std::minmax_element(ps.x.begin(), ps.x.end());
    auto [c, d] = std::minmax_element(ps.y.begin(), ps.y.end());
    xmin = *a; xmax = *b; ymin = *c; ymax = *d;
  }
  // One empty cell of padding on every side, so that the 3x3 stencil needs no bounds test.
  xmin_ = xmin - cell_;
  ymin_ = ymin - cell_;
  const double nxd = std::floor((xmax - xmin_) * inv_cell_) + 2.0;
  const double nyd = std::floor((ymax - ymin_) * inv_cell_) + 2.0;
  if (!(nxd * nyd < 2.0e9)) throw std::runtime_error("neighbour grid: domain too large for its cells");
  nx_ = static_cast<int>(nxd) + 1;
  ny_ = static_cast<int>(nyd) + 1;
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;

  // Counting sort by cell index (stable: equal cells keep their relative order).
  cell_of_.resize(n);
  count_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = static_cast<std::size_t>(cell_y(ps.y[i])) * nx_ + cell_x(ps.x[i]);
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++count_[c + 1];
  }
  start_.assign(ncell + 1, 0);
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] = start_[c] + count_[c + 1];
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  ps.permute(order_);
  x0_ = ps.x;
  y0_ = ps.y;
}

}  // namespace nappe
