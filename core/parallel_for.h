// The one thread pool of the toolkit: every stage that runs independent jobs
// in parallel (datagen's scenes, the train grids and folds, Table I's
// episodes, the dataset reports) runs them through ParallelFor, so that they
// share one exception policy and one rule for what the thread count changes.
#pragma once

#include <cstdint>
#include <functional>

namespace actsee::core {

// `requested` > 0 as given; <= 0: one per hardware thread (at least 1).
int ResolveThreads(int requested);

// How many workers ParallelFor(n, threads, ...) uses: min(threads, n), at
// least 1 (0 when n <= 0). Callers size per-worker state with it.
int WorkerCount(std::int64_t n, int threads);

using ParallelBody = std::function<void(int worker, std::int64_t index)>;
using ParallelProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// Runs body(worker, index) exactly once for each index in [0, n), on
// WorkerCount(n, threads) workers, the calling thread among them (worker 0).
// `worker` is in [0, WorkerCount) and no two calls with the same worker run
// at once, so per-worker state needs no lock. Indices are handed out in
// increasing order; a result that depends only on its index (written to its
// own slot) is therefore the same for every thread count.
//
// Exceptions: once a body throws, no further index is started; the bodies
// already running finish; then, on the calling thread, the exception of the
// lowest index that threw is rethrown. Every index below it has run, so this
// is the exception a serial loop would have thrown.
//
// `progress`, when set, is called after each index completes with the number
// done so far and n: from the worker threads, never two calls at once, with
// `done` increasing by one each call. An exception it throws counts as its
// index's. threads <= 0 is ResolveThreads(threads).
void ParallelFor(std::int64_t n, int threads, const ParallelBody& body,
                 const ParallelProgress& progress = {});

}  // namespace actsee::core
