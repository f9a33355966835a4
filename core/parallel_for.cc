// ParallelFor: an atomic counter hands out indices to std::threads; the
// first failure by index wins (core/parallel_for.h).
#include "core/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace actsee::core {

int ResolveThreads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int WorkerCount(std::int64_t n, int threads) {
  if (n <= 0) return 0;
  return static_cast<int>(std::min<std::int64_t>(ResolveThreads(threads), n));
}

namespace {

// What the workers share: the next index, the stop flag, and (under the
// mutex) the progress count and the lowest-index failure.
struct Pool {
  std::int64_t n = 0;
  const ParallelBody* body = nullptr;
  const ParallelProgress* progress = nullptr;
  std::atomic<std::int64_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::int64_t done = 0;
  std::int64_t failed_index = 0;
  std::exception_ptr failure;

  void Fail(std::int64_t index, std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure || index < failed_index) {
      failure = std::move(e);
      failed_index = index;
    }
    stop = true;
  }

  // Once stop is seen no index is taken; an index taken always runs, so
  // every index below a failing one has run.
  void Work(int worker) {
    while (!stop) {
      const std::int64_t index = next.fetch_add(1);
      if (index >= n) return;
      try {
        (*body)(worker, index);
        if (*progress) {
          std::lock_guard<std::mutex> lock(mutex);
          (*progress)(++done, n);
        }
      } catch (...) {
        Fail(index, std::current_exception());
      }
    }
  }
};

}  // namespace

void ParallelFor(std::int64_t n, int threads, const ParallelBody& body,
                 const ParallelProgress& progress) {
  const int workers = WorkerCount(n, threads);
  if (workers == 0) return;
  Pool pool;
  pool.n = n;
  pool.body = &body;
  pool.progress = &progress;
  std::vector<std::thread> spawned;
  spawned.reserve(static_cast<std::size_t>(workers - 1));
  try {
    for (int w = 1; w < workers; ++w) spawned.emplace_back([&pool, w] { pool.Work(w); });
  } catch (...) {
    // No thread to be had: the ones started finish what they hold, then
    // the caller sees the system_error.
    pool.Fail(-1, std::current_exception());
  }
  pool.Work(0);
  for (std::thread& t : spawned) t.join();
  if (pool.failure) std::rethrow_exception(pool.failure);
}

}  // namespace actsee::core
