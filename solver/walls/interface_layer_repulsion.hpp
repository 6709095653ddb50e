#pragma once
// The hybrid wall's soft repulsion (paper eqs. 11-12): each interface particle s pushes a
// fluid particle a with, per unit mass,
//   f_as = K Psi(q) x_as / |x_as|^2,  q = |x_as| / h,
//   Psi(q) = [exp(-3 q^2) - exp(-3 k_s^2)] / [1 - exp(-3 k_s^2)] for q <= k_s, else 0,
//   K = 0.01 b0 gamma / rho0 (= 0.01 c0^2), k_s = 1.5.
// Psi falls smoothly to zero at k_s, so the force has no jump and no singular core: unlike a
// Lennard-Jones wall it does not set the near-wall pressure ringing.
#include <cmath>
namespace nappe {
struct InterfaceLayerRepulsion {
  double K, ks2, inv_h2, tail, inv_norm;
  InterfaceLayerRepulsion(double K_, double ks, double h)
      : K(K_), ks2(ks * ks), inv_h2(1.0 / (h * h)), tail(std::exp(-3.0 * ks * ks)),
        inv_norm(1.0 / (1.0 - std::exp(-3.0 * ks * ks))) {}
  double psi(double q2) const { return q2 <= ks2 ? (std::exp(-3.0 * q2) - tail) * inv_norm : 0.0; }
  // Scalar s such that f_as = s * x_as.
  double factor(double r2) const {
    const double q2 = r2 * inv_h2;
    return q2 <= ks2 ? K * psi(q2) / r2 : 0.0;
  }
};
}  // namespace nappe
