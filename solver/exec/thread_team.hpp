#pragma once
// The run's threads, kept from one parallel loop to the next (issue 18, item 4).
// OpenMP's fork-join under OMP_WAIT_POLICY=passive (the benchmarks' setting, since threads that
// spin without bound have made a two-thread run ten times slower beside another process) puts
// the second thread to sleep at the end of every region, and this machine (a virtual one) took
// about 0.3 ms to wake it again: the weir at 1 cm ran its first 0.3 s in 10.7 s on two threads
// passive, 8.9 s with libgomp's default spin, 16.2 s on one (bench/README.md). Here:
// - a loop is cut into chunks that the threads take as they come free, the calling thread
//   among them: when the other thread is late (asleep, or its core taken by another process),
//   the caller does the chunks itself instead of waiting for it;
// - a thread that has nothing to do spins for at most kTeamSpinSeconds, then sleeps on a futex
//   (std::atomic::wait); with more threads than cores it does not spin.
// The number of threads is OpenMP's (omp_get_max_threads(): OMP_NUM_THREADS, --threads). The
// chunks are fixed by the loop alone (not by who takes them) and every particle sums its own
// neighbours, so which thread takes a chunk never changes a result; reductions combine the
// chunks' parts in chunk order.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace nappe {

// How long a thread with nothing to do spins before it sleeps.
inline constexpr double kTeamSpinSeconds = 2e-4;

// A light loop (a few arithmetic operations per particle) is cut into chunks of at least this
// many elements (taking a chunk costs ~0.1 us, handing out a loop ~1 us, the chunk a few us)...
inline constexpr std::size_t kTeamChunkMin = 2048;
// ... and at most this many chunks per thread; the pair loop takes the same number of chunks
// balanced by work (NeighbourGrid::balanced_ranges).
inline constexpr std::size_t kChunksPerThread = 4;

// fn(c) for c = 0 .. chunks - 1, each once, on the team's threads (the caller among them);
// returns when every call has returned. A call that throws (std::bad_alloc under a memory
// limit) does not end the loop early: the others still run, and once every call has returned
// the first exception is thrown on the caller (never while a worker still uses fn). Inside a
// chunk, a loop runs on the calling thread.
void team_chunks_erased(std::size_t chunks, void (*call)(void*, std::size_t), void* fn);

template <class Fn> void team_chunks(std::size_t chunks, Fn&& fn) {
  if (chunks <= 1 || omp_get_max_threads() <= 1) {
    for (std::size_t c = 0; c < chunks; ++c) fn(c);
    return;
  }
  team_chunks_erased(
      chunks, [](void* f, std::size_t c) { (*static_cast<std::remove_reference_t<Fn>*>(f))(c); },
      static_cast<void*>(&fn));
}

// The chunks a loop over parts of the work takes: kChunksPerThread per thread (1 on one thread).
inline std::size_t team_parts() {
  const std::size_t threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  return threads == 1 ? 1 : threads * kChunksPerThread;
}

// The chunks of a light loop of n elements.
inline std::size_t light_chunks(std::size_t n) { return std::clamp<std::size_t>(n / kTeamChunkMin, 1, team_parts()); }

// The first element of chunk c of `chunks` equal chunks of [0, n).
inline std::size_t chunk_begin(std::size_t n, std::size_t c, std::size_t chunks) { return n * c / chunks; }

// fn(i) for every i of the ranges [bounds[c], bounds[c+1]), a chunk each.
template <class Fn> void team_for_ranges(const std::vector<std::size_t>& bounds, Fn&& fn) {
  team_chunks(bounds.size() - 1, [&](std::size_t c) {
    for (std::size_t i = bounds[c]; i < bounds[c + 1]; ++i) fn(i);
  });
}

// fn(i) for i in [0, n): a light loop.
template <class Fn> void parallel_for(std::size_t n, Fn&& fn) {
  const std::size_t chunks = light_chunks(n);
  team_chunks(chunks, [&](std::size_t c) {
    const std::size_t hi = chunk_begin(n, c + 1, chunks);
    for (std::size_t i = chunk_begin(n, c, chunks); i < hi; ++i) fn(i);
  });
}

// acc = combine(acc, part(lo, hi)) over the chunks [lo, hi) of [0, n), in chunk order.
template <class T, class Part, class Combine> T parallel_reduce(std::size_t n, T init, Part&& part, Combine&& combine) {
  const std::size_t chunks = light_chunks(n);
  std::vector<T> parts(chunks, init);
  team_chunks(chunks,
              [&](std::size_t c) { parts[c] = part(chunk_begin(n, c, chunks), chunk_begin(n, c + 1, chunks)); });
  T acc = init;
  for (const T& p : parts) acc = combine(acc, p);
  return acc;
}

}  // namespace nappe
