#include "run/run_summary.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "input/case_file.hpp"
#include "integrators/integrator.hpp"
#include "io/checked_file.hpp"
#include "version.hpp"
#include "walls/wall_model.hpp"

namespace nappe {

namespace {

long peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss * 1024L;
}

bool applies(const CheckSpec& ck, const Case& c) {
  if (!ck.only_wall.empty() && std::find(ck.only_wall.begin(), ck.only_wall.end(), c.wall->name) == ck.only_wall.end())
    return false;
  if (ck.max_dx > 0 && c.dx > ck.max_dx * (1 + 1e-9)) return false;
  return !(ck.min_dx > 0 && c.dx < ck.min_dx * (1 - 1e-9));
}

nlohmann::json evaluate_check(const CheckSpec& ck, const Metrics& m) {
  auto it = m.find(ck.metric);
  const double v = it == m.end() ? NAN : it->second;
  bool pass = std::isfinite(v);
  nlohmann::json j;
  j["name"] = ck.metric;
  j["value"] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  j["unit"] = ck.unit;
  j["label"] = ck.label;
  j["profile"] = kCheckProfileNames[int(ck.profile)];
  if (ck.has_min) pass = pass && v >= ck.min;
  if (ck.has_max) pass = pass && v <= ck.max;
  if (ck.has_reference) {
    j["reference"] = ck.reference;
    if (ck.tolerance > 0) {
      pass = pass && std::abs(v - ck.reference) <= ck.tolerance;
      j["tolerance"] = ck.tolerance;
    }
    if (ck.rel_tolerance > 0) {
      pass = pass && std::abs(v / ck.reference - 1.0) <= ck.rel_tolerance;
      j["tolerance"] = fmt::format("{} relative", ck.rel_tolerance);
    }
  } else {
    j["reference"] = nullptr;
    j["tolerance"] = ck.has_min && ck.has_max ? fmt::format("[{}, {}]", ck.min, ck.max)
                     : ck.has_min             ? fmt::format(">= {}", ck.min)
                                              : fmt::format("<= {}", ck.max);
  }
  if (ck.has_min) j["min"] = ck.min;
  if (ck.has_max) j["max"] = ck.max;
  j["pass"] = pass;
  j["gated"] = ck.gate;
  return j;
}

}  // namespace

nlohmann::json evaluate_checks(const Case& c, const RunOutcome& r, bool& all_pass) {
  nlohmann::json out = nlohmann::json::array();
  all_pass = true;
  for (const auto& ck : c.checks) {
    if (!applies(ck, c)) continue;
    out.push_back(evaluate_check(ck, r.metrics));
    if (ck.gate) all_pass = all_pass && out.back()["pass"].get<bool>();
  }
  if (r.status != RunStatus::completed) {
    all_pass = false;
    out.push_back({{"name", "completed"},
                   {"value", r.counters.t},
                   {"reference", c.t_end},
                   {"tolerance", "run reaches t_end"},
                   {"unit", "s"},
                   {"label", r.diagnosis},
                   {"pass", false}});
  }
  return out;
}

void write_summary(const Case& c, const std::string& dir, const RunOutcome& r, const nlohmann::json& checks) {
  const RunCounters& k = r.counters;
  const double updates = double(k.evaluations) * double(r.n_fluid0);
  nlohmann::json j;
  j["case"] = c.name;
  j["version"] = kVersion;
  j["commit"] = kGitCommit;
  j["status"] = name_of(r.status);
  if (r.status == RunStatus::interrupted) j["stop_cause"] = name_of(r.stop_cause);
  if (!r.diagnosis.empty()) j["diagnosis"] = r.diagnosis;
  j["dx"] = c.dx;
  j["h"] = r.h;
  j["t_end"] = c.t_end;
  j["threads"] = r.threads;
  j["particles"] = {{"fluid", r.n_fluid0}, {"wall", r.n_wall}};
  j["scheme"] = {{"kernel", name_of(c.kernel)},      {"wall", c.wall->name}, {"density", name_of(c.density)},
                 {"integrator", c.integrator->name}, {"cfl", r.cfl},         {"c0", r.c0}};
  // The pieces' own words (from their declarations), for the report's labels.
  j["scheme_labels"] = {{"wall", c.wall->doc}, {"density", doc_of(c.density)}, {"integrator", c.integrator->doc}};
  // Every family's members, its default first (the report's order and defaults).
  const auto strings = [](const auto& names) { return std::vector<std::string>(std::begin(names), std::end(names)); };
  j["scheme_families"] = {{"wall", strings(wall_models().names())},
                          {"density", strings(kDensityNames)},
                          {"integrator", strings(integrators().names())},
                          {"kernel", strings(kKernelNames)}};
  j["steps"] = k.step;
  j["dt_min"] = std::isfinite(k.dt_min) ? k.dt_min : 0.0;
  j["dt_max"] = k.dt_max;
  j["rhs_evaluations"] = k.evaluations;
  j["neighbour_list_builds"] = k.list_builds;
  j["steps_redone"] = k.steps_redone;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;
  j["pair_interactions"] = k.pairs;
  j["particle_updates"] = updates;
  j["updates_per_cpu_second"] = r.cpu_seconds > 0 ? updates / r.cpu_seconds : 0.0;
  j["peak_rss_bytes"] = peak_rss_bytes();
  if (!r.phases.is_null()) j["phases"] = r.phases;
  j["metrics"] = nlohmann::json::object();
  for (const auto& [key, v] : r.metrics)
    j["metrics"][key] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  j["checks"] = checks;
  j["outcome"] = r.outcome;
  j["warnings"] = r.warnings;  // most of the fluid left the domain, or was taken out (run/fluid_loss.hpp)
  if (!r.mass_balance.empty()) j["mass_balance"] = r.mass_balance;
  if (r.steady >= 0) {
    j["steady"] = r.steady == 1;
    j["t_steady"] = r.steady == 1 ? nlohmann::json(r.t_steady) : nlohmann::json(nullptr);
  }
  const std::filesystem::path d(dir);
  write_file((d / "summary.json").string(), j.dump(2) + "\n");
  write_file((d / "case.toml").string(), resolved_toml(c));
}

void print_table(const Case& c, const std::string& dir, const RunOutcome& r, const nlohmann::json& checks) {
  std::printf("%s: %s at t = %.6g s after %ld steps, %.1f s wall (%d threads), %zu fluid + %zu wall particles\n",
              c.name.c_str(), std::string(name_of(r.status)).c_str(), r.counters.t, long(r.counters.step),
              r.wall_seconds, r.threads, r.n_fluid0, r.n_wall);
  if (!r.diagnosis.empty()) std::printf("  diagnosis: %s\n", r.diagnosis.c_str());
  for (const auto& w : r.warnings) std::printf("  WARNING: %s\n", w.c_str());
  for (const auto& [k, v] : r.metrics) std::printf("  %-28s %.6g\n", k.c_str(), v);
  for (const auto& ck : checks)
    std::printf(
        "  check %-22s %s  value %s  %s\n", ck["name"].get<std::string>().c_str(),
        ck["pass"].get<bool>() ? "PASS" : (ck.value("gated", true) ? "FAIL" : "MISS (known, not gated)"),
        ck["value"].dump().c_str(),
        ck["tolerance"].is_string() ? ck["tolerance"].get<std::string>().c_str() : ck["tolerance"].dump().c_str());
  std::printf("  wrote %s\n", dir.c_str());
  std::fflush(stdout);
  if (r.status == RunStatus::blew_up)
    std::fprintf(stderr, "nappe: error: %s: the run blew up: %s\n", c.source_path.c_str(), r.diagnosis.c_str());
  for (const auto& w : r.warnings) std::fprintf(stderr, "nappe: warning: %s: %s\n", c.source_path.c_str(), w.c_str());
}

}  // namespace nappe
