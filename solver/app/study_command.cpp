// `nappe study FILE [--jobs N] [--out DIR] [--pool DIR] [--adopt DIR]... [--threads N] [--force]
//                   [--dry-run] [--skip-missing] [--quiet]
//                   [--executor local|slurm] [--partition P] [--time T] [--mem M] [--cpus-per-task N] [--wait]`
// Runs a study file (solver/harness/study_spec.hpp describes the format) through `nappe run`
// child processes and writes study.csv, study.json (and convergence.json or critical_cfl.json)
// into --out; with --executor slurm it submits them as a Slurm job array instead
// (harness/slurm_executor.hpp). Exit codes: 0 every run gave a result, 1 some run could not run, 2 bad study
// file, 77 the case does not exist and --skip-missing was given (ctest's skip code), 6 a study file could
// not be written.
#include <cstdio>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "harness/slurm_executor.hpp"
#include "harness/study.hpp"
#include "io/checked_file.hpp"
#include "model/case_error.hpp"

namespace {

using namespace nappe;

std::string resolve(const std::string& arg) { return resolve_case(arg); }

// --partition, --time, --mem: Slurm's own formats only (they become #SBATCH lines).
CLI::Validator slurm_format(const std::string& key) {
  return CLI::Validator([key](std::string& v) { return harness::slurm_value_error(key, v); }, key);
}

const bool registered = register_command([](CLI::App& app) {
  struct Args {
    std::string file;
    harness::StudyOptions opt;
    harness::SlurmOptions slurm;
    bool skip_missing = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("study",
                                 "run a study file (a sweep, a convergence study over dx, or a critical-CFL "
                                 "bisection): writes study.csv, study.json, convergence.json into --out");
  sub->add_option("file", args->file, "study file (TOML), e.g. verification/elliptical_drop/study.toml")->required();
  sub->add_option("--jobs", args->opt.jobs, "runs at once (default 2)")->check(CLI::Range(1, 256));
  sub->add_option("--out", args->opt.out, "study folder (default runs/studies/<study name>)");
  sub->add_option("--pool", args->opt.pool, "folder of the run folders (default <out>/runs; share it to reuse runs)");
  sub->add_option("--threads", args->opt.threads, "threads per run (default cores / jobs)")->check(CLI::Range(1, 1024));
  sub->add_option("--adopt", args->opt.adopt,
                  "a folder of other run folders (e.g. build/runs-ctest): one with the same "
                  "inputs hash is used instead of a new run (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--force", args->opt.force,
                "rerun even the runs whose inputs are unchanged (each run's earlier files go to its .previous/)");
  sub->add_flag("--dry-run", args->opt.dry_run, "list the runs and which would be reused; run nothing");
  sub->add_flag("--skip-missing", args->skip_missing, "exit 77 (skip) when the study's case does not exist yet");
  sub->add_flag("--quiet", args->opt.quiet, "no progress lines");
  sub->add_option("--executor", args->opt.executor,
                  "where the runs run: local (here, --jobs at a time; the default) or "
                  "slurm (a job array and a dependent assemble job, via sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  const std::string slurm_only = "Slurm (--executor slurm)";
  sub->add_option("--partition", args->slurm.resources.partition,
                  "Slurm partition (default: [slurm] partition, else the cluster's)")
      ->check(slurm_format("partition"))
      ->group(slurm_only);
  sub->add_option("--time", args->slurm.resources.time, "time limit of each run, Slurm's format (e.g. 02:00:00)")
      ->check(slurm_format("time"))
      ->group(slurm_only);
  sub->add_option("--mem", args->slurm.resources.mem, "memory of each run (e.g. 4G)")
      ->check(slurm_format("mem"))
      ->group(slurm_only);
  sub->add_option("--cpus-per-task", args->slurm.resources.cpus_per_task,
                  "CPUs of each array task = the run's threads "
                  "(default: [slurm] cpus_per_task, else --threads, else 1)")
      ->check(CLI::Range(1, 1024))
      ->group(slurm_only);
  sub->add_flag("--wait", args->slurm.wait,
                "stay until the study is assembled; report the failed runs by name and reason")
      ->group(slurm_only);
  return CommandEntry{
      sub, [args]() -> int {
        try {
          const harness::StudySpec spec = harness::load_study(args->file, &resolve);
          if (!spec.case_exists) {
            std::fprintf(stderr, "nappe%s study: %s: case '%s' not found (%s)%s\n",
                         args->skip_missing ? "" : ": error:", args->file.c_str(), spec.case_arg.c_str(),
                         spec.case_path.c_str(), args->skip_missing ? ": skipped" : "");
            return args->skip_missing ? 77 : 2;
          }
          if (args->opt.executor == "slurm") return harness::submit_study_slurm(spec, args->opt, args->slurm);
          const auto& r = args->slurm.resources;
          if (args->slurm.wait || !r.partition.empty() || !r.time.empty() || !r.mem.empty() || r.cpus_per_task > 0) {
            std::fprintf(
                stderr,
                "nappe: error: study: --wait, --partition, --time, --mem and --cpus-per-task need --executor slurm\n");
            return 2;
          }
          return harness::run_study(spec, args->opt);
        } catch (...) { return exit_code_for_current_exception(); }
      }};
});

}  // namespace
