#include "run/guard.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "exec/thread_team.hpp"

namespace nappe {

std::string GuardVerdict::message() const {
  return fmt::format("particle {} at ({:.6g}, {:.6g}) m: {} = {:.6g}", id, x, y, quantity, value);
}

namespace {
// What is wrong with particle i, or an empty verdict (walls that still carry rho0 are skipped).
GuardVerdict diagnose(const Particles& ps, std::size_t i, double rho0, double max_dev) {
  GuardVerdict v;
  if (ps.kind[i] != Kind::fluid && ps.rho[i] == rho0) return v;
  const auto bad = [&](const char* q, double val) {
    v.ok = false;
    v.quantity = q;
    v.id = ps.id[i];
    v.x = ps.x[i];
    v.y = ps.y[i];
    v.value = val;
  };
  if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.y[i])) bad("position", std::isfinite(ps.x[i]) ? ps.y[i] : ps.x[i]);
  else if (!std::isfinite(ps.u[i]) || !std::isfinite(ps.v[i]))
    bad("velocity", std::isfinite(ps.u[i]) ? ps.v[i] : ps.u[i]);
  else if (!std::isfinite(ps.rho[i])) bad("density", ps.rho[i]);
  else if (std::abs(ps.rho[i] / rho0 - 1.0) > max_dev)
    bad("density deviation |rho/rho0 - 1|", std::abs(ps.rho[i] / rho0 - 1.0));
  return v;
}
}  // namespace

// The first offending particle in store order: found in parallel, diagnosed once.
GuardVerdict check_state(const Particles& ps, double rho0, double max_dev) {
  const std::size_t n = ps.size();
  const std::size_t first = parallel_reduce(
      n, n,
      [&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i)
          if (!diagnose(ps, i, rho0, max_dev).ok) return i;
        return n;
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
  return first < n ? diagnose(ps, first, rho0, max_dev) : GuardVerdict{};
}

}  // namespace nappe
