// Critical CFL by bisection (see critical_cfl.hpp).
#include "harness/critical_cfl.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "input/case_file.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStepFactor = 20;  // step budget of a trial over the steps its CFL number asks for

double metric(const nlohmann::json& summary, const char* name) {
  if (!summary.is_object() || !summary.contains("metrics")) return kNaN;
  const auto& m = summary["metrics"];
  return m.contains(name) && m[name].is_number() ? m[name].get<double>() : kNaN;
}

// Kinetic-energy growth from probes.csv: max KE over the second half of the sampled times over
// the max over the first half (floored at 1e-6 of the initial mechanical energy, so that a
// start at rest does not divide by zero); also the largest density deviation column.
void energy_from_probes(const fs::path& csv, double& ratio, double& max_dev) {
  ratio = 0;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return;
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) head.push_back(c);
  }
  const auto col = [&](const std::string& n) { return int(std::find(head.begin(), head.end(), n) - head.begin()); };
  const int it = col("t"), ik = col("kinetic_energy"), ip = col("potential_energy"), id = col("max_density_deviation");
  if (it >= int(head.size()) || ik >= int(head.size())) return;
  std::vector<double> t, ke;
  double e0 = kNaN;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::strtod(c.c_str(), nullptr));
    if (int(v.size()) != int(head.size())) continue;
    t.push_back(v[it]);
    ke.push_back(v[ik]);
    if (std::isnan(e0)) e0 = v[ik] + (ip < int(head.size()) ? v[ip] : 0.0);
    if (id < int(head.size())) max_dev = std::max(max_dev, v[id]);
  }
  if (t.size() < 2) return;
  const double half = 0.5 * (t.front() + t.back());
  double early = 0, late = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= half) early = std::max(early, ke[k]);
    else late = std::max(late, ke[k]);
  }
  const double floor = std::max(1e-6 * std::abs(e0), 1e-300);
  ratio = late / std::max(early, floor);
}

}  // namespace

Outcome classify(const RunResult& r, const CriticalCflSpec& spec) {
  Outcome o;
  if (r.timed_out || r.stalled) {  // the time step collapsed or the run crawled: a failure of the method
    o.outcome = "stalled";
    o.reasons = {"stalled", r.message};
    return o;
  }
  if (r.exit_code == 1 || r.exit_code > 128) {  // internal error or a crash while the state ran away
    o.outcome = "crashed";
    o.reasons = {"crashed", r.message.empty() ? fmt::format("exit code {}", r.exit_code) : r.message};
    return o;
  }
  if (!r.run_status || r.run_status == RunStatus::interrupted || !r.summary.is_object()) {
    o.outcome = r.status == "pending" ? "pending" : "error";  // bad input: not a stability result
    o.reasons.push_back(r.message.empty() ? "no summary.json" : r.message);
    return o;
  }
  const bool by_outcome = spec.criteria == "outcome";
  const std::string verdict = r.summary.contains("outcome") ? r.summary["outcome"].value("verdict", "") : "";
  if (by_outcome && !verdict.empty() && verdict != "stable") o.reasons.push_back(verdict);
  if (!by_outcome && r.run_status == RunStatus::blew_up) o.reasons.push_back("blew_up");
  if (!by_outcome && metric(r.summary, "lost") > 0) o.reasons.push_back("lost");
  if (!by_outcome && metric(r.summary, "penetrated") > 0) o.reasons.push_back("penetrated");
  o.density_deviation = std::max(0.0, metric(r.summary, "max_density_deviation"));
  if (std::isnan(o.density_deviation)) o.density_deviation = 0;
  energy_from_probes(fs::path(r.folder) / "probes.csv", o.energy_ratio, o.density_deviation);
  if (o.density_deviation > spec.max_density_deviation) o.reasons.push_back("density");
  if (!by_outcome && o.energy_ratio > spec.energy_growth) o.reasons.push_back("energy");
  o.outcome = o.reasons.empty() ? "stable" : o.reasons.front();
  return o;
}

namespace {

// The bisection of one variant: the bracket so far, and whether it is done.
struct Bracket {
  double lo = kNaN, hi = kNaN;  // largest stable, smallest failing
  bool done = false;
};

// A trial of a variant at a CFL number.
RunRequest trial_request(const StudySpec& spec, const Variant& variant, double cfl) {
  RunRequest q;
  q.case_path = spec.case_path;
  q.overrides = variant.overrides;
  q.overrides.push_back(fmt::format("scheme.cfl={:.17g}", cfl));
  q.label = fmt::format("{}{}cfl={:.4g}", variant.label, variant.label.empty() ? "" : ", ", cfl);
  // Step budget: kStepFactor x the steps the CFL condition alone asks for (t_end c0 / (cfl h));
  // a run that needs more has a collapsed time step (the velocity-limited dt of a run-away state).
  try {
    const Case c = load_case(q.case_path, q.overrides);
    q.step_budget = long(kStepFactor * c.t_end * c.effective_c0() / (c.effective_cfl() * c.h())) + 1000;
  } catch (const std::exception&) {
    q.step_budget = 0;  // the runner reports the bad input
  }
  return q;
}

// A trial's outcome taken into its variant's bracket: one that could not run (or a dry run)
// ends the bisection, with a note; a failing trial below the smallest failing CFL so far takes
// its place (and gives the failure mode); a stable one above the largest stable CFL, its place.
void take_trial(CflTrial t, Bracket& b, CriticalCflResult& r) {
  const double c = t.cfl;
  if (t.outcome.outcome == "error" || t.outcome.outcome == "pending") {
    b.done = true;
    if (r.note.empty())
      r.note = t.outcome.outcome == "pending" ? "dry run" : "a trial run failed to run: " + t.outcome.reasons.front();
  } else if (t.outcome.failed()) {
    if (std::isnan(b.hi) || c < b.hi) {
      b.hi = c;
      r.failure_mode = t.outcome.outcome;
    }
  } else if (std::isnan(b.lo) || c > b.lo) {
    b.lo = c;
  }
  r.trials.push_back(std::move(t));
}

// After a round: done when even `low` failed, or `high` held, or the bracket is as narrow as
// the tolerance, or the variant has had max_runs trials.
void close_if_done(const CriticalCflSpec& cc, Bracket& b, CriticalCflResult& r) {
  if (std::isnan(b.lo)) {
    b.done = true;
    r.note = fmt::format("fails already at the lowest CFL tried ({:g})", cc.low);
  } else if (std::isnan(b.hi)) {
    b.done = true;
    r.note = fmt::format("stable over the whole bracket (up to {:g})", cc.high);
  } else if (b.hi - b.lo <= cc.tolerance * (1 + 1e-9)) b.done = true;
  else if (int(r.trials.size()) >= cc.max_runs) {
    b.done = true;
    r.note = fmt::format("stopped after {} runs", cc.max_runs);
  }
}

}  // namespace

std::vector<CriticalCflResult> critical_cfl(const StudySpec& spec, const std::vector<Variant>& variants,
                                            const RunnerOptions& opt) {
  const CriticalCflSpec& cc = spec.critical;
  std::vector<CriticalCflResult> res(variants.size());
  std::vector<Bracket> st(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) res[v].variant = variants[v];
  for (int round = 0;; ++round) {
    // The round's trials: low and high in the first round, the midpoint of each open bracket after.
    std::vector<RunRequest> batch;
    std::vector<std::pair<std::size_t, double>> who;  // variant, CFL
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (st[v].done) continue;
      std::vector<double> cfls;
      if (round == 0) cfls = {cc.low, cc.high};
      else cfls = {0.5 * (st[v].lo + st[v].hi)};
      for (double c : cfls) {
        batch.push_back(trial_request(spec, variants[v], c));
        who.emplace_back(v, c);
      }
    }
    if (batch.empty()) break;
    const std::vector<RunResult> runs = run_all(batch, opt);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto [v, c] = who[k];
      take_trial(CflTrial{c, runs[k], classify(runs[k], cc)}, st[v], res[v]);
    }
    for (std::size_t v = 0; v < variants.size(); ++v)
      if (!st[v].done) close_if_done(cc, st[v], res[v]);
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    res[v].critical = st[v].lo;
    res[v].failing = st[v].hi;
  }
  return res;
}

}  // namespace nappe::harness
