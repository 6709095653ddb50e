// The `impact_pressure` probe: one wall point in the dam-break scaling, against a reference
// series (Buchner 2002, sensor P1); the point placed and interpolated by the rule of
// pressure_point.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "kernels/kernels.hpp"
#include "model/case_error.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

namespace {

// The wall particles' own pressure at the wall point (Adami's extrapolation, docs/method.md section 4):
// Shepard-normalised over the wall particles within the support of (x_s, y_s) that face the
// fluid (nonzero pressure or in front of the point's normal); 0 where none carries pressure.
double wall_particle_pressure(const ProbeContext& ctx, const ProbePoint& pt) {
  double num = 0, den = 0;
  with_kernel(ctx.sp.kernel, ctx.sp.h, [&](const auto& kern) {
    ctx.grid.for_each_candidate(pt.xs, pt.ys, [&](std::uint32_t j) {
      if (ctx.ps.kind[j] == Kind::fluid) return;
      const double ddx = pt.xs - ctx.ps.x[j], ddy = pt.ys - ctx.ps.y[j], r2 = ddx * ddx + ddy * ddy;
      if (r2 >= kern.support2 || ctx.ps.nx[j] * pt.nx + ctx.ps.ny[j] * pt.ny < 0.5) return;  // this wall's face only
      const double wv = kern.w_r2(r2) * ctx.ps.m[j] / ctx.ps.rho[j];
      num += ctx.ps.p[j] * wv;
      den += wv;
    });
  });
  return den > 0 ? num / den : 0.0;
}

// `impact_pressure`: one wall point, p* = p/(rho0 g H) against t* = t sqrt(g/H) (H: `height`,
// default the water height), recorded after every step. Metrics, from the series smoothed by
// a centred moving average of width `filter` (t*, default 0.05; it removes the particle-scale
// acoustic noise of WCSPH, period ~ 3 Delta / c0 ~ 0.004 t* at H/Delta = 60, and leaves the
// impact's rise, ~0.1 t*, alone):
//   impact_time_star      first t* at which the smoothed p* rises through `onset` (default
//                         0.1), crossing interpolated (the wall reads exactly 0 until water
//                         reaches it). For the data, the crossing must also stay above onset
//                         for `hold` (default 0.3 t*): the digitised record has pre-impact
//                         sensor noise up to p* = 0.16 (t* = 0.55) and zigzags at the rise;
//   impact_time_star_raw  the same on the raw series (step resolution; noise-sensitive);
//   arrival_time_star     first t* at which the point is wet (water has reached it);
//   first_peak_star       max p* from the impact to the plateau window's start;
//   plateau_pressure_star mean p* over the window `plateau` = [3.5, 5.2] (raw series, trapezoid);
//   second_peak_star, second_peak_time_star: max p* and its t* in `second_peak` = [5.4, 6.4].
// With `reference` (a CSV of t*, p* beside the case), the same metrics of the data
// (suffix _data; the data are sorted by t*, interpolated linearly, not smoothed) and
// plateau_pressure_error = plateau_pressure_star / plateau_pressure_star_data - 1.
class ImpactPressure final : public Probe {
 public:
  ImpactPressure(const TypedTable& s, const Case& c) : Probe(s) {
    const std::string what = fmt::format("probe '{}'", s.name);
    const auto xy = s.get_vec("point");
    const auto n = s.get_vec("normal");
    if (xy.size() != 2 || n.size() != 2)
      throw CaseError(fmt::format("{}: {}: point (and normal) must be [x, y]", c.source_path, what));
    pt_ = place_probe_point(c, xy[0], xy[1], n[0], n[1], true, s.get("wall_offset"), what);
    reading_ = s.get_str("reading");
    if (reading_ != "fluid" && reading_ != "wall" && reading_ != "face")
      throw CaseError(fmt::format("{}: {}: key 'reading': found \"{}\", allowed: fluid, wall, face", c.source_path,
                                  what, reading_));
    if (reading_ == "face") {  // points across the face, along the wall's tangent
      const double d = s.get("face", 0.0);
      if (!(d > 0)) throw CaseError(fmt::format("{}: {}: reading = \"face\" needs face > 0 (m)", c.source_path, what));
      for (int k = 0; k < 5; ++k) {
        const double off = (k / 4.0 - 0.5) * d;
        ProbePoint q = pt_;
        q.xs -= off * pt_.ny;
        q.xp -= off * pt_.ny;
        q.ys += off * pt_.nx;
        q.yp += off * pt_.nx;
        face_.push_back(q);
      }
    }
    suffix_ = reading_ == "fluid" ? "" : "_" + reading_;
    prefix_ = s.get_str("prefix");
    hydro_ = s.get_bool("hydrostatic_correction");
    min_support_ = s.get("min_support");
    H_ = s.get("height", c.water_height());
    pscale_ = 1.0 / (c.rho0 * c.gravity * H_);
    tscale_ = std::sqrt(c.gravity / H_);
    const std::string ref = s.get_str("reference");
    if (!ref.empty()) {
      data_ = read_reference_xy(c, ref, what);
      std::stable_sort(data_.begin(), data_.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    }
  }
  std::vector<std::string> columns() const override { return {"t_star", "p_star"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const PointPressure r = read(ctx);
    if (ts_.empty()) record(ctx.t, r);
    row.insert(row.end(), {ctx.t * tscale_, r.p * pscale_});
  }
  void after_step(const ProbeContext& ctx) override { record(ctx.t, read(ctx)); }
  // The metrics below; with reading = wall or face each name carries the suffix _wall / _face.
  void finish(const ProbeContext&, Metrics& out) override {
    Metrics m;
    filtered_ = smooth(ts_, ps_, spec_.get("filter"));
    const double onset = spec_.get("onset"), hold = spec_.get("hold");
    const auto plat = spec_.get_vec("plateau"), sec = spec_.get_vec("second_peak");
    const auto metrics = [&](const std::vector<double>& t, const std::vector<double>& raw, const std::vector<double>& f,
                             const std::string& suffix) {
      const double ti = onset_time(t, f, onset, suffix.empty() ? 0.0 : hold);
      m["impact_time_star" + suffix] = ti;
      m["first_peak_star" + suffix] = std::isfinite(ti) ? peak(t, f, ti, plat[0]).first : NAN;
      m["plateau_pressure_star" + suffix] = mean(t, raw, plat[0], plat[1]);
      const auto sp = peak(t, f, sec[0], sec[1]);
      m["second_peak_star" + suffix] = sp.first;
      m["second_peak_time_star" + suffix] = sp.second;
    };
    metrics(ts_, ps_, filtered_, "");
    m["impact_time_star_raw"] = onset_time(ts_, ps_, onset, 0.0);
    m["arrival_time_star"] = NAN;
    for (std::size_t k = 0; k < ts_.size(); ++k)
      if (wet_[k] != 0) {
        m["arrival_time_star"] = ts_[k];
        break;
      }
    if (!data_.empty()) {
      std::vector<double> t, p;
      for (const auto& d : data_) {
        t.push_back(d[0]);
        p.push_back(d[1]);
      }
      metrics(t, p, p, "_data");
      m["plateau_pressure_error"] = m["plateau_pressure_star"] / m["plateau_pressure_star_data"] - 1.0;
    }
    for (const auto& [k, v] : m) out[prefix_ + k + suffix_] = v;
  }
  void write_files(const std::string& dir) const override {
    std::ostringstream out;  // written whole and checked (io/checked_file)
    out << fmt::format(
        "# p* = p/(rho0 g H), t* = t sqrt(g/H), H = {} m, every step; wall point ({:.6g}, {:.6g}), "
        "interpolated at ({:.6g}, {:.6g}); p_star_filtered: centred moving average over {} t*\n",
        H_, pt_.xs, pt_.ys, pt_.xp, pt_.yp, spec_.get("filter"));
    out << "t_star,p_star,p_star_filtered\n";
    for (std::size_t k = 0; k < ts_.size(); ++k)
      out << fmt::format("{:.7g},{:.6g},{:.6g}\n", ts_[k], ps_[k], k < filtered_.size() ? filtered_[k] : NAN);
    write_file((std::filesystem::path(dir) / (name() + "_series.csv")).string(), out.str());
  }
  std::vector<double> save_state() const override {
    std::vector<double> s(ts_);
    s.insert(s.end(), ps_.begin(), ps_.end());
    s.insert(s.end(), wet_.begin(), wet_.end());
    return s;
  }
  // The samples' times (scaled, t*: record()) finite, >= 0 and rising.
  std::string state_problem(const std::vector<double>& s, double /*t*/) const override {
    for (std::size_t k = 0; k < s.size() / 3; ++k)
      if (!(std::isfinite(s[k]) && s[k] >= 0) || (k > 0 && !(s[k] > s[k - 1])))
        return fmt::format("a sample at t* = {} (the samples' times rise from 0)", s[k]);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    const std::size_t n = s.size() / 3;
    ts_.assign(s.begin(), s.begin() + n);
    ps_.assign(s.begin() + n, s.begin() + 2 * n);
    wet_.assign(s.begin() + 2 * n, s.begin() + 3 * n);
  }

 private:
  void record(double t, const PointPressure& r) {
    const double ts = t * tscale_;
    if (!ts_.empty() && ts <= ts_.back()) return;
    ts_.push_back(ts);
    ps_.push_back(r.p * pscale_);
    wet_.push_back(r.wet ? 1.0 : 0.0);
  }
  // Cumulative trapezoid integral of the piecewise-linear series at time s.
  static double integral_to(const std::vector<double>& t, const std::vector<double>& p, const std::vector<double>& P,
                            double s) {
    if (s <= t.front()) return (s - t.front()) * p.front();
    if (s >= t.back()) return P.back() + (s - t.back()) * p.back();
    const std::size_t i = std::upper_bound(t.begin(), t.end(), s) - t.begin() - 1;
    const double w = t[i + 1] > t[i] ? (s - t[i]) / (t[i + 1] - t[i]) : 0.0;
    const double ps = p[i] + w * (p[i + 1] - p[i]);
    return P[i] + 0.5 * (p[i] + ps) * (s - t[i]);
  }
  static std::vector<double> cumulative(const std::vector<double>& t, const std::vector<double>& p) {
    std::vector<double> P(t.size(), 0.0);
    for (std::size_t i = 1; i < t.size(); ++i) P[i] = P[i - 1] + 0.5 * (p[i] + p[i - 1]) * (t[i] - t[i - 1]);
    return P;
  }
  static std::vector<double> smooth(const std::vector<double>& t, const std::vector<double>& p, double w) {
    if (t.size() < 2 || !(w > 0)) return p;
    const auto P = cumulative(t, p);
    std::vector<double> f(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double a = std::max(t.front(), t[k] - 0.5 * w), b = std::min(t.back(), t[k] + 0.5 * w);
      f[k] = b > a ? (integral_to(t, p, P, b) - integral_to(t, p, P, a)) / (b - a) : p[k];
    }
    return f;
  }
  static double mean(const std::vector<double>& t, const std::vector<double>& p, double a, double b) {
    if (t.size() < 2 || t.back() < b) return NAN;  // the run (or data) must cover the window
    const auto P = cumulative(t, p);
    return (integral_to(t, p, P, b) - integral_to(t, p, P, a)) / (b - a);
  }
  static std::pair<double, double> peak(const std::vector<double>& t, const std::vector<double>& p, double a,
                                        double b) {
    double best = NAN, at = NAN;
    if (t.empty() || t.back() < b) return {best, at};
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= a && t[k] <= b && !(p[k] <= best)) {
        best = p[k];
        at = t[k];
      }
    return {best, at};
  }
  static double onset_time(const std::vector<double>& t, const std::vector<double>& p, double onset, double hold) {
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (!(p[k] > onset && p[k - 1] <= onset)) continue;
      bool stays = true;
      std::size_t j = k;
      for (; j < t.size() && t[j] <= t[k] + hold; ++j)
        if (p[j] <= onset) {
          stays = false;
          break;
        }
      if (!stays || j == t.size()) continue;  // dips back, or the series ends within the hold
      return t[k - 1] + (onset - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1]);
    }
    return NAN;
  }

  // The wall pressure read one of three ways (`reading`): fluid (default) interpolated off the
  // wall and carried back to it (probe_pressure); wall: the wall particles' own (Adami)
  // pressure at the point, wet as the fluid reading; face: the fluid reading averaged over
  // five points across a transducer face `face` m wide.
  PointPressure read(const ProbeContext& ctx) const {
    PointPressure r = probe_pressure(ctx, pt_, hydro_, min_support_);
    if (reading_ == "wall") {
      r.p = r.wet ? wall_particle_pressure(ctx, pt_) : 0.0;
    } else if (reading_ == "face") {
      double sum = 0;
      for (const auto& q : face_) sum += probe_pressure(ctx, q, hydro_, min_support_).p;
      r.p = sum / double(face_.size());
    }
    return r;
  }

  ProbePoint pt_;
  std::vector<ProbePoint> face_;
  std::string reading_ = "fluid", suffix_, prefix_;
  bool hydro_ = true;
  double min_support_ = 0.5, H_ = 1, pscale_ = 1, tscale_ = 1;
  std::vector<std::array<double, 2>> data_;
  std::vector<double> ts_, ps_, wet_, filtered_;
};

const ProbeType kImpactPressure{
    "impact_pressure",
    "dam-break wall pressure p* = p/(rho0 g H) against t* = t sqrt(g/H) at one wall point (placed as for "
    "pressure), every step; impact time, plateau, second peak, against a reference series",
    {required("point", ParamKind::vector, "m", "[x, y] on a solid surface"),
     optional_key("normal", ParamKind::vector, "-", "[nx, ny] outward wall normal ([0, 0]: the nearest edge's)",
                  std::vector<double>{0.0, 0.0}),
     optional_key("wall_offset", ParamKind::number, "-", "interpolation point off the wall, in dx", 1.5),
     optional_key("hydrostatic_correction", ParamKind::boolean, "-", "as for pressure", true),
     optional_key("min_support", ParamKind::number, "-", "as for pressure", 0.5),
     optional_key("reading", ParamKind::string, "-",
                  "fluid (interpolated off the wall, carried back), wall (the wall particles' own pressure at the "
                  "point), face (the fluid reading averaged across `face`); wall and face suffix their metrics _wall, "
                  "_face",
                  std::string("fluid")),
     optional_key("face", ParamKind::number, "m", "width of the transducer face for reading = \"face\""),
     optional_key("prefix", ParamKind::string, "-",
                  "put before each metric's name (e.g. \"P2_\"): two impact_pressure probes of one reading need "
                  "different prefixes",
                  std::string()),
     optional_key("height", ParamKind::number, "m", "H of the scaling (default: the water height)"),
     optional_key("reference", ParamKind::string, "-",
                  "CSV (t*, p*) beside the case: the same metrics of the data, suffix _data", std::string()),
     optional_key("onset", ParamKind::number, "-", "p* threshold of the impact time", 0.1),
     optional_key("hold", ParamKind::number, "-", "data only: p* must stay above onset this long, in t*", 0.3),
     optional_key("filter", ParamKind::number, "-", "width in t* of the centred moving average for times and peaks",
                  0.05),
     optional_key("plateau", ParamKind::vector, "-", "[t0*, t1*] of the mean plateau pressure",
                  std::vector<double>{3.5, 5.2}),
     optional_key("second_peak", ParamKind::vector, "-", "[t0*, t1*] searched for the second peak",
                  std::vector<double>{5.4, 6.4})},
    [](const TypedTable& s, const Case& c) -> std::unique_ptr<Probe> {
      return std::make_unique<ImpactPressure>(s, c);
    }};
const Registrar<ProbeType> reg_impact_pressure{kImpactPressure};

}  // namespace

}  // namespace nappe
