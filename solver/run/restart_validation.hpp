#pragma once
// A restart file is check-summed (run/checkpoint), but a checksum only proves that the file
// is as it was written, not that what was written makes sense: a forged file with a valid
// checksum, or one written by another build, must not start a run from a state no run could
// reach. Before --resume continues, the checkpoint is range-checked against the case and its
// freshly built scene, and against the run folder:
//  - time finite in [0, t_end], step >= 0, counters >= 0, the next output event consistent
//    with the time; dt extremes positive, the density deviation within the guard's; at least a
//    right-hand side per step;
//  - the mass ledger: finite, outflows >= 0, none without open boundaries, and closed (the
//    domain's fluid mass = initial + in - out - lost, to 1e-8); next_id in [the case's
//    particles, 2^32 - 1] (the case's count without open boundaries);
//  - particles: ids unique and of the scene; each wall particle where the scene put it; each
//    particle of the kind and mass the scene gave it; fluid in the domain, with finite
//    velocity and pressure, density > 0; fluid count + lost = the scene's fluid count;
//  - the VTK series: the names the run gives (snapshot_0000.vtp, ...), at times <= t, each
//    file present; probes.csv unchanged up to its length at the checkpoint (its FNV-1a hash).
// The probes' and open boundaries' states are checked by the run as it takes them back
// (Run::restore_states, run/run_setup.cpp: each one's state_problem, then load and save
// unchanged), the [steady] verdict by steady_state_problem below.
// Anything else: CaseError naming the case file and the restart file (exit code 2).
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/scene.hpp"
#include "model/case.hpp"
#include "run/checkpoint.hpp"

namespace nappe {

void validate_restart(const Checkpoint& ck, const Case& c, const Particles& initial, const Scene& scene,
                      const std::vector<double>& events, const std::string& dir);

// What is wrong with the [steady] monitor's state (run/steady_state.hpp) in a restart file at
// time t ("" when nothing): its verdict t_steady is -1 (not steady) or a time in [min_time, t]
// of a [steady] that watches metrics. (Its layout is checked by the round trip of run/.)
std::string steady_state_problem(const std::vector<double>& s, const SteadySpec& spec, double t);

// FNV-1a of the first `bytes` bytes of a file (probes.csv at a checkpoint); throws CaseError
// naming the file when it is shorter or unreadable.
std::uint64_t file_prefix_hash(const std::string& path, std::uint64_t bytes);

}  // namespace nappe
