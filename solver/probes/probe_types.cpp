#include "probes/probe_types.hpp"

namespace nappe {

const std::vector<ProbeType>& probe_types() {
  static const std::vector<ProbeType> types = {
      {"ellipse_axes",
       "semi-axes of a free drop from the second moments of its volume; reference: the exact ODE of "
       "Monaghan (1994) solved with GSL",
       {{"strain_rate", ParamKind::number, "1/s", "initial strain rate A0 (u = -A0 x, v = A0 y)", true},
        {"radius", ParamKind::number, "m", "initial radius R", true}}},
      {"hydrostatic",
       "still-water metrics against p = rho0 g (eta - y): pressure errors, speed, penetration, wall gap, mass",
       {{"after", ParamKind::number, "s", "max_speed is measured after this time (default 1 s, capped at t_end/2)"},
        {"near_wall", ParamKind::number, "-", "near-wall band width in dx (default 3)"}}},
  };
  return types;
}

const ProbeType* find_probe_type(const std::string& type) {
  for (const auto& t : probe_types())
    if (t.type == type) return &t;
  return nullptr;
}

}  // namespace nappe
