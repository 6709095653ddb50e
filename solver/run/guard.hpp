#pragma once
// The stability guard: a cheap test after every step for a state that has blown up.
// It names the particle, the quantity, where and when, so that a failure can be diagnosed.
#include <string>

#include "particles/particles.hpp"

namespace nappe {

struct GuardVerdict {
  bool ok = true;
  std::string quantity;  // "x", "velocity", "density", ...
  std::uint32_t id = 0;
  double x = 0, y = 0, value = 0;
  std::string message() const;
};

GuardVerdict check_state(const Particles& ps, double rho0, double max_density_deviation);

}  // namespace nappe
