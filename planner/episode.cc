// The episode loop: act, apply to the hidden world, observe, associate,
// update the belief.
#include "planner/episode.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "planner/hungarian.h"

namespace actsee::planner {
namespace {

// The world's clusters in a shuffled order, associated back to the tracked
// objects; returns the observed table type of each tracked object.
std::vector<int> Observe(const ObjectSearchModel& model, const SearchState& world, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> u(world.num_objects);
  for (double& x : u) x = unit(rng);
  const std::vector<int> types = model.SampleObservedTypes(world, u);
  std::vector<int> present;
  for (int o = 0; o < world.num_objects; ++o) {
    if (world.objects[o].present) present.push_back(o);
  }
  std::vector<int> order(present.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const core::Shelf& shelf = model.shelf();
  std::vector<std::pair<double, double>> tracked, clusters;
  for (int o : present) {
    tracked.emplace_back(shelf.CellCentreXCm(world.objects[o].i), shelf.CellCentreYCm(world.objects[o].j));
  }
  for (int c : order) clusters.push_back(tracked[c]);
  const std::vector<int> cluster_of = AssociateByDistance(tracked, clusters);
  std::vector<int> observed(world.num_objects, -1);
  for (std::size_t t = 0; t < present.size(); ++t) {
    observed[present[t]] = types[present[order[cluster_of[t]]]];
  }
  return observed;
}

}  // namespace

EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth, SearchPolicy& policy,
                         std::uint64_t seed, const EpisodeOptions& options) {
  EpisodeResult result;
  std::mt19937_64 rng(seed);
  SearchState world = truth;
  TypeBelief belief(model, world);
  belief.Update(world, Observe(model, world, rng));
  double discount = 1.0;
  for (int step = 0; step < options.step_cap; ++step) {
    const SearchState view = belief.MostLikely(world);
    const auto started = std::chrono::steady_clock::now();
    const SearchAction action = policy.Act(belief, view, step);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    double reward = 0.0;
    const bool terminal = model.Apply(world, action, &reward);
    result.discounted_reward += discount * reward;
    result.planning_ms += ms;
    result.steps = step + 1;
    discount *= core::kDiscount;
    TraceStep record;
    if (options.record_trace) {
      record.step = step;
      record.action = action;
      record.reward = reward;
      record.planning_ms = ms;
    }
    if (terminal) {
      result.success = reward == core::kRewardFindCorrect || reward == core::kRewardNoneCorrect;
      if (options.record_trace) {
        const auto p = belief.TargetProbabilities();
        record.p_target.assign(p.begin(), p.begin() + belief.num_objects());
        result.trace.push_back(record);
      }
      return result;
    }
    const std::vector<int> observed = Observe(model, world, rng);
    belief.Update(world, observed);
    if (options.record_trace) {
      record.observed_types = observed;
      const auto p = belief.TargetProbabilities();
      record.p_target.assign(p.begin(), p.begin() + belief.num_objects());
      result.trace.push_back(record);
    }
  }
  result.step_cap_hit = true;
  return result;
}

}  // namespace actsee::planner
