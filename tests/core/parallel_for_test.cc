// The one thread pool (core/parallel_for.h): every index runs once, results
// written by index do not depend on the thread count, a worker's calls never
// overlap, and the lowest failing index's exception reaches the caller after
// every worker has stopped.
#include "core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/splitmix64.h"

namespace actsee::core {
namespace {

TEST(ParallelFor, WorkerCountIsTheThreadsCappedByTheIndices) {
  EXPECT_EQ(WorkerCount(0, 4), 0);
  EXPECT_EQ(WorkerCount(-3, 4), 0);
  EXPECT_EQ(WorkerCount(3, 16), 3);
  EXPECT_EQ(WorkerCount(100, 4), 4);
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_EQ(WorkerCount(100, 0), std::min(100, ResolveThreads(0)));
}

TEST(ParallelFor, RunsEveryIndexExactlyOnceOnValidWorkers) {
  for (int threads : {1, 2, 4, 7}) {
    const std::int64_t n = 2000;
    std::vector<std::atomic<int>> calls(n);
    std::atomic<bool> bad_worker{false};
    const int workers = WorkerCount(n, threads);
    ParallelFor(n, threads, [&](int worker, std::int64_t i) {
      if (worker < 0 || worker >= workers) bad_worker = true;
      ++calls[static_cast<std::size_t>(i)];
    });
    EXPECT_FALSE(bad_worker) << threads << " threads";
    for (std::int64_t i = 0; i < n; ++i)
      ASSERT_EQ(calls[static_cast<std::size_t>(i)], 1) << "index " << i;
  }
}

TEST(ParallelFor, NoIndicesRunsNothing) {
  int calls = 0;
  ParallelFor(
      0, 4, [&](int, std::int64_t) { ++calls; }, [&](std::int64_t, std::int64_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// A result that depends on its index alone (a seeded stream per index, with
// per-worker scratch state) comes out byte for byte the same for 1 and N
// threads.
TEST(ParallelFor, OneThreadAndManyGiveTheSameResults) {
  const auto run = [](int threads) {
    const std::int64_t n = 500;
    std::vector<std::uint64_t> out(n);
    std::vector<std::vector<std::uint64_t>> scratch(
        static_cast<std::size_t>(WorkerCount(n, threads)));
    ParallelFor(n, threads, [&](int worker, std::int64_t i) {
      std::vector<std::uint64_t>& s = scratch[static_cast<std::size_t>(worker)];
      s.clear();
      std::uint64_t x = SplitMix64(static_cast<std::uint64_t>(i));
      for (int k = 0; k < 100 + static_cast<int>(i % 37); ++k) s.push_back(x = SplitMix64(x));
      std::uint64_t sum = 0;
      for (std::uint64_t v : s) sum ^= v;
      out[static_cast<std::size_t>(i)] = sum;
    });
    return out;
  };
  const std::vector<std::uint64_t> one = run(1);
  EXPECT_EQ(run(3), one);
  EXPECT_EQ(run(8), one);
}

TEST(ParallelFor, AWorkersCallsNeverOverlap) {
  const int threads = 4;
  std::vector<std::atomic<int>> busy(threads);
  std::atomic<bool> overlap{false};
  ParallelFor(4000, threads, [&](int worker, std::int64_t) {
    if (busy[static_cast<std::size_t>(worker)].fetch_add(1) != 0) overlap = true;
    for (volatile int k = 0; k < 200; ++k) {
    }
    --busy[static_cast<std::size_t>(worker)];
  });
  EXPECT_FALSE(overlap);
}

TEST(ParallelFor, ProgressCountsUpByOneAndIsNeverCalledTwiceAtOnce) {
  const std::int64_t n = 3000;
  std::vector<std::int64_t> seen;
  std::atomic<int> inside{0};
  bool overlap = false, wrong_total = false;
  ParallelFor(
      n, 4, [](int, std::int64_t) {},
      [&](std::int64_t done, std::int64_t total) {
        if (inside.fetch_add(1) != 0) overlap = true;
        if (total != n) wrong_total = true;
        seen.push_back(done);
        --inside;
      });
  EXPECT_FALSE(overlap);
  EXPECT_FALSE(wrong_total);
  ASSERT_EQ(static_cast<std::int64_t>(seen.size()), n);
  for (std::int64_t i = 0; i < n; ++i) ASSERT_EQ(seen[static_cast<std::size_t>(i)], i + 1);
}

// Indices 300 and 700 throw. Whatever the thread count, the caller gets
// index 300's exception (a serial loop's), with its type, every index below
// 300 has run, and no body is still running when it arrives.
TEST(ParallelFor, TheLowestFailingIndexsExceptionReachesTheCallerAfterAllWorkersStop) {
  for (int threads : {1, 2, 4, 8}) {
    const std::int64_t n = 1000;
    std::vector<std::atomic<int>> calls(n);
    std::atomic<int> running{0};
    int running_at_catch = -1;
    std::string what;
    try {
      ParallelFor(n, threads, [&](int, std::int64_t i) {
        ++running;
        ++calls[static_cast<std::size_t>(i)];
        for (volatile int k = 0; k < 2000; ++k) {
        }
        --running;
        if (i == 300 || i == 700) throw InputError("index " + std::to_string(i));
      });
    } catch (const InputError& e) {
      running_at_catch = running;
      what = e.what();
    }
    EXPECT_EQ(what, "index 300") << threads << " threads";
    EXPECT_EQ(running_at_catch, 0) << threads << " threads";
    for (std::int64_t i = 0; i <= 300; ++i)
      ASSERT_EQ(calls[static_cast<std::size_t>(i)], 1) << "index " << i;
    for (std::int64_t i = 301; i < n; ++i)
      ASSERT_LE(calls[static_cast<std::size_t>(i)], 1) << "index " << i;
  }
}

TEST(ParallelFor, NoIndexStartsAfterAFailureOnOneThread) {
  int calls = 0;
  EXPECT_THROW(ParallelFor(100, 1,
                           [&](int, std::int64_t i) {
                             ++calls;
                             if (i == 5) throw std::runtime_error("five");
                           }),
               std::runtime_error);
  EXPECT_EQ(calls, 6);
}

TEST(ParallelFor, AThrowingProgressHookCountsAsItsIndexsFailure) {
  EXPECT_THROW(ParallelFor(
                   50, 3, [](int, std::int64_t) {},
                   [](std::int64_t done, std::int64_t) {
                     if (done == 10) throw InputError("progress");
                   }),
               InputError);
}

}  // namespace
}  // namespace actsee::core
