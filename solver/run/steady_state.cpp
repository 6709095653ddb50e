#include "run/steady_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "model/case_error.hpp"

namespace nappe {

namespace {

constexpr int kQuarters = 8;  // quarter windows over the two windows (rule 2)

// The least-squares slope of y against t over the samples first..last.
double least_squares_slope(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                           std::size_t last) {
  const double n = double(last - first + 1);
  double st = 0, sy = 0;
  for (std::size_t k = first; k <= last; ++k) st += t[k], sy += y[k];
  const double tm = st / n, ym = sy / n;
  double stt = 0, sty = 0;
  for (std::size_t k = first; k <= last; ++k) stt += (t[k] - tm) * (t[k] - tm), sty += (t[k] - tm) * (y[k] - ym);
  return stt > 0 ? sty / stt : NAN;
}

bool constant_since_start(const SteadySeries& s, std::size_t m, std::size_t last) {
  for (std::size_t k = 1; k <= last; ++k)
    if (s.values[k][m] != s.values[0][m]) return false;
  return true;
}

// Rules 1 and 2 for metric m over the samples first..last of the two windows that end at
// t[last]: the relative change of its window means and the span of its quarter-window means
// over its mean; false where they cannot be read.
bool read_metric(const SteadySeries& s, std::size_t m, std::size_t first, std::size_t last, double W, double& change,
                 double& span) {
  const double tl = s.t[last];
  std::array<double, kQuarters> sum{};
  std::array<int, kQuarters> count{};
  for (std::size_t k = first; k <= last; ++k) {
    const double offset = s.t[k] - (tl - 2 * W);  // in (0, 2W]
    const int q = std::clamp(int(std::ceil(offset / (W / 4) - 1e-9)) - 1, 0, kQuarters - 1);
    sum[q] += s.values[k][m];
    ++count[q];
  }
  double sa = 0, sb = 0, lo = INFINITY, hi = -INFINITY;
  int na = 0, nb = 0;
  for (int q = 0; q < kQuarters; ++q) {
    if (!count[q]) return false;
    (q < kQuarters / 2 ? sa : sb) += sum[q];
    (q < kQuarters / 2 ? na : nb) += count[q];
    lo = std::min(lo, sum[q] / count[q]);
    hi = std::max(hi, sum[q] / count[q]);
  }
  const double a = sa / na, b = sb / nb, scale = std::max(std::abs(a), std::abs(b));
  change = scale > 0 ? std::abs(b - a) / scale : 0.0;
  span = hi > lo ? (hi - lo) / (std::abs(sa + sb) / (na + nb)) : 0.0;
  return std::isfinite(change) && std::isfinite(span) && !constant_since_start(s, m, last);
}

}  // namespace

SteadyReading steady_reading(const SteadySeries& s, std::size_t last, double window) {
  SteadyReading r;
  const double tl = s.t[last], W = window, eps = 1e-9 * std::max(1.0, tl);
  if (tl < 2 * W - eps) return r;
  std::size_t first = last;
  while (first > 0 && s.t[first - 1] > tl - 2 * W + eps) --first;
  if (s.open() && last > first) {
    const double dt = s.t[last] - s.t[first];
    const double through = std::max(s.in[last] - s.in[first], s.out[last] - s.out[first]) / dt;
    if (through > 0) r.storage_rate = least_squares_slope(s.t, s.stored, first, last) / through;
  }
  r.change = r.fluctuation = 0;
  for (std::size_t m = 0; m < s.values[last].size(); ++m) {
    double change = NAN, span = NAN;
    if (!read_metric(s, m, first, last, W, change, span)) {
      r.change = r.fluctuation = NAN;
      break;
    }
    r.change = std::max(r.change, change);
    r.fluctuation = std::max(r.fluctuation, span);
  }
  return r;
}

bool is_steady(const SteadySpec& spec, const SteadyReading& r, double t, bool open) {
  const bool stored_settled = !open || std::abs(r.storage_rate) < spec.storage;  // false for NaN
  return t >= spec.min_time && r.change < spec.tolerance && r.fluctuation < spec.fluctuation && stored_settled;
}

double steady_time(const SteadySpec& spec, const SteadySeries& s, SteadyReading* last) {
  SteadyReading r;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    r = steady_reading(s, k, spec.window);
    if (is_steady(spec, r, s.t[k], s.open())) {
      if (last) *last = r;
      return s.t[k];
    }
  }
  if (last) *last = r;
  return NAN;
}

void steady_metrics(double t_steady, const SteadyReading& r, Metrics& m) {
  m["steady"] = std::isfinite(t_steady) ? 1.0 : 0.0;
  m["t_steady"] = t_steady;
  m["steady_change"] = r.change;
  m["steady_fluctuation"] = r.fluctuation;
  m["storage_rate"] = r.storage_rate;
}

SteadyMonitor::SteadyMonitor(const Case& c, const std::vector<std::string>& header)
    : Probe(TypedTable{"steady", "steady", {}, {}}), spec_(c.steady), open_(!c.boundaries.empty()) {
  for (const auto& m : spec_.metrics) {
    const auto it = std::find(header.begin(), header.end(), m);
    if (it == header.end()) {
      std::string all;
      for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
      throw CaseError(
          fmt::format("{}: key 'steady.metrics': \"{}\" is not a probes.csv column of this case; the "
                      "columns: {}",
                      c.source_path, m, all));
    }
    columns_.push_back(static_cast<std::size_t>(it - header.begin()));
  }
}

void SteadyMonitor::sample(const ProbeContext& ctx, std::vector<double>& row) {
  if (spec_.metrics.empty() || reached()) return;
  series_.t.push_back(ctx.t);
  std::vector<double> v;
  for (std::size_t k : columns_) v.push_back(row[k]);
  series_.values.push_back(std::move(v));
  if (open_) {
    const MassLedger f = ctx.flows ? *ctx.flows : MassLedger{};
    series_.stored.push_back(f.mass_in - f.mass_out - f.mass_lost);  // the fluid's mass, less its initial
    series_.in.push_back(f.mass_in);
    series_.out.push_back(f.mass_out);
  }
  last_ = steady_reading(series_, series_.t.size() - 1, spec_.window);
  if (is_steady(spec_, last_, ctx.t, open_)) t_steady_ = ctx.t;
}

void SteadyMonitor::finish(const ProbeContext&, Metrics& m) {
  if (spec_.metrics.empty()) return;
  steady_metrics(reached() ? t_steady_ : NAN, last_, m);
}

// Layout: t_steady, the last readings (change, fluctuation, storage rate), then per sample its
// time, the metrics' values and, with open boundaries, stored, in and out.
std::vector<double> SteadyMonitor::save_state() const {
  std::vector<double> s{t_steady_, last_.change, last_.fluctuation, last_.storage_rate};
  for (std::size_t k = 0; k < series_.t.size(); ++k) {
    s.push_back(series_.t[k]);
    s.insert(s.end(), series_.values[k].begin(), series_.values[k].end());
    if (open_) s.insert(s.end(), {series_.stored[k], series_.in[k], series_.out[k]});
  }
  return s;
}

void SteadyMonitor::load_state(const std::vector<double>& s) {
  series_ = {};
  if (s.size() < 4) return;
  t_steady_ = s[0];
  last_ = {s[1], s[2], s[3]};
  const std::size_t n = columns_.size(), w = 1 + n + (open_ ? 3 : 0);
  for (std::size_t k = 4; k + w <= s.size(); k += w) {
    const auto at = s.begin() + static_cast<std::ptrdiff_t>(k);
    series_.t.push_back(s[k]);
    series_.values.emplace_back(at + 1, at + static_cast<std::ptrdiff_t>(1 + n));
    if (open_) {
      series_.stored.push_back(s[k + 1 + n]);
      series_.in.push_back(s[k + 2 + n]);
      series_.out.push_back(s[k + 3 + n]);
    }
  }
}

}  // namespace nappe
