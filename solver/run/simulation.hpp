#pragma once
// The time loop: neighbour grid -> rates -> integrator step -> guard -> probes and writers.
#include <string>

#include "model/case.hpp"
#include "run/run_status.hpp"

namespace nappe {

struct RunOptions {
  std::string out_dir;
  int threads = 0;              // 0: OpenMP's default
  bool progress = true;         // progress line on stderr
  bool strict = false;          // failed checks give exit code 3
  double checkpoint_every = 0;  // simulated seconds between restart files (0: none)
  bool resume = false;          // continue from out_dir/restart.bin
  bool force = false;           // a fresh run into a folder of another run: its files moved aside (run/output_lock)
  int held_lock_fd = -1;        // the folder's lock, handed down by the study that started the run
};

// Runs the case, writes the run folder, returns an ExitCode.
int run_case(const Case& c, const RunOptions& opt);

}  // namespace nappe
