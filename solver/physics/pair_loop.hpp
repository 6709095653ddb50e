#pragma once
// The right-hand side as a composition of policies (in the spirit of SPHinXsys's
// Integration1stHalf<Inner<>, Contact<Wall>>): one pair-term set (PairTerms) serves every pass
// (fluid neighbours, wall neighbours, a dynamic wall particle's own continuity), with the
// kernel evaluator (tabulated or exact), the density treatment and the wall's contact
// behaviour as template parameters chosen once per evaluation, never per pair. A wall's file
// (walls/*_wall.cpp) instantiates it with its contact policy:
//   struct MyWall {
//     static constexpr bool in_sums;         // wall particles enter the SPH sums (their p, rho)
//     static constexpr bool evolves;         // wall density follows continuity, p = Tait (dynamic)
//     static constexpr bool computes_state;  // the wall's p, rho come from its own pass (wall_state)
//     template <class K> static void wall_state(Particles&, const NeighbourGrid&, const K& kernel,
//                                               const SchemeParams&, const TaitEOS&, StageFields&);
//     explicit MyWall(const SchemeParams&);
//     void contact(Kind kind_j, double r2, double dx, double dy, PairSums& s) const;  // its extra force
//   };
//   evaluate = &evaluate_rates_with<MyWall>, update_wall_state = &update_wall_state_with<MyWall>.
#include <cmath>
#include <cstdint>

#include "exec/phase_clock.hpp"
#include "exec/thread_team.hpp"
#include "particles/neighbour_grid.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/hu_adams_momentum.hpp"
#include "physics/laminar_viscosity_morris1997.hpp"
#include "physics/rates.hpp"
#include "physics/rusanov_diffusion.hpp"

namespace nappe {

// Pressure from the state: Tait for fluid (and evolving walls); a wall that computes its own
// state (e.g. Adami's dummy particles, walls/adami_dummy_pressure.hpp) gets it from the fluid
// afterwards, in its own pass. Then volumes and sound speeds of everybody.
template <class Wall, class K>
void stage_fields(Particles& ps, const NeighbourGrid& grid, const K& kern, const SchemeParams& sp, const TaitEOS& eos,
                  StageFields& sf) {
  const std::size_t n = ps.size();
  sf.V.resize(n);
  sf.c.resize(n);
  parallel_for(n, [&](std::size_t i) {
    if (ps.kind[i] == Kind::fluid || Wall::evolves) ps.p[i] = eos.tait_pressure(ps.rho[i]);
    sf.V[i] = ps.m[i] / ps.rho[i];
  });
  if constexpr (Wall::computes_state) {
    const PhaseScope phase(Phase::wall_pressure);
    Wall::wall_state(ps, grid, kern, sp, eos, sf);
  }
  parallel_for(n, [&](std::size_t i) {
    if (Wall::computes_state && ps.kind[i] != Kind::fluid) sf.V[i] = ps.m[i] / ps.rho[i];
    sf.c[i] = eos.sound_speed(ps.rho[i]);
  });
}

// The kernel as the pair loop evaluates it: tabulated (default) or exact. The neighbour lists
// reach past the support (their skin): outside it both give exactly 0 (the tables end in
// zeros; the exact form selects), so a listed pair beyond the support adds nothing.
template <class K> struct TabulatedEval {
  const K& k;
  double F(double r2) const { return k.grad_factor_fast(r2); }
  double minus_dw_dr(double r2, double F) const { return -std::sqrt(r2) * F; }
};
template <class K> struct ExactEval {
  const K& k;
  double F(double r2) const { return r2 < k.support2 ? k.grad_factor(r2) : 0.0; }
  double minus_dw_dr(double r2, double F) const { return -std::sqrt(r2) * F; }
};

// x rounded to a double here: the compiler cannot fuse the product that made x into the sum
// that x feeds (GCC contracts a * b + c into one fused multiply-add with -march=native).
inline double rounded(double x) {
  asm("" : "+x"(x));
  return x;
}

// What particle i sums over its neighbours: velocity divergence, density diffusion, acceleration.
struct PairSums {
  double div = 0.0, diff = 0.0, ax = 0.0, ay = 0.0;
};

// The arrays the pair loop reads. u_visc, v_visc: a wall particle's velocity in the laminar
// viscosity, its extrapolated one (StageFields::wall_u) where the wall computed it, else its own.
struct PairArrays {
  const double *x, *y, *u, *v, *rho, *p, *m, *nx, *ny, *gate_shift, *V, *c, *u_visc, *v_visc;
  const Kind* kind;
  PairArrays(const Particles& ps, const StageFields& sf)
      : x(ps.x.data()), y(ps.y.data()), u(ps.u.data()), v(ps.v.data()), rho(ps.rho.data()), p(ps.p.data()),
        m(ps.m.data()), nx(ps.nx.data()), ny(ps.ny.data()), gate_shift(ps.gate_shift.data()), V(sf.V.data()),
        c(sf.c.data()), u_visc(sf.wall_u.empty() ? ps.u.data() : sf.wall_u.data()),
        v_visc(sf.wall_v.empty() ? ps.v.data() : sf.wall_v.data()), kind(ps.kind.data()) {}
};

// The pair terms of one particle i, the same for every pass. x_ij = (dx, dy) = x_i - x_j, and
// grad_i W_ij = x_ij F.
template <class Eval, class Density> struct PairTerms {
  PairArrays a;
  Eval ev;
  Density density;
  double k_gx, k_gy;  // rho0 g / c0^2, or 0 without the hydrostatic correction
  double alpha, h;    // Monaghan viscosity
  double nu;          // laminar viscosity (Morris 1997), 0: none
  double ui, vi, rhoi, pi, Vi, ci, inv_mi;

  void at(std::size_t i) {
    ui = a.u[i];
    vi = a.v[i];
    rhoi = a.rho[i];
    pi = a.p[i];
    Vi = a.V[i];
    ci = a.c[i];
    inv_mi = 1.0 / a.m[i];
  }
  // Continuity (paper eq. 6, first term) with u_i - u_j = (uij, vij), and the density
  // treatment's term on rho_j - rho_i less its hydrostatic part rho0 g.x_ji / c0^2 (x_ji = -x_ij).
  // wall_pass: the term of a treatment with rounded_in_wall_passes is rounded before it is
  // summed. Only so are results bitwise those of the loop before the policies (fd46e5e), whose
  // wall passes chose the kernel evaluator per pair: the compiler did not fuse the Rusanov
  // term's last product into the sum there, and does in the fluid pass.
  template <bool wall_pass>
  void continuity(PairSums& s, std::uint32_t j, double dx, double dy, double r2, double F, double uij,
                  double vij) const {
    const double Vj = a.V[j];
    s.div += velocity_divergence_term(Vj, uij, vij, dx * F, dy * F);
    const double drho = a.rho[j] - rhoi - hydrostatic_density_difference(k_gx, k_gy, -dx, -dy);
    const double term = density.term(ev, r2, F, ci, a.c[j], Vj, drho);
    if constexpr (wall_pass && Density::rounded_in_wall_passes) s.diff += rounded(term);
    else s.diff += term;
  }
  // Hu-Adams pressure force (paper eq. 8): the scalar that multiplies grad_i W_ij.
  double pressure(std::uint32_t j) const {
    return hu_adams_pressure_coefficient(inv_mi, Vi, a.V[j], pi, a.p[j], rhoi, a.rho[j]);
  }
  // Monaghan viscosity: the scalar that multiplies grad_i W_ij.
  double viscosity(std::uint32_t j, double dx, double dy, double r2) const {
    return monaghan_viscosity_coefficient(alpha, h, ci, a.c[j], rhoi, a.rho[j], a.m[j],
                                          (ui - a.u[j]) * dx + (vi - a.v[j]) * dy, r2);
  }
  // Laminar viscosity (Morris 1997 eq. 8): the scalar that multiplies u_i - u_j.
  double laminar(std::uint32_t j, double r2, double F) const {
    return morris_viscosity_coefficient(nu, h, rhoi, a.rho[j], a.m[j], r2, F);
  }
};

// The pair loop, a gather: each particle sums over its own neighbours, so each pair is seen
// from both sides and the threads need no locks (DualSPHysics style). It walks the grid's
// neighbour lists (built once per step): the physics terms over the fluid neighbours, then
// over the (few) wall neighbours.
template <class Eval, class Wall, class Density> class PairLoop {
 public:
  PairLoop(const Particles& ps, const NeighbourGrid& grid, const Eval& ev, const SchemeParams& sp,
           const StageFields& sf)
      : grid_(grid), wall_(sp), gate_(sp.wall_gate), support2_(ev.k.support2), gx_(sp.gx + sp.body_force_x),
        gy_(sp.gy), terms_{PairArrays(ps, sf),
                           ev,
                           Density{sp.delta * sp.h * sp.c0},
                           0.0,
                           0.0,
                           sp.alpha,
                           sp.h,
                           sp.nu,
                           0,
                           0,
                           0,
                           0,
                           0,
                           0,
                           0} {
    const double k_h = sp.diffusion_hydrostatic_correction ? sp.rho0 / (sp.c0 * sp.c0) : 0.0;
    terms_.k_gx = k_h * sp.gx;
    terms_.k_gy = k_h * sp.gy;
  }

  // Fluid particle i: continuity, density treatment and Hu-Adams over its fluid neighbours,
  // Monaghan and laminar viscosity, then the wall neighbours seen from the front. Returns the
  // pairs seen.
  std::uint64_t fluid_particle(std::size_t i, Rates& out) const {
    PairTerms<Eval, Density> t = terms_;
    t.at(i);
    PairSums s;
    std::uint64_t pairs = fluid_pass(t, i, s);
    if (t.alpha > 0.0) viscosity_pass(t, i, s);  // separate passes: most schemes here run without them
    if (t.nu > 0.0) laminar_pass(t, i, s);
    pairs += wall_pass(t, i, s);
    out.drho[i] = t.rhoi * s.div + s.diff;
    out.dx[i] = t.ui;
    out.dy[i] = t.vi;
    out.du[i] = s.ax + gx_;
    out.dv[i] = s.ay + gy_;
    return pairs;
  }

  // A dynamic wall particle i (Crespo et al. 2007): continuity with the fluid in front of it
  // (a wall particle does not move: u_i - u_j = -u_j).
  void evolving_wall_particle(std::size_t i, Rates& out) const {
    PairTerms<Eval, Density> t = terms_;
    t.at(i);
    const PairArrays& a = t.a;
    const NeighbourGrid::Span fl = grid_.fluid_neighbours(i);
    PairSums s;
    for (std::size_t k = 0; k < fl.n; ++k) {
      const std::uint32_t j = fl.first[k];
      const double dx = grid_.separation_x(a.x[i] - a.x[j]), dy = a.y[i] - a.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= support2_ || -(dx * a.nx[i] + dy * a.ny[i]) <= a.gate_shift[i] - gate_) continue;
      t.template continuity<true>(s, j, dx, dy, r2, t.ev.F(r2), -a.u[j], -a.v[j]);
    }
    out.drho[i] = t.rhoi * s.div + s.diff;
  }

 private:
  // A scalar loop on purpose: with `omp simd` GCC 12 vectorises it (AVX-512 gathers, the
  // tables end in zeros so no select is needed) but on this AMD EPYC it ran 1.57x slower
  // than scalar (bench: 40.9 vs 26.1 ms per evaluation at 1e5 particles): twelve gathers
  // per eight pairs cost more than the arithmetic they feed.
  std::uint64_t fluid_pass(const PairTerms<Eval, Density>& t, std::size_t i, PairSums& s) const {
    const PairArrays& a = t.a;
    const double xi = a.x[i], yi = a.y[i];
    const NeighbourGrid::Span fl = grid_.fluid_neighbours(i);
    double in_support = 0.0;
    for (std::size_t k = 0; k < fl.n; ++k) {
      const std::uint32_t j = fl.first[k];
      const double dx = grid_.separation_x(xi - a.x[j]), dy = yi - a.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= support2_) continue;  // the list's skin: ~25 % of its entries
      in_support += 1.0;
      const double F = t.ev.F(r2);
      t.template continuity<false>(s, j, dx, dy, r2, F, t.ui - a.u[j], t.vi - a.v[j]);
      const double sc = t.pressure(j);
      s.ax += sc * (dx * F);
      s.ay += sc * (dy * F);
    }
    return static_cast<std::uint64_t>(in_support);
  }

  // fn(j, dx, dy, r2, F) for every fluid neighbour j of i inside the support, in list order.
  template <class Fn>
  void for_each_fluid_neighbour_in_support(const PairTerms<Eval, Density>& t, std::size_t i, Fn&& fn) const {
    const PairArrays& a = t.a;
    const NeighbourGrid::Span fl = grid_.fluid_neighbours(i);
    for (std::size_t k = 0; k < fl.n; ++k) {
      const std::uint32_t j = fl.first[k];
      const double dx = grid_.separation_x(a.x[i] - a.x[j]), dy = a.y[i] - a.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= support2_) continue;
      fn(j, dx, dy, r2, t.ev.F(r2));
    }
  }

  void viscosity_pass(const PairTerms<Eval, Density>& t, std::size_t i, PairSums& s) const {
    for_each_fluid_neighbour_in_support(t, i, [&](std::uint32_t j, double dx, double dy, double r2, double F) {
      const double sc = t.viscosity(j, dx, dy, r2);
      s.ax += sc * dx * F;
      s.ay += sc * dy * F;
    });
  }

  void laminar_pass(const PairTerms<Eval, Density>& t, std::size_t i, PairSums& s) const {
    const PairArrays& a = t.a;
    for_each_fluid_neighbour_in_support(t, i, [&](std::uint32_t j, double, double, double r2, double F) {
      const double sc = t.laminar(j, r2, F);
      s.ax += sc * (t.ui - a.u[j]);
      s.ay += sc * (t.vi - a.v[j]);
    });
  }

  // Wall neighbours seen from the front: the wall's contact force, and the SPH sums with the
  // wall's pressure and density where the wall takes part in them.
  std::uint64_t wall_pass(const PairTerms<Eval, Density>& t, std::size_t i, PairSums& s) const {
    const PairArrays& a = t.a;
    const NeighbourGrid::Span wl = grid_.wall_neighbours(i);
    std::uint64_t pairs = 0;
    for (std::size_t k = 0; k < wl.n; ++k) {
      const std::uint32_t j = wl.first[k];
      const double dx = grid_.separation_x(a.x[i] - a.x[j]), dy = a.y[i] - a.y[j], r2 = dx * dx + dy * dy;
      if (r2 >= support2_) continue;
      if (dx * a.nx[j] + dy * a.ny[j] <= a.gate_shift[j] - gate_) continue;  // the far side of a plate
      wall_.contact(a.kind[j], r2, dx, dy, s);
      if constexpr (Wall::in_sums) {
        ++pairs;
        const double F = t.ev.F(r2);
        t.template continuity<true>(s, j, dx, dy, r2, F, t.ui - a.u[j], t.vi - a.v[j]);
        double sc = t.pressure(j);
        if (t.alpha > 0.0) sc += t.viscosity(j, dx, dy, r2);
        s.ax += sc * (dx * F);
        s.ay += sc * (dy * F);
        if (t.nu > 0.0) {  // no-slip: the wall particles at rest, or Adami's extrapolated velocity
          const double sv = t.laminar(j, r2, F);
          s.ax += sv * (t.ui - a.u_visc[j]);
          s.ay += sv * (t.vi - a.v_visc[j]);
        }
      }
    }
    return pairs;
  }

  const NeighbourGrid& grid_;
  const Wall wall_;
  const double gate_, support2_, gx_, gy_;
  PairTerms<Eval, Density> terms_;
};

template <class Eval, class Wall, class Density>
std::uint64_t pair_loop(Particles& ps, const NeighbourGrid& grid, const Eval& ev, const SchemeParams& sp,
                        const StageFields& sf, Rates& out) {
  const PhaseScope phase(Phase::pair_loop);
  const std::size_t n = ps.size();
  out.resize(n);
  const PairLoop<Eval, Wall, Density> loop(ps, grid, ev, sp, sf);
  const Kind* kind = ps.kind.data();
  // The chunks split the particles by their lists' lengths (grid.balanced_ranges), not by index.
  const auto& ranges = grid.balanced_ranges(
      team_parts(), Wall::evolves ? NeighbourGrid::Work::pair_loop_and_walls : NeighbourGrid::Work::pair_loop);
  std::vector<std::uint64_t> pairs_of(ranges.size() - 1, 0);
  team_chunks(ranges.size() - 1, [&](std::size_t c) {
    std::uint64_t pairs = 0;
    for (std::size_t i = ranges[c]; i < ranges[c + 1]; ++i) {
      out.dx[i] = out.dy[i] = out.du[i] = out.dv[i] = out.drho[i] = 0.0;
      if (kind[i] == Kind::fluid) pairs += loop.fluid_particle(i, out);
      else if constexpr (Wall::evolves) loop.evolving_wall_particle(i, out);
    }
    pairs_of[c] = pairs;
  });
  std::uint64_t pairs = 0;
  for (const std::uint64_t p : pairs_of) pairs += p;
  return pairs;
}

// evaluate_rates (walls/wall_model.hpp) with the wall `Wall`: the kernel, its evaluator and the
// density treatment chosen here, once.
template <class Wall>
std::uint64_t evaluate_rates_with(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                                  StageFields& sf, Rates& out) {
  return with_kernel(sp.kernel, sp.h, [&](const auto& kern) {
    using K = std::decay_t<decltype(kern)>;
    stage_fields<Wall>(ps, grid, kern, sp, eos, sf);
    return with_type_at<DensityTreatments>(sp.density.index, [&](auto density) {
      using D = typename decltype(density)::type;
      return sp.kernel_table ? pair_loop<TabulatedEval<K>, Wall, D>(ps, grid, TabulatedEval<K>{kern}, sp, sf, out)
                             : pair_loop<ExactEval<K>, Wall, D>(ps, grid, ExactEval<K>{kern}, sp, sf, out);
    });
  });
}

template <class Wall>
void update_wall_state_with(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                            StageFields& sf) {
  with_kernel(sp.kernel, sp.h, [&](const auto& kern) { stage_fields<Wall>(ps, grid, kern, sp, eos, sf); });
}

}  // namespace nappe
