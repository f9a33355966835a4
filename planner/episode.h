// One simulated run of a planner on a scene (docs/design.md section 7,
// "Episodes"), the one episode loop of the toolkit: the world's
// true types are hidden from the planner; each step the policy acts, the
// action is applied to the hidden world, an ObservationSource (table-sampled
// or perception in the loop) looks at the result and the belief fuses it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/belief.h"
#include "planner/object_search.h"
#include "planner/observation_source.h"
#include "planner/policies.h"

namespace actsee::planner {

struct EpisodeOptions {
  // Ends runs that loop. 30 steps: the paper's cases need at most 4, and
  // 0.95^30 = 0.21, so anything later counts little.
  int step_cap = 30;
  bool record_trace = false;
};

// What one look did, for traces: per tracked object.
struct LookRecord {
  std::vector<int> readings;       // as the source gave them (a table type, kNotSeen, kNoReading)
  std::vector<ViewKey> view_keys;  // ObjectSearchModel::ViewKeyOf (0: off the shelf)
  std::vector<int> cells;          // ObservationCell at the object's true type (-1: off the shelf)
  std::vector<LookOutcome> outcomes;           // what the belief did with each reading
  std::vector<std::vector<double>> p_type;     // the source's classifier distribution (empty: none)
  std::vector<std::vector<double>> posterior;  // P(catalog type) per object after the fusion
  // P(confusable pose, z = 1) per object after the fusion (TypeBelief::
  // ConfusedProbability; 0 throughout where the table has no confusion).
  std::vector<double> p_confused;
  // The world's z per object (StepObservation::confused; empty when the
  // source has none).
  std::vector<std::uint8_t> world_confused;
};

struct TraceStep {
  int step = 0;
  SearchAction action;
  double reward = 0.0;
  double planning_ms = 0.0;
  // The policy's search status ("" for a policy without a search).
  std::string search_status;
  SearchState world_before;             // the true state when acting
  std::vector<double> p_target_before;  // per object, when acting
  std::vector<int> observed_types;      // the readings after the action (empty after the last)
  std::vector<double> p_target;         // per object, after the update
  LookRecord look;                      // the look after the action (empty after the last)
};

// How an episode ended: by which declaration, or by the step cap or the
// source before any. Set in the one place the loop ends (RunEpisode).
enum class EpisodeEnd : std::int8_t {
  kFound,        // DECLARE_FIND of the target
  kNoneRight,    // DECLARE_NONE with no target on the shelf
  kFoundWrong,   // DECLARE_FIND of anything else (-10 000)
  kNoneWrong,    // DECLARE_NONE while the target is on the shelf (-250)
  kStepCap,      // EpisodeOptions::step_cap steps without a declaration
  kSourceEnded,  // StepObservation::end_episode
};
inline constexpr int kEpisodeEndCount = 6;
static_assert(static_cast<int>(EpisodeEnd::kSourceEnded) == kEpisodeEndCount - 1);

// "found", "none_right", "wrong_find", "none_wrong", "step_cap", "source_ended":
// the names of the files and the JSON.
const char* EpisodeEndName(EpisodeEnd end);
// The end of that name; none for another string.
std::optional<EpisodeEnd> EpisodeEndOf(const std::string& name);
// Whether the end is a correct declaration (EpisodeResult::success()).
inline bool IsSuccess(EpisodeEnd end) {
  return end == EpisodeEnd::kFound || end == EpisodeEnd::kNoneRight;
}

// Runs per EpisodeEnd, indexed by its value.
using EpisodeEndCounts = std::array<int, kEpisodeEndCount>;

// Steps per SearchStatus, indexed by its value.
using SearchStatusCounts = std::array<int, kSearchStatusCount>;

struct EpisodeResult {
  double discounted_reward = 0.0;
  // The one stored word on how the run ended; the three questions below are
  // asked of it, so that no second field can disagree with it.
  EpisodeEnd end = EpisodeEnd::kStepCap;
  bool success() const { return IsSuccess(end); }  // a correct declaration
  bool step_cap_hit() const { return end == EpisodeEnd::kStepCap; }
  bool ended_by_source() const { return end == EpisodeEnd::kSourceEnded; }
  int steps = 0;
  double planning_ms = 0.0;   // total over the steps
  int memory_full_steps = 0;  // steps whose search filled a node pool
  SearchStatusCounts search_status_steps{};
  // The source's counts, summed over the looks, in the order first seen.
  std::vector<std::pair<std::string, long long>> source_counts;
  std::vector<TraceStep> trace;
  // With record_trace: P(target) per object before any look (the prior),
  // and the first look (before the first action).
  std::vector<double> prior;
  LookRecord first_look;
};

// @pre truth is a valid state of the model (FromScene).
EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth,
                         SearchPolicy& policy, ObservationSource& source, std::uint64_t seed,
                         const EpisodeOptions& options = {});

// With observations sampled from the model's table (TableObservationSource).
EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth,
                         SearchPolicy& policy, std::uint64_t seed,
                         const EpisodeOptions& options = {});

}  // namespace actsee::planner
