#pragma once
// Wall pressure of Adami, Hu & Adams (2012) for dummy particles, as the paper's eqs. 9-10 use it:
//   p_s = sum_a [p_a + rho_a g.(x_s - x_a)] W_sa V_a / sum_a W_sa V_a     (a: fluid neighbours of s)
//   rho_s = inverse Tait of p_s;  no fluid neighbour: p_s = 0, rho_s = rho0.
// A negative p_s is clamped to zero (so rho_s >= rho0): the wall never pulls on the fluid.
// Fluid that sees s from behind its surface ((x_a - x_s).n_s <= gate_shift_s - wall_gate) is left out.
// With sp.wall_velocity_extrapolated, also the velocity s carries in the laminar viscosity
// (Adami et al. 2012 eqs. 22-23, the walls at rest, u_wall = 0):
//   u_s = 2 u_wall - sum_a u_a W_sa V_a / sum_a W_sa V_a,   no fluid neighbour: u_s = 0,
// which puts the no-slip plane midway between the fluid and the wall particles, on the surface
// of the half-inside layout (docs/method.md section 4).
// Used by the `hybrid` (paper), `dummy` (Adami et al. 2012) and `penetration` walls; runs
// before the pair loop of every right-hand-side evaluation.
#include <algorithm>

#include "exec/thread_team.hpp"
#include "particles/neighbour_grid.hpp"
#include "physics/rates.hpp"
#include "physics/scheme.hpp"
#include "physics/tait_eos.hpp"

namespace nappe {

template <class K>
void adami_wall_pressure(Particles& ps, const NeighbourGrid& grid, const K& kern, const SchemeParams& sp,
                         const TaitEOS& eos, StageFields& sf) {
  // Floor on the extrapolated pressure: zero. It is -0.0, the value of the expression that
  // stood here (0 * tait_pressure(rho0 / 2)), so that a clamped p_s keeps the sign of zero it
  // had and the outputs stay bitwise the same: std::max(p, -0.0) is -0.0 for p < 0.
  const double p_floor = -0.0;
  const double* x = ps.x.data();
  const double* y = ps.y.data();
  const double* p = ps.p.data();
  const double* rho = ps.rho.data();
  const double* u = ps.u.data();
  const double* v = ps.v.data();
  const double* V = sf.V.data();
  const Kind* kind = ps.kind.data();
  const bool extrapolate = sp.wall_velocity_extrapolated;
  if (extrapolate) {  // every wall particle's entry is written below; the fluid's are not read
    sf.wall_u.resize(ps.size());
    sf.wall_v.resize(ps.size());
  } else {
    sf.wall_u.clear();
    sf.wall_v.clear();
  }
  // The chunks split the walls by their lists' lengths (the wet walls are few, and not spread evenly).
  const auto& ranges = grid.balanced_ranges(team_parts(), NeighbourGrid::Work::walls_only);
  team_for_ranges(ranges, [&](std::size_t s) {
    if (kind[s] == Kind::fluid) return;
    const double xs = x[s], ys = y[s], nxs = ps.nx[s], nys = ps.ny[s], gate = ps.gate_shift[s] - sp.wall_gate;
    double num = 0.0, den = 0.0, num_u = 0.0, num_v = 0.0;
    const NeighbourGrid::Span fluid = grid.fluid_neighbours(s);
    for (std::size_t k = 0; k < fluid.n; ++k) {
      const std::uint32_t a = fluid.first[k];
      const double dx = grid.separation_x(x[a] - xs), dy = y[a] - ys, r2 = dx * dx + dy * dy;
      if (r2 >= kern.support2) continue;
      if (dx * nxs + dy * nys <= gate) continue;  // fluid behind this surface
      const double wv = (sp.kernel_table ? kern.w_fast(r2) : kern.w_r2(r2)) * V[a];
      num += (p[a] + rho[a] * (sp.gx * (-dx) + sp.gy * (-dy))) * wv;
      den += wv;
      if (extrapolate) {
        num_u += u[a] * wv;
        num_v += v[a] * wv;
      }
    }
    const double ps_ = den > 0.0 ? std::max(num / den, p_floor) : 0.0;
    ps.p[s] = ps_;
    ps.rho[s] = den > 0.0 ? eos.tait_density(ps_) : eos.rho0;
    if (extrapolate) {
      sf.wall_u[s] = den > 0.0 ? -num_u / den : 0.0;
      sf.wall_v[s] = den > 0.0 ? -num_v / den : 0.0;
    }
  });
}

// The wall-state pass of a contact policy whose dummy particles carry this pressure
// (physics/pair_loop.hpp calls it before the pair loop): a policy derives from it.
struct AdamiWallState {
  static constexpr bool computes_state = true;
  template <class K>
  static void wall_state(Particles& ps, const NeighbourGrid& grid, const K& kern, const SchemeParams& sp,
                         const TaitEOS& eos, StageFields& sf) {
    adami_wall_pressure(ps, grid, kern, sp, eos, sf);
  }
};

}  // namespace nappe
