#pragma once
// `nappe study FILE --executor slurm`: the study's runs as one Slurm job array, plus a job that
// assembles the study's tables once the array has ended. Nothing of the study lives on the
// submitting machine once submitted: every path in the scripts is absolute and every file
// is under the study folder, which must be on a filesystem shared by the login and compute
// nodes (the run pool, the scripts, the manifest, the logs; the nappe binary too).
//
//   <out>/slurm/<submission>/manifest.json   the runs to do: label, inputs hash, folder, --set
//   <out>/slurm/<submission>/runs.sbatch      the array: task K runs `nappe study-task MANIFEST K`
//   <out>/slurm/<submission>/assemble.sbatch  afterany:<array>: `nappe study-assemble MANIFEST <array>`
//   <out>/slurm/<submission>/logs/            task-K.log, assemble.log (Slurm's --output)
//
// Only runs that are not done are submitted (done: the runner's reuse by inputs hash finds a
// run that completed or blew up), so submitting again runs what is missing or failed. A task
// holds its run folder's lock (run/output_lock, the one lock of a run folder) while it runs and skips a variant that
// another submission finished meanwhile. The assembled study.json has one row per variant
// however its task ended: a failed, cancelled or killed task is a failed run with its exit
// code, its Slurm state and the tail of its log.
#include <string>

#include <nlohmann/json.hpp>

#include "harness/study.hpp"

namespace nappe::harness {

struct SlurmOptions {
  SlurmSpec resources;      // --partition, --time, --mem, --cpus-per-task: override the [slurm] table
  bool wait = false;        // block until the assemble job has ended; report the failed runs
  double poll_seconds = 2;  // squeue every this many seconds while waiting
};

// Plans, writes and submits (or, with opt.dry_run, prints) the scripts. Exit code: 0 submitted
// (with --wait: every run gave a result), 1 a run failed (with --wait) or sbatch refused.
int submit_study_slurm(const StudySpec& spec, const StudyOptions& opt, const SlurmOptions& so);

// The array task `index` of a manifest (`nappe study-task`): returns 0 when the run completed
// or blew up (a result), else the run's exit code, so that Slurm marks the task FAILED.
int run_study_task(const std::string& manifest, int index);

// The dependent job (`nappe study-assemble`): study.json, study.csv, convergence.json from the
// run folders, with the scheduler's state of the array's tasks. `spec` is the manifest's study file.
int assemble_study(const StudySpec& spec, const std::string& manifest, const std::string& array_job);

// The runner's options that find, without running anything, which runs are done (by inputs
// hash, in the pool and the adopted folders): the submission's plan and the assembly's rows.
RunnerOptions plan_options(const std::string& pool, int threads, bool force, const std::vector<std::string>& adopt);

// The manifest as written by submit_study_slurm (throws StudyError naming the file).
nlohmann::json read_manifest(const std::string& path);

}  // namespace nappe::harness
