// The repulsive wall of Monaghan (1994) (walls/lennard_jones_monaghan1994.hpp): one layer of
// boundary particles that push the fluid and stay out of the SPH sums.
#include <limits>

#include "physics/pair_loop.hpp"
#include "walls/lennard_jones_monaghan1994.hpp"
#include "walls/wall_model.hpp"

namespace nappe {
namespace {

extern const WallModel kLennardJones;

struct LennardJones {
  static constexpr bool in_sums = false, evolves = false, computes_state = false;
  LennardJonesWall lj;
  // D = coefficient * g * H (Monaghan 1994: D = 5 g H), r0 = the initial spacing.
  explicit LennardJones(const SchemeParams& sp)
      : lj(wall_param(sp, kLennardJones, "lj_coefficient") * -sp.gy * wall_param(sp, kLennardJones, "lj_height"),
           sp.dx) {}
  void contact(Kind, double r2, double dx, double dy, PairSums& s) const {
    const double f = lj.factor(r2);
    s.ax += f * dx;
    s.ay += f * dy;
  }
};

// lj_height = 0: the water height.
void resolve(const WallScene& scene, WallParams& p) {
  if (!(p["lj_height"] > 0)) p["lj_height"] = scene.water_height;
}

const WallModel kLennardJones{
    .name = "lennard_jones",
    .doc = "Lennard-Jones repulsive boundary particles (Monaghan 1994), outside the SPH sums",
    .params = {number_key("lj_coefficient", "-", 5.0, 0, 1000, false, "lennard_jones: D = coefficient * g * H"),
               number_key("lj_height", "m", 0.0, 0, std::numeric_limits<double>::infinity(), false,
                          "lennard_jones: H; 0: the water height")},
    .dummy_layers = false,
    .resolve = &resolve,
    .evaluate = &evaluate_rates_with<LennardJones>,
    .update_wall_state = &update_wall_state_with<LennardJones>,
};
const Registrar<WallModel> reg{kLennardJones};

}  // namespace
}  // namespace nappe
