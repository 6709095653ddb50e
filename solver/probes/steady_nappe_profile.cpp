// The steady nappe of a sharp-crested weir in the head's units: the lower and upper free
// surface of the topmost body of fluid (measures.hpp, topmost_body_surfaces) averaged over the
// output times of the last `window` seconds of the run (the [steady] window when the run stops
// steady), in x/h0 from the crest's upstream edge and y/h0 from the crest, h0 the window mean
// of the head at the gauge (eta - (w + dx/2), as the weir_rating probe measures it). The origin
// is the crest the fluid sees, as the head's: the fluid ends dx/2 off a wall (weir_rating.cpp),
// so the edge lies at (crest_x - dx/2, w + dx/2); at the gauge y_upper/h0 is then 1. How
// sharp-crested weir nappes are tabulated (e.g. Montes 1992, Curvature analysis of spillway
// profiles, 11th Australasian Fluid Mechanics Conference). Written as nappe_profile_steady.csv
// (x_over_h0, y_lower_over_h0, y_upper_over_h0, x, y_lower, y_upper, samples); metrics: the
// lower nappe's highest point over the crest, lower_nappe_peak_over_h0 and its
// lower_nappe_peak_x_over_h0 (over the bins wholly downstream of the upstream edge).
#include <cmath>
#include <deque>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "probes/measures.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class SteadyNappeProfile final : public Probe {
 public:
  using Probe::Probe;
  void sample(const ProbeContext& ctx, std::vector<double>&) override {
    const double crest = spec_.get("crest") + 0.5 * ctx.c.dx;
    Sample s{ctx.t, free_surface_elevation(ctx, spec_.get("gauge_x"), crest, INFINITY) - crest, {}};
    s.bins = topmost_body_surfaces(ctx, spec_.get("x_min"), spec_.get("x_max"));
    samples_.push_back(std::move(s));
    while (!samples_.empty() && samples_.front().t < ctx.t - spec_.get("window") - 1e-9) samples_.pop_front();
  }
  void finish(const ProbeContext& ctx, Metrics& m) override {
    mean_profile(ctx.t, ctx.c.dx);
    const double x_edge = spec_.get("crest_x");
    origin_x_ = x_edge - 0.5 * ctx.c.dx;
    origin_y_ = spec_.get("crest") + 0.5 * ctx.c.dx;
    double peak = NAN, peak_x = NAN;
    for (const auto& r : rows_)  // bins wholly downstream of the edge (upstream, the body reaches the floor)
      if (r.x - 0.5 * ctx.c.dx >= x_edge - 1e-9 && std::isfinite(r.lower) && !(r.lower <= peak)) {
        peak = r.lower;
        peak_x = r.x;
      }
    m["lower_nappe_peak_over_h0"] = (peak - origin_y_) / h0_;
    m["lower_nappe_peak_x_over_h0"] = (peak_x - origin_x_) / h0_;
    m["nappe_profile_h0"] = h0_;
  }
  void write_files(const std::string& dir) const override {
    std::ostringstream out;  // written whole and checked (io/checked_file)
    out << fmt::format(
        "# steady nappe over the last {:g} s, h0 = {:.6g} m, origin (the crest the fluid sees) at x = "
        "{:.6g} m, y = {:.6g} m\n",
        spec_.get("window"), h0_, origin_x_, origin_y_);
    out << "x_over_h0,y_lower_over_h0,y_upper_over_h0,x,y_lower,y_upper,samples\n";
    for (const auto& r : rows_)
      out << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", (r.x - origin_x_) / h0_,
                         (r.lower - origin_y_) / h0_, (r.upper - origin_y_) / h0_, r.x, r.lower, r.upper, r.n);
    write_file(dir + "/nappe_profile_steady.csv", out.str());
  }

 private:
  struct Sample {
    double t, h0;
    std::vector<SurfaceBin> bins;
  };
  struct Row {
    double x, lower, upper;
    int n;
  };
  // Window means per bin (a bin counts the samples that had fluid in it) and of the head.
  void mean_profile(double t1, double dx) {
    const double x0 = spec_.get("x_min");
    std::map<long, Row> sum;
    double sh = 0;
    int n = 0;
    for (const auto& s : samples_) {
      if (s.t < t1 - spec_.get("window") - 1e-9 || !std::isfinite(s.h0)) continue;
      sh += s.h0;
      ++n;
      for (const auto& b : s.bins) {
        Row& r = sum.try_emplace(std::lround((b.x - x0) / dx - 0.5), Row{b.x, 0, 0, 0}).first->second;
        r.lower += b.lower;
        r.upper += b.upper;
        ++r.n;
      }
    }
    h0_ = n ? sh / n : NAN;
    rows_.clear();
    for (const auto& [k, r] : sum) rows_.push_back({r.x, r.lower / r.n, r.upper / r.n, r.n});
  }

  std::deque<Sample> samples_;
  std::vector<Row> rows_;
  double h0_ = NAN, origin_x_ = 0, origin_y_ = 0;  // set by finish(), which runs before write_files()

 public:
  // The window's samples: t, h0, the bin count, then x, lower, upper per bin.
  std::vector<double> save_state() const override {
    std::vector<double> st;
    for (const auto& s : samples_) {
      st.insert(st.end(), {s.t, s.h0, static_cast<double>(s.bins.size())});
      for (const auto& b : s.bins) st.insert(st.end(), {b.x, b.lower, b.upper});
    }
    return st;
  }
  std::string state_problem(const std::vector<double>& st, double t) const override {
    for (std::size_t k = 0; k + 3 <= st.size();) {
      if (!recorded_by(st[k], t)) return fmt::format("a sample at t = {} s", st[k]);
      if (!whole_in(st[k + 2], double(st.size() - k - 3) / 3)) return fmt::format("a sample of {} bins", st[k + 2]);
      k += 3 + 3 * std::size_t(st[k + 2]);
    }
    return "";
  }
  void load_state(const std::vector<double>& st) override {
    samples_.clear();
    for (std::size_t k = 0; k + 3 <= st.size();) {
      Sample s{st[k], st[k + 1], {}};
      const auto nb = static_cast<std::size_t>(st[k + 2]);
      k += 3;
      for (std::size_t b = 0; b < nb && k + 3 <= st.size(); ++b, k += 3)
        s.bins.push_back({st[k], st[k + 1], st[k + 2]});
      samples_.push_back(std::move(s));
    }
  }
};

namespace {
// x_max > x_min, window > 0 and the rows it keeps are checked with the case (input/case_validation.cpp).
std::unique_ptr<Probe> make(const TypedTable& s, const Case&) { return std::make_unique<SteadyNappeProfile>(s); }

const ProbeType kType{
    "steady_nappe_profile",
    "the weir's lower and upper nappe averaged over the last window, in x/h0 and y/h0 from the crest's upstream "
    "edge (nappe_profile_steady.csv)",
    {required("crest", ParamKind::number, "m", "crest height w"),
     required("gauge_x", ParamKind::number, "m", "x of the head gauge upstream (h0 as weir_rating measures it)"),
     required("x_min", ParamKind::number, "m", "start of the profile"),
     required("x_max", ParamKind::number, "m", "end of the profile"),
     optional_key("crest_x", ParamKind::number, "m", "x of the crest's upstream edge (the origin of x/h0)", 0.0),
     optional_key("window", ParamKind::number, "s", "averaging window before the end of the run", 0.5)},
    &make};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
