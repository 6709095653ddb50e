#include "particles/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exec/thread_team.hpp"

namespace nappe {

void NeighbourGrid::rebuild(Particles& ps, double cell_size) { rebuild(ps, cell_size, ps.x, ps.y); }

void NeighbourGrid::rebuild(Particles& ps, double cell_size, std::vector<double> x_ref, std::vector<double> y_ref) {
  if (x_ref.size() != ps.size() || y_ref.size() != ps.size())
    throw std::invalid_argument("neighbour grid: reference positions of another store");
  x_ref_ = std::move(x_ref);
  y_ref_ = std::move(y_ref);
  sort_and_build(ps, cell_size);
  valid_ = true;
}

bool NeighbourGrid::update(Particles& ps, double cell_size, double skin, double ahead) {
  if (valid_for(ps) && cell_size == cell_ && max_displacement(ps) + ahead < 0.5 * skin) return false;
  rebuild(ps, cell_size);
  return true;
}

double NeighbourGrid::max_displacement(const Particles& ps) const {
  const std::size_t n = std::min(ps.size(), x_ref_.size());
  const double *x = ps.x.data(), *y = ps.y.data(), *xr = x_ref_.data(), *yr = y_ref_.data();
  const double d2 = parallel_reduce(
      n, 0.0,
      [&](std::size_t lo, std::size_t hi) {
        double m = 0.0;
        for (std::size_t i = lo; i < hi; ++i) {
          const double dx = separation_x(x[i] - xr[i]), dy = y[i] - yr[i];
          m = std::max(m, dx * dx + dy * dy);
        }
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  return std::sqrt(d2);
}

bool NeighbourGrid::covers(const Particles& ps, double skin) const {
  return valid_for(ps) && max_displacement(ps) < 0.5 * skin;
}

// Counting sort by the key 2 cell + (wall ? 1 : 0) of the reference positions (stable: equal
// keys keep their order, so a store already in this order stays as it is).
void NeighbourGrid::sort_and_build(Particles& ps, double cell_size) {
  const std::size_t n = ps.size();
  cell_ = cell_size;
  inv_cell_ = 1.0 / cell_size;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  if (n) {
    auto [a, b] = std::minmax_element(x_ref_.begin(), x_ref_.end());
    auto [c, d] = std::minmax_element(y_ref_.begin(), y_ref_.end());
    xmin = *a;
    xmax = *b;
    ymin = *c;
    ymax = *d;
  }
  // One empty cell of padding on every side, so that the 3x3 stencil needs no bounds test.
  xmin_ = xmin - cell_;
  ymin_ = ymin - cell_;
  const double nxd = std::floor((xmax - xmin_) * inv_cell_) + 2.0;
  const double nyd = std::floor((ymax - ymin_) * inv_cell_) + 2.0;
  if (!(nxd * nyd < 1.0e9)) throw std::runtime_error("neighbour grid: domain too large for its cells");
  nx_ = static_cast<int>(nxd) + 1;
  ny_ = static_cast<int>(nyd) + 1;
  if (period_ > 0) {  // whole columns at least a cell wide tile the strip, one padding column each side
    const int columns = static_cast<int>(std::floor(period_ / cell_ * (1 + 1e-12)));
    if (columns < 3) throw std::runtime_error("neighbour grid: a periodic strip narrower than three cells");
    nx_ = columns + 2;
    inv_cell_x_ = columns / period_;
  }
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;

  const std::size_t nkey = 2 * ncell;
  cell_of_.resize(n);
  count_.assign(nkey + 1, 0);
  parallel_for(n, [&](std::size_t i) {
    const std::size_t c = static_cast<std::size_t>(cell_y(y_ref_[i])) * nx_ + cell_x(x_ref_[i]);
    cell_of_[i] = static_cast<std::uint32_t>(2 * c + (ps.kind[i] == Kind::fluid ? 0 : 1));
  });
  for (std::size_t i = 0; i < n; ++i) ++count_[cell_of_[i] + 1];
  start_.assign(nkey + 1, 0);
  for (std::size_t c = 0; c < nkey; ++c) start_[c + 1] = start_[c] + count_[c + 1];
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  bool sorted = true;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t to = fill[cell_of_[i]]++;
    order_[to] = static_cast<std::uint32_t>(i);
    sorted = sorted && to == i;
  }
  if (!sorted) {
    ps.permute(order_);
    std::vector<double> tmp(n);
    for (auto* r : {&x_ref_, &y_ref_}) {
      for (std::size_t i = 0; i < n; ++i) tmp[i] = (*r)[order_[i]];
      r->swap(tmp);
    }
  }
  build_lists(ps);
  for (Ranges& r : ranges_) r.parts = 0;
}

const std::vector<std::size_t>& NeighbourGrid::balanced_ranges(std::size_t parts, Work w) const {
  Ranges& r = ranges_[static_cast<int>(w)];
  if (r.parts == parts) return r.bounds;
  const std::size_t n = n_fluid_.size();
  const bool fluid_fluid = w != Work::walls_only, wall_lists = w != Work::pair_loop;
  std::vector<double> prefix(n + 1, 0.0);  // work before particle i
  for (std::size_t i = 0; i < n; ++i) {
    const bool heavy = is_wall_[i] ? wall_lists : fluid_fluid;
    prefix[i + 1] = prefix[i] + (heavy ? 2.0 + n_fluid_[i] + n_wall_[i] : 1.0);
  }
  r.bounds.assign(parts + 1, n);
  r.bounds[0] = 0;
  for (std::size_t t = 1; t < parts; ++t)
    r.bounds[t] = std::min(
        n, static_cast<std::size_t>(
               std::lower_bound(prefix.begin(), prefix.end(), prefix[n] * double(t) / double(parts)) - prefix.begin()));
  r.parts = parts;
  return r.bounds;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> NeighbourGrid::missing_pairs(const Particles& ps,
                                                                                  double support) const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> missing;
  if (!valid_for(ps)) {
    missing.emplace_back(UINT32_MAX, UINT32_MAX);  // no lists for this store at all
    return missing;
  }
  Particles now = ps;
  NeighbourGrid fresh;
  fresh.set_periodic_x(period_x0_, period_);
  fresh.rebuild(now, support * (1 + 1e-9));
  std::vector<std::uint32_t> index_of(ps.size());  // stable id -> index in ps
  std::vector<std::uint32_t> listed;
  for (std::size_t i = 0; i < ps.size(); ++i) index_of[i] = static_cast<std::uint32_t>(i);
  std::sort(index_of.begin(), index_of.end(), [&](std::uint32_t a, std::uint32_t b) { return ps.id[a] < ps.id[b]; });
  std::vector<std::uint32_t> ids(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) ids[k] = ps.id[index_of[k]];
  const auto index = [&](std::uint32_t id) {
    return index_of[static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin())];
  };
  const double s2 = support * support;
  for (std::size_t a = 0; a < now.size(); ++a) {
    const std::uint32_t i = index(now.id[a]);
    listed.clear();
    for (const Span sp : {fluid_neighbours(i), wall_neighbours(i)})
      listed.insert(listed.end(), sp.first, sp.first + sp.n);
    std::sort(listed.begin(), listed.end());
    for (const Span sp : {fresh.fluid_neighbours(a), fresh.wall_neighbours(a)})
      for (std::size_t k = 0; k < sp.n; ++k) {
        const std::uint32_t b = sp.first[k];
        const double dx = separation_x(now.x[a] - now.x[b]), dy = now.y[a] - now.y[b];
        if (dx * dx + dy * dy >= s2) continue;
        if (!std::binary_search(listed.begin(), listed.end(), index(now.id[b])))
          missing.emplace_back(now.id[a], now.id[b]);
      }
  }
  return missing;
}

// Appends to out[n..] every j in [b, e), j != i, closer to (xi, yi) than sqrt(r2max) (at the
// reference positions), in ascending j; returns the new count. Branch-free: j is written
// whatever the test says and kept by advancing the count, so a disordered flow (where the
// test is a coin toss) costs no mispredictions. The slot past the count is always within
// the piece: a piece holds every candidate of its range.
std::size_t NeighbourGrid::append_within(double xi, double yi, double r2max, std::uint32_t b, std::uint32_t e,
                                         std::size_t i, std::uint32_t* out, std::size_t n) const {
  const double* x = x_ref_.data();
  const double* y = y_ref_.data();
  for (std::uint32_t j = b; j < e; ++j) {
    const double dx = separation_x(xi - x[j]), dy = yi - y[j];
    out[n] = j;
    n += static_cast<std::size_t>((dx * dx + dy * dy < r2max) & (j != i));
  }
  return n;
}

// One scan of the 3x3 stencil per particle (three contiguous index ranges); each chunk lists
// a contiguous range of particles into its own piece, kept from step to step. The piece is
// first sized to the number of candidates of its range (a cheap count of cell ranges), so the
// fill never reallocates and a list's address is known as soon as it is written.
void NeighbourGrid::build_lists(const Particles& ps) {
  const std::size_t n = ps.size();
  const double r2max = cell_ * cell_;
  const double* x = x_ref_.data();
  const double* y = y_ref_.data();
  const Kind* kind = ps.kind.data();
  first_.resize(n);
  n_fluid_.resize(n);
  n_wall_.resize(n);
  is_wall_.resize(n);
  for (std::size_t i = 0; i < n; ++i) is_wall_[i] = kind[i] != Kind::fluid;
  part_.resize(team_parts());
  const std::size_t chunks = part_.size();
  team_chunks(chunks, [&](std::size_t t) {
    const std::size_t lo = chunk_begin(n, t, chunks), hi = chunk_begin(n, t + 1, chunks);
    std::size_t bound = 0, widest = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      std::size_t cand = 0;
      for_each_stencil_cell(x[i], y[i], [&](std::size_t cc) { cand += start_[2 * cc + 2] - start_[2 * cc]; });
      bound += cand;
      widest = std::max(widest, cand);
    }
    Piece& piece = part_[t];
    if (piece.capacity < bound) {
      piece.capacity = bound + bound / 8;
      piece.data.reset(new std::uint32_t[piece.capacity]);  // not value-initialised
    }
    std::vector<std::uint32_t> walls(widest);
    std::uint32_t* out = piece.data.get();
    for (std::size_t i = lo; i < hi; ++i) {
      const double xi = x[i], yi = y[i];
      first_[i] = out;
      std::size_t nf = 0, nw = 0;
      const bool wall_i = kind[i] != Kind::fluid;  // a wall particle lists only fluid
      for_each_stencil_cell(xi, yi, [&](std::size_t cc) {
        nf = append_within(xi, yi, r2max, start_[2 * cc], start_[2 * cc + 1], i, out, nf);
        if (!wall_i) nw = append_within(xi, yi, r2max, start_[2 * cc + 1], start_[2 * cc + 2], i, walls.data(), nw);
      });
      std::copy(walls.begin(), walls.begin() + static_cast<std::ptrdiff_t>(nw), out + nf);
      n_fluid_[i] = static_cast<std::uint32_t>(nf);
      n_wall_[i] = static_cast<std::uint32_t>(nw);
      out += nf + nw;
    }
  });
}

}  // namespace nappe
