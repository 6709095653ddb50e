// Dummy particles of Adami, Hu & Adams (2012): the wall layers carry the pressure extrapolated
// from the fluid (walls/adami_dummy_pressure.hpp) and enter the SPH sums; no extra force.
#include "physics/pair_loop.hpp"
#include "walls/adami_dummy_pressure.hpp"
#include "walls/wall_model.hpp"

namespace nappe {
namespace {

struct DummyWall : AdamiWallState {
  static constexpr bool in_sums = true, evolves = false;
  explicit DummyWall(const SchemeParams&) {}
  void contact(Kind, double, double, double, PairSums&) const {}
};

const WallModel kDummy{
    .name = "dummy",
    .doc = "dummy layers with the Adami et al. (2012) pressure, no repulsion",
    .params = {},
    .evaluate = &evaluate_rates_with<DummyWall>,
    .update_wall_state = &update_wall_state_with<DummyWall>,
};
const Registrar<WallModel> reg{kDummy};

}  // namespace
}  // namespace nappe
