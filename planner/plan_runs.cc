// The runs of `actsee plan`: the model and planner made once, N seeded
// episodes, their summary and the clairvoyant bounds.
#include "planner/plan_runs.h"

#include <algorithm>

#include "core/error.h"
#include "planner/policies.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"

namespace actsee::planner {

ObservationTable LoadTableArgument(const std::string& argument, const core::Catalog& catalog,
                                   int theta_levels) {
  if (argument == "builtin:synthetic") return MakeSyntheticTable(catalog, theta_levels);
  return ReadObservationTable(argument);
}

void CheckSceneFitsTable(const core::Scene& scene, const core::Catalog& catalog,
                         const ObservationTable& table, const std::string& scenario_name,
                         const std::string& table_name) {
  const auto& names = table.type_names();
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const std::string& name = catalog.type(scene.objects[o].type).name;
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(scenario_name + ": objects[" + std::to_string(o) + "].type " + name +
                       " is not in the table " + table_name);
    }
  }
}

bool PlanRunsOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (runs < 1) return fail("runs: must be >= 1, got " + std::to_string(runs));
  if (episode_seed && runs != 1) {
    return fail("runs: must be 1 with an episode seed, got " + std::to_string(runs));
  }
  if (step_cap < 1) return fail("step_cap: must be >= 1, got " + std::to_string(step_cap));
  return true;
}

std::string PlanText(const ClairvoyantResult& r) {
  std::string plan;
  for (const auto& a : r.plan) plan += (plan.empty() ? "" : " ") + ActionName(a);
  return r.stalls ? plan + " (last two repeated forever)" : plan;
}

PlanRunsSummary RunPlanRuns(const core::Catalog& catalog, const core::Shelf& shelf,
                            const core::Scene& scene, ObservationTable table,
                            const RobotPlannerOptions& planner, const PlanRunsOptions& options,
                            const std::string& scenario_name, const std::string& table_name,
                            const EpisodeRunner& runner,
                            const std::function<void(const ObjectSearchModel&)>& model_hook) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("plan options: " + why);
  if (!planner.IsValid(&why)) throw InputError("planner options: " + why);
  CheckSceneFitsTable(scene, catalog, table, scenario_name, table_name);
  const ObjectSearchModel model(catalog, shelf, std::move(table), scene.target_type,
                                ToModelOptions(planner));
  const SearchState truth = model.FromScene(scene);
  PlanRunsSummary summary;
  summary.clairvoyant = ClairvoyantValue(model, truth);
  ClairvoyantOptions unfiltered;
  unfiltered.moves = ClairvoyantMoves::kUnfiltered;
  summary.clairvoyant_unfiltered = ClairvoyantValue(model, truth, unfiltered);

  const std::unique_ptr<SearchPolicy> policy = MakeRobotPolicy(planner, model);
  const bool is_despot = planner.planner == "despot";
  if (model_hook) model_hook(model);
  EpisodeOptions episode_options;
  episode_options.step_cap = options.step_cap;
  episode_options.record_trace = options.record_trace;
  EpisodeStatsBuilder stats;
  for (int run = 0; run < options.runs; ++run) {
    const RunSeeds seeds = options.episode_seed ? SeedsOfEpisode(*options.episode_seed)
                                                : SeedsOfRun(options.seed, run);
    policy->Reseed(seeds.policy);
    EpisodeResult r = runner ? runner(model, truth, *policy, run, seeds.episode, episode_options)
                             : RunEpisode(model, truth, *policy, seeds.episode, episode_options);
    stats.Add(OutcomeOf(r));
    summary.episodes.push_back(std::move(r));
  }
  static_cast<EpisodeStats&>(summary) = stats.Finish();
  summary.despot = ToDespotOptions(planner);
  summary.is_despot = is_despot;
  summary.target_prior = planner.target_prior;
  summary.discount = model.discount();
  summary.rewards = model.rewards();
  summary.episode_seed = options.episode_seed;
  return summary;
}

}  // namespace actsee::planner
