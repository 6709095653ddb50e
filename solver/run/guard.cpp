#include "run/guard.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace nappe {

std::string GuardVerdict::message() const {
  return fmt::format("particle {} at ({:.6g}, {:.6g}) m: {} = {:.6g}", id, x, y, quantity, value);
}

GuardVerdict check_state(const Particles& ps, double rho0, double max_dev) {
  GuardVerdict v;
  const auto bad = [&](std::size_t i, const char* q, double val) {
    v.ok = false; v.quantity = q; v.id = ps.id[i]; v.x = ps.x[i]; v.y = ps.y[i]; v.value = val;
  };
  // The first offending particle in store order (found in parallel, then diagnosed alone).
  const std::size_t n = ps.size();
  std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != Kind::fluid && ps.rho[i] == rho0) continue;
    const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.u[i]) &&
                        std::isfinite(ps.v[i]) && std::isfinite(ps.rho[i]);
    if (!finite || std::abs(ps.rho[i] / rho0 - 1.0) > max_dev) first = std::min(first, i);
  }
  for (std::size_t i = first; i < n && v.ok; ++i) {
    if (ps.kind[i] != Kind::fluid && ps.rho[i] == rho0) continue;
    if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.y[i])) bad(i, "position", std::isfinite(ps.x[i]) ? ps.y[i] : ps.x[i]);
    else if (!std::isfinite(ps.u[i]) || !std::isfinite(ps.v[i])) bad(i, "velocity", std::isfinite(ps.u[i]) ? ps.v[i] : ps.u[i]);
    else if (!std::isfinite(ps.rho[i])) bad(i, "density", ps.rho[i]);
    else if (std::abs(ps.rho[i] / rho0 - 1.0) > max_dev) bad(i, "density deviation |rho/rho0 - 1|", std::abs(ps.rho[i] / rho0 - 1.0));
  }
  return v;
}

}  // namespace nappe
