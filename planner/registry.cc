// MakePolicy, the DESPOT defaults and the run seeds.
#include "planner/registry.h"

#include <algorithm>

#include "core/error.h"

namespace actsee::planner {

DespotOptions DefaultDespotOptions() {
  DespotOptions o;
  o.num_scenarios = 100;
  o.max_depth = 20;
  o.max_rollout_steps = 3;
  o.lambda = 0.01;
  o.xi = 0.95;
  o.max_particles = 1000000;
  o.max_trials.reset();
  o.time_per_step = std::chrono::milliseconds(1000);
  return o;
}

bool PolicyOptions::IsValid(std::string* why) const {
  if (max_nodes < 0 || max_nodes > kMaxNodePool) {
    *why = "max_nodes must be between 0 (from the budget) and " + std::to_string(kMaxNodePool) +
           ", got " + std::to_string(max_nodes);
    return false;
  }
  return despot.IsValid(why);
}

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = {"despot", "greedy", "out-only"};
  return names;
}

bool IsPlannerName(const std::string& name) {
  const auto& names = PlannerNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string PlannerNameList() {
  std::string out;
  for (const std::string& n : PlannerNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

DespotOptions EffectiveDespotOptions(const PolicyOptions& options) {
  DespotOptions o = options.despot;
  const int nodes = options.max_nodes > 0 ? options.max_nodes : ObjectSearchNodePool(o);
  o.max_value_nodes = nodes;
  o.max_action_nodes = nodes;
  return o;
}

std::unique_ptr<SearchPolicy> MakePolicy(const std::string& name, const ObjectSearchModel& model,
                                         const PolicyOptions& options) {
  if (!IsPlannerName(name)) {
    throw InputError("unknown planner '" + name + "' (expected one of " + PlannerNameList() + ")");
  }
  if (name == "greedy") return std::make_unique<GreedyPolicy>(model);
  if (name == "out-only") return std::make_unique<OutOnlyPolicy>(model);
  std::string why;
  if (!options.IsValid(&why)) throw InputError("despot options: " + why);
  return std::make_unique<DespotPolicy>(model, EffectiveDespotOptions(options), 1);
}

RunSeeds SeedsOfRun(std::uint64_t seed, int run) {
  return SeedsOfEpisode(internal::SplitMix64(seed * 1000003ULL + static_cast<std::uint64_t>(run)));
}

RunSeeds SeedsOfEpisode(std::uint64_t episode) {
  RunSeeds s;
  s.episode = episode;
  s.policy = internal::SplitMix64(episode);
  return s;
}

}  // namespace actsee::planner
