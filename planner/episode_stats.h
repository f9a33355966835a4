// The statistics of N episodes of one planner on one scene, the one
// aggregation behind `actsee plan`'s summary and Table I's cells, so that the
// two (and the Python bindings) give the same numbers with the same
// arithmetic. Field names are the JSON keys both writers use.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "planner/episode.h"

namespace actsee::planner {

// One episode as the statistics see it.
struct EpisodeOutcome {
  double reward = 0.0;                    // discounted
  EpisodeEnd end = EpisodeEnd::kStepCap;  // the one stored word; the two below ask it
  bool success() const { return IsSuccess(end); }
  bool step_cap_hit() const { return end == EpisodeEnd::kStepCap; }
  bool ended_by_source() const { return end == EpisodeEnd::kSourceEnded; }
  int steps = 0;
  int memory_full_steps = 0;
  double planning_ms = 0.0;
  SearchStatusCounts search_status_steps{};
  // The source's counts (perception: failures), as the episode's; whether
  // the source ended it is `end`'s alone (ended_by_source).
  std::vector<std::pair<std::string, long long>> source_counts;
};

EpisodeOutcome OutcomeOf(const EpisodeResult& e);

struct EpisodeStats {
  int runs = 0;
  double mean_discounted_reward = 0.0;
  double std_discounted_reward = 0.0;  // sample standard deviation (n - 1)
  double success_rate = 0.0;
  double mean_steps = 0.0;
  double mean_planning_ms_per_step = 0.0;
  int step_cap_hits = 0;
  EpisodeEndCounts ends{};    // runs per EpisodeEnd
  int memory_full_steps = 0;  // steps whose DESPOT search filled a node pool
  SearchStatusCounts search_status_steps{};
  // The source's counts summed over the runs, in the order first seen; the
  // runs with a segmentation failure, of those the failed ones, and the runs
  // the source ended.
  std::vector<std::pair<std::string, long long>> source_counts;
  int runs_with_failure = 0, failed_runs_with_failure = 0, runs_ended_by_source = 0;
};

// Adds episodes one at a time, in run order; Finish gives their statistics
// (all zero for no episode).
class EpisodeStatsBuilder {
 public:
  void Add(const EpisodeOutcome& e);
  EpisodeStats Finish() const;

 private:
  EpisodeStats stats_;
  std::vector<double> rewards_;
  long long steps_ = 0;
  double planning_ms_ = 0.0;
  int successes_ = 0;
};

// The sum of the source counts of `e` named `name`.
long long CountOf(const EpisodeOutcome& e, const std::string& name);

}  // namespace actsee::planner
