#pragma once
// Runs that stop when steady ([steady] in a case file): the window means of the named
// probes.csv columns over two consecutive windows [t - 2W, t - W) and [t - W, t] differ by less
// than the tolerance (relative), for every column; then the run stops at t, t_steady = t. It
// is a probe without columns placed after the case's probes, so it reads their values in the
// row being sampled and its memory goes into restart files with theirs.
#include <string>
#include <vector>

#include "probes/probe.hpp"

namespace nappe {

class SteadyMonitor final : public Probe {
 public:
  // `header`: the probes.csv columns before this probe's turn. Throws CaseError for a metric
  // that is not among them.
  SteadyMonitor(const Case& c, const std::vector<std::string>& header);
  void sample(const ProbeContext& ctx, std::vector<double>& row) override;
  void finish(const ProbeContext& ctx, Metrics& m) override;
  std::vector<double> save_state() const override;
  void load_state(const std::vector<double>& s) override;

  bool reached() const { return t_steady_ >= 0; }
  double t_steady() const { return t_steady_; }

 private:
  // The largest relative change of a window mean at sample `last` (window_mean_change).
  double change_at(std::size_t last) const;

  SteadySpec spec_;
  std::vector<std::size_t> columns_;         // index of each metric in the row
  std::vector<double> t_;                    // sample times
  std::vector<std::vector<double>> values_;  // per sample, the metrics' values
  double t_steady_ = -1, last_change_ = NAN;
};

// The largest relative change, over the metrics, between the window means over
// (t - 2W, t - W] and (t - W, t] with t = t[last] (values[k]: sample k's metrics); NaN before
// t = 2W, where a window holds no sample, or where a mean is not finite.
double window_mean_change(const std::vector<double>& t, const std::vector<std::vector<double>>& values,
                          std::size_t last, double window);

// The first sample time at which the series are steady by `spec` (as SteadyMonitor decides
// while a run goes), NaN if none; last_change (if given): the change there, or at the last
// sample when none is steady. For series recorded whole (the FV side).
double steady_time(const SteadySpec& spec, const std::vector<double>& t, const std::vector<std::vector<double>>& values,
                   double* last_change = nullptr);

// The verdict's metrics, the SPH run's and the FV run's alike: steady (1/0), t_steady (NaN when
// not steady), steady_change (the change then, or at the last sample).
void steady_metrics(double t_steady, double last_change, Metrics& m);

}  // namespace nappe
