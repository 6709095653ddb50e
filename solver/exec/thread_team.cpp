// The run's team of threads (thread_team.hpp): workers created on first use, kept until the
// process ends. A loop is published as a ticket (its generation, the next chunk to take, the
// number of chunks) in one atomic word; a thread takes a chunk by advancing the ticket of the
// loop it was woken for, so a late thread finds the loop taken or gone and takes nothing. The
// caller takes chunks too, then waits until every chunk taken has returned.
#include "exec/thread_team.hpp"

#include <immintrin.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace nappe {

namespace {

thread_local bool in_team_call = false;

// The cores this process may run on.
int usable_cores() {
  cpu_set_t set;
  return sched_getaffinity(0, sizeof(set), &set) == 0 ? CPU_COUNT(&set) : 1;
}

// Spins until ready() or kTeamSpinSeconds have passed; returns ready(). With more threads than
// cores it does not spin: a spinning thread would hold the core that the thread it waits for
// needs (three threads on two cores, one fixed part per thread: 0.26-0.40 ms a loop spinning,
// 0.06-0.10 ms without; with chunks and no spin, 1-16 us: bench/README.md).
template <class Ready> bool spin_until(Ready ready, bool may_spin) {
  if (!may_spin) return ready();
  using Clock = std::chrono::steady_clock;
  const auto end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kTeamSpinSeconds));
  for (;;) {
    for (int k = 0; k < 64; ++k) {
      if (ready()) return true;
      _mm_pause();
    }
    if (Clock::now() >= end) return ready();
  }
}

// Waits until ready(), spinning first; a.wait(value) sleeps until a is no longer `value`.
template <class Ready> void wait_on(std::atomic<std::uint32_t>& a, Ready ready, bool may_spin) {
  if (spin_until(ready, may_spin)) return;
  for (std::uint32_t v = a.load(std::memory_order_acquire); !ready(); v = a.load(std::memory_order_acquire))
    a.wait(v, std::memory_order_acquire);
}

// The ticket: generation (32 bits) | next chunk (16) | chunks (16).
constexpr std::uint64_t ticket(std::uint32_t generation, std::uint64_t next, std::uint64_t chunks) {
  return (std::uint64_t{generation} << 32) | (next << 16) | chunks;
}
constexpr std::uint32_t generation_of(std::uint64_t t) { return static_cast<std::uint32_t>(t >> 32); }
constexpr std::uint64_t next_of(std::uint64_t t) { return (t >> 16) & 0xffff; }
constexpr std::uint64_t chunks_of(std::uint64_t t) { return t & 0xffff; }

class Team {
 public:
  Team() = default;
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;
  ~Team() {
    stop_.store(true, std::memory_order_relaxed);
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
  }

  void run(std::size_t chunks, void (*call)(void*, std::size_t), void* fn) {
    if (chunks > 0xffff) throw std::length_error("thread team: more than 65535 chunks in one loop");
    const int threads = omp_get_max_threads();
    grow(static_cast<std::size_t>(threads - 1));
    may_spin_.store(threads <= cores_, std::memory_order_relaxed);
    call_ = call;
    fn_ = fn;
    done_.store(0, std::memory_order_relaxed);
    const std::uint32_t g = ++generation_;
    ticket_.store(ticket(g, 0, chunks), std::memory_order_release);
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_all();
    in_team_call = true;
    take_chunks(g);
    in_team_call = false;
    const auto all_done = [&] { return done_.load(std::memory_order_acquire) == chunks; };
    wait_on(done_, all_done, may_spin_.load(std::memory_order_relaxed));
    if (failed_.load(std::memory_order_acquire)) {  // every chunk has returned: fn is no longer in use
      std::exception_ptr e;
      std::swap(e, error_);
      failed_.store(false, std::memory_order_relaxed);
      std::rethrow_exception(e);
    }
  }

 private:
  void grow(std::size_t workers) {
    const std::uint32_t now = wake_.load(std::memory_order_relaxed);  // a new worker's first loop is the next
    while (workers_.size() < workers) workers_.emplace_back([this, now] { serve(now); });
  }

  // Takes the chunks of loop g that are left, one at a time.
  void take_chunks(std::uint32_t g) {
    std::uint64_t t = ticket_.load(std::memory_order_acquire);
    for (;;) {
      if (generation_of(t) != g || next_of(t) >= chunks_of(t)) return;
      if (!ticket_.compare_exchange_weak(t, t + (std::uint64_t{1} << 16), std::memory_order_acq_rel,
                                         std::memory_order_acquire))
        continue;
      try {
        call_(fn_, next_of(t));
      } catch (...) {  // kept for the caller (run), the first one
        const std::lock_guard<std::mutex> lock(error_mutex_);
        if (!error_) error_ = std::current_exception();
        failed_.store(true, std::memory_order_release);
      }
      if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == chunks_of(t)) done_.notify_one();
      t = ticket_.load(std::memory_order_acquire);
    }
  }

  void serve(std::uint32_t seen) {
    in_team_call = true;
    for (;;) {
      wait_on(
          wake_, [&] { return wake_.load(std::memory_order_acquire) != seen; },
          may_spin_.load(std::memory_order_relaxed));
      seen = wake_.load(std::memory_order_acquire);
      if (stop_.load(std::memory_order_relaxed)) return;
      take_chunks(generation_of(ticket_.load(std::memory_order_acquire)));
    }
  }

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> ticket_{0};
  std::atomic<std::uint32_t> wake_{0};  // bumped for every loop: what a sleeping worker waits on
  std::atomic<std::uint32_t> done_{0};  // chunks of the current loop that have returned
  std::atomic<bool> stop_{false};
  std::atomic<bool> may_spin_{true};  // the team's threads fit on the cores
  std::atomic<bool> failed_{false};   // a chunk of the current loop threw: error_ holds the first exception
  std::mutex error_mutex_;
  std::exception_ptr error_;
  const int cores_ = usable_cores();
  std::uint32_t generation_ = 0;  // the caller's count of loops
  // The current loop: written before its ticket is published, read by whoever takes a chunk of it.
  void (*call_)(void*, std::size_t) = nullptr;
  void* fn_ = nullptr;
};

}  // namespace

void team_chunks_erased(std::size_t chunks, void (*call)(void*, std::size_t), void* fn) {
  if (in_team_call) {  // a loop inside a chunk: its chunks in turn, here
    for (std::size_t c = 0; c < chunks; ++c) call(fn, c);
    return;
  }
  static Team team;
  static std::mutex one_caller;  // the run's loop thread is the only caller; a second one waits
  const std::lock_guard<std::mutex> lock(one_caller);
  team.run(chunks, call, fn);
}

}  // namespace nappe
