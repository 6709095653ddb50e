#pragma once
// One run of a case (run_case, run/simulation.hpp): its state, its outputs and its steps, each a
// member. Included only by the three files that define them:
//   run/run_setup.cpp    the run built from the case (scheme parameters, scene, probes, open
//                        boundaries, the rate function, the event times) and --resume;
//   run/simulation.cpp   the time loop: the settling phase, the step (eq. 15), its lists and
//                        guard, the lost and the open boundaries' particles, run_case itself;
//   run/run_outputs.cpp  probes.csv, the restart file, last_good.vtp and the metrics at the end.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "boundaries/open_boundary.hpp"
#include "geometry/scene.hpp"
#include "integrators/integrator.hpp"
#include "io/checked_file.hpp"
#include "io/vtk_writer.hpp"
#include "particles/neighbour_grid.hpp"
#include "physics/rates.hpp"
#include "probes/probe.hpp"
#include "run/checkpoint.hpp"
#include "run/output_lock.hpp"
#include "run/phase_report.hpp"
#include "run/run_summary.hpp"
#include "run/signals.hpp"
#include "run/simulation.hpp"

namespace nappe {

class OutcomeMonitor;
class SteadyMonitor;

class Run {
 public:
  using Clock = std::chrono::steady_clock;
  Run(const Case& c, const RunOptions& opt);
  int execute();

 private:
  // Global observables of the fluid.
  struct Globals {
    double mass = 0, kinetic = 0, potential = 0, max_dev = 0;
    long fluid = 0;
  };
  static Globals globals(const Particles& ps, double rho0, double g);
  static double cpu_seconds();
  // The first multiple of `every` after `time` (infinity when every = 0: no restart files).
  static double next_multiple(double every, double time);

  void open_probes_csv(std::uint64_t resume_bytes);
  void restore_states(const Checkpoint& ck);
  void resume(Checkpoint& ck);
  void start();
  void advance();
  bool step_once();
  void integrate(double& dt, bool& lands, double vmax);
  void check_lists(const Particles& p) const;
  bool count_lost_and_penetrated();
  bool exchange_open_boundaries();
  void rebuild_neighbours_after_insert_or_remove();
  std::vector<std::string> csv_columns() const;
  bool stop_if_steady();
  void sample();
  void write_restart();
  void stop(RunStatus status, std::string diagnosis);
  void write_last_good();
  void print_progress();
  RunOutcome finish();
  std::map<std::string, double> mass_balance() const;
  ProbeContext context() const {
    return ProbeContext{c_, scene_, ps_, grid_, sp_, eos_, k_.t, long(k_.step), &k_.flows};
  }
  BoundaryContext boundary_context() { return BoundaryContext{c_, eos_, scene_.support, k_.flows}; }

  const Case& c_;
  const RunOptions& opt_;
  const std::filesystem::path dir_;
  const OutputLock lock_;  // the folder created, not the case's, ours alone: before anything is built
  const int threads_;
  const TaitEOS eos_;
  const SchemeParams sp_;
  Scene scene_;
  Particles& ps_;
  const std::size_t n_fluid0_, n_wall_;
  const double mass0_, skin_, cell_, cfl_;
  NeighbourGrid grid_;
  std::vector<std::unique_ptr<Probe>> probes_;
  OutcomeMonitor* outcome_ = nullptr;  // the last of probes_
  SteadyMonitor* steady_ = nullptr;    // the one before it
  std::vector<std::unique_ptr<OpenBoundary>> boundaries_;
  std::unique_ptr<Integrator> integrator_;
  StageFields sf_;
  RunCounters k_;
  RateFn rate_fn_;
  std::vector<double> snapshots_, events_;
  VtkSeries vtk_;
  std::optional<CheckedFile> csv_;  // probes.csv
  RunStatus status_ = RunStatus::completed;
  StopCause stop_cause_ = StopCause::none;
  std::string diagnosis_;
  double dt_first_ = 0, next_checkpoint_ = 0;
  std::int64_t restart_step_ = -1;
  const long stop_after_ = stop_after_steps();
  const Clock::time_point t_start_ = Clock::now();
  std::optional<PhaseReport> phases_;  // from the start of the time loop
  bool outside_skin_ = false;          // a stage found a particle skin/2 or more from the lists' positions
  const bool check_lists_ =
      std::getenv("NAPPE_CHECK_LISTS") != nullptr;  // the lists against a fresh build, every stage
  Clock::time_point last_progress_ = t_start_;
  const double cpu_start_ = cpu_seconds();
};

}  // namespace nappe
