#pragma once
// The right-hand side L(U) of dU/dt = L(U) for U = (x, y, u, v, rho): one fused pass over
// particle pairs into which the physics terms plug (physics/pair_loop.hpp), instantiated by each
// wall with its contact policy; the run calls it through the wall (walls/wall_model.hpp
// evaluate_rates).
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
  // A wall particle's velocity in the laminar viscosity's sums, Adami et al. (2012) eq. 23
  // (walls/adami_dummy_pressure.hpp); empty where the walls' own velocity (zero) is used.
  std::vector<double> wall_u, wall_v;
};

}  // namespace nappe
