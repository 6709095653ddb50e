// Dynamic boundary particles of Crespo et al. (2007) (walls/dynamic_crespo2007.hpp): the wall
// particles' density follows continuity with the fluid in front of them, their pressure is
// Tait's; they enter the fluid's sums like any neighbour, with no extra force.
#include "physics/pair_loop.hpp"
#include "walls/wall_model.hpp"

namespace nappe {
namespace {

struct DynamicWall {
  static constexpr bool in_sums = true, evolves = true, computes_state = false;
  explicit DynamicWall(const SchemeParams&) {}
  void contact(Kind, double, double, double, PairSums&) const {}
};

const WallModel kDynamic{
    .name = "dynamic",
    .doc = "dynamic boundary particles (Crespo et al. 2007): continuity and Tait pressure on the wall layers",
    .params = {},
    .evolving_density = true,
    .evaluate = &evaluate_rates_with<DynamicWall>,
    .update_wall_state = &update_wall_state_with<DynamicWall>,
};
const Registrar<WallModel> reg{kDynamic};

}  // namespace
}  // namespace nappe
