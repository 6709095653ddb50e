#include "run/signals.hpp"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "model/case_error.hpp"

namespace nappe {

namespace {

// SIGHUP: the terminal or the ssh session went away; SIGXFSZ: a write passed the file-size
// limit (ulimit -f), whose default action kills without a restart file (handled, the write
// fails with EFBIG instead: the run ends with a restart file, or with exit 6 if that cannot be
// written either).
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXFSZ};
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old[std::size(kStopSignals)];

extern "C" void on_stop_signal(int sig) { g_signal = sig; }  // async-signal-safe: one store

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // one-shot; system calls resume after it
  for (std::size_t k = 0; k < std::size(kStopSignals); ++k) sigaction(kStopSignals[k], &sa, &g_old[k]);
}

StopSignals::~StopSignals() {
  for (std::size_t k = 0; k < std::size(kStopSignals); ++k) sigaction(kStopSignals[k], &g_old[k], nullptr);
}

int stop_signal() { return g_signal; }

std::string stop_reason() {
  switch (g_signal) {
    case SIGINT:
      return "stopped by SIGINT";
    case SIGTERM:
      return "stopped by SIGTERM";
    case SIGHUP:
      return "stopped by SIGHUP";
    case SIGXFSZ:
      return "stopped by SIGXFSZ (a file reached the size limit, ulimit -f)";
    case 0:
      return "stopped by NAPPE_STOP_AFTER_STEPS";
  }
  return "stopped by signal " + std::to_string(g_signal);
}

namespace {

// A whole number in [lo, hi] from the environment variable `name`; `fallback` when unset or
// empty; CaseError naming it and what is allowed otherwise.
long env_whole(const char* name, long lo, long hi, long fallback, const char* allowed) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0' || n < lo || n > hi)
    throw CaseError(fmt::format("environment variable {}: found '{}', allowed: {} (or unset it)", name,
                                std::string(s).substr(0, 64), allowed));
  return n;
}

}  // namespace

long stop_after_steps() { return env_whole("NAPPE_STOP_AFTER_STEPS", 1, LONG_MAX, 0, "a whole number of steps > 0"); }

void check_run_environment(int threads_option) {
  stop_after_steps();
  // OpenMP's thread count when --threads is not given: the same range as --threads (libgomp
  // takes a list "N,M,..." for nested levels; nappe uses the first).
  if (threads_option > 0) return;
  const char* s = std::getenv("OMP_NUM_THREADS");
  if (!s || !*s) return;
  const std::string first = std::string(s).substr(0, std::string(s).find(','));
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(first.c_str(), &end, 10);
  if (errno != 0 || end == first.c_str() || *end != '\0' || n < 1 || n > kMaxThreads)
    throw CaseError(
        fmt::format("environment variable OMP_NUM_THREADS: found '{}', allowed: a thread count in [1, {}] "
                    "like --threads (or unset it)",
                    std::string(s).substr(0, 64), kMaxThreads));
}

}  // namespace nappe
