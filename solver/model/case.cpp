#include "model/case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "integrators/integrator.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

const ParamValue& TypedTable::value(const std::string& k) const {
  if (auto it = params.find(k); it != params.end()) return it->second;
  if (auto it = defaults.find(k); it != defaults.end()) return it->second;
  throw std::logic_error("probe '" + name + "' (" + type + ") reads key '" + k + "', which has no declared default");
}

Rect rect_of(const TypedTable& spec) {
  const auto v = spec.get_vec("rect");
  return Rect{v[0], v[1], v[2], v[3]};
}

double Case::h() const { return dx * (h_over_dx > 0 ? h_over_dx : kernel_default_h_over_dx(kernel)); }

// scheme.cfl = 0: the integrator's default (integrators/integrators.cpp).
double Case::effective_cfl() const { return cfl > 0 ? cfl : integrator->default_cfl; }

double Case::effective_alpha() const {
  return artificial_viscosity >= 0 ? artificial_viscosity : default_alpha_of(density);
}

WallParams Case::resolved_wall_params() const {
  WallParams p = wall_params;
  const WallScene scene{.water_height = water_height()};
  for (const WallModel* m : wall_models().all())
    if (m->resolve) m->resolve(scene, p);
  return p;
}

double Case::water_height() const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& w : water) {
    double x0, y0, x1, y1;
    w.shape.bounds(x0, y0, x1, y1);
    lo = std::min(lo, y0);
    hi = std::max(hi, y1);
  }
  return water.empty() ? 0.0 : hi - lo;
}

double Case::effective_u_max() const {
  if (u_max > 0) return u_max;
  double u = std::sqrt(2.0 * gravity * water_height());
  // A moving start counts too: the largest initial speed anywhere in a water region.
  for (const auto& w : water) {
    double x0, y0, x1, y1;
    w.shape.bounds(x0, y0, x1, y1);
    for (double xx : {x0, x1})
      for (double yy : {y0, y1}) {
        const auto& G = w.velocity_gradient;
        const double uu = w.velocity[0] + G[0] * xx + G[1] * yy, vv = w.velocity[1] + G[2] * xx + G[3] * yy;
        u = std::max(u, std::hypot(uu, vv));
      }
  }
  return u;
}

double Case::effective_c0() const { return c0 > 0 ? c0 : c0_factor * effective_u_max(); }

}  // namespace nappe
