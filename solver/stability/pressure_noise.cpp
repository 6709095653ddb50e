#include "stability/pressure_noise.hpp"

#include <cmath>
#include <vector>

#include "exec/thread_team.hpp"
#include "kernels/kernels.hpp"

namespace nappe {

PressureNoise pressure_noise(const Particles& ps, const NeighbourGrid& grid, KernelKind kernel, double h,
                             const TaitEOS& eos) {
  const std::size_t n = ps.size();
  std::vector<double> delta(n, 0.0);
  with_kernel(kernel, h, [&](const auto& kern) {
    parallel_for(n, [&](std::size_t a) {
      if (ps.kind[a] != Kind::fluid) return;
      double num = 0, den = 0;
      const auto nb = grid.fluid_neighbours(a);
      for (std::size_t k = 0; k < nb.n; ++k) {
        const std::uint32_t b = nb.first[k];
        const double dx = ps.x[a] - ps.x[b], dy = ps.y[a] - ps.y[b], r2 = dx * dx + dy * dy;
        if (r2 >= kern.support2) continue;
        const double wv = kern.w_r2(r2) * ps.m[b] / ps.rho[b];
        num += eos.tait_pressure(ps.rho[b]) * wv;
        den += wv;
      }
      if (den > 0) delta[a] = eos.tait_pressure(ps.rho[a]) - num / den;
    });
  });
  // Summed in store order: the same number at any thread count.
  PressureNoise out;
  double sum2 = 0, largest = -1;
  long fluid = 0;
  for (std::size_t a = 0; a < n; ++a) {
    if (ps.kind[a] != Kind::fluid) continue;
    ++fluid;
    sum2 += delta[a] * delta[a];
    if (std::abs(delta[a]) > largest) {
      largest = std::abs(delta[a]);
      out.worst = a;
    }
  }
  out.any = fluid > 0;
  out.rms = fluid > 0 ? std::sqrt(sum2 / double(fluid)) : 0.0;
  return out;
}

}  // namespace nappe
