#pragma once
// Cell linked list with cells at least as large as the kernel support (plus a skin).
// rebuild() sorts the particles by cell (row-major), so that the three cells of one stencil
// row are one contiguous index range: a neighbour scan is three linear sweeps of memory.
// Between rebuilds particles may move by less than skin/2 and every pair within the support
// is still found.
#include <cstdint>
#include <vector>

#include "particles/particles.hpp"

namespace nappe {

class NeighbourGrid {
 public:
  // Sorts `ps` by cell and records the cell ranges. cell_size >= support + skin.
  void rebuild(Particles& ps, double cell_size);

  // Calls fn(j) for every particle j in the 3x3 cells around the cell of (x, y), as of the
  // last rebuild; the caller applies the distance test. i itself is included.
  template <class Fn>
  void for_each_candidate(double x, double y, Fn&& fn) const {
    const int cx = cell_x(x), cy = cell_y(y);
    for (int row = cy - 1; row <= cy + 1; ++row) {
      const std::size_t first = static_cast<std::size_t>(row) * nx_ + (cx - 1);
      const std::uint32_t b = start_[first], e = start_[first + 3];
      for (std::uint32_t j = b; j < e; ++j) fn(j);
    }
  }

  // Index ranges of the three stencil rows of particle position (x, y).
  struct Rows { std::uint32_t begin[3], end[3]; };
  Rows stencil(double x, double y) const {
    Rows r;
    const int cx = cell_x(x), cy = cell_y(y);
    for (int k = 0; k < 3; ++k) {
      const std::size_t first = static_cast<std::size_t>(cy - 1 + k) * nx_ + (cx - 1);
      r.begin[k] = start_[first];
      r.end[k] = start_[first + 3];
    }
    return r;
  }

  double cell_size() const { return cell_; }
  // Positions at the last rebuild, to measure how far particles have moved since.
  const std::vector<double>& x_at_rebuild() const { return x0_; }
  const std::vector<double>& y_at_rebuild() const { return y0_; }

 private:
  int cell_x(double x) const { return clampi(static_cast<int>((x - xmin_) * inv_cell_), 1, nx_ - 2); }
  int cell_y(double y) const { return clampi(static_cast<int>((y - ymin_) * inv_cell_), 1, ny_ - 2); }
  static int clampi(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

  double xmin_ = 0, ymin_ = 0, cell_ = 1, inv_cell_ = 1;
  int nx_ = 3, ny_ = 3;
  std::vector<std::uint32_t> start_;  // start_[c] .. start_[c+1]: particles of cell c
  std::vector<std::uint32_t> cell_of_, order_, count_;
  std::vector<double> x0_, y0_;
};

}  // namespace nappe
