// Still water at rest (docs/method.md section 8): the pressure against p = rho0 g (eta - y)
// with eta the effective free surface (Delta/2 above the top fluid row), errors divided by
// rho0 g H; the largest speed after the initial transient; the first row's gap to the floor.
#include <algorithm>
#include <cmath>

#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class Hydrostatic final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override { return {"pressure_l2_error", "max_speed"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const Errors e = errors(ctx);
    row.insert(row.end(), {e.l2, speed(ctx)});
  }
  void after_step(const ProbeContext& ctx) override {
    if (ctx.t >= after(ctx)) max_speed_ = std::max(max_speed_, speed(ctx));
  }
  std::vector<double> save_state() const override { return {max_speed_}; }
  void load_state(const std::vector<double>& s) override { max_speed_ = s.empty() ? 0.0 : s[0]; }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    const Errors e = errors(ctx);
    m["pressure_l2_error"] = e.l2;
    m["near_wall_pressure_rms"] = e.near_wall;
    m["max_speed"] = max_speed_;
    m["max_speed_limit"] = 0.01 * std::sqrt(ctx.c.gravity * ctx.c.water_height());
    // First fluid row: particles within half a spacing of where the lattice puts it above the floor
    // (the bottom of the lowest water region): dx in the paper's layout, dx/2 with walls_half_inside.
    const double window = (ctx.c.walls_half_inside ? 1.0 : 1.5) * ctx.c.dx;
    double floor_y = INFINITY;
    for (const auto& w : ctx.c.water) {
      double x0, y0, x1, y1;
      w.shape.bounds(x0, y0, x1, y1);
      floor_y = std::min(floor_y, y0);
    }
    double gap = 0;
    long n = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid && ctx.ps.y[i] - floor_y < window) {
        gap += ctx.ps.y[i] - floor_y;
        ++n;
      }
    m["wall_gap"] = n ? gap / n / ctx.c.dx : NAN;
  }

 private:
  struct Errors {
    double l2, near_wall;
  };
  double after(const ProbeContext& ctx) const { return std::min(spec_.get("after"), 0.5 * ctx.c.t_end); }
  static double speed(const ProbeContext& ctx) {
    double s = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid) s = std::max(s, std::hypot(ctx.ps.u[i], ctx.ps.v[i]));
    return s;
  }
  Errors errors(const ProbeContext& ctx) const {
    const double eta = ctx.scene.water_eta.empty() ? 0 : ctx.scene.water_eta[0];
    const double scale = ctx.c.rho0 * ctx.c.gravity * ctx.c.water_height();
    const double band = spec_.get("near_wall") * ctx.c.dx;
    double s = 0, sw = 0;
    long n = 0, nw = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i) {
      if (ctx.ps.kind[i] != Kind::fluid) continue;
      const double e = ctx.ps.p[i] - ctx.c.rho0 * ctx.c.gravity * (eta - ctx.ps.y[i]);
      s += e * e;
      ++n;
      if (ctx.scene.distance_to_solid(ctx.ps.x[i], ctx.ps.y[i]) <= band) {
        sw += e * e;
        ++nw;
      }
    }
    return {n ? std::sqrt(s / n) / scale : NAN, nw ? std::sqrt(sw / nw) / scale : NAN};
  }
  double max_speed_ = 0;
};

namespace {
const ProbeType kType{
    "hydrostatic",
    "still-water metrics against p = rho0 g (eta - y): pressure errors, speed, penetration, wall gap, mass",
    {optional_key("after", ParamKind::number, "s", "max_speed is measured after this time (capped at t_end/2)", 1.0),
     optional_key("near_wall", ParamKind::number, "-", "near-wall band width in dx", 3.0)},
    [](const TypedTable& s, const Case&) -> std::unique_ptr<Probe> { return std::make_unique<Hydrostatic>(s); }};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
