#pragma once
// Continuity equation, paper eq. 6, first term: drho_i/dt = rho_i sum_j V_j (u_i - u_j) . grad_i W_ij.
// This returns the summand without the factor rho_i (applied once per particle).
namespace nappe {
inline double velocity_divergence_term(double Vj, double uij, double vij, double gwx, double gwy) {
  return Vj * (uij * gwx + vij * gwy);
}
}  // namespace nappe
