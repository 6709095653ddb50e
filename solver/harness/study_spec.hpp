#pragma once
// A study as data: a TOML file next to its case says which case, which parameters are swept
// over which values (one or more axes: their product is run), fixed overrides, which metrics
// are gathered and which one is the "error" of the accuracy-against-cost chart. Mode
// "critical_cfl" bisects the CFL number per variant instead (harness/critical_cfl).
//
//   name = "hydrostatic_walls"                 # study name (default: file stem)
//   description = "..."
//   case = "case.toml"                         # relative to the study file, or a bundled case name
//   mode = "sweep"                             # or "critical_cfl"
//   metrics = ["pressure_l2_error", "max_speed"]
//   [[axis]]
//   parameter = "wall"                         # dx, cfl, wall, density, integrator, kernel,
//   values = ["hybrid", "dummy"]               # h_over_dx, t_end, or any --set key
//   labels = ["hybrid (paper)", "Adami"]       # optional, one per value, each one line of text
//   # or: scale = [4, 2, 1]                    # factors on the case's own value (numbers)
//   [axis.with]                                # optional: keys that move with the axis, one
//   "boundary[0].q" = [0.02, 0.06]             # value per value of the axis
//   [fixed]                                    # --set overrides of every run
//   time.t_end = 2.0
//   [error]                                    # the accuracy axis of the work-precision chart
//   metric = "pressure_l2_error"
//   reference = "exact"                        # exact | experimental | formula | extrapolated
//   label = "L2 pressure error / (rho0 g H)"
//   target = 0.535                             # optional: the error is then metric/target - 1
//   [convergence]                              # dx studies: metrics that get a GCI (default: all)
//   metrics = ["pressure_l2_error"]
//   [slurm]                                    # `--executor slurm` only; options override
//   partition = "compute"   time = "02:00:00"   mem = "4G"   cpus_per_task = 2
//   [critical_cfl]                             # mode = "critical_cfl" only
//   low = 0.1   high = 3.2   tolerance = 0.05   max_runs = 10
//   max_density_deviation = 0.1   energy_growth = 10   max_seconds = 600
//   criteria = "run"                           # or "outcome": fail on the run's outcome verdict
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace nappe::harness {

struct StudyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Axis {
  std::string parameter;            // as written (e.g. "dx")
  std::string key;                  // the case-file key (e.g. "discretisation.dx")
  std::vector<std::string> values;  // TOML literals for --set (strings quoted)
  std::vector<std::string> shown;   // values as displayed (numbers %g, strings bare)
  std::vector<double> numbers;      // numeric values (NaN for strings)
  std::vector<std::string> labels;  // display labels (default: shown)
  std::vector<double> scale;        // `scale = [...]`: factors on the case's own value
  // [axis.with]: keys that change together with this axis, one TOML literal per value of it
  // (a rating study's head: the inlet's q, the spacing and the geometry move together).
  std::vector<std::pair<std::string, std::vector<std::string>>> with;
  bool is_dx() const { return key == "discretisation.dx"; }
};

struct CriticalCflSpec {
  double low = 0.1, high = 3.2;        // bracket of the bisection (CFL numbers)
  double tolerance = 0.05;             // stop when high - low <= tolerance
  int max_runs = 10;                   // per variant, including the two bracket runs
  double max_density_deviation = 0.1;  // |rho/rho0 - 1| above this is a failure
  double energy_growth = 10.0;         // max KE over the run's second half / first half
  double max_seconds = 600;            // CPU seconds: a trial that uses more is stopped: "stalled"
  std::string criteria = "run";        // "run": the criteria below; "outcome": the run's own outcome
                                       // verdict (summary.json "outcome", stability/outcome.hpp) and
                                       // max_density_deviation (energy_growth is then not used)
};

struct SlurmSpec {        // [slurm]: resources of each array task (harness/slurm_executor)
  std::string partition;  // sbatch --partition ("" : the cluster's default)
  std::string time;       // --time, Slurm's format ("30", "02:00:00", "1-12:00:00")
  std::string mem;        // --mem, e.g. "4G" ("" : the partition's default)
  int cpus_per_task = 0;  // --cpus-per-task = threads per run (0: --threads, else 1)
};

// "" when `value` is a valid Slurm value of `key` (partition, time, mem), else what is allowed.
std::string slurm_value_error(const std::string& key, const std::string& value);

struct StudySpec {
  std::string file, dir;  // the study file and its folder
  std::string name, description, mode = "sweep";
  std::string case_arg;   // as written
  std::string case_path;  // resolved path (may not exist: see case_exists)
  bool case_exists = false;
  std::vector<Axis> axes;
  std::vector<std::pair<std::string, std::string>> fixed;  // key, TOML literal
  std::vector<std::string> metrics;
  std::string error_metric, error_reference = "exact", error_label;
  double error_target = std::numeric_limits<double>::quiet_NaN();  // given: error = metric/target - 1
  std::vector<std::string> convergence_metrics;                    // empty: every metric
  CriticalCflSpec critical;
  SlurmSpec slurm;
  int dx_axis() const;  // index of the dx axis, -1 if none
};

// One point of the product of the axes.
struct Variant {
  std::vector<std::size_t> at;         // value index per axis
  std::vector<std::string> overrides;  // fixed + axes, "key=value"
  std::string label;                   // "dx=0.05, wall=dummy"
  std::string group;                   // the label without the dx axis ("" if none)
};

// Every key is set once: by one axis, one axis's [axis.with] or [fixed] (a key set twice is
// refused: the rows would be labelled with values that never ran). The name is a plain name
// (the case name's rule: it names runs/studies/<name> and the Slurm jobs).
// Reads and checks a study file (throws StudyError naming the file and key). `resolve_case`
// turns a bundled case name into a path when `case` is not a file beside the study.
StudySpec load_study(const std::string& path, std::string (*resolve_case)(const std::string&));

// The product of the axes, first axis slowest. `skip_axis` >= 0 leaves that axis out.
std::vector<Variant> expand(const StudySpec& s, int skip_axis = -1);

// The case-file key of a study parameter name (dx -> discretisation.dx, wall -> scheme.wall ...).
std::string parameter_key(const std::string& parameter);

}  // namespace nappe::harness
