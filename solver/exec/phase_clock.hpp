#pragma once
// Where a run's wall time goes, by phase of the time loop (summary.json
// "phases"), and the CPU time of the thread that runs the loop (in a one-thread run,
// the phases' CPU times: unlike wall times they do not count the time the process
// waited for a core on a loaded machine). One clock per process, driven from the thread that runs the loop:
// at any moment exactly one phase is running, so the phases' times are
// exclusive and add up to the time loop's. A PhaseScope switches to its phase
// and back to the one it interrupted (the pair loop inside the integrator's
// step is the pair loop's, not the integrator's).
// Cost: a switch reads the thread's CPU clock, a system call (CLOCK_THREAD_CPUTIME_ID has
// no vDSO path): 0.22-0.24 us measured here against 0.02 us for steady_clock; an RK4 step
// switches about 35 times (per stage: list test, wall pressure, pair loop; then the step's
// own phases), so ~8 us a step: 0.06 % of a weir step at 1 cm (13 ms), 1-2 % of a
// 1000-particle step (~0.5 ms). Kept, because the per-phase CPU time is what tells a phase's cost from
// a loaded machine's waits (bench/README.md).
#include <array>
#include <chrono>
#include <ctime>
#include <string_view>

namespace nappe {

enum class Phase {
  other,          // anything not listed below (set-up, the loop's bookkeeping)
  lists,          // cell sort and neighbour lists (NeighbourGrid::rebuild), and the
                  // Verlet test
  wall_pressure,  // Adami's wall pressure, before each pair loop
  pair_loop,      // the right-hand side's pair sums
  integrator,     // the integrator's state updates and the per-stage fields (EOS,
                  // volumes)
  time_step,      // the CFL step
  guard,          // the stability guard (check_state)
  penetration,    // lost particles (domain) and fluid inside solids
  probes,         // probes after each step and at each sample (with the outcome
                  // detectors)
  output,         // probes.csv, snapshots, restart files
  count
};
inline constexpr std::array<std::string_view, static_cast<std::size_t>(Phase::count)> kPhaseNames = {
    "other",     "lists", "wall_pressure", "pair_loop", "integrator",
    "time_step", "guard", "penetration",   "probes",    "output"};

struct PhaseSeconds {
  std::array<double, static_cast<std::size_t>(Phase::count)> s{};
  double total() const {
    double t = 0;
    for (double x : s) t += x;
    return t;
  }
  PhaseSeconds operator-(const PhaseSeconds &o) const {
    PhaseSeconds d;
    for (std::size_t k = 0; k < s.size(); ++k) d.s[k] = s[k] - o.s[k];
    return d;
  }
};

class PhaseClock {
 public:
  using Clock = std::chrono::steady_clock;
  // Starts afresh: every phase at 0, `other` running.
  void reset() { *this = PhaseClock{}; }
  // Books the time since the last switch to the running phase; `p` runs from
  // now. Returns the phase that was running.
  Phase switch_to(Phase p) {
    const Clock::time_point now = Clock::now();
    const double cpu = thread_cpu_now();
    acc_.s[static_cast<std::size_t>(running_)] += std::chrono::duration<double>(now - since_).count();
    cpu_.s[static_cast<std::size_t>(running_)] += cpu - cpu_since_;
    since_ = now;
    cpu_since_ = cpu;
    const Phase was = running_;
    running_ = p;
    return was;
  }
  // The times booked so far, the running phase's up to now.
  PhaseSeconds read() {
    switch_to(running_);
    return acc_;
  }
  // The loop thread's CPU seconds booked so far, by phase (call after read()).
  const PhaseSeconds &thread_cpu() const { return cpu_; }

 private:
  static double thread_cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }
  PhaseSeconds acc_, cpu_;
  double cpu_since_ = thread_cpu_now();
  Phase running_ = Phase::other;
  Clock::time_point since_ = Clock::now();
};

// The process's clock.
PhaseClock &phase_clock();

class PhaseScope {
 public:
  explicit PhaseScope(Phase p) : was_(phase_clock().switch_to(p)) {}
  ~PhaseScope() { phase_clock().switch_to(was_); }
  PhaseScope(const PhaseScope &) = delete;
  PhaseScope &operator=(const PhaseScope &) = delete;

 private:
  Phase was_;
};

}  // namespace nappe
