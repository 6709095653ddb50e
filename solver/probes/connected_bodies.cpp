// Connected bodies of fluid (connected_bodies.hpp): union-find with path halving, the root of
// a set being its smallest particle index, over the fluid-fluid neighbour lists.
#include "probes/connected_bodies.hpp"

#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "model/case_error.hpp"

namespace nappe {

namespace {

std::int64_t find_root(std::vector<std::int64_t>& parent, std::int64_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

FluidBodies fluid_bodies(const ProbeContext& ctx, double link) {
  // The neighbour lists reach the grid's cell size (the kernel support plus a skin).
  if (link > ctx.grid.cell_size())
    throw CaseError(fmt::format("connected bodies: link distance {} m exceeds the neighbour lists' reach {} m", link,
                                ctx.grid.cell_size()));
  const auto& ps = ctx.ps;
  const std::size_t n = ps.size();
  std::vector<std::int64_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::int64_t{0});
  const double link2 = link * link;
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    const auto nb = ctx.grid.fluid_neighbours(i);
    for (std::size_t k = 0; k < nb.n; ++k) {
      const std::uint32_t j = nb.first[k];
      if (j <= i) continue;  // each pair once
      const double dx = ps.x[i] - ps.x[j], dy = ps.y[i] - ps.y[j];
      if (dx * dx + dy * dy >= link2) continue;
      const std::int64_t a = find_root(parent, std::int64_t(i)), b = find_root(parent, std::int64_t(j));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  FluidBodies out;
  out.body.assign(n, -1);
  out.size.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid) continue;
    out.body[i] = find_root(parent, std::int64_t(i));
    ++out.size[out.body[i]];
  }
  return out;
}

std::int64_t largest_body(const FluidBodies& b) {
  std::int64_t best = -1;
  for (std::size_t i = 0; i < b.size.size(); ++i)
    if (b.size[i] > 0 && (best < 0 || b.size[i] > b.size[best])) best = std::int64_t(i);
  return best;
}

std::int64_t body_at(const ProbeContext& ctx, const FluidBodies& b, double x, double y, double reach) {
  double best = reach * reach;
  std::int64_t label = -1;
  for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
    if (b.body[i] < 0) continue;
    const double dx = ctx.ps.x[i] - x, dy = ctx.ps.y[i] - y, r2 = dx * dx + dy * dy;
    if (r2 <= best) {
      best = r2;
      label = b.body[i];
    }
  }
  return label;
}

}  // namespace nappe
