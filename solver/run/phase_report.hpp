#pragma once
// The phases' times of a run (exec/phase_clock.hpp) for summary.json: over the
// whole run, and over its first and its last fifth of simulated time, each with
// the particle updates per CPU-second in it, so that a cost that grows as the
// flow develops shows where it grows: the loop thread's CPU time by phase, the pairs
// summed per particle update, and the neighbour lists' make-up at the window's end (list
// entries per fluid particle, fluid and wall; the share of fluid with a wall in its list).
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "exec/phase_clock.hpp"
#include "particles/neighbour_grid.hpp"
#include "particles/particles.hpp"

namespace nappe {

class PhaseReport {
 public:
  // Starts the process's phase clock afresh: the run (or its resumed part)
  // starts at t_start with `evaluations` right-hand sides done.
  PhaseReport(double t_start, double t_end, std::uint64_t evaluations);
  // After each step: the simulated time reached, the right-hand-side
  // evaluations so far and the particles (their fluid counted at the windows' edges).
  void after_step(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles& ps,
                  const NeighbourGrid& grid);
  // {"seconds": {phase: s}, "share": {phase: fraction}, "start": window, "end":
  // window}; a window: {"t": [t0, t1], "seconds", "share",
  // "updates_per_cpu_second"}.
  nlohmann::json to_json(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles& ps,
                         const NeighbourGrid& grid);

 private:
  // List entries per fluid particle (fluid and wall neighbours within the lists' radius)
  // and the share of fluid particles with a wall in their list; not valid before a build.
  struct ListMakeUp {
    bool valid = false;
    double fluid_entries = 0, wall_entries = 0, near_walls_share = 0;
  };
  static ListMakeUp list_make_up(const Particles& ps, const NeighbourGrid& grid);
  struct Mark {
    double t = 0;
    PhaseSeconds phases, thread_cpu;
    double cpu = 0;
    std::uint64_t evaluations = 0, pairs = 0;
    std::size_t fluid = 0;
    ListMakeUp lists;
  };
  Mark mark(double t, std::uint64_t evaluations, std::uint64_t pairs, const Particles& ps, const NeighbourGrid& grid);
  static nlohmann::json window(const Mark& a, const Mark& b);
  double start_end_,
      end_start_;  // the first window ends, the last begins (simulated seconds)
  Mark begin_;
  std::optional<Mark> at_start_end_, at_end_start_;  // when the run got there
};

}  // namespace nappe
