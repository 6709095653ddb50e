// Pressure probe points (probes.hpp), shared by the two pressure probe types: `pressure`
// (pressure_probe.cpp) and `impact_pressure` (impact_pressure.cpp).
//
// Where a wall probe sits and how it is interpolated (the rule; nothing to move by hand when
// Delta changes):
//  1. The user gives the point ON the solid surface. It is snapped to the nearest exposed
//     solid edge of the case (an edge shared by two solids is not exposed; the point must lie
//     within Delta/2 of such an edge). The outward normal n is that edge's; at a vertex, the
//     mean of the two edges' normals; or the one the user gives (`normals` / `normal`).
//  2. The interpolation point is x_p = x_s + wall_offset * Delta * n, wall_offset = 1.5 by
//     default: halfway between the first two fluid rows (the lattice starts them at Delta and
//     2 Delta from a wall, and the hybrid wall keeps them there), where a kernel of width
//     about Delta is nearly centred in the fluid and hardly reaches the empty half-cell at
//     the wall (on a lattice at rest the fluid weights' centroid lies 1.60 Delta from the
//     wall, their sum is 0.94). A multiple of Delta, so the probe converges to the wall as
//     Delta -> 0; the error it leaves is dp/dn * 1.5 Delta (plus the kernel's own smoothing).
//  3. Shepard-normalised SPH interpolation over FLUID particles only (wall particles carry a
//     pressure extrapolated from the same fluid, so counting them would count the fluid
//     twice), each fluid particle's pressure taken back to the wall point hydrostatically,
//     as the Adami wall pressure of docs/method.md section 4 does:
//         p(x_s) = sum_a [p_a + rho_a g.(x_s - x_a)] W(x_p - x_a) V_a / sum_a W(x_p - x_a) V_a
//     (g = (0, -g): a fluid particle above the wall point adds rho_a g (y_a - y_s)).
//     On a vertical wall the correction averages to almost nothing; on a floor it adds the
//     rho g * 1.5 Delta of the offset. `hydrostatic_correction = false` drops it.
//     p_a is the Tait pressure of rho_a (not the stored field, which after a step still
//     holds the last Runge-Kutta stage's value).
//  4. Wet or dry: where sum_a W V_a (the kernel's fluid coverage at x_p; 0.94 at
//     1.5 Delta from a wall in still water) is below `min_support` (default 0.5) the point is
//     dry and reads p = 0 (gauge): a lone splash particle is not amplified by the Shepard
//     division into a full pressure.
// A point with `on_wall = false` is interpolated where it is given, without offset or
// correction (a point inside the fluid).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kernels/kernels.hpp"
#include "model/case_error.hpp"
#include "probes/probes.hpp"

namespace nappe {

namespace {

bool inside_any(const Case& c, double x, double y, double margin) {
  for (const auto& s : c.solids)
    if (s.shape.contains(x, y) && s.shape.distance_to_boundary(x, y) > margin) return true;
  return false;
}

}  // namespace

ProbePoint place_probe_point(const Case& c, double x, double y, double nx, double ny, bool on_wall, double wall_offset,
                             const std::string& what) {
  ProbePoint pt;
  pt.xs = pt.xp = x;
  pt.ys = pt.yp = y;
  pt.on_wall = on_wall;
  if (!on_wall) return pt;
  const double dx = c.dx;
  // Nearest exposed edge (the test the scene uses for its interface layer).
  double best = INFINITY, sx = x, sy = y;
  double mnx = 0, mny = 0;
  for (const auto& sol : c.solids) {
    const auto& v = sol.shape.v;
    const std::size_t nv = v.size();
    for (std::size_t e = 0; e < nv; ++e) {
      const Vec2 a = v[e], b = v[(e + 1) % nv];
      const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
      if (len2 <= 0) continue;
      const double len = std::sqrt(len2);
      const double enx = ey / len, eny = -ex / len;  // outward for counter-clockwise polygons
      const double s = std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / len2, 0.0, 1.0);
      const double qx = a[0] + s * ex, qy = a[1] + s * ey;
      if (inside_any(c, qx + 0.25 * dx * enx, qy + 0.25 * dx * eny, 0.1 * dx)) continue;  // not exposed
      const double d = std::hypot(x - qx, y - qy);
      if (d < best - 1e-9 * dx) {
        best = d;
        sx = qx;
        sy = qy;
        mnx = enx;
        mny = eny;
      } else if (d <= best + 1e-9 * dx) {  // a vertex: the mean of its edges' normals
        mnx += enx;
        mny += eny;
      }
    }
  }
  if (!(best <= 0.5 * dx))
    throw CaseError(
        fmt::format("{}: {}: the point ({}, {}) is {} from the nearest exposed solid surface; a wall probe "
                    "point must lie on a solid surface (within dx/2 = {} m), or set on_wall = false",
                    c.source_path, what, x, y, std::isfinite(best) ? fmt::format("{:.4g} m", best) : "far", 0.5 * dx));
  if (nx != 0 || ny != 0) {
    mnx = nx;
    mny = ny;
  }
  const double nn = std::hypot(mnx, mny);
  if (!(nn > 1e-12))
    throw CaseError(fmt::format("{}: {}: no outward normal at ({}, {}); give one", c.source_path, what, x, y));
  pt.xs = sx;
  pt.ys = sy;
  pt.nx = mnx / nn;
  pt.ny = mny / nn;
  pt.xp = sx + wall_offset * dx * pt.nx;
  pt.yp = sy + wall_offset * dx * pt.ny;
  if (inside_any(c, pt.xp, pt.yp, 0.0))
    throw CaseError(
        fmt::format("{}: {}: the interpolation point ({:.5g}, {:.5g}), {} dx off the wall at ({}, {}), lies "
                    "inside a solid (a corner or a gap narrower than the offset); give the normal or move "
                    "the point",
                    c.source_path, what, pt.xp, pt.yp, wall_offset, x, y));
  return pt;
}

PointPressure probe_pressure(const ProbeContext& ctx, const ProbePoint& pt, bool hydrostatic, double min_support) {
  double num = 0, den = 0;
  const bool corr = hydrostatic && pt.on_wall;
  with_kernel(ctx.sp.kernel, ctx.sp.h, [&](const auto& kern) {
    ctx.grid.for_each_candidate(pt.xp, pt.yp, [&](std::uint32_t j) {
      if (ctx.ps.kind[j] != Kind::fluid) return;
      const double ddx = pt.xp - ctx.ps.x[j], ddy = pt.yp - ctx.ps.y[j], r2 = ddx * ddx + ddy * ddy;
      if (r2 >= kern.support2) return;
      const double rho = ctx.ps.rho[j];
      const double wv = kern.w_r2(r2) * ctx.ps.m[j] / rho;
      double p = ctx.eos.tait_pressure(rho);
      if (corr) p += rho * (ctx.sp.gx * (pt.xs - ctx.ps.x[j]) + ctx.sp.gy * (pt.ys - ctx.ps.y[j]));
      num += p * wv;
      den += wv;
    });
  });
  PointPressure r;
  r.support = den;
  r.wet = den >= min_support && den > 0;
  r.p = r.wet ? num / den : 0.0;
  return r;
}

}  // namespace nappe
