// A candidate for issue 27 item 2 (not the default): Adami's dummy layers (eqs. 9-10, as the
// `dummy` wall) plus a repulsion from the interface layer that acts only inside a penetration
// distance r0 = range * dx and is zero from the lattice spacing on (range = 1):
//   f_as = K (1 - r / r0)^2 x_as / r^2   for r = |x_as| < r0, else 0,   K = coefficient * c0^2
// (docs/method.md sections 4 and 9). A fluid particle at rest on the lattice, dx off the
// surface, feels nothing, so the wall holds the water where the scene put it; one that comes
// closer is pushed back with a force that grows as it penetrates.
#include <cmath>

#include "physics/pair_loop.hpp"
#include "walls/adami_dummy_pressure.hpp"
#include "walls/wall_model.hpp"

namespace nappe {
namespace {

extern const WallModel kPenetration;

struct PenetrationWall : AdamiWallState {
  static constexpr bool in_sums = true, evolves = false;
  double K, r0, inv_r0;
  explicit PenetrationWall(const SchemeParams& sp)
      : K(wall_param(sp, kPenetration, "penetration_coefficient") * sp.c0 * sp.c0),
        r0(wall_param(sp, kPenetration, "penetration_range") * sp.dx), inv_r0(1.0 / r0) {}
  void contact(Kind kind_j, double r2, double dx, double dy, PairSums& s) const {
    if (kind_j != Kind::wall_interface || r2 >= r0 * r0) return;
    const double a = 1.0 - std::sqrt(r2) * inv_r0, f = K * a * a / r2;
    s.ax += f * dx;
    s.ay += f * dy;
  }
};

const WallModel kPenetration{
    .name = "penetration",
    .doc =
        "dummy layers with the Adami pressure plus a repulsion of the interface layer that acts only closer than "
        "the lattice spacing (a candidate of issue 27)",
    .params = {number_key("penetration_coefficient", "-", 0.01, 0, 100, false,
                          "penetration wall: K = coefficient * c0^2"),
               number_key("penetration_range", "-", 1.0, 0, 3, true,
                          "penetration wall: r0, where the repulsion ends, in dx")},
    .evaluate = &evaluate_rates_with<PenetrationWall>,
    .update_wall_state = &update_wall_state_with<PenetrationWall>,
};
const Registrar<WallModel> reg{kPenetration};

}  // namespace
}  // namespace nappe
