#pragma once
// The classical repulsive wall of Monaghan (1994): one layer of boundary particles, each
// exerting on a fluid particle, per unit mass,
//   f = D [(r0/r)^12 - (r0/r)^4] x / r^2  for r < r0,  r0 = initial spacing, D = 5 g H.
// Boundary particles do not enter the SPH sums: the fluid near the wall sees a truncated kernel.
namespace nappe {
struct LennardJonesWall {
  double D, r0_2;
  LennardJonesWall(double D_, double r0) : D(D_), r0_2(r0 * r0) {}
  double factor(double r2) const {
    if (r2 >= r0_2) return 0.0;
    const double s2 = r0_2 / r2, s4 = s2 * s2, s12 = s4 * s4 * s4;
    return D * (s12 - s4) / r2;
  }
};
}  // namespace nappe
