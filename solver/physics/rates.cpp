#include "physics/rates.hpp"

#include <cmath>

#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/delta_sph.hpp"
#include "physics/hu_adams_momentum.hpp"
#include "physics/rusanov_diffusion.hpp"
#include "walls/adami_dummy_pressure.hpp"
#include "walls/interface_layer_repulsion.hpp"
#include "walls/lennard_jones_monaghan1994.hpp"

namespace nappe {

namespace {

// Pressure from the state: Tait for fluid (and dynamic walls); Adami walls get theirs from
// the fluid afterwards. Then volumes and sound speeds of everybody.
template <class K>
void stage_fields(Particles& ps, const NeighbourGrid& grid, const K& kern, const SchemeParams& sp,
                  const TaitEOS& eos, StageFields& sf) {
  const std::size_t n = ps.size();
  sf.V.resize(n);
  sf.c.resize(n);
  const bool adami = sp.wall == WallKind::hybrid || sp.wall == WallKind::dummy;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == Kind::fluid || sp.wall == WallKind::dynamic) ps.p[i] = eos.tait_pressure(ps.rho[i]);
    sf.V[i] = ps.m[i] / ps.rho[i];
  }
  if (adami) adami_wall_pressure(ps, grid, kern, sp, eos, sf.V);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (adami && ps.kind[i] != Kind::fluid) sf.V[i] = ps.m[i] / ps.rho[i];
    sf.c[i] = eos.sound_speed(ps.rho[i]);
  }
}

template <class K, WallKind W, DensityKind D>
std::uint64_t pair_loop(Particles& ps, const NeighbourGrid& grid, const K& kern, const SchemeParams& sp,
                        const StageFields& sf, Rates& out) {
  constexpr bool walls_in_sums = W != WallKind::lennard_jones;
  constexpr bool walls_evolve = W == WallKind::dynamic;
  const std::size_t n = ps.size();
  out.resize(n);
  const double* x = ps.x.data(); const double* y = ps.y.data();
  const double* u = ps.u.data(); const double* v = ps.v.data();
  const double* rho = ps.rho.data(); const double* p = ps.p.data(); const double* m = ps.m.data();
  const double* nx = ps.nx.data(); const double* ny = ps.ny.data();
  const Kind* kind = ps.kind.data();
  const double* V = sf.V.data(); const double* c = sf.c.data();
  const InterfaceLayerRepulsion repulsion(sp.repulsion_K, sp.repulsion_ks, sp.h);
  const LennardJonesWall lj(sp.lj_D, sp.lj_r0);
  const double delta_h_c0 = sp.delta * sp.h * sp.c0;
  const double alpha = sp.alpha, h = sp.h, gate = sp.wall_gate;
  const bool tab = sp.kernel_table;
  const double k_h = sp.diffusion_hydrostatic_correction ? sp.rho0 / (sp.c0 * sp.c0) : 0.0;
  const double k_gx = k_h * sp.gx, k_gy = k_h * sp.gy;
  std::uint64_t pairs = 0;

#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::size_t i = 0; i < n; ++i) {
    const Kind ki = kind[i];
    out.dx[i] = out.dy[i] = out.du[i] = out.dv[i] = out.drho[i] = 0.0;
    if (ki != Kind::fluid && !walls_evolve) continue;
    const double xi = x[i], yi = y[i], ui = u[i], vi = v[i], rhoi = rho[i], pi = p[i];
    const double Vi = V[i], ci = c[i], inv_mi = 1.0 / m[i];
    double div = 0.0, diff = 0.0, ax = 0.0, ay = 0.0;
    std::uint64_t my_pairs = 0;
    const auto rows = grid.stencil(xi, yi);
    for (int k = 0; k < 3; ++k)
      for (std::uint32_t j = rows.begin[k]; j < rows.end[k]; ++j) {
        const double dx = xi - x[j], dy = yi - y[j], r2 = dx * dx + dy * dy;
        if (r2 >= kern.support2 || j == i) continue;
        const Kind kj = kind[j];
        if (ki != Kind::fluid) {  // dynamic wall particle: continuity with fluid only
          if (kj != Kind::fluid || -(dx * nx[i] + dy * ny[i]) <= -gate) continue;
        } else if (kj != Kind::fluid) {
          if (dx * nx[j] + dy * ny[j] <= -gate) continue;  // the far side of a plate
          if constexpr (W == WallKind::lennard_jones) {
            const double s = lj.factor(r2);
            ax += s * dx; ay += s * dy;
            continue;
          }
          if constexpr (W == WallKind::hybrid) {
            if (kj == Kind::wall_interface) {
              const double s = repulsion.factor(r2);
              ax += s * dx; ay += s * dy;
            }
          }
        }
        if constexpr (!walls_in_sums) {
          if (kj != Kind::fluid) continue;
        }
        ++my_pairs;
        const double F = tab ? kern.grad_factor_fast(r2) : kern.grad_factor(r2);
        const double gwx = dx * F, gwy = dy * F;
        const double rhoj = rho[j], Vj = V[j];
        const double uij = ui - u[j], vij = vi - v[j];
        div += velocity_divergence_term(Vj, uij, vij, gwx, gwy);
        if constexpr (D != DensityKind::none) {
          // x_ji = -dx: the hydrostatic part rho0 g.(x_j - x_i)/c0^2, when corrected
          const double drho = rhoj - rhoi - hydrostatic_density_difference(k_gx, k_gy, -dx, -dy);
          if constexpr (D == DensityKind::rusanov)
            diff += rusanov_diffusion(ci, c[j], Vj, drho, tab ? kern.minus_dw_dr_fast(r2) : -std::sqrt(r2) * F);
          if constexpr (D == DensityKind::delta_sph) diff += delta_sph_diffusion(delta_h_c0, Vj, drho, F);
        }
        if (ki == Kind::fluid) {
          double s = hu_adams_pressure_coefficient(inv_mi, Vi, Vj, pi, p[j], rhoi, rhoj);
          if (alpha > 0.0) s += monaghan_viscosity_coefficient(alpha, h, ci, c[j], rhoi, rhoj, m[j], uij * dx + vij * dy, r2);
          ax += s * gwx; ay += s * gwy;
        }
      }
    out.drho[i] = rhoi * div + diff;
    if (ki == Kind::fluid) {
      out.dx[i] = ui; out.dy[i] = vi;
      out.du[i] = ax + sp.gx; out.dv[i] = ay + sp.gy;
      pairs += my_pairs;
    }
  }
  return pairs;
}

template <class K, WallKind W>
std::uint64_t dispatch_density(Particles& ps, const NeighbourGrid& g, const K& k, const SchemeParams& sp,
                               const StageFields& sf, Rates& out) {
  switch (sp.density) {
    case DensityKind::delta_sph: return pair_loop<K, W, DensityKind::delta_sph>(ps, g, k, sp, sf, out);
    case DensityKind::none: return pair_loop<K, W, DensityKind::none>(ps, g, k, sp, sf, out);
    case DensityKind::rusanov: break;
  }
  return pair_loop<K, W, DensityKind::rusanov>(ps, g, k, sp, sf, out);
}

template <class K>
std::uint64_t dispatch_wall(Particles& ps, const NeighbourGrid& g, const K& k, const SchemeParams& sp,
                            const StageFields& sf, Rates& out) {
  switch (sp.wall) {
    case WallKind::dummy: return dispatch_density<K, WallKind::dummy>(ps, g, k, sp, sf, out);
    case WallKind::lennard_jones: return dispatch_density<K, WallKind::lennard_jones>(ps, g, k, sp, sf, out);
    case WallKind::dynamic: return dispatch_density<K, WallKind::dynamic>(ps, g, k, sp, sf, out);
    case WallKind::hybrid: break;
  }
  return dispatch_density<K, WallKind::hybrid>(ps, g, k, sp, sf, out);
}

}  // namespace

std::uint64_t evaluate_rates(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp,
                             const TaitEOS& eos, StageFields& sf, Rates& out) {
  return with_kernel(sp.kernel, sp.h, [&](const auto& kern) {
    stage_fields(ps, grid, kern, sp, eos, sf);
    return dispatch_wall(ps, grid, kern, sp, sf, out);
  });
}

void update_wall_state(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                       StageFields& sf) {
  with_kernel(sp.kernel, sp.h, [&](const auto& kern) { stage_fields(ps, grid, kern, sp, eos, sf); });
}

}  // namespace nappe
