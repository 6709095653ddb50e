// First contact: the first time fluid enters a region (for the weir: the nappe reaching the
// floor downstream of the plate). Checked after every step, so the time is resolved to one
// time step. With `body` = "largest" or "point" only the particles of one connected body count
// (connected_bodies.hpp: particles linked within link_dx * dx): the nappe attached to its
// reservoir, not a droplet or strand torn off its tip ahead of the sheet. With `min_volume`
// the body must hold that much water in the region (the sum of its particles' volumes m/rho,
// m^2 per unit width), a threshold fixed in metres: the sheet landing, not its edge, whose
// thickness is a fixed number of particles and shrinks with dx (issue 15).
#include <cmath>

#include <fmt/format.h>

#include "model/case_error.hpp"

#include "probes/connected_bodies.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class FirstContact final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override { return {"contact"}; }
  void sample(const ProbeContext&, std::vector<double>& row) override { row.push_back(std::isfinite(t_) ? 1.0 : 0.0); }
  void after_step(const ProbeContext& ctx) override {
    if (std::isfinite(t_) || ctx.t > spec_.get("until", INFINITY)) return;
    const auto r = spec_.get_vec("region");
    const double top = spec_.has("band_dx") ? r[1] + spec_.get("band_dx") * ctx.c.dx : r[3];
    const auto in_region = [&](std::size_t i) {
      return ctx.ps.kind[i] == Kind::fluid && ctx.ps.x[i] >= r[0] && ctx.ps.x[i] <= r[2] && ctx.ps.y[i] >= r[1] &&
             ctx.ps.y[i] <= top;
    };
    std::size_t first = ctx.ps.size();
    for (std::size_t i = 0; i < ctx.ps.size() && first == ctx.ps.size(); ++i)
      if (in_region(i)) first = i;
    if (first == ctx.ps.size()) return;
    const std::string body = spec_.get_str("body");
    if (body == "any") {
      t_ = ctx.t;
      x_ = ctx.ps.x[first];
      return;
    }
    // Only now (some fluid is in the region) are the bodies worth labelling.
    const double link = spec_.get("link_dx") * ctx.c.dx;
    const FluidBodies b = fluid_bodies(ctx, link);
    std::int64_t followed = -1;
    if (body == "largest") {
      followed = largest_body(b);
    } else {
      const auto p = spec_.get_vec("point");
      followed = body_at(ctx, b, p[0], p[1], link);
    }
    if (followed < 0) return;
    const double needed = spec_.get("min_volume", 0.0);
    double volume = 0;
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (b.body[i] == followed && in_region(i)) {
        volume += ctx.ps.m[i] / ctx.ps.rho[i];
        if (volume < needed) continue;
        t_ = ctx.t;
        x_ = ctx.ps.x[i];
        return;
      }
  }
  // <metric>: the time; <metric>_x: where along the region a particle first entered it.
  void finish(const ProbeContext&, Metrics& m) override {
    m[spec_.get_str("metric", name())] = t_;
    m[spec_.get_str("metric", name()) + "_x"] = x_;
  }
  std::vector<double> save_state() const override { return {t_, x_}; }
  std::string state_problem(const std::vector<double>& s, double t) const override {
    if (!s.empty() && !std::isnan(s[0]) && !recorded_by(s[0], t))
      return fmt::format("a first contact at t = {} s", s[0]);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    t_ = s.empty() ? NAN : s[0];
    x_ = s.size() > 1 ? s[1] : NAN;
  }

 private:
  double t_ = NAN, x_ = NAN;
};

namespace {
std::unique_ptr<Probe> make(const TypedTable& s, const Case&) {
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw CaseError(fmt::format("probe '{}' (first_contact): key '{}': {}", s.name, key, what));
  };
  if (s.get_vec("region").size() != 4)
    fail("region", fmt::format("found {} numbers, expected [x0, y0, x1, y1]", s.get_vec("region").size()));
  const std::string body = s.get_str("body");
  if (body != "any" && body != "largest" && body != "point")
    fail("body", fmt::format("found \"{}\", allowed: any, largest, point", body));
  if (body == "point" && (!s.has("point") || s.get_vec("point").size() != 2))
    fail("point", "body = \"point\" needs point = [x, y] (a place inside the body to follow)");
  const double link = s.get("link_dx");
  if (!(link > 0 && link <= 2.5)) fail("link_dx", fmt::format("found {}, allowed (0, 2.5] (in dx)", link));
  return std::make_unique<FirstContact>(s);
}

const ProbeType kType{
    "first_contact",
    "the first time fluid enters a region (checked every step): any fluid particle, or one of a connected body's",
    {required("region", ParamKind::vector, "m", "[x0, y0, x1, y1]"),
     optional_key("band_dx", ParamKind::number, "-",
                  "if given, the region's top is y0 + band_dx * dx (scales with dx)"),
     optional_key("body", ParamKind::string, "-",
                  "which fluid counts: any, largest (the connected body with most particles), point (the body "
                  "holding the particle nearest to `point`); bodies: particles linked within link_dx * dx",
                  std::string("any")),
     optional_key("point", ParamKind::vector, "m", "[x, y] inside the body to follow (body = \"point\")"),
     optional_key("link_dx", ParamKind::number, "-", "link distance of connected bodies in dx (at most 2.5)", 1.5),
     optional_key("min_volume", ParamKind::number, "m^2",
                  "body = largest or point: the body's water in the region (sum of m/rho, per unit width) must "
                  "reach this; 0: one particle"),
     optional_key("until", ParamKind::number, "s", "the region is watched up to this time (default t_end); later: NaN"),
     optional_key("metric", ParamKind::string, "-", "name of the metric (default: the probe's name)")},
    &make};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
