#pragma once
// Helpers that several probe types share. (Each type declares and registers itself in its
// own file: probes/probe_types.hpp.)
#include <array>
#include <memory>

#include "probes/probe.hpp"

namespace nappe {
// Two-column numeric CSV beside the case (lines starting with # and the header row skipped).
std::vector<std::array<double, 2>> read_reference_xy(const Case& c, const std::string& file, const std::string& what);
// A pressure probe point: the wall point (snapped to the nearest exposed solid surface), its
// outward normal, and the interpolation point wall_offset * dx into the fluid (pressure_point.cpp).
struct ProbePoint {
  double xs = 0, ys = 0, nx = 0, ny = 0, xp = 0, yp = 0;
  bool on_wall = true;
};
ProbePoint place_probe_point(const Case& c, double x, double y, double nx, double ny, bool on_wall, double wall_offset,
                             const std::string& what);
struct PointPressure {
  double p = 0, support = 0;  // p in Pa (0 where dry); support = sum_a W V_a over fluid
  bool wet = false;
};
PointPressure probe_pressure(const ProbeContext& ctx, const ProbePoint& pt, bool hydrostatic, double min_support);

// Exact elliptical drop at time t: {A, a, b}.
std::array<double, 3> elliptical_drop_exact(double A0, double R, double t);
}  // namespace nappe
