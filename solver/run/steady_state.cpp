#include "run/steady_state.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "model/case_error.hpp"

namespace nappe {

SteadyMonitor::SteadyMonitor(const Case& c, const std::vector<std::string>& header)
    : Probe(TypedTable{"steady", "steady", {}, {}}), spec_(c.steady) {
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
  t_.push_back(ctx.t);
  std::vector<double> v;
  for (std::size_t k : columns_) v.push_back(row[k]);
  values_.push_back(std::move(v));
  last_change_ = change_at(t_.size() - 1);
  if (ctx.t >= spec_.min_time && last_change_ < spec_.tolerance) t_steady_ = ctx.t;
}

double SteadyMonitor::change_at(std::size_t last) const { return window_mean_change(t_, values_, last, spec_.window); }

double window_mean_change(const std::vector<double>& t, const std::vector<std::vector<double>>& values,
                          std::size_t last, double window) {
  const double tl = t[last], W = window, eps = 1e-9 * std::max(1.0, tl);
  if (tl < 2 * W - eps) return NAN;
  double worst = 0;
  for (std::size_t m = 0; m < values[last].size(); ++m) {
    double sa = 0, sb = 0;
    int na = 0, nb = 0;
    for (std::size_t k = 0; k <= last; ++k) {
      if (t[k] > tl - W + eps) {
        sb += values[k][m];
        ++nb;
      } else if (t[k] > tl - 2 * W + eps) {
        sa += values[k][m];
        ++na;
      }
    }
    if (!na || !nb) return NAN;
    const double a = sa / na, b = sb / nb, scale = std::max(std::abs(a), std::abs(b));
    const double change = scale > 0 ? std::abs(b - a) / scale : 0.0;
    if (!std::isfinite(change)) return NAN;
    worst = std::max(worst, change);
  }
  return worst;
}

double steady_time(const SteadySpec& spec, const std::vector<double>& t, const std::vector<std::vector<double>>& values,
                   double* last_change) {
  double change = NAN;
  for (std::size_t k = 0; k < t.size(); ++k) {
    change = window_mean_change(t, values, k, spec.window);
    if (t[k] >= spec.min_time && change < spec.tolerance) {
      if (last_change) *last_change = change;
      return t[k];
    }
  }
  if (last_change) *last_change = change;
  return NAN;
}

void SteadyMonitor::finish(const ProbeContext&, Metrics& m) {
  if (spec_.metrics.empty()) return;
  steady_metrics(reached() ? t_steady_ : NAN, last_change_, m);
}

void steady_metrics(double t_steady, double last_change, Metrics& m) {
  m["steady"] = std::isfinite(t_steady) ? 1.0 : 0.0;
  m["t_steady"] = t_steady;
  m["steady_change"] = last_change;  // the last relative change of a window mean
}

// Layout: t_steady, last change, then per sample its time and the metrics' values.
std::vector<double> SteadyMonitor::save_state() const {
  std::vector<double> s{t_steady_, last_change_};
  for (std::size_t k = 0; k < t_.size(); ++k) {
    s.push_back(t_[k]);
    s.insert(s.end(), values_[k].begin(), values_[k].end());
  }
  return s;
}

void SteadyMonitor::load_state(const std::vector<double>& s) {
  t_.clear();
  values_.clear();
  if (s.size() < 2) return;
  t_steady_ = s[0];
  last_change_ = s[1];
  const std::size_t w = 1 + columns_.size();
  for (std::size_t k = 2; k + w <= s.size(); k += w) {
    t_.push_back(s[k]);
    values_.emplace_back(s.begin() + static_cast<std::ptrdiff_t>(k + 1),
                         s.begin() + static_cast<std::ptrdiff_t>(k + w));
  }
}

}  // namespace nappe
