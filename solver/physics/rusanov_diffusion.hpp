#pragma once
// Rusanov-flux density diffusion, paper eq. 6 second term (Ferrari et al. 2009):
//   sum_j c_ij V_j (rho_j - rho_i) n_ij . grad_i W_ij,  n_ij = (x_j - x_i)/r,  c_ij = max(c_i, c_j).
// With grad_i W_ij = x_ij F(r^2): n_ij . grad_i W_ij = -r F >= 0.
// drho = rho_j - rho_i, or its dynamic part (see hydrostatic_density_difference).
#include <algorithm>
namespace nappe {
// minus_dw_dr = -dW/dr = n_ij . grad_i W_ij.
inline double rusanov_diffusion(double ci, double cj, double Vj, double drho, double minus_dw_dr) {
  return std::max(ci, cj) * Vj * drho * minus_dw_dr;
}

// The hydrostatic part of rho_j - rho_i, linearised: rho0 g.(x_j - x_i) / c0^2 (Fourtakas et al.
// 2019). Density diffusion acting on the full difference pulls free-surface particles (whose
// neighbours all lie below) towards the denser fluid: still water drifts into motion.
// Subtracting this part (key scheme.diffusion_hydrostatic_correction) removes that drift;
// the paper's scheme does not subtract it.
inline double hydrostatic_density_difference(double k_gx, double k_gy, double xji, double yji) {
  return k_gx * xji + k_gy * yji;
}
}  // namespace nappe
