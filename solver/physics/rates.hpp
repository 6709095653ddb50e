#pragma once
// The right-hand side L(U) of dU/dt = L(U) for U = (x, y, u, v, rho): one fused pass over
// particle pairs into which the physics terms plug (physics/pair_loop.hpp).
#include <cstdint>
#include <vector>

#include "particles/neighbour_grid.hpp"
#include "physics/scheme.hpp"
#include "physics/tait_eos.hpp"

namespace nappe {

struct Rates {
  std::vector<double> dx, dy, du, dv, drho;
  void resize(std::size_t n) {
    dx.resize(n);
    dy.resize(n);
    du.resize(n);
    dv.resize(n);
    drho.resize(n);
  }
};

// Per-stage per-particle quantities, computed once per evaluation, not per pair.
struct StageFields {
  std::vector<double> V, c;  // volume m/rho, sound speed
};

// Evaluates the rates at the current state of `ps`. Updates ps.p (fluid: Tait; walls: the
// wall treatment's pressure, and rho for Adami walls). Returns the number of interacting
// pairs seen from fluid particles (i, j within the support).
std::uint64_t evaluate_rates(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                             StageFields& sf, Rates& out);

// Brings wall pressures up to date with the fluid (for output), without computing rates.
void update_wall_state(Particles& ps, const NeighbourGrid& grid, const SchemeParams& sp, const TaitEOS& eos,
                       StageFields& sf);

}  // namespace nappe
