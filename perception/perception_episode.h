// One episode with perception in the loop (issue 8): as planner/episode.h's
// RunEpisode, except that each step's observation is made by the
// PerceptionObserver from the true scene rather than sampled from the table.
// The planner's own model (and so its belief update) is unchanged.
#pragma once

#include <cstdint>
#include <vector>

#include "perception/observer.h"
#include "planner/episode.h"

namespace actsee::perception {

struct PerceptionStep {
  planner::TraceStep step;       // as the table-sampled trace records it
  Perception before;             // what was seen before the step's action
  std::vector<double> p_target_before;  // per tracked object, when acting
  planner::SearchState world_before;    // the true state when acting
};

struct PerceptionEpisodeResult {
  planner::EpisodeResult episode;
  // Steps whose observation held a segmentation failure (ground truth).
  int failure_steps = 0;
  int merges = 0, splits = 0, misses = 0, association_errors = 0, detected_merges = 0;
  // The episode was ended by FailurePolicy::kFail.
  bool ended_by_failure = false;
  std::vector<PerceptionStep> trace;  // when options.record_trace
};

PerceptionEpisodeResult RunPerceptionEpisode(const planner::ObjectSearchModel& model,
                                             const planner::SearchState& truth, planner::SearchPolicy& policy,
                                             PerceptionObserver& observer, std::uint64_t seed,
                                             const planner::EpisodeOptions& options = {});

}  // namespace actsee::perception
