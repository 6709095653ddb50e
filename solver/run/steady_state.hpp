#pragma once
// Runs that stop when steady ([steady] in a case file; docs/open_boundaries.md section 7). At
// each sample time t >= max(2 W, min_time), over the two windows (t - 2W, t - W] and (t - W, t],
// the flow is steady when, for every metric (a probes.csv column),
//   1. its window means differ by less than `tolerance` (relative): no drift;
//   2. its eight quarter-window means span less than `fluctuation` of its mean: no sloshing
//      or swing that two window means could straddle by chance;
// and, with open boundaries,
//   3. the fluid stored in the domain changes (least-squares slope over both windows) by less
//      than `storage` of the throughput: no pool still filling or draining.
// A metric that has not changed since the first sample carries no evidence: no verdict. The
// monitor is a probe without columns placed after the case's probes, so it reads their values
// in the row being sampled and its memory goes into restart files with theirs.
#include <cmath>
#include <string>
#include <vector>

#include "probes/probe.hpp"

namespace nappe {

// The series the rule reads: per sample its time, the metrics' values and, with open
// boundaries, the fluid stored in the domain and the cumulative inflow and outflow (one unit
// for the three: kg/m on the SPH side, m^2 on the FV side; empty without open boundaries).
struct SteadySeries {
  std::vector<double> t;
  std::vector<std::vector<double>> values;
  std::vector<double> stored, in, out;
  bool open() const { return !stored.empty(); }
};

// The rule's readings at one sample (NaN where they cannot be read yet, see steady_reading).
struct SteadyReading {
  double change = NAN;        // rule 1: the largest relative change of a metric's window mean
  double fluctuation = NAN;   // rule 2: the largest span of a metric's quarter-window means / |mean|
  double storage_rate = NAN;  // rule 3: (dM/dt) / throughput, signed; NaN without open boundaries
};

// The readings at sample `last` with windows of length `window`: NaN before t = 2W, where a
// quarter window holds no sample, where a value is not finite, where a metric has been
// constant since the first sample (change and fluctuation), and where nothing flows through
// (storage_rate).
SteadyReading steady_reading(const SteadySeries& s, std::size_t last, double window);

// Whether `r`, read at time t, is steady by `spec` (rule 3 only where the series is open).
bool is_steady(const SteadySpec& spec, const SteadyReading& r, double t, bool open);

// The first sample time at which the series is steady by `spec`, NaN if none; last (if given):
// the readings there, or at the last sample when none is. For series recorded whole (the FV side).
double steady_time(const SteadySpec& spec, const SteadySeries& s, SteadyReading* last = nullptr);

// The verdict's metrics, the SPH run's and the FV run's alike: steady (1/0), t_steady (NaN when
// not steady), and the readings then (or at the last sample): steady_change,
// steady_fluctuation, storage_rate.
void steady_metrics(double t_steady, const SteadyReading& r, Metrics& m);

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
  SteadySpec spec_;
  bool open_;                         // the case has open boundaries: rule 3 applies
  std::vector<std::size_t> columns_;  // index of each metric in the row
  SteadySeries series_;
  double t_steady_ = -1;
  SteadyReading last_;
};

}  // namespace nappe
