#pragma once
// Runs cases the way a user does: each request is one `nappe run CASE --out FOLDER --set ...`
// child process of the same binary (/proc/self/exe), up to `jobs` at a time, each with
// `threads` OpenMP threads. The folder is named by a hash of the resolved inputs (the case as
// `nappe check` would print it, with every default filled in, plus the solver version and
// commit), so that a run already done with the same inputs is reused, not run again.
#include <map>
#include <string>
#include <vector>

#include <optional>

#include <nlohmann/json.hpp>

#include "run/run_status.hpp"

namespace nappe::harness {

struct RunRequest {
  std::string case_path;
  std::vector<std::string> overrides;  // "key=value" for --set
  std::string label;                   // for the progress line
  long step_budget = 0;                // > 0: the run stops after this many steps (the solver's
                                       // NAPPE_STOP_AFTER_STEPS hook) and counts as stalled
};

// bugprone-exception-escape is a false positive here: clang-tidy 14 flags the implicit
// special members of any struct that holds an nlohmann::json (tried on a two-member struct).
// NOLINTNEXTLINE(bugprone-exception-escape)
struct RunResult {
  std::string folder;                      // absolute path of the run folder
  std::string hash;                        // 16 hex digits
  bool reused = false;                     // summary.json with the same inputs was already there
  int exit_code = -1;                      // of `nappe run` (0 ok, 2 bad input, 4 blew up, ...)
  std::string status;                      // the run's status name (run/run_status.hpp), or the harness's:
                                           // error (no summary), pending, timed_out, stalled, locked (its
                                           // folder is in use by another run: not run, not deleted)
  std::optional<RunStatus> run_status;     // summary.json's status; none when there is no summary
  StopCause stop_cause = StopCause::none;  // summary.json's stop_cause of an interrupted run
  std::string message;                     // diagnosis or the last line of run.log
  nlohmann::json summary;                  // summary.json (null when missing)
  double seconds = 0;                      // wall time of the child (0 when reused)
  bool timed_out = false;                  // stopped by the runner after RunnerOptions::timeout_s
  bool stalled = false;                    // ran out of its step budget (the time step collapsed)
};

struct RunnerOptions {
  std::string pool;                // folder that holds the run folders
  int jobs = 2;                    // child processes at once
  int threads = 1;                 // --threads of each child
  bool force = false;              // rerun even when a matching summary exists
  bool dry_run = false;            // only resolve, hash and report reuse
  bool quiet = false;              // no progress lines
  std::vector<std::string> adopt;  // folders of other run folders (e.g. build/runs-ctest): a
                                   // run there with the same inputs hash is used, not rerun
  double timeout_s = 0;            // > 0: a run that has used this many CPU seconds gets
                                   // SIGTERM (10 s later SIGKILL) and counts as timed out
  int held_lock_fd = -1;           // >= 0: the caller holds the lock of the (one) request's run
                                   // folder on this descriptor (a Slurm task); else run_all takes
                                   // each folder's lock (run/output_lock) before it runs in it
};

// The resolved inputs of a request and their hash (throws CaseError on a bad case/override).
std::string resolved_inputs(const RunRequest& r);
std::string inputs_hash(const std::string& resolved_text);

// The inputs hash of an existing run folder (from its case.toml and summary.json), "" if none.
std::string folder_hash(const std::string& folder);

// The finished runs under the --adopt folders: by inputs hash (the case and the build that ran
// it), and each with its resolved case, to say why a run of the same case is not adopted (the
// build's version or commit is part of the inputs; so is every key, defaults included).
struct AdoptIndex {
  struct Run {
    std::string folder, build;  // build: "nappe VERSION (COMMIT)"
    std::string case_text;      // its case.toml without comment lines
  };
  std::map<std::string, std::string> by_hash;  // inputs hash -> folder
  std::vector<Run> runs;
};
AdoptIndex adoptable_runs(const RunnerOptions& opt);

// Runs every request (`jobs` at a time, the most expensive first); results in the order of the
// vector. A run folder is run in only under its lock (run/output_lock.hpp), held from the
// decision to run until the run's end is recorded and handed to the `nappe run` child; a
// folder whose lock another process holds is neither run nor reused nor deleted: "locked".
// The earlier files of a folder that is run again are moved into its .previous/, as
// `nappe run --force` does.
std::vector<RunResult> run_all(const std::vector<RunRequest>& requests, const RunnerOptions& opt);

// The number of cores this process may use (sched_getaffinity), at least 1.
int available_cores();

}  // namespace nappe::harness
