// The weir measured like a hydraulics lab (docs/method.md section 6): discharge per unit width both as
// the SPH-interpolated integral of u dy through the crest section and as the rate at which
// fluid volume accumulates downstream of the plate; the head h0 over the crest both at an
// upstream gauge (where the surface is not drawn down) and from the reservoir's fluid volume;
// Rehbock's q at the measured h0; a rating curve (t, h0, q, q_rehbock) over the whole run
// (rating.csv) and Rehbock's curve q(h0) (rehbock_curve.csv);
// and the reservoir's pressure at its upstream wall against rho0 g (eta - y).
//
// Where the fluid's surfaces are: each particle stands for a cell of side dx, so the free
// surface lies dx/2 above the top particle (the 0.5 contour of the kernel sum), and against a
// wall, whose interface layer sits on the geometric surface while the fluid stops dx from it,
// the fluid ends dx/2 off the surface. The crest the fluid sees is therefore w + dx/2: the head
// is h0 = eta - (w + dx/2), the section integral starts at w + dx/2, and the reservoir level
// from its volume is V / (L - dx) over a floor dx/2 up (L - dx: the fluid's width between
// walls). At rest all three read the geometric head exactly; without the dx/2 the head
// would be dx/2 too large (+2.3 % at dx = 1 cm, +3.4 % in Rehbock's q).
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "model/case_error.hpp"
#include "probes/measures.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class WeirRating final : public Probe {
 public:
  using Probe::Probe;
  std::vector<std::string> columns() const override {
    return {"q_section", "q_volume", "h0_gauge", "h0_volume", "q_rehbock", "volume_downstream"};
  }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const double w = spec_.get("crest"), g = ctx.c.gravity, crest = w + 0.5 * ctx.c.dx;
    const auto res = spec_.get_vec("reservoir");
    const double q = section_discharge(ctx, spec_.get("section_x"), crest);
    // Downstream: the fluid past the plate plus what open boundaries took out (boundaries/), so
    // that the volume rate is the discharge over the crest with an outlet or sink as without.
    const double vout = ctx.flows ? ctx.flows->volume_out : 0.0;
    const double vol = fluid_volume(ctx, spec_.get("plate_x"), INFINITY) + vout;
    const double q_vol = samples_.empty() || ctx.t <= samples_.back().t
                             ? NAN
                             : (vol - samples_.back().vol) / (ctx.t - samples_.back().t);
    const double eta = free_surface_elevation(ctx, spec_.get("gauge_x"), crest, INFINITY);
    const double h0 = eta - crest;
    const double h0v = fluid_volume(ctx, res[0], res[1]) / (res[1] - res[0] - ctx.c.dx) - w;
    const double qr = rehbock_discharge(h0, w, g);
    samples_.push_back({ctx.t, q, q_vol, h0, h0v, qr, vol, vout});
    row.insert(row.end(), {q, q_vol, h0, h0v, qr, vol});
  }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    std::vector<WeirSample> window;
    for (const auto& s : samples_) window.push_back({s.t, s.q, s.h0, s.h0v, s.vol, s.vout});
    gravity_ = ctx.c.gravity;
    const double q_ref = spec_.has("q_reference") ? spec_.get("q_reference") : 0.0;
    weir_window_metrics(window, ctx.t, spec_.get("window"), spec_.get("crest"), ctx.c.gravity,
                        spec_.has("q_reference") ? &q_ref : nullptr, m);
    m["reservoir_pressure_error"] = reservoir_pressure_error(ctx);
  }
  void write_files(const std::string& dir) const override {
    std::ostringstream out;  // written whole and checked (io/checked_file)
    out << "t,h0,q,q_rehbock,q_volume,h0_volume\n";
    for (const auto& s : samples_)
      out << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", s.t, s.h0, s.q, s.qr, s.qv, s.h0v);
    write_file(dir + "/rating.csv", out.str());
    std::vector<double> heads;
    for (const auto& s : samples_) heads.push_back(s.h0);
    write_rehbock_curve(dir + "/rehbock_curve.csv", spec_.get("crest", 0), gravity_, heads);
  }

 private:
  // L2 of p - rho0 g (eta - y) over a column 1.5 dx inside the upstream wall, divided by
  // rho0 g (eta - floor); eta is the free surface on the same line.
  double reservoir_pressure_error(const ProbeContext& ctx) const {
    const double dx = ctx.c.dx, x = spec_.get("wall_x") + 1.5 * dx, floor = spec_.get("floor");
    const double eta = free_surface_elevation(ctx, x, floor, INFINITY);
    if (!std::isfinite(eta) || eta - floor < 4 * dx) return NAN;
    const double scale = ctx.c.rho0 * ctx.c.gravity * (eta - floor);
    double s = 0;
    int n = 0;
    for (double y = floor + 1.5 * dx; y <= eta - 1.5 * dx; y += dx) {
      double p;
      if (!interpolate_fluid(ctx, x, y, ctx.ps.p, p)) continue;
      const double e = p - ctx.c.rho0 * ctx.c.gravity * (eta - y);
      s += e * e;
      ++n;
    }
    return n ? std::sqrt(s / n) / scale : NAN;
  }
  struct Sample {
    double t, q, qv, h0, h0v, qr, vol, vout;
  };
  static constexpr std::size_t kFields = 8;
  std::vector<Sample> samples_;
  double gravity_ = 9.81;  // set by finish(), which runs before write_files()

 public:
  std::vector<double> save_state() const override {
    std::vector<double> s;
    for (const auto& x : samples_) s.insert(s.end(), {x.t, x.q, x.qv, x.h0, x.h0v, x.qr, x.vol, x.vout});
    return s;
  }
  std::string state_problem(const std::vector<double>& s, double t) const override {
    for (std::size_t k = 0; k + kFields <= s.size(); k += kFields)
      if (!recorded_by(s[k], t) || (k > 0 && s[k] < s[k - kFields]))
        return fmt::format("a sample at t = {} s (the samples' times rise, in [0, {}] s)", s[k], t);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    samples_.clear();
    for (std::size_t k = 0; k + kFields <= s.size(); k += kFields)
      samples_.push_back({s[k], s[k + 1], s[k + 2], s[k + 3], s[k + 4], s[k + 5], s[k + 6], s[k + 7]});
  }
};

namespace {
std::unique_ptr<Probe> make(const TypedTable& s, const Case&) {
  const auto r = s.get_vec("reservoir");
  if (r.size() != 2 || !(r[1] > r[0]))
    throw CaseError(fmt::format("probe '{}' (weir_rating): key 'reservoir': expected [x0, x1] with x1 > x0", s.name));
  return std::make_unique<WeirRating>(s);
}

const ProbeType kType{
    "weir_rating",
    "weir discharge (section integral and downstream volume rate), head at a gauge and from the "
    "reservoir volume, Rehbock, rating.csv, reservoir wall pressure",
    {required("crest", ParamKind::number, "m", "crest height w (bottom of the section, Rehbock's w)"),
     required("section_x", ParamKind::number, "m", "x of the vertical section above the crest"),
     required("plate_x", ParamKind::number, "m", "fluid with x >= plate_x counts as downstream"),
     required("gauge_x", ParamKind::number, "m", "x of the head gauge upstream"),
     required("reservoir", ParamKind::vector, "m", "[x0, x1] of the reservoir (mean level from volume)"),
     optional_key("window", ParamKind::number, "s", "averaging window for q and h0 before t_end", 0.1),
     optional_key("wall_x", ParamKind::number, "m", "x of the reservoir's upstream wall (pressure column)", 0.0),
     optional_key("floor", ParamKind::number, "m", "floor height", 0.0),
     optional_key("q_reference", ParamKind::number, "m^2/s",
                  "a published q to compare with (metric q_reference_error)")},
    &make};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
