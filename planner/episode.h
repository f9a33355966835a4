// One simulated run of a planner on a scene (DESIGN.md section 7,
// "Episodes"): the world's true types are hidden from the planner; each step
// the world returns one cluster per object on the shelf (its position and a
// type drawn from the table at the object's occlusion level), in a shuffled
// order; the clusters are associated with the tracked objects by the
// Hungarian algorithm on distance, and the belief is updated.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/belief.h"
#include "planner/object_search.h"
#include "planner/policies.h"

namespace actsee::planner {

struct EpisodeOptions {
  // Ends runs that loop. 30 steps: the paper's cases need at most 4, and
  // 0.95^30 = 0.21, so anything later counts little.
  int step_cap = 30;
  bool record_trace = false;
};

struct TraceStep {
  int step = 0;
  SearchAction action;
  double reward = 0.0;
  double planning_ms = 0.0;
  std::vector<int> observed_types;  // table indices after the action; -1 when gone
  std::vector<double> p_target;     // per object, after the update
};

struct EpisodeResult {
  double discounted_reward = 0.0;
  bool success = false;  // ended by a correct declaration
  bool step_cap_hit = false;
  int steps = 0;
  double planning_ms = 0.0;  // total over the steps
  std::vector<TraceStep> trace;
};

// @pre truth is a valid state of the model (FromScene).
EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth, SearchPolicy& policy,
                         std::uint64_t seed, const EpisodeOptions& options = {});

}  // namespace actsee::planner
