#pragma once
// Cell linked list with cells at least as large as the kernel support (plus a skin).
// rebuild() sorts the particles by cell (row-major), fluid before walls within a cell, so that
// the three cells of one stencil row are one contiguous index range (a neighbour scan is three
// linear sweeps of memory) and the fluid of one cell is a range of its own.
// rebuild() also makes the neighbour lists (Verlet lists with a skin, Verlet 1967) of radius
// cell_size = support + skin, from the positions it is given, which it keeps as the reference.
// Verlet's criterion: while no particle is skin/2 or more from its reference position, every
// pair within the support is listed (|x_ij| < support at the positions now implies
// |x_ij| < support + skin at the reference ones) and the 3x3 stencil of a point still finds
// every particle within the support of it. So the lists and the sort serve several steps:
// update() rebuilds only when the largest displacement since the build, plus what the next
// step may add, reaches skin/2; covers() tests the criterion at the positions now (the time
// loop tests it at every stage and redoes a step that broke it); missing_pairs() checks the
// lists against a fresh build (the debug check NAPPE_CHECK_LISTS=1, and the unit tests).
// A periodic x (set_periodic_x, the case's domain.periodic_x): the columns of cells tile the
// strip [x0, x0 + length) and wrap, and a pair's x separation is its nearest image's
// (separation_x): the lists, the displacement test and the pair loop see across the seam.
// for_each_candidate and stencil() do not wrap (the probes' kernel sums stop at the seam).
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "particles/particles.hpp"

namespace nappe {

class NeighbourGrid {
 public:
  // Sorts `ps` by cell and builds the lists from its positions now. cell_size = support + skin.
  void rebuild(Particles& ps, double cell_size);
  // The same with the given reference positions (a restart file's, in the store's order: the
  // store is already sorted by them, so the run goes on with the lists it had).
  void rebuild(Particles& ps, double cell_size, std::vector<double> x_ref, std::vector<double> y_ref);
  // Rebuilds when the lists are invalid, or when the largest displacement since the build plus
  // `ahead` (a bound on the next step's move) reaches skin/2. Returns whether it rebuilt.
  bool update(Particles& ps, double cell_size, double skin, double ahead);
  // Verlet's criterion at the positions now: every particle less than skin/2 from its reference.
  bool covers(const Particles& ps, double skin) const;
  // The largest displacement since the build (0 for an empty store).
  double max_displacement(const Particles& ps) const;
  // Particles were inserted or removed, or moved by hand: the next update() rebuilds.
  void invalidate() { valid_ = false; }
  bool valid_for(const Particles& ps) const { return valid_ && x_ref_.size() == ps.size(); }
  // The reference positions (the restart file keeps them).
  const std::vector<double>& x_reference() const { return x_ref_; }
  const std::vector<double>& y_reference() const { return y_ref_; }
  // Pairs within `support` at the positions now that the lists lack (found by a fresh build):
  // fluid-fluid and fluid-wall pairs, (id_i, id_j) by stable id. Empty when the lists are exact.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> missing_pairs(const Particles& ps, double support) const;

  // Calls fn(j) for every particle j in the 3x3 cells around the cell of (x, y), as of the
  // last rebuild (every j within the support of (x, y) while covers() holds); the caller
  // applies the distance test. i itself is included.
  template <class Fn> void for_each_candidate(double x, double y, Fn&& fn) const {
    const int cx = cell_x(x), cy = cell_y(y);
    for (int row = cy - 1; row <= cy + 1; ++row) {
      const std::size_t first = static_cast<std::size_t>(row) * nx_ + (cx - 1);
      const std::uint32_t b = start_[2 * first], e = start_[2 * (first + 3)];
      for (std::uint32_t j = b; j < e; ++j) fn(j);
    }
  }

  // Index ranges of the three stencil rows of particle position (x, y).
  struct Rows {
    std::uint32_t begin[3], end[3];
  };
  Rows stencil(double x, double y) const {
    Rows r;
    const int cx = cell_x(x), cy = cell_y(y);
    for (int k = 0; k < 3; ++k) {
      const std::size_t first = static_cast<std::size_t>(cy - 1 + k) * nx_ + (cx - 1);
      r.begin[k] = start_[2 * first];
      r.end[k] = start_[2 * (first + 3)];
    }
    return r;
  }

  // The neighbour lists, valid until the next rebuild while covers() holds (every pair within
  // the support is listed; the caller applies the distance test). A fluid particle
  // lists its fluid neighbours, then its wall neighbours; a wall particle its fluid neighbours
  // only. Entries ascend in j (cell-scan order; in a periodic strip the far side's column
  // comes in stencil order), whatever the number of threads.
  struct Span {
    const std::uint32_t* first;
    std::size_t n;
  };
  Span fluid_neighbours(std::size_t i) const { return {first_[i], n_fluid_[i]}; }
  Span wall_neighbours(std::size_t i) const { return {first_[i] + n_fluid_[i], n_wall_[i]}; }

  double cell_size() const { return cell_; }

  // x wraps on [x0, x0 + length) from the next build on (length <= 0: not periodic). The strip
  // must hold at least three cells.
  void set_periodic_x(double x0, double length) {
    period_x0_ = x0;
    period_ = length > 0 ? length : 0.0;
    valid_ = false;
  }
  double period_x() const { return period_; }
  // The x separation d = x_i - x_j of a pair, that of the nearest image in a periodic strip.
  double separation_x(double d) const { return period_ > 0 ? d - period_ * std::nearbyint(d / period_) : d; }

  // Contiguous ranges of particles of about equal work for `parts` threads, from the lists'
  // lengths (as of the last build): [bounds[t], bounds[t+1]) for thread t. For the pair loop a
  // fluid particle weighs 2 + its list's length (fluid and walls), a wall particle 1, or 2 + its
  // list's length with pair_loop_and_walls (dynamic walls: their own continuity); for the wall
  // pressure (walls_only) a wall particle weighs 2 + its fluid list's length, a fluid particle 1.
  // A split by index alone can give one thread the floor's rows (many walls, cheap in the pair
  // loop) and the other the bulk of the fluid.
  enum class Work { pair_loop, pair_loop_and_walls, walls_only };
  const std::vector<std::size_t>& balanced_ranges(std::size_t parts, Work w) const;

 private:
  int cell_x(double x) const {
    if (period_ > 0) {  // columns 1 .. nx_ - 2 tile the strip
      const int n = nx_ - 2, k = static_cast<int>(std::floor((x - period_x0_) * inv_cell_x_)) % n;
      return 1 + (k < 0 ? k + n : k);
    }
    return clampi(static_cast<int>((x - xmin_) * inv_cell_), 1, nx_ - 2);
  }
  // A stencil column: in a periodic strip the padding columns stand for the far side's.
  int wrap_column(int col) const {
    if (period_ <= 0) return col;
    return col == 0 ? nx_ - 2 : (col == nx_ - 1 ? 1 : col);
  }
  int cell_y(double y) const { return clampi(static_cast<int>((y - ymin_) * inv_cell_), 1, ny_ - 2); }
  static int clampi(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

  void sort_and_build(Particles& ps, double cell_size);
  // fn(cell) for the 3x3 cells around the cell of (x, y), row by row (columns wrapped).
  template <class Fn> void for_each_stencil_cell(double x, double y, Fn&& fn) const {
    const int cx = cell_x(x), cy = cell_y(y);
    for (int row = cy - 1; row <= cy + 1; ++row)
      for (int col = cx - 1; col <= cx + 1; ++col) fn(static_cast<std::size_t>(row) * nx_ + wrap_column(col));
  }
  double xmin_ = 0, ymin_ = 0, cell_ = 1, inv_cell_ = 1;
  double period_x0_ = 0, period_ = 0, inv_cell_x_ = 1;  // a periodic x: the strip and its columns' width
  bool valid_ = false;
  std::vector<double> x_ref_, y_ref_;  // positions at the build, in the store's order
  int nx_ = 3, ny_ = 3;
  // Cell c holds [start_[2c], start_[2c+1]) fluid, then [start_[2c+1], start_[2c+2]) walls.
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> cell_of_, order_, count_;
  void build_lists(const Particles& ps);
  std::size_t append_within(double xi, double yi, double r2max, std::uint32_t b, std::uint32_t e, std::size_t i,
                            std::uint32_t* out, std::size_t n) const;
  // The lists live in one piece per chunk (a chunk lists a contiguous range of particles,
  // exec/thread_team.hpp); the list of i starts at first_[i]: n_fluid_[i] fluid, then n_wall_[i] walls.
  // A piece is sized to the stencil candidates of its range before it is filled, so it never
  // moves while filled; its memory is not initialised (only what is written is resident).
  struct Piece {
    std::unique_ptr<std::uint32_t[]> data;
    std::size_t capacity = 0;
  };
  std::vector<Piece> part_;
  std::vector<const std::uint32_t*> first_;
  std::vector<std::uint32_t> n_fluid_, n_wall_;
  std::vector<std::uint8_t> is_wall_;
  // balanced_ranges' answers, kept until the next build (one per kind of work).
  struct Ranges {
    std::size_t parts = 0;
    std::vector<std::size_t> bounds;
  };
  mutable Ranges ranges_[3];
};

}  // namespace nappe
