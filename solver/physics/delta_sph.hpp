#pragma once
// delta-SPH density diffusion (Molteni & Colagrossi 2009):
//   delta h c0 sum_j psi_ij . grad_i W_ij V_j,  psi_ij = 2 (rho_j - rho_i) x_ji / r^2.
// x_ji . grad_i W_ij = -r^2 F, so the summand is 2 (rho_j - rho_i) (-F) V_j times delta h c0.
namespace nappe {
inline double delta_sph_diffusion(double delta_h_c0, double Vj, double drho, double F) {
  return 2.0 * delta_h_c0 * drho * (-F) * Vj;
}
}  // namespace nappe
