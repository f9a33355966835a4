// The one aggregation of episodes (episode_stats.h).
#include "planner/episode_stats.h"

#include <algorithm>
#include <cmath>

namespace actsee::planner {

EpisodeOutcome OutcomeOf(const EpisodeResult& e) {
  EpisodeOutcome r;
  r.reward = e.discounted_reward;
  r.end = e.end;
  r.steps = e.steps;
  r.memory_full_steps = e.memory_full_steps;
  r.planning_ms = e.planning_ms;
  r.search_status_steps = e.search_status_steps;
  r.source_counts = e.source_counts;
  return r;
}

long long CountOf(const EpisodeOutcome& e, const std::string& name) {
  long long total = 0;
  for (const auto& [n, v] : e.source_counts) total += n == name ? v : 0;
  return total;
}

void EpisodeStatsBuilder::Add(const EpisodeOutcome& e) {
  rewards_.push_back(e.reward);
  steps_ += e.steps;
  planning_ms_ += e.planning_ms;
  successes_ += e.success() ? 1 : 0;
  stats_.step_cap_hits += e.step_cap_hit() ? 1 : 0;
  ++stats_.ends[static_cast<int>(e.end)];
  stats_.memory_full_steps += e.memory_full_steps;
  for (int k = 0; k < kSearchStatusCount; ++k)
    stats_.search_status_steps[k] += e.search_status_steps[k];
  for (const auto& [name, value] : e.source_counts) {
    auto it = std::find_if(stats_.source_counts.begin(), stats_.source_counts.end(),
                           [&name = name](const auto& entry) { return entry.first == name; });
    if (it == stats_.source_counts.end()) {
      stats_.source_counts.emplace_back(name, value);
    } else {
      it->second += value;
    }
  }
  const bool had_failure = CountOf(e, "segmentation_failure_steps") > 0;
  stats_.runs_with_failure += had_failure ? 1 : 0;
  stats_.failed_runs_with_failure += had_failure && !e.success() ? 1 : 0;
  stats_.runs_ended_by_source += e.ended_by_source() ? 1 : 0;
}

EpisodeStats EpisodeStatsBuilder::Finish() const {
  EpisodeStats s = stats_;
  s.runs = static_cast<int>(rewards_.size());
  if (rewards_.empty()) return s;
  const double n = static_cast<double>(rewards_.size());
  double sum = 0.0;
  for (double r : rewards_) sum += r;
  s.mean_discounted_reward = sum / n;
  double var = 0.0;
  for (double r : rewards_) {
    var += (r - s.mean_discounted_reward) * (r - s.mean_discounted_reward);
  }
  s.std_discounted_reward = rewards_.size() > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;
  s.success_rate = static_cast<double>(successes_) / n;
  s.mean_steps = static_cast<double>(steps_) / n;
  s.mean_planning_ms_per_step = steps_ > 0 ? planning_ms_ / static_cast<double>(steps_) : 0.0;
  return s;
}

}  // namespace actsee::planner
