// Elliptical drop (Monaghan 1994, docs/method.md section 8): a free disc of radius R under the pure strain
// u = -A x, v = A y stays an ellipse with semi-axes a (x) and b (y), a b = R^2, and
//   dA/dt = A^2 (a^2 - b^2)/(a^2 + b^2),  da/dt = -A a,  db/dt = A b.
// The drop's semi-axes are measured from the second moments of its volume (for a uniform
// ellipse <x^2> = a^2/4): a = 2 sqrt(lambda_min), b = 2 sqrt(lambda_max) of the covariance.
#include <cmath>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

namespace {
int ellipse_ode(double, const double y[], double f[], void*) {
  const double A = y[0], a = y[1], b = y[2];
  f[0] = A * A * (a * a - b * b) / (a * a + b * b);
  f[1] = -A * a;
  f[2] = A * b;
  return GSL_SUCCESS;
}
}  // namespace

std::array<double, 3> elliptical_drop_exact(double A0, double R, double t) {
  double y[3] = {A0, R, R};
  gsl_odeiv2_system sys = {ellipse_ode, nullptr, 3, nullptr};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-8, 1e-13, 1e-13);
  double t0 = 0;
  const int status = gsl_odeiv2_driver_apply(d, &t0, t, y);
  gsl_odeiv2_driver_free(d);
  if (status != GSL_SUCCESS) return {NAN, NAN, NAN};
  return {y[0], y[1], y[2]};
}

class EllipseAxes final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override { return {"a", "b", "b_exact"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    measure(ctx);
    row.insert(row.end(), {a_, b_, exact(ctx.t)[2]});
  }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    measure(ctx);
    const auto ex = exact(ctx.t);
    m["semi_major_axis"] = b_;
    m["semi_major_axis_exact"] = ex[2];
    m["semi_major_error"] = b_ / ex[2] - 1.0;
    m["semi_minor_axis"] = a_;
    m["semi_minor_axis_exact"] = ex[1];
    m["semi_minor_error"] = a_ / ex[1] - 1.0;
  }

 private:
  std::array<double, 3> exact(double t) const {
    return elliptical_drop_exact(spec_.get("strain_rate"), spec_.get("radius"), t);
  }
  void measure(const ProbeContext& ctx) {
    const auto& ps = ctx.ps;
    double V = 0, cx = 0, cy = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      const double w = ps.m[i] / ps.rho[i];
      V += w;
      cx += w * ps.x[i];
      cy += w * ps.y[i];
    }
    cx /= V;
    cy /= V;
    double sxx = 0, syy = 0, sxy = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      const double w = ps.m[i] / ps.rho[i], dx = ps.x[i] - cx, dy = ps.y[i] - cy;
      sxx += w * dx * dx;
      syy += w * dy * dy;
      sxy += w * dx * dy;
    }
    sxx /= V;
    syy /= V;
    sxy /= V;
    const double tr = 0.5 * (sxx + syy), det = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    a_ = 2.0 * std::sqrt(tr - det);
    b_ = 2.0 * std::sqrt(tr + det);
  }
  double a_ = 0, b_ = 0;
};

namespace {
const ProbeType kType{
    "ellipse_axes",
    "semi-axes of a free drop from the second moments of its volume; reference: the exact ODE of "
    "Monaghan (1994) solved with GSL",
    {required("strain_rate", ParamKind::number, "1/s", "initial strain rate A0 (u = -A0 x, v = A0 y)"),
     required("radius", ParamKind::number, "m", "initial radius R")},
    [](const TypedTable& s, const Case&) -> std::unique_ptr<Probe> { return std::make_unique<EllipseAxes>(s); }};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
