#pragma once
// Restart files (run folder/restart.bin): everything the time loop needs to continue a run so
// that it ends bit for bit where the uninterrupted run would have (at the same thread count):
// the whole particle store in its current order and the positions its neighbour lists were
// built from (together they fix the lists, hence the summation order of the pair loop), time, step, the next output
// event, the run's counters and extremes, the VTK series so far, the length of probes.csv, and the memory of every
// probe.
//
// Format: "NAPPERST", a format version, the payload in native byte order (little-endian
// machines), and an FNV-1a checksum of all that. Written atomically: a temporary file,
// flushed and fsync'ed, then renamed over the old one (and the folder fsync'ed), so that a
// crash or a kill while writing leaves the previous restart file intact.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "boundaries/mass_ledger.hpp"
#include "model/case.hpp"
#include "particles/particles.hpp"

namespace nappe {

// The time loop's clock and counters: what a checkpoint saves of them, as one block.
struct RunCounters {
  double t = 0;
  std::int64_t step = 0;
  std::uint64_t next_event = 0;  // index into the run's sorted event times
  std::int64_t lost = 0, penetrated = 0;
  double max_dev_seen = 0, dt_min = std::numeric_limits<double>::infinity(), dt_max = 0;
  std::uint64_t pairs = 0, evaluations = 0;
  std::uint64_t list_builds = 0, steps_redone = 0;  // neighbour-list builds; steps done again (run/simulation.cpp)
  MassLedger flows;                                 // open boundaries' mass balance and the next particle identity
};

struct Checkpoint {
  std::uint64_t case_fingerprint = 0;  // of the resolved configuration: resume only the same case
  RunCounters counters;
  std::uint64_t csv_bytes = 0;                            // probes.csv is cut back to this length on resume
  std::uint64_t csv_hash = 0;                             // FNV-1a of those bytes: an edited probes.csv is refused
  std::vector<std::pair<double, std::string>> snapshots;  // the VTK series written so far
  std::vector<std::vector<double>> probe_states;          // Probe::save_state(), in case order
  std::vector<std::vector<double>> boundary_states;       // OpenBoundary::save_state(), in case order
  Particles particles;
  // The neighbour lists' reference positions (NeighbourGrid::x_reference), in store order;
  // empty when the lists were to be rebuilt anyway.
  std::vector<double> list_x, list_y;
};

// Fingerprint of a case's resolved configuration (every default filled in).
std::uint64_t case_fingerprint(const Case& c);

// The restart file of a run folder: DIR/restart.bin.
std::string restart_path(const std::string& dir);

// Writes `path` atomically; throws WriteError (io/checked_file) when it cannot.
void write_checkpoint(const std::string& path, const Checkpoint& ck);

// Reads `path`; throws CaseError naming the file when it is missing, truncated, corrupt, of
// another format version, or larger than max_bytes (or half the memory the process may use:
// io/memory_limit.hpp), refused by its size before it is read.
Checkpoint read_checkpoint(const std::string& path, std::uint64_t max_bytes = UINT64_MAX);
// The most bytes a restart file of this case can hold: 256 MiB (the probes' states), 128 bytes
// per particle of twice the case's estimate (geometry/scene.hpp), 64 numbers per output event
// and probe. A 3 GB file of garbage is refused at once, not read whole first.
std::uint64_t restart_size_bound(const Case& c, std::size_t n_events, std::size_t n_probes);
// The same from the file's bytes (`path` names it in messages; the restart fuzzer calls this).
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& path);

// For `--resume`: reads DIR/restart.bin and checks that it belongs to this case (same resolved
// configuration, events, probes and open boundaries); throws CaseError naming the case file and
// the restart file.
Checkpoint load_for_resume(const Case& c, const std::string& dir, std::size_t n_events, std::size_t n_probes,
                           std::size_t n_boundaries);

// Cuts a file (probes.csv) back to `bytes`, the length it had at the checkpoint.
void cut_file(const Case& c, const std::string& path, std::uint64_t bytes);

}  // namespace nappe
