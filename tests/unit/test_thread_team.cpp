// The run's thread team (exec/thread_team.hpp): every chunk of a loop runs once at every
// thread count, a loop's chunks are fixed by the loop alone, reductions combine the chunks in
// chunk order, a loop inside a chunk runs on its caller, and the team follows the thread count
// up and down.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <new>
#include <numeric>
#include <vector>

#include "exec/thread_team.hpp"

namespace {

using namespace nappe;

struct Threads {
  int saved = omp_get_max_threads();
  explicit Threads(int n) { omp_set_num_threads(n); }
  ~Threads() { omp_set_num_threads(saved); }
};

// Every index of [0, n) visited exactly once.
void expect_each_once(std::size_t n) {
  std::vector<int> seen(n, 0);
  parallel_for(n, [&](std::size_t i) { ++seen[i]; });
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(seen[i], 1) << "index " << i << " of " << n;
}

TEST(ThreadTeam, ParallelForVisitsEveryIndexOnceAtEveryThreadCount) {
  for (int t : {1, 2, 3, 4, 2, 1}) {  // the team grows, then serves fewer threads than it has
    const Threads threads(t);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, kTeamChunkMin - 1, 2 * kTeamChunkMin, std::size_t{100003}})
      expect_each_once(n);
  }
}

TEST(ThreadTeam, EveryChunkRunsOnce) {
  const Threads threads(2);
  std::vector<std::atomic<int>> runs(37);
  for (int k = 0; k < 2000; ++k) team_chunks(runs.size(), [&](std::size_t c) { runs[c]++; });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 2000);
}

// A chunk that throws (std::bad_alloc under a memory limit): the other chunks still run, the
// exception reaches the caller once every chunk has returned (it used to leave the workers in a
// loop whose function had gone: a segfault under ulimit -v), and the team serves the next loop.
TEST(ThreadTeam, AChunksExceptionReachesTheCallerAfterEveryChunk) {
  for (int t : {2, 3}) {
    const Threads threads(t);
    for (std::size_t bad : {std::size_t{0}, std::size_t{5}, std::size_t{36}}) {
      std::vector<std::atomic<int>> runs(37);
      EXPECT_THROW(team_chunks(runs.size(),
                               [&](std::size_t c) {
                                 runs[c]++;
                                 if (c == bad) throw std::bad_alloc();
                               }),
                   std::bad_alloc);
      for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
      std::atomic<int> after{0};
      team_chunks(runs.size(), [&](std::size_t) { after++; });
      EXPECT_EQ(after.load(), 37);
    }
  }
}

TEST(ThreadTeam, ChunksDependOnTheLoopNotOnWhoTakesThem) {
  const Threads threads(2);
  const std::size_t n = 100 * kTeamChunkMin;
  EXPECT_EQ(light_chunks(n), 2 * kChunksPerThread);
  EXPECT_EQ(light_chunks(kTeamChunkMin - 1), 1u);  // a short loop stays on its caller
  std::vector<std::size_t> first(light_chunks(n), n);
  team_chunks(first.size(), [&](std::size_t c) { first[c] = chunk_begin(n, c, first.size()); });
  for (std::size_t c = 1; c < first.size(); ++c) EXPECT_GT(first[c], first[c - 1]);
}

TEST(ThreadTeam, RangesFollowTheirBounds) {
  const Threads threads(2);
  const std::vector<std::size_t> bounds{0, 7, 7, 20};  // an empty range among them
  std::vector<int> seen(20, 0);
  team_for_ranges(bounds, [&](std::size_t i) { ++seen[i]; });
  EXPECT_EQ(std::accumulate(seen.begin(), seen.end(), 0), 20);
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(ThreadTeam, ReduceCombinesTheChunksInChunkOrder) {
  const Threads threads(3);
  const std::size_t n = 100 * kTeamChunkMin;
  // The chunks' first indices, in the order they were combined: ascending.
  const std::vector<std::size_t> firsts = parallel_reduce(
      n, std::vector<std::size_t>{}, [](std::size_t lo, std::size_t) { return std::vector<std::size_t>{lo}; },
      [](std::vector<std::size_t> a, const std::vector<std::size_t>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
      });
  ASSERT_EQ(firsts.size(), 3 * kChunksPerThread);
  for (std::size_t c = 0; c < firsts.size(); ++c) EXPECT_EQ(firsts[c], chunk_begin(n, c, firsts.size()));
  const double largest = parallel_reduce(
      n, 0.0,
      [](std::size_t lo, std::size_t hi) {
        double m = 0;
        for (std::size_t i = lo; i < hi; ++i) m = std::max(m, static_cast<double>(i));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  EXPECT_EQ(largest, static_cast<double>(n - 1));
}

TEST(ThreadTeam, ALoopInsideAChunkRunsOnItsCaller) {
  const Threads threads(2);
  std::vector<std::atomic<int>> inner(4 * 4);
  team_chunks(4, [&](std::size_t outer) { team_chunks(4, [&](std::size_t c) { inner[4 * outer + c]++; }); });
  for (const auto& c : inner) EXPECT_EQ(c.load(), 1);
}

}  // namespace
