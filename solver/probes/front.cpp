// Dam-break surge front (docs/method.md section 8; Martin & Moyce 1952, Koshizuka & Oka 1996).
//
// What is measured. The front z is the x of the leading fluid particle on the floor, measured
// from the back wall x0, in the scaling of the data: Z = z/a against T = t sqrt(2g/a).
// At t = 0 the lattice puts the column's last particle column at x = x0 + a, so Z(0) = 1
// exactly, as in the data (the particle's own half cell, Delta/2, is not added).
//
// The rule, so that one stray particle does not count. Take the fluid particles in the floor
// band, floor <= y <= floor + band*Delta (default band = 3: the three lowest lattice rows),
// and sort them by x. Start at the smallest x (the back of the column, at the wall) and walk
// to the right; the walk stops at the first gap wider than gap*Delta (default gap = 2) in x
// between consecutive band particles. The front is the last particle reached. A droplet that
// has broken away ahead of the surge, or one that splashed up and landed ahead, is beyond a
// gap and does not count; a particle that flew above the band does not count either. Both
// lengths are multiples of Delta, so the rule needs no retuning when Delta changes and the
// band shrinks to the contact line as Delta -> 0.
//
// Comparison. The front is computed after every step; at every data time T_k (T_k > 0,
// T_k <= t_max_star and within the run) it is interpolated linearly in t between the two
// steps around T_k. The relative error e_k = Z(T_k)/Z_k - 1 gives
//   front_rms_error  = sqrt(mean e_k^2) over all the series' points pooled,
//   front_max_error  = max |e_k|,  front_rms_error_<file stem> per series,
//   front_bias       = mean e_k (> 0: the computed front runs ahead of the data),
//   front_Z_at_T<m>  = Z at each of the `marks` times.
// The data's T = 0 point (Koshizuka & Oka: Z = 1) is the initial condition, not a
// measurement, and is left out.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/checked_file.hpp"
#include "io/input_file.hpp"
#include "io/limits.hpp"
#include "model/case_error.hpp"
#include "probes/probe.hpp"
#include "probes/probe_types.hpp"
#include "probes/probes.hpp"

namespace nappe {

std::vector<std::array<double, 2>> read_reference_xy(const Case& c, const std::string& file, const std::string& what) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : fs::path(c.source_dir) / file;
  if (const std::string why = not_a_regular_file(path.string()); !why.empty())  // not a FIFO, a device, ...
    throw CaseError(fmt::format("{}: {}: reference file '{}' cannot be read (looked in {}: {})", c.source_path, what,
                                file, path.string(), why));
  std::istringstream in(read_input_file(path.string(), "reference file", limits::kMaxTextFileBytes));
  std::vector<std::array<double, 2>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double a, b;
    if (ss >> a >> b) out.push_back({a, b});  // the header row does not parse and is skipped
  }
  if (out.empty())
    throw CaseError(fmt::format("{}: {}: reference file '{}' holds no data rows", c.source_path, what, path.string()));
  return out;
}

namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',' || ch == ';') {
      const auto b = cur.find_first_not_of(" \t"), e = cur.find_last_not_of(" \t");
      if (b != std::string::npos) out.push_back(cur.substr(b, e - b + 1));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return out;
}

struct Series {
  std::string stem;
  std::vector<std::array<double, 2>> data;  // T, Z
  std::vector<double> sim;                  // Z computed at each data T (NaN: not reached / not compared)
};

class Front final : public Probe {
 public:
  Front(const TypedTable& s, const Case& c) : Probe(s) {
    double X0 = INFINITY, X1 = -INFINITY, Y0 = INFINITY;
    for (const auto& w : c.water) {
      double x0, y0, x1, y1;
      w.shape.bounds(x0, y0, x1, y1);
      X0 = std::min(X0, x0);
      X1 = std::max(X1, x1);
      Y0 = std::min(Y0, y0);
    }
    x0_ = s.get("x0", X0);
    floor_ = s.get("floor", Y0);
    a_ = s.get("length", X1 - X0);
    if (!(a_ > 0)) throw CaseError(fmt::format("{}: probe '{}': length a must be positive", c.source_path, s.name));
    tscale_ = std::sqrt(2.0 * c.gravity / a_);
    tmax_star_ = s.get("t_max_star");
    marks_ = s.get_vec("marks");
    mark_z_.assign(marks_.size(), NAN);
    for (const auto& f : split_list(s.get_str("references"))) {
      Series sr;
      sr.stem = std::filesystem::path(f).stem().string();
      sr.data = read_reference_xy(c, f, fmt::format("probe '{}'", s.name));
      sr.sim.assign(sr.data.size(), NAN);
      series_.push_back(std::move(sr));
    }
  }

  std::vector<std::string> columns() const override { return {"x", "T", "Z"}; }
  void sample(const ProbeContext& ctx, std::vector<double>& row) override {
    const double z = front(ctx);
    if (!have_prev_) observe(ctx.t, z);  // t = 0: the start of the interpolation
    row.insert(row.end(), {x0_ + z, ctx.t * tscale_, z / a_});
  }
  void after_step(const ProbeContext& ctx) override { observe(ctx.t, front(ctx)); }

  void finish(const ProbeContext& ctx, Metrics& m) override {
    double s2 = 0, s1 = 0, emax = 0;
    long n = 0;
    for (const auto& sr : series_) {
      double ss = 0;
      long ns = 0;
      for (std::size_t k = 0; k < sr.data.size(); ++k) {
        if (!std::isfinite(sr.sim[k])) continue;
        const double e = sr.sim[k] / sr.data[k][1] - 1.0;
        ss += e * e;
        ++ns;
        s2 += e * e;
        s1 += e;
        ++n;
        emax = std::max(emax, std::abs(e));
      }
      m["front_rms_error_" + sr.stem] = ns ? std::sqrt(ss / ns) : NAN;
    }
    if (!series_.empty()) {
      m["front_rms_error"] = n ? std::sqrt(s2 / n) : NAN;
      m["front_max_error"] = n ? emax : NAN;
      m["front_bias"] = n ? s1 / n : NAN;
      m["front_points"] = double(n);
    }
    for (std::size_t k = 0; k < marks_.size(); ++k) m[fmt::format("front_Z_at_T{:g}", marks_[k])] = mark_z_[k];
    m["front_Z_final"] = front(ctx) / a_;
    m["front_T_final"] = ctx.t * tscale_;
  }

  void write_files(const std::string& dir) const override {
    std::ostringstream out;  // written whole and checked (io/checked_file)
    out << "# surge front against the data at the data's times: T = t sqrt(2g/a), Z = z/a, a = " << a_ << " m\n";
    out << "series,T,Z_data,Z_sim,rel_error\n";
    for (const auto& sr : series_)
      for (std::size_t k = 0; k < sr.data.size(); ++k)
        out << sr.stem << "," << sr.data[k][0] << "," << sr.data[k][1] << ","
            << (std::isfinite(sr.sim[k]) ? fmt::format("{:.6g}", sr.sim[k]) : std::string("nan")) << ","
            << (std::isfinite(sr.sim[k]) ? fmt::format("{:.6g}", sr.sim[k] / sr.data[k][1] - 1.0) : std::string("nan"))
            << "\n";
    write_file((std::filesystem::path(dir) / (name() + "_vs_data.csv")).string(), out.str());
  }

  std::vector<double> save_state() const override {
    std::vector<double> s{have_prev_ ? 1.0 : 0.0, prev_t_, prev_z_};
    s.insert(s.end(), mark_z_.begin(), mark_z_.end());
    for (const auto& sr : series_) s.insert(s.end(), sr.sim.begin(), sr.sim.end());
    return s;
  }
  std::string state_problem(const std::vector<double>& s, double t) const override {
    if (s.size() >= 3 && !recorded_by(s[1], t)) return fmt::format("the last sample at t = {} s", s[1]);
    return "";
  }
  void load_state(const std::vector<double>& s) override {
    if (s.size() < 3) return;
    std::size_t k = 0;
    have_prev_ = s[k++] != 0;
    prev_t_ = s[k++];
    prev_z_ = s[k++];
    for (auto& v : mark_z_)
      if (k < s.size()) v = s[k++];
    for (auto& sr : series_)
      for (auto& v : sr.sim)
        if (k < s.size()) v = s[k++];
  }

 private:
  // Front position z (m from x0) by the band-and-gap rule above; NaN without fluid in the band.
  double front(const ProbeContext& ctx) {
    const double dx = ctx.c.dx, top = floor_ + spec_.get("band") * dx * (1 + 1e-9), gap = spec_.get("gap") * dx;
    xs_.clear();
    for (std::size_t i = 0; i < ctx.ps.size(); ++i)
      if (ctx.ps.kind[i] == Kind::fluid && ctx.ps.y[i] <= top && ctx.ps.y[i] >= floor_ - dx && ctx.ps.x[i] >= x0_ - dx)
        xs_.push_back(ctx.ps.x[i]);
    if (xs_.empty()) return NAN;
    std::sort(xs_.begin(), xs_.end());
    double f = xs_[0];
    for (std::size_t k = 1; k < xs_.size() && xs_[k] - f <= gap; ++k) f = xs_[k];
    return f - x0_;
  }
  // Interpolates Z at every data time and mark crossed between the previous observation and t.
  void observe(double t, double z) {
    if (have_prev_ && t > prev_t_) {
      const auto at = [&](double T) -> double {  // Z at scaled time T if prev_t < t(T) <= t, else NaN
        const double tk = T / tscale_;
        if (!(tk > prev_t_ && tk <= t)) return NAN;
        const double w = (tk - prev_t_) / (t - prev_t_);
        return ((1 - w) * prev_z_ + w * z) / a_;
      };
      for (auto& sr : series_)
        for (std::size_t k = 0; k < sr.data.size(); ++k) {
          const double T = sr.data[k][0];
          if (T <= 0 || T > tmax_star_ * (1 + 1e-12)) continue;
          const double v = at(T);
          if (std::isfinite(v)) sr.sim[k] = v;
        }
      for (std::size_t k = 0; k < marks_.size(); ++k) {
        const double v = at(marks_[k]);
        if (std::isfinite(v)) mark_z_[k] = v;
      }
    }
    have_prev_ = true;
    prev_t_ = t;
    prev_z_ = z;
  }

  double x0_ = 0, floor_ = 0, a_ = 1, tscale_ = 1, tmax_star_ = 9;
  std::vector<double> marks_, mark_z_;
  std::vector<Series> series_;
  std::vector<double> xs_;
  bool have_prev_ = false;
  double prev_t_ = 0, prev_z_ = 0;
};

}  // namespace

namespace {
const ProbeType kType{
    "front",
    "dam-break surge front Z = z/a against T = t sqrt(2g/a): the leading fluid particle of the floor band "
    "reached from the back without a gap; against reference series (front_rms_error, front_max_error)",
    {optional_key("x0", ParamKind::number, "m", "x of the back wall, origin of z (default: left edge of the water)"),
     optional_key("floor", ParamKind::number, "m", "y of the floor surface (default: bottom of the water)"),
     optional_key("length", ParamKind::number, "m", "column width a (default: width of the water)"),
     optional_key("band", ParamKind::number, "-", "floor band height in dx", 3.0),
     optional_key("gap", ParamKind::number, "-", "largest gap in x, in dx, that the front walk crosses", 2.0),
     optional_key("references", ParamKind::string, "-", "comma-separated CSV files (T, Z) beside the case",
                  std::string()),
     optional_key("t_max_star", ParamKind::number, "-", "data points with T above this are not compared", 9.0),
     optional_key("marks", ParamKind::vector, "-", "T values at which Z is reported (metrics front_Z_at_T<T>)",
                  std::vector<double>{})},
    [](const TypedTable& s, const Case& c) -> std::unique_ptr<Probe> { return std::make_unique<Front>(s, c); }};
const Registrar<ProbeType> reg{kType};
}  // namespace

}  // namespace nappe
