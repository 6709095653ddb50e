// run_study: expand the study into variants, run them (harness/runner), write the tables.
#include "harness/study.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "input/case_file.hpp"
#include "io/checked_file.hpp"
#include "version.hpp"

namespace nappe::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void write_json(const fs::path& p, const json& j) {
  write_file(p.string(), j.dump(2) + "\n");  // through a temporary file, checked
}

json header(const StudySpec& s, const StudyOptions& opt, int threads) {
  json axes = json::array();
  for (const auto& a : s.axes) {
    json vals = json::array();
    for (std::size_t k = 0; k < a.values.size(); ++k)
      vals.push_back(std::isfinite(a.numbers[k]) ? json(a.numbers[k]) : json(a.shown[k]));
    axes.push_back({{"parameter", a.parameter}, {"key", a.key}, {"values", vals}, {"labels", a.labels}});
  }
  json fixed = json::object();  // TOML literals back to numbers and plain strings
  for (const auto& [k, v] : s.fixed) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (!v.empty() && end && *end == '\0') fixed[k] = d;
    else if (v.size() >= 2 && v.front() == '"') fixed[k] = v.substr(1, v.size() - 2);
    else fixed[k] = v;
  }
  return {{"study", s.name},
          {"description", s.description},
          {"file", fs::absolute(s.file).string()},
          {"case_file", s.case_path},
          {"mode", s.mode},
          {"axes", axes},
          {"fixed", fixed},
          {"metrics", s.metrics},
          {"error",
           {{"metric", s.error_metric.empty() ? json(nullptr) : json(s.error_metric)},
            {"reference", s.error_reference},
            {"label", s.error_label},
            {"target", std::isfinite(s.error_target) ? json(s.error_target) : json(nullptr)}}},
          {"convergence_metrics", s.convergence_metrics.empty() ? s.metrics : s.convergence_metrics},
          {"nappe", {{"version", kVersion}, {"commit", kGitCommit}}},
          {"jobs", opt.jobs},
          {"threads_per_run", threads},
          {"executor", opt.executor},
          {"pool", fs::absolute(opt.pool).string()}};
}

std::string num(const json& v, const char* spec, double scale = 1) {
  return v.is_number() ? fmt::format(fmt::runtime(spec), scale * v.get<double>()) : std::string("-");
}

void print_convergence(const json& conv) {
  for (const auto& [m, list] : conv["metrics"].items())
    for (const auto& e : list) {
      const std::string group = e["group"].get<std::string>().empty() ? "" : " [" + e["group"].get<std::string>() + "]";
      if (e["gci"].is_null()) {
        std::printf("  GCI of %s%s: %s\n", m.c_str(), group.c_str(), e.value("note", "").c_str());
        continue;
      }
      const json& g = e["gci"];
      std::printf("  GCI of %s%s: %s, p = %s, phi_ext = %s, GCI_fine = %s %%, GCI_23/(r^p GCI_12) = %s\n", m.c_str(),
                  group.c_str(), g["type"].get<std::string>().c_str(), num(g["p"], "{:.3g}").c_str(),
                  num(g["phi_ext"], "{:.6g}").c_str(), num(g["gci_fine"], "{:.3g}", 100).c_str(),
                  num(g["asymptotic_ratio"], "{:.3g}").c_str());
    }
}

// Every variant must make a valid case before anything runs: a typo in a study file is an
// error of the study, not a column of failed runs.
void validate(const StudySpec& spec, const std::vector<Variant>& variants) {
  for (const auto& v : variants) {
    std::vector<std::string> o = v.overrides;
    if (spec.mode == "critical_cfl") o.push_back(fmt::format("scheme.cfl={:.17g}", spec.critical.low));
    try {
      load_case(spec.case_path, o);
    } catch (const std::exception& e) {
      throw StudyError(fmt::format("{}: variant '{}': {}", spec.file, v.label, e.what()));
    }
  }
}

json critical_entry(const CriticalCflResult& r) {
  json trials = json::array();
  for (const auto& t : r.trials) trials.push_back({{"cfl", t.cfl}, {"outcome", t.outcome.outcome}});
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"label", r.variant.label},
          {"critical_cfl", num(r.critical)},
          {"failing_cfl", num(r.failing)},
          {"failure_mode", r.failure_mode.empty() ? json(nullptr) : json(r.failure_mode)},
          {"note", r.note},
          {"trials", trials}};
}

// A row of a run that gave no result: neither completed nor blew up (nor is it pending in a dry
// run, or a critical-CFL trial that crashed or stalled: those are results of the bisection).
bool failed_to_run(const json& r) {
  const std::string st = r["status"];
  const std::string outcome = r.value("outcome", "");
  return st != "completed" && st != "blew_up" && st != "pending" && outcome != "crashed" && outcome != "stalled";
}

}  // namespace

json begin_study(const StudySpec& spec, StudyOptions& opt, int threads) {
  if (opt.out.empty()) opt.out = "runs/studies/" + spec.name;
  if (opt.pool.empty()) opt.pool = (fs::path(opt.out) / "runs").string();
  opt.jobs = std::max(1, opt.jobs);
  json study = header(spec, opt, threads);
  try {
    study["case"] = load_case(spec.case_path).name;
  } catch (const std::exception& e) {
    throw StudyError(fmt::format("{}: case '{}': {}", spec.file, spec.case_arg, e.what()));
  }
  validate(spec, expand(spec));
  for (const auto& a : opt.adopt) {  // a folder of run folders: a typo is an error, not "nothing adopted"
    std::error_code ec;
    if (!fs::is_directory(a, ec))
      throw StudyError(
          fmt::format("{}: --adopt '{}': {}", spec.file, a,
                      fs::exists(a, ec) ? "not a folder (a folder of run folders is expected)" : "no such folder"));
  }
  if (!opt.dry_run || opt.executor == "local") {  // a local dry run has always made the folders
    for (const std::string& dir : {opt.out, opt.pool}) {
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec)
        throw WriteError(fmt::format("{}: study folder '{}' cannot be made: {}", spec.file, dir, ec.message()),
                         ec.value());
    }
  }
  return study;
}

int run_study(const StudySpec& spec, const StudyOptions& in) {
  StudyOptions opt = in;
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, available_cores() / std::max(1, opt.jobs));
  json study = begin_study(spec, opt, threads);
  RunnerOptions ro{opt.pool, opt.jobs, threads, opt.force, opt.dry_run, opt.quiet, opt.adopt};
  const auto t0 = std::chrono::steady_clock::now();

  json rows = json::array();
  if (spec.mode == "critical_cfl") {
    const std::vector<Variant> variants = expand(spec);
    RunnerOptions cro = ro;
    cro.timeout_s = spec.critical.max_seconds;
    const auto results = critical_cfl(spec, variants, cro);
    json per_variant = json::array();
    for (const auto& r : results) {
      for (const auto& t : r.trials) {
        json row = run_row(spec, r.variant, t.run, opt.out);
        row["cfl"] = t.cfl;
        row["inputs"]["cfl"] = t.cfl;
        row["outcome"] = t.outcome.outcome;
        row["reasons"] = t.outcome.reasons;
        row["energy_ratio"] = t.outcome.energy_ratio;
        row["density_deviation"] = t.outcome.density_deviation;
        rows.push_back(row);
      }
      per_variant.push_back(critical_entry(r));
    }
    study["critical_cfl"] = {{"low", spec.critical.low},
                             {"high", spec.critical.high},
                             {"tolerance", spec.critical.tolerance},
                             {"max_density_deviation", spec.critical.max_density_deviation},
                             {"energy_growth", spec.critical.energy_growth},
                             {"max_seconds", spec.critical.max_seconds},
                             {"criteria", spec.critical.criteria},
                             {"variants", per_variant}};
    write_json(fs::path(opt.out) / "critical_cfl.json", study["critical_cfl"]);
  } else {
    const std::vector<Variant> variants = expand(spec);
    std::vector<RunRequest> reqs;
    for (const auto& v : variants) reqs.push_back({spec.case_path, v.overrides, v.label});
    const std::vector<RunResult> results = run_all(reqs, ro);
    for (std::size_t k = 0; k < variants.size(); ++k) rows.push_back(run_row(spec, variants[k], results[k], opt.out));
  }
  return finish_study(spec, opt, study, rows,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

int finish_study(const StudySpec& spec, const StudyOptions& opt, json study, const json& rows, double elapsed) {
  study["runs"] = rows;
  study["elapsed_seconds"] = elapsed;
  long reused = 0, failed = 0;
  double run_seconds = 0;
  for (const auto& r : rows) {
    reused += r["reused"].get<bool>();
    failed += failed_to_run(r);
    if (r["costs"].contains("wall_seconds") && r["costs"]["wall_seconds"].is_number())
      run_seconds += r["costs"]["wall_seconds"].get<double>();
  }
  if (opt.quiet)  // no progress lines, but a run that could not run (or its folder was locked) is named
    for (const auto& r : rows)
      if (failed_to_run(r))
        std::fprintf(stderr, "nappe study: %s: %s: %s: %s\n", spec.name.c_str(), r["label"].get<std::string>().c_str(),
                     r["status"].get<std::string>().c_str(), r.value("message", "").c_str());
  study["reused"] = reused;
  study["sum_run_wall_seconds"] = run_seconds;
  if (opt.dry_run) {
    std::printf("%s: %zu runs (%ld reused), dry run: nothing written\n", spec.name.c_str(), rows.size(), reused);
    return 0;
  }
  write_json(fs::path(opt.out) / "study.json", study);
  write_csv(spec, rows, (fs::path(opt.out) / "study.csv").string());
  if (spec.dx_axis() >= 0 && spec.axes[spec.dx_axis()].values.size() >= 3) {  // a GCI needs three spacings
    json conv = convergence_table(spec, rows);
    conv["case"] = study.value("case", json(nullptr));
    write_json(fs::path(opt.out) / "convergence.json", conv);
    if (!opt.quiet) print_convergence(conv);
  }
  if (!opt.quiet) {
    if (spec.mode == "critical_cfl")
      for (const auto& v : study["critical_cfl"]["variants"])
        std::printf("  critical CFL [%s]: stable up to %s, fails at %s (%s) %s\n",
                    v["label"].get<std::string>().c_str(), v["critical_cfl"].dump().c_str(),
                    v["failing_cfl"].dump().c_str(),
                    v["failure_mode"].is_null() ? "-" : v["failure_mode"].get<std::string>().c_str(),
                    v["note"].get<std::string>().c_str());
    std::printf("%s: %zu runs (%ld reused, %ld failed to run), %.1f s; wrote %s\n", spec.name.c_str(), rows.size(),
                reused, failed, elapsed, (fs::path(opt.out) / "study.json").c_str());
  }
  return failed ? 1 : 0;
}

}  // namespace nappe::harness
