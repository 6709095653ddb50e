// Plane Poiseuille flow in a periodic channel (docs/method.md section 9): the flow
// between two plates at y_b and y_t (the water region's bottom and top), driven by the body
// force G = physics.body_force_x against the viscosity nu = physics.nu, has the steady profile
//   u(y) = G / (2 nu) (y - y_b) (y_t - y),   flow rate Q = G H^3 / (12 nu),  H = y_t - y_b
// (Batchelor 1967, An Introduction to Fluid Dynamics, section 4.2). A wall whose no-slip plane
// stands off its surface narrows the channel, and Q goes as the width cubed. The probe fits
// u(y) = G / (2 nu) (y - y0) (y1 - y) to the fluid particles (the curvature is the exact one, the
// two planes are free: linear least squares in y0 + y1 and y0 y1) and reports each plane's
// offset from its plate in dx, positive into the fluid; Q from the particles' volume flux,
// sum_a V_a u_a / L over the strip of width L, against the exact Q; from a fit with a free
// curvature as well, the curvature over the exact one (1: the viscous term is right, whatever
// the walls do); and the first row's mean distance to each plate in dx.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "model/case_error.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"

namespace nappe {

namespace {

// Solves the 3x3 system m x = r by Cramer's rule (m symmetric positive definite here).
std::array<double, 3> solve3(const double m[3][3], const double r[3]) {
  const auto det = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det(m);
  std::array<double, 3> x{};
  for (int k = 0; k < 3; ++k) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] = j == k ? r[i] : m[i][j];
    x[k] = det(a) / d;
  }
  return x;
}

}  // namespace

class Poiseuille final : public Probe {
 public:
  Poiseuille(TypedTable spec, const Case& c) : Probe(std::move(spec)), width_(c.domain[2] - c.domain[0]) {
    for (const auto& w : c.water) {
      double x0, y0, x1, y1;
      w.shape.bounds(x0, y0, x1, y1);
      yb_ = std::min(yb_, y0);
      yt_ = std::max(yt_, y1);
    }
  }
  std::vector<std::string> columns() const override { return {"flow_rate", "flow_rate_error"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const double q = flow_rate(ctx);
    row.insert(row.end(), {q, q / exact_flow_rate(ctx) - 1});
  }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    const double q = flow_rate(ctx), qe = exact_flow_rate(ctx), dx = ctx.c.dx;
    m["flow_rate"] = q;
    m["flow_rate_exact"] = qe;
    m["flow_rate_error"] = q / qe - 1;
    const Fit f = fit(ctx);
    m["wall_offset_bottom"] = (f.y0 - yb_) / dx;
    m["wall_offset_top"] = (yt_ - f.y1) / dx;
    m["wall_offset"] = 0.5 * ((f.y0 - yb_) + (yt_ - f.y1)) / dx;
    m["fit_rms"] = f.rms;
    m["curvature_ratio"] = f.curvature_ratio;
    m["first_row_gap_bottom"] = first_row_gap(ctx, yb_, 1.0);
    m["first_row_gap_top"] = first_row_gap(ctx, yt_, -1.0);
  }

 private:
  struct Fit {
    double y0, y1, rms, curvature_ratio;
  };
  // With the exact curvature A = G / (2 nu), in eta = y - (y_b + y_t)/2: u/A + eta^2 = s eta - p
  // with s = eta0 + eta1, p = eta0 eta1 (least squares over the fluid particles); the residual's
  // rms over the exact centre speed; and the curvature of a free fit u = a eta^2 + b eta + c
  // over the exact one (-a / A).
  Fit fit(const ProbeContext& ctx) const {
    const double A = ctx.c.body_force_x / (2 * ctx.c.nu), mid = 0.5 * (yb_ + yt_);
    double n = 0, se = 0, see = 0, sz = 0, sez = 0;
    double mm[3][3] = {}, rr[3] = {};
    for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
      if (ctx.ps.kind[i] != Kind::fluid) continue;
      const double e = ctx.ps.y[i] - mid, u = ctx.ps.u[i], z = u / A + e * e;
      n += 1;
      se += e;
      see += e * e;
      sz += z;
      sez += e * z;
      const double f[3] = {e * e, e, 1.0};
      for (int r = 0; r < 3; ++r) {
        rr[r] += f[r] * u;
        for (int k = 0; k < 3; ++k) mm[r][k] += f[r] * f[k];
      }
    }
    const double det = n * see - se * se;
    const double s = (n * sez - se * sz) / det, p = -(see * sz - se * sez) / det;
    const double root = std::sqrt(std::max(0.0, s * s - 4 * p));
    Fit f{mid + 0.5 * (s - root), mid + 0.5 * (s + root), 0, -solve3(mm, rr)[0] / A};
    double res = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid) {
        const double r = ctx.ps.u[i] - A * (ctx.ps.y[i] - f.y0) * (f.y1 - ctx.ps.y[i]);
        res += r * r;
      }
    const double u_centre = A * 0.25 * (yt_ - yb_) * (yt_ - yb_);
    f.rms = n > 0 ? std::sqrt(res / n) / u_centre : NAN;
    return f;
  }
  // The first row's mean distance to the plate at y_plate (fluid within 1.5 dx of it, on the
  // side `side` = +1 above, -1 below), in dx: 1 on the lattice the scene starts from.
  static double first_row_gap(const ProbeContext& ctx, double y_plate, double side) {
    double gap = 0, n = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
      const double d = side * (ctx.ps.y[i] - y_plate);
      if (ctx.ps.kind[i] != Kind::fluid || d >= 1.5 * ctx.c.dx) continue;
      gap += d;
      n += 1;
    }
    return n > 0 ? gap / n / ctx.c.dx : NAN;
  }
  // sum_a V_a u_a over the fluid, per unit length of the strip (m^2/s).
  double flow_rate(const ProbeContext& ctx) const {
    double q = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid) q += ctx.ps.m[i] / ctx.ps.rho[i] * ctx.ps.u[i];
    return q / width_;
  }
  double exact_flow_rate(const ProbeContext& ctx) const {
    const double H = yt_ - yb_;
    return ctx.c.body_force_x * H * H * H / (12 * ctx.c.nu);
  }
  double width_, yb_ = INFINITY, yt_ = -INFINITY;
};

namespace {
std::unique_ptr<Probe> make(const TypedTable& s, const Case& c) {
  const auto refuse = [&](const std::string& key, const std::string& what) {
    throw CaseError(fmt::format("{}: key '{}': the poiseuille probe '{}' {}", c.source_path, key, s.name, what));
  };
  if (!(c.nu > 0)) refuse("physics.nu", "needs a laminar viscosity: set physics.nu > 0 (m^2/s)");
  if (c.body_force_x == 0) refuse("physics.body_force_x", "needs a driving body force: set physics.body_force_x");
  if (!c.periodic_x) refuse("domain.periodic_x", "needs a periodic channel: set domain.periodic_x = true");
  return std::make_unique<Poiseuille>(s, c);
}
const ProbeType kType{"poiseuille",
                      "plane Poiseuille flow between the water region's bottom and top: the flow rate against "
                      "G H^3 / (12 nu) and the fitted no-slip planes' offsets from the plates (dx)",
                      {},
                      make};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
