#pragma once
// The end of a run: the case's checks evaluated on the metrics, summary.json and case.toml
// written, the terminal table printed.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/case.hpp"
#include "probes/probe.hpp"
#include "run/checkpoint.hpp"
#include "run/run_status.hpp"

namespace nappe {

// What the summary states about one run. (bugprone-exception-escape: the false positive of
// harness/runner.hpp's RunResult, flagged for any struct holding an nlohmann::json.)
// NOLINTNEXTLINE(bugprone-exception-escape)
struct RunOutcome {
  RunStatus status = RunStatus::completed;
  StopCause stop_cause = StopCause::none;
  std::string diagnosis;  // why a run did not complete (empty when it did)
  RunCounters counters;
  Metrics metrics;
  std::size_t n_fluid0 = 0, n_wall = 0;
  int threads = 1;
  double h = 0, cfl = 0, c0 = 0, wall_seconds = 0, cpu_seconds = 0;
  nlohmann::json outcome;                      // the outcome detectors' verdict (stability/)
  nlohmann::json phases;                       // where the time loop's wall time went (run/phase_report.hpp)
  std::map<std::string, double> mass_balance;  // open boundaries: mass in, out, lost, stored, the error (empty without)
  int steady = -1;                             // [steady]: 1 steady, 0 not (-1: no [steady] table)
  double t_steady = 0;                         // when steady
  std::vector<std::string> warnings;  // summary.json "warnings", the table's WARNING lines (run/fluid_loss.hpp)
};

// The case's [[check]] tables on the metrics (the ones that apply to this wall and dx), plus a
// failed "completed" check when the run did not complete; all_pass: every gated check passed.
nlohmann::json evaluate_checks(const Case& c, const RunOutcome& r, bool& all_pass);

// Writes DIR/summary.json and DIR/case.toml.
void write_summary(const Case& c, const std::string& dir, const RunOutcome& r, const nlohmann::json& checks);

// The terminal table: status, metrics, checks.
void print_table(const Case& c, const std::string& dir, const RunOutcome& r, const nlohmann::json& checks);

}  // namespace nappe
