#pragma once
// Dynamic boundary particles of Crespo, Gomez-Gesteira & Dalrymple (2007), the DualSPHysics
// default: fixed wall particles (interface and dummy layers alike) whose density follows the
// continuity equation with their fluid neighbours, and whose pressure is the Tait pressure of
// that density. They enter the fluid's sums like any neighbour; there is no extra force.
// The pair loop evaluates the wall particle's continuity with the same density treatment
// as the fluid's; this header holds the wall's initial state rule.
#include "physics/tait_eos.hpp"

namespace nappe {
// Initial density of a dynamic wall particle at height y below the free surface eta:
// the hydrostatic density, as for the fluid (rho0 above the surface).
inline double dynamic_wall_initial_density(const TaitEOS& eos, double rho0, double g, double eta, double y) {
  const double p = rho0 * g * (eta - y);
  return p > 0.0 ? eos.tait_density(p) : rho0;
}
}  // namespace nappe
