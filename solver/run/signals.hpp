#pragma once
// Clean interruption of a run. SIGINT, SIGTERM, SIGHUP and SIGXFSZ only set a flag; the time loop looks at it
// after every step, writes a restart file there and ends with exit code 5 (kInterrupted), so
// that `nappe run ... --resume` continues exactly where it stopped. A second signal of the
// same kind gets the default action (the handler is one-shot): a second Ctrl-C kills at once.
#include <string>

namespace nappe {

// Installs the handlers for its lifetime and restores the previous ones afterwards.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

// The signal that asked the run to stop (SIGINT, SIGTERM, SIGHUP, SIGXFSZ), or 0.
int stop_signal();
// Why the run stopped, for its diagnosis: "stopped by SIGTERM", ...
std::string stop_reason();

// Testing hook: the environment variable NAPPE_STOP_AFTER_STEPS=N makes the loop stop at
// the end of step N exactly as if a signal had arrived then (a deterministic interruption
// for the restart tests). 0 when unset; CaseError (exit code 2) when it is not a whole number > 0.
long stop_after_steps();

// The most threads a run takes (--threads, OMP_NUM_THREADS).
inline constexpr int kMaxThreads = 1024;

// The environment a run reads, checked before anything is built: NAPPE_STOP_AFTER_STEPS (above)
// and, without --threads (threads_option 0), OMP_NUM_THREADS: a thread count in [1,
// kMaxThreads] like --threads. CaseError naming the variable and what is allowed.
void check_run_environment(int threads_option);

}  // namespace nappe
