#pragma once
// Pressure noise against a smoothed signal (the `noisy` detector of stability/outcome). For
// every fluid particle a, the departure of its pressure from the kernel-smoothed pressure of
// the fluid around it (Shepard-normalised, a itself included),
//   delta_a = p_a - sum_b p_b W_ab V_b / sum_b W_ab V_b,   V_b = m_b / rho_b,  p = Tait (eq. 4),
// and the rms of delta over the fluid. A smooth field (hydrostatic, an impact's pressure hump)
// gives delta of order |grad p| h only where the kernel is cut by a surface; the chequerboard
// of WCSPH without density diffusion gives delta of the order of p itself.
#include <cstddef>

#include "particles/neighbour_grid.hpp"
#include "particles/particles.hpp"
#include "physics/scheme.hpp"
#include "physics/tait_eos.hpp"

namespace nappe {

struct PressureNoise {
  double rms = 0;         // Pa
  std::size_t worst = 0;  // the fluid particle with the largest |delta_a|
  bool any = false;       // false without fluid
};

// The neighbour lists of `grid` must be valid for `ps` (as after a step: rebuilt at its start).
PressureNoise pressure_noise(const Particles& ps, const NeighbourGrid& grid, KernelKind kernel, double h,
                             const TaitEOS& eos);

}  // namespace nappe
