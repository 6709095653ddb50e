// Jet (nappe) profile: at chosen times, for bins of width dx from x_min to x_max, the lower
// and upper free surface of the topmost body of fluid in the bin (measures.hpp,
// topmost_body_surfaces: particles closer than 2.5 dx in y belong to one body; each particle
// stands for dx, so the surfaces lie dx/2 beyond the outermost particles). Written as nappe_profile.csv
// (x,y_lower,y_upper) for the last time, and nappe_profiles.csv (t,x,y_lower,y_upper) for all of them.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "probes/measures.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

class JetProfile final : public Probe {
 public:
  using Probe::Probe;
  void sample(const ProbeContext& ctx, std::vector<double>&) override {
    for (double tk : spec_.get_vec("times"))
      if (std::abs(ctx.t - tk) <= 1e-9 * std::max(1.0, tk)) profile(ctx);
  }
  void write_files(const std::string& dir) const override {
    std::ostringstream all, last;  // written whole and checked (io/checked_file)
    all << "t,x,y_lower,y_upper\n";
    last << "x,y_lower,y_upper\n";
    const double t_last = rows_.empty() ? 0 : rows_.back()[0];
    for (const auto& r : rows_) {
      all << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", r[0], r[1], r[2], r[3]);
      if (r[0] == t_last) last << fmt::format("{:.6g},{:.6g},{:.6g}\n", r[1], r[2], r[3]);
    }
    write_file(dir + "/nappe_profiles.csv", all.str());
    write_file(dir + "/nappe_profile.csv", last.str());
  }

 private:
  void profile(const ProbeContext& ctx) {
    for (const auto& b : topmost_body_surfaces(ctx, spec_.get("x_min"), spec_.get("x_max")))
      rows_.push_back({ctx.t, b.x, b.lower, b.upper});
  }

 public:
  std::vector<double> save_state() const override {
    std::vector<double> s;
    for (const auto& r : rows_) s.insert(s.end(), r.begin(), r.end());
    return s;
  }
  std::string state_problem(const std::vector<double>& s, double t) const override {
    for (std::size_t k = 0; k + 3 < s.size(); k += 4)
      if (!recorded_by(s[k], t)) return fmt::format("a row at t = {} s", s[k]);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    rows_.clear();
    for (std::size_t k = 0; k + 3 < s.size(); k += 4) rows_.push_back({s[k], s[k + 1], s[k + 2], s[k + 3]});
  }

 private:
  std::vector<std::array<double, 4>> rows_;
};

namespace {
const ProbeType kType{
    "jet_profile",
    "lower and upper free surface of the topmost body of fluid against x at chosen times "
    "(nappe_profile.csv, nappe_profiles.csv)",
    {required("times", ParamKind::vector, "s", "times (each must be a snapshot or output time)"),
     required("x_min", ParamKind::number, "m", "start of the profile"),
     required("x_max", ParamKind::number, "m", "end of the profile")},
    [](const TypedTable& s, const Case&) -> std::unique_ptr<Probe> { return std::make_unique<JetProfile>(s); }};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
