// The perception episode loop: observe through the pipeline, act, apply.
#include "perception/perception_episode.h"

#include <chrono>
#include <random>

#include "core/rewards.h"

namespace actsee::perception {
namespace {

void Count(const Perception& p, PerceptionEpisodeResult* r) {
  r->failure_steps += p.counts.any_failure() ? 1 : 0;
  r->merges += p.counts.merges;
  r->splits += p.counts.splits;
  r->misses += p.counts.misses;
  r->association_errors += p.counts.association_errors;
  r->detected_merges += p.counts.detected_merges;
}

}  // namespace

PerceptionEpisodeResult RunPerceptionEpisode(const planner::ObjectSearchModel& model,
                                             const planner::SearchState& truth, planner::SearchPolicy& policy,
                                             PerceptionObserver& observer, std::uint64_t seed,
                                             const planner::EpisodeOptions& options) {
  PerceptionEpisodeResult result;
  planner::EpisodeResult& episode = result.episode;
  std::mt19937_64 rng(seed);
  planner::SearchState world = truth;
  planner::TypeBelief belief(model, world);
  Perception seen = observer.Observe(world, rng);
  Count(seen, &result);
  belief.Update(world, seen.observed_table_types);
  const bool fail_on_merge = observer.options().on_failure == FailurePolicy::kFail;
  double discount = 1.0;
  for (int step = 0; step < options.step_cap; ++step) {
    if (fail_on_merge && seen.counts.detected_merges > 0) {
      result.ended_by_failure = true;
      episode.steps = step;
      return result;
    }
    const planner::SearchState view = belief.MostLikely(world);
    const auto started = std::chrono::steady_clock::now();
    const planner::SearchAction action = policy.Act(belief, view, step);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    PerceptionStep record;
    if (options.record_trace) {
      record.before = seen;
      record.world_before = world;
      const auto p = belief.TargetProbabilities();
      record.p_target_before.assign(p.begin(), p.begin() + belief.num_objects());
      record.step.step = step;
      record.step.action = action;
      record.step.planning_ms = ms;
    }
    double reward = 0.0;
    const bool terminal = model.Apply(world, action, &reward);
    episode.discounted_reward += discount * reward;
    episode.planning_ms += ms;
    episode.steps = step + 1;
    discount *= core::kDiscount;
    if (options.record_trace) record.step.reward = reward;
    if (terminal) {
      episode.success = reward == core::kRewardFindCorrect || reward == core::kRewardNoneCorrect;
      if (options.record_trace) {
        const auto p = belief.TargetProbabilities();
        record.step.p_target.assign(p.begin(), p.begin() + belief.num_objects());
        result.trace.push_back(std::move(record));
      }
      return result;
    }
    seen = observer.Observe(world, rng);
    Count(seen, &result);
    belief.Update(world, seen.observed_table_types);
    if (options.record_trace) {
      record.step.observed_types = seen.observed_table_types;
      const auto p = belief.TargetProbabilities();
      record.step.p_target.assign(p.begin(), p.begin() + belief.num_objects());
      result.trace.push_back(std::move(record));
    }
  }
  episode.step_cap_hit = true;
  return result;
}

}  // namespace actsee::perception
