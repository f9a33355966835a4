// The train drivers' worker pool: independent fits pulled from a shared
// counter by a few threads. An exception in a worker (a fit refusing its
// data) must reach the caller as the InputError it is, not end the process
// in std::terminate, so it is caught there and rethrown after the join.
#pragma once

#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace actsee::train::internal {

// Runs work() on `threads` threads, the calling thread among them; once all
// have returned, rethrows the first exception any of them threw.
inline void RunOnThreads(int threads, const std::function<void()>& work) {
  std::mutex mutex;
  std::exception_ptr failure;
  auto guarded = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(guarded);
  guarded();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace actsee::train::internal
