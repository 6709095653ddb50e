#include "stability/pairing.hpp"

#include <cmath>
#include <vector>

#include "exec/thread_team.hpp"

namespace nappe {

Pairing pairing(const Particles& ps, const NeighbourGrid& grid, double distance) {
  const std::size_t n = ps.size();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> first2(n, kInf), second2(n, kInf);  // squared distances to the two nearest
  parallel_for(n, [&](std::size_t a) {
    if (ps.kind[a] != Kind::fluid) return;
    const auto nb = grid.fluid_neighbours(a);
    for (std::size_t k = 0; k < nb.n; ++k) {
      const std::uint32_t b = nb.first[k];
      if (b == a) continue;
      const double dx = ps.x[a] - ps.x[b], dy = ps.y[a] - ps.y[b], r2 = dx * dx + dy * dy;
      if (r2 < first2[a]) {
        second2[a] = first2[a];
        first2[a] = r2;
      } else if (r2 < second2[a]) second2[a] = r2;
    }
  });
  Pairing out;
  long fluid = 0, paired = 0;
  const double f2 = kPairRatio * kPairRatio;
  for (std::size_t a = 0; a < n; ++a) {
    if (ps.kind[a] != Kind::fluid) continue;
    ++fluid;
    if (first2[a] < distance * distance && first2[a] < f2 * second2[a]) ++paired;
    if (first2[a] < out.nearest * out.nearest) {
      out.nearest = std::sqrt(first2[a]);
      out.closest = a;
    }
  }
  out.share = fluid > 0 ? double(paired) / double(fluid) : 0.0;
  return out;
}

}  // namespace nappe
