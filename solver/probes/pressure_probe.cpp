// The `pressure` probe: the pressure at a list of points, on walls or in the fluid, placed and
// interpolated by the rule of pressure_point.cpp.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "model/case_error.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

namespace {

// `pressure`: p at each point at output times (probes.csv: <name>.p0, <name>.p1, ... in Pa);
// metrics <name>.p<k>_max (largest over all steps), <name>.p<k>_final, and with
// average = [t0, t1] the time mean <name>.p<k>_mean over that window (trapezoid over steps).
class Pressure final : public Probe {
 public:
  Pressure(const TypedTable& s, const Case& c) : Probe(s) {
    const auto xy = s.get_vec("points");
    const auto nrm = s.get_vec("normals");
    const std::string what = fmt::format("probe '{}'", s.name);
    if (xy.empty() || xy.size() % 2)
      throw CaseError(
          fmt::format("{}: {}: points must be [x0, y0, x1, y1, ...] (an even, non-zero count)", c.source_path, what));
    if (!nrm.empty() && nrm.size() != xy.size())
      throw CaseError(
          fmt::format("{}: {}: normals must give [nx, ny] for every point ([0, 0]: find it)", c.source_path, what));
    hydro_ = s.get_bool("hydrostatic_correction");
    min_support_ = s.get("min_support");
    const bool on_wall = s.get_bool("on_wall");
    const double off = s.get("wall_offset");
    for (std::size_t k = 0; k < xy.size(); k += 2)
      pts_.push_back(place_probe_point(c, xy[k], xy[k + 1], nrm.empty() ? 0 : nrm[k], nrm.empty() ? 0 : nrm[k + 1],
                                       on_wall, off, fmt::format("{} point {}", what, k / 2)));
    avg_ = s.get_vec("average");
    if (!avg_.empty() && (avg_.size() != 2 || !(avg_[1] > avg_[0])))
      throw CaseError(fmt::format("{}: {}: average must be [t0, t1] with t1 > t0", c.source_path, what));
    const std::size_t n = pts_.size();
    prev_.assign(n, 0.0);
    max_.assign(n, -INFINITY);
    integral_.assign(n, 0.0);
  }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (std::size_t k = 0; k < pts_.size(); ++k) c.push_back(fmt::format("p{}", k));
    return c;
  }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    std::vector<double> p = measure(ctx);
    if (!have_prev_) observe(ctx.t, p);
    row.insert(row.end(), p.begin(), p.end());
  }
  void after_step(const ProbeContext& ctx) override { observe(ctx.t, measure(ctx)); }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    const std::vector<double> p = measure(ctx);
    const double covered = avg_.empty() ? 0 : std::clamp(ctx.t, avg_[0], avg_[1]) - avg_[0];
    for (std::size_t k = 0; k < pts_.size(); ++k) {
      m[fmt::format("{}.p{}_max", name(), k)] = max_[k];
      m[fmt::format("{}.p{}_final", name(), k)] = p[k];
      if (!avg_.empty()) m[fmt::format("{}.p{}_mean", name(), k)] = covered > 0 ? integral_[k] / covered : NAN;
    }
  }
  void write_files(const std::string& dir) const override {
    std::ostringstream out;  // written whole and checked (io/checked_file)
    out << "# probe points: the wall point given (snapped), its outward normal, the interpolation point\n";
    out << "k,x_wall,y_wall,nx,ny,x_interp,y_interp\n";
    for (std::size_t k = 0; k < pts_.size(); ++k)
      out << fmt::format("{},{:.8g},{:.8g},{:.6g},{:.6g},{:.8g},{:.8g}\n", k, pts_[k].xs, pts_[k].ys, pts_[k].nx,
                         pts_[k].ny, pts_[k].xp, pts_[k].yp);
    write_file((std::filesystem::path(dir) / (name() + "_points.csv")).string(), out.str());
  }
  std::vector<double> save_state() const override {
    std::vector<double> s{have_prev_ ? 1.0 : 0.0, t_prev_};
    for (std::size_t k = 0; k < pts_.size(); ++k) s.insert(s.end(), {prev_[k], max_[k], integral_[k]});
    return s;
  }
  std::string state_problem(const std::vector<double>& s, double t) const override {
    if (s.size() >= 2 && !recorded_by(s[1], t)) return fmt::format("the last sample at t = {} s", s[1]);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    if (s.size() != 2 + 3 * pts_.size()) return;
    have_prev_ = s[0] != 0;
    t_prev_ = s[1];
    for (std::size_t k = 0; k < pts_.size(); ++k) {
      prev_[k] = s[2 + 3 * k];
      max_[k] = s[3 + 3 * k];
      integral_[k] = s[4 + 3 * k];
    }
  }

 private:
  std::vector<double> measure(const ProbeContext& ctx) const {
    std::vector<double> p;
    for (const auto& pt : pts_) p.push_back(probe_pressure(ctx, pt, hydro_, min_support_).p);
    return p;
  }
  void observe(double t, const std::vector<double>& p) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      max_[k] = std::max(max_[k], p[k]);
      if (have_prev_ && !avg_.empty()) {  // trapezoid over [t_prev, t] clipped to the window
        const double a = std::max(t_prev_, avg_[0]), b = std::min(t, avg_[1]);
        if (b > a) {
          const auto lin = [&](double s) { return prev_[k] + (p[k] - prev_[k]) * (s - t_prev_) / (t - t_prev_); };
          integral_[k] += 0.5 * (lin(a) + lin(b)) * (b - a);
        }
      }
      prev_[k] = p[k];
    }
    have_prev_ = true;
    t_prev_ = t;
  }
  std::vector<ProbePoint> pts_;
  bool hydro_ = true;
  double min_support_ = 0.5;
  std::vector<double> avg_, prev_, max_, integral_;
  bool have_prev_ = false;
  double t_prev_ = 0;
};

const ProbeType kPressure{
    "pressure",
    "pressure at points on walls (interpolated wall_offset dx into the fluid, hydrostatically corrected "
    "back to the wall) or in the fluid; columns p0, p1, ... (Pa); metrics <name>.p<k>_max/_final/_mean",
    {required("points", ParamKind::vector, "m", "[x0, y0, x1, y1, ...]: points on a solid surface (or in the fluid)"),
     optional_key("normals", ParamKind::vector, "-",
                  "[nx0, ny0, ...] outward wall normals ([0, 0] or none: the nearest edge's)", std::vector<double>{}),
     optional_key("on_wall", ParamKind::boolean, "-", "points lie on walls; false: interpolate where given", true),
     optional_key("wall_offset", ParamKind::number, "-", "distance of the interpolation point from the wall, in dx",
                  1.5),
     optional_key("hydrostatic_correction", ParamKind::boolean, "-", "add rho_a g.(x_wall - x_a) per particle", true),
     optional_key("min_support", ParamKind::number, "-", "below this fluid kernel sum the point is dry, p = 0", 0.5),
     optional_key("average", ParamKind::vector, "s", "[t0, t1]: time window of the metric <name>.p<k>_mean",
                  std::vector<double>{})},
    [](const TypedTable& s, const Case& c) -> std::unique_ptr<Probe> { return std::make_unique<Pressure>(s, c); }};
const Registrar<ProbeType> reg_pressure{kPressure};

}  // namespace

}  // namespace nappe
