// The paper's hybrid wall: dummy layers carrying the Adami pressure (eqs. 9-10) in the SPH
// sums, plus the soft repulsion of the interface layer (eqs. 11-12).
#include <limits>

#include "physics/pair_loop.hpp"
#include "walls/adami_dummy_pressure.hpp"
#include "walls/interface_layer_repulsion.hpp"
#include "walls/wall_model.hpp"

namespace nappe {
namespace {

extern const WallModel kHybrid;

struct HybridWall : AdamiWallState {
  static constexpr bool in_sums = true, evolves = false;
  InterfaceLayerRepulsion repulsion;
  // K = coefficient * b0 gamma / rho0 (eq. 11), b0 = rho0 c0^2 / gamma (eq. 4).
  explicit HybridWall(const SchemeParams& sp)
      : repulsion(wall_param(sp, kHybrid, "repulsion_coefficient") * (sp.rho0 * sp.c0 * sp.c0 / sp.gamma) * sp.gamma /
                      sp.rho0,
                  wall_param(sp, kHybrid, "repulsion_range"), sp.h) {}
  void contact(Kind kind_j, double r2, double dx, double dy, PairSums& s) const {
    if (kind_j != Kind::wall_interface) return;
    const double f = repulsion.factor(r2);
    s.ax += f * dx;
    s.ay += f * dy;
  }
};

const WallModel kHybrid{
    .name = "hybrid",
    .doc = "the paper's hybrid wall: dummy layers with Adami pressure plus a soft repulsive interface layer",
    .is_default = true,
    .params = {number_key("repulsion_coefficient", "-", 0.01, 0, 100, false,
                          "hybrid wall: K = coefficient * b0 gamma / rho0 (eq. 11)"),
               number_key("repulsion_range", "-", 1.5, 0, 3, true, "hybrid wall: k_s, range of Psi in h")},
    .evaluate = &evaluate_rates_with<HybridWall>,
    .update_wall_state = &update_wall_state_with<HybridWall>,
};
const Registrar<WallModel> reg{kHybrid};

}  // namespace
}  // namespace nappe
