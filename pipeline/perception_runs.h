// `actsee plan --perception models/` as a library: the runs of one planner on
// one scene through perception in the loop (perception/perception_source.h),
// with their segmentation counts and, when asked, one picture per run.
// The command line (apps/perception_plan.h) and the Python module's
// actsee.plan both run it, so the two give the same numbers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "perception/perception_source.h"
#include "pipeline/benchmark.h"
#include "planner/episode.h"
#include "planner/object_search.h"
#include "planner/policies.h"

namespace actsee::pipeline {

// What the runs' looks did: the keys of `actsee plan --json`'s "perception".
struct PerceptionRunCounts {
  int runs = 0;
  int segmentation_failure_runs = 0;              // runs with a look that held a failure
  int failed_runs_with_segmentation_failure = 0;  // of those, the unsuccessful ones
  int runs_ended_by_segmentation_failure = 0;     // FailurePolicy::kFail ended them
  int merges = 0, splits = 0, misses = 0, association_errors = 0, detected_merges = 0;
};

class PerceptionRuns {
 public:
  // An observer on `model` (its catalog, shelf and table) from the setup's
  // models; with a setup.pictures_dir, one PNG per run there (the folder is
  // made). @throws InputError naming the model file that does not fit, or
  // the pictures folder that cannot be made.
  PerceptionRuns(const planner::ObjectSearchModel& model, const PerceptionSetup& setup);

  // One run of the one episode loop (planner/episode.h) through the
  // perception source; its picture is written here.
  planner::EpisodeResult Run(const planner::ObjectSearchModel& model,
                             const planner::SearchState& truth, planner::SearchPolicy& policy,
                             int run, std::uint64_t seed, const planner::EpisodeOptions& options);
  const PerceptionRunCounts& counts() const { return counts_; }

 private:
  std::string pictures_dir_;
  std::unique_ptr<perception::PerceptionSource> source_;
  PerceptionRunCounts counts_;
};

// CheckPerceptionSetup against the model's world, table and target, then the
// runs. @throws InputError naming the model directory and what does not fit.
std::unique_ptr<PerceptionRuns> MakePerceptionRuns(const PerceptionSetup& setup,
                                                   const planner::ObjectSearchModel& model,
                                                   const std::string& table_path);

}  // namespace actsee::pipeline
