#pragma once
// Rusanov-flux density diffusion, paper eq. 6 second term (Ferrari et al. 2009):
//   sum_j c_ij V_j (rho_j - rho_i) n_ij . grad_i W_ij,  n_ij = (x_j - x_i)/r,  c_ij = max(c_i, c_j).
// With grad_i W_ij = x_ij F(r^2): n_ij . grad_i W_ij = -r F >= 0.
#include <algorithm>
namespace nappe {
inline double rusanov_diffusion(double ci, double cj, double Vj, double rhoi, double rhoj, double r, double F) {
  return std::max(ci, cj) * Vj * (rhoj - rhoi) * (-r * F);
}
}  // namespace nappe
