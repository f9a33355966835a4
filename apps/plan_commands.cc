// `actsee plan`: runs a planner of the registry (planner/registry.h) on a
// scene file for N seeded runs of the one episode loop, observations
// sampled from an observation table or made by perception in the loop, and
// prints the summary (text or one JSON object) beside the clairvoyant bound.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/yaml/world_files.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/policies.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "apps/perception_plan.h"

namespace actsee::apps {
namespace {

// The table argument: `builtin:synthetic` builds planner/synthetic_table.h's
// table in memory; any other value is a path to a binary table, read by
// planner/table_reader.h (whose messages name the file and the field).
planner::ObservationTable LoadTableArgument(const std::string& argument, const core::Catalog& catalog,
                                            const core::Shelf& shelf) {
  if (argument == "builtin:synthetic") return planner::MakeSyntheticTable(catalog, shelf.theta_levels);
  return planner::ReadObservationTable(argument);
}

struct PlanArgs {
  WorldOptions world;
  std::string table;
  std::string scenario;
  std::string planner = "despot";
  int runs = 100;
  std::uint64_t seed = 1;
  std::string trials;   // parsed by hand so that a bad budget is exit 1
  std::string time_ms;
  std::string max_nodes;  // DESPOT's node pools; empty: from the budget (planner::ObjectSearchNodePool)
  int scenarios = planner::DefaultDespotOptions().num_scenarios;
  int depth = planner::DefaultDespotOptions().max_depth;
  int rollout = planner::DefaultDespotOptions().max_rollout_steps;
  int expand = 0;  // moves a DESPOT node expands: 0 all, N the top N by utility
  int step_cap = 30;
  bool json = false;
  std::string trace_path;
  PerceptionPlanArgs perception;  // --perception models/ (apps/perception_plan.h)
};

int ParseBudget(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw InputError(flag + ": expected a whole number, got '" + text + "'");
  }
  if (value < 1 || value > 100000000) {
    throw InputError(flag + ": must be between 1 and 100000000, got " + text);
  }
  return static_cast<int>(value);
}

// A reading in a trace: the table type's name, "not_seen", or null (no reading).
nlohmann::ordered_json ReadingJson(int reading, const planner::ObservationTable& table) {
  if (reading >= 0) return table.type_names()[reading];
  if (reading == planner::kNotSeen) return "not_seen";
  return nullptr;
}

// What a look was and did, per object (issue 13 item 5): the reading, the
// view key and observation cell, whether the belief fused it, the
// classifier's probabilities (perception) and the posterior after it.
nlohmann::ordered_json LookJson(const planner::LookRecord& look, const planner::ObjectSearchModel& model) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  const core::Catalog& catalog = model.catalog();
  for (std::size_t o = 0; o < look.readings.size() && o < look.outcomes.size(); ++o) {
    nlohmann::ordered_json entry = {{"reading", ReadingJson(look.readings[o], model.table())},
                                    {"view_key", look.view_keys[o]},
                                    {"cell", look.cells[o]},
                                    {"look", planner::LookOutcomeName(look.outcomes[o])}};
    if (o < look.p_type.size() && !look.p_type[o].empty()) {
      nlohmann::ordered_json svm = nlohmann::ordered_json::object();
      for (std::size_t t = 0; t < look.p_type[o].size() && static_cast<int>(t) < catalog.size(); ++t) {
        svm[catalog.type(static_cast<int>(t)).name] = look.p_type[o][t];
      }
      entry["svm_p"] = std::move(svm);
    }
    nlohmann::ordered_json posterior = nlohmann::ordered_json::object();
    for (std::size_t t = 0; t < look.posterior[o].size(); ++t) {
      if (look.posterior[o][t] > 0.0) posterior[catalog.type(static_cast<int>(t)).name] = look.posterior[o][t];
    }
    entry["posterior"] = std::move(posterior);
    objects.push_back(std::move(entry));
  }
  return objects;
}

// The run's first line: the prior and the first look, before any action.
nlohmann::ordered_json InitialTraceLine(int run, const planner::EpisodeResult& r, const planner::ObjectSearchModel& model) {
  return {{"run", run}, {"step", nullptr}, {"prior", r.prior}, {"look", LookJson(r.first_look, model)}};
}

nlohmann::ordered_json TraceLine(int run, const planner::TraceStep& t, const planner::ObjectSearchModel& model) {
  nlohmann::ordered_json observed = nlohmann::ordered_json::array();
  for (int o : t.observed_types) observed.push_back(ReadingJson(o, model.table()));
  nlohmann::ordered_json line = {{"run", run},         {"step", t.step},       {"action", planner::ActionName(t.action)},
                                 {"reward", t.reward}, {"observed", observed}, {"p_target", t.p_target},
                                 {"planning_ms", t.planning_ms}};
  if (!t.search_status.empty()) line["search_status"] = t.search_status;
  if (!t.look.outcomes.empty()) line["look"] = LookJson(t.look, model);
  return line;
}

// "MOVE_INSIDE(1, 10, 5) DECLARE_FIND(0)"; a plan that moves forever ends
// with "(repeated)".
std::string PlanText(const planner::ClairvoyantResult& r) {
  std::string plan;
  for (const auto& a : r.plan) plan += (plan.empty() ? "" : " ") + planner::ActionName(a);
  return r.stalls ? plan + " (last two repeated forever)" : plan;
}

void RunPlan(const PlanArgs& args) {
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  if (!planner::IsPlannerName(args.planner)) {
    throw InputError("--planner: unknown planner '" + args.planner + "' (expected " + planner::PlannerNameList() + ")");
  }
  if (args.runs < 1) throw InputError("--runs: must be >= 1, got " + std::to_string(args.runs));
  if (args.scenarios < 1) throw InputError("--scenarios: must be >= 1, got " + std::to_string(args.scenarios));
  if (args.depth < 1) throw InputError("--depth: must be >= 1, got " + std::to_string(args.depth));
  if (args.rollout < 0) throw InputError("--rollout: must be >= 0, got " + std::to_string(args.rollout));
  if (args.expand < 0) throw InputError("--expand: must be >= 0, got " + std::to_string(args.expand));
  if (args.step_cap < 1) throw InputError("--step-cap: must be >= 1, got " + std::to_string(args.step_cap));
  planner::PolicyOptions policy_options;
  planner::DespotOptions& despot_options = policy_options.despot;
  despot_options.num_scenarios = args.scenarios;
  despot_options.max_depth = args.depth;
  despot_options.max_rollout_steps = args.rollout;
  if (!args.trials.empty() && !args.time_ms.empty()) {
    throw InputError("--trials and --time-ms: give one budget, not both");
  }
  if (!args.trials.empty()) {
    despot_options.max_trials = ParseBudget("--trials", args.trials);
  } else if (!args.time_ms.empty()) {
    despot_options.time_per_step = std::chrono::milliseconds(ParseBudget("--time-ms", args.time_ms));
  }
  if (!args.max_nodes.empty()) {
    const int nodes = ParseBudget("--max-nodes", args.max_nodes);
    if (nodes > planner::kMaxNodePool) {
      throw InputError("--max-nodes: at most " + std::to_string(planner::kMaxNodePool) + ", got " + args.max_nodes);
    }
    policy_options.max_nodes = nodes;
  }
  const planner::DespotOptions effective = planner::EffectiveDespotOptions(policy_options);
  const core::Scene scene = yaml::LoadScene(args.scenario, catalog, shelf);
  planner::ObservationTable table = LoadTableArgument(args.table, catalog, shelf);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const std::string& name = catalog.type(scene.objects[o].type).name;
    const auto& names = table.type_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(args.scenario + ": objects[" + std::to_string(o) + "].type " + name +
                       " is not in the table " + args.table);
    }
  }
  planner::ObjectSearchOptions model_options;
  model_options.max_expanded_moves = args.expand;
  const planner::ObjectSearchModel model(catalog, shelf, std::move(table), scene.target_type, model_options);
  const planner::SearchState truth = model.FromScene(scene);
  const planner::ClairvoyantResult clairvoyant = planner::ClairvoyantValue(model, truth);
  planner::ClairvoyantOptions unfiltered_options;
  unfiltered_options.moves = planner::ClairvoyantMoves::kUnfiltered;
  const planner::ClairvoyantResult unfiltered = planner::ClairvoyantValue(model, truth, unfiltered_options);

  const std::unique_ptr<planner::SearchPolicy> policy = planner::MakePolicy(args.planner, model, policy_options);
  const bool is_despot = args.planner == "despot";

  std::unique_ptr<PerceptionPlan> perception = MakePerceptionPlan(args.perception, model, args.world);
  planner::EpisodeOptions episode_options;
  episode_options.step_cap = args.step_cap;
  episode_options.record_trace = !args.trace_path.empty();
  std::vector<double> rewards;
  int successes = 0, cap_hits = 0, memory_full_steps = 0;
  long long steps = 0;
  double planning_ms = 0.0;
  std::ostringstream trace;
  for (int run = 0; run < args.runs; ++run) {
    const planner::RunSeeds seeds = planner::SeedsOfRun(args.seed, run);
    policy->Reseed(seeds.policy);
    const planner::EpisodeResult r =
        perception ? perception->Run(model, truth, *policy, run, seeds.episode, episode_options)
                   : planner::RunEpisode(model, truth, *policy, seeds.episode, episode_options);
    memory_full_steps += r.memory_full_steps;
    rewards.push_back(r.discounted_reward);
    successes += r.success ? 1 : 0;
    cap_hits += r.step_cap_hit ? 1 : 0;
    steps += r.steps;
    planning_ms += r.planning_ms;
    if (episode_options.record_trace) trace << InitialTraceLine(run, r, model).dump() << "\n";
    for (const planner::TraceStep& t : r.trace) trace << TraceLine(run, t, model).dump() << "\n";
  }
  double mean = 0.0;
  for (double r : rewards) mean += r;
  mean /= rewards.size();
  double var = 0.0;
  for (double r : rewards) var += (r - mean) * (r - mean);
  const double stddev = rewards.size() > 1 ? std::sqrt(var / (rewards.size() - 1)) : 0.0;
  if (!args.trace_path.empty()) WriteFileAtomically(args.trace_path, trace.str());

  const double mean_steps = static_cast<double>(steps) / args.runs;
  const double ms_per_step = steps > 0 ? planning_ms / steps : 0.0;
  if (args.json) {
    nlohmann::ordered_json out = {{"planner", args.planner},
                                  {"scenario", args.scenario},
                                  {"runs", args.runs},
                                  {"mean_discounted_reward", mean},
                                  {"std_discounted_reward", stddev},
                                  {"success_rate", static_cast<double>(successes) / args.runs},
                                  {"mean_steps", mean_steps},
                                  {"mean_planning_ms_per_step", ms_per_step},
                                  {"clairvoyant_value", clairvoyant.value},
                                  {"step_cap_hits", cap_hits},
                                  {"clairvoyant_exact", clairvoyant.exact},
                                  {"clairvoyant_plan", PlanText(clairvoyant)},
                                  {"clairvoyant_unfiltered_value", unfiltered.value},
                                  {"clairvoyant_unfiltered_exact", unfiltered.exact},
                                  {"clairvoyant_unfiltered_plan", PlanText(unfiltered)},
                                  {"memory_full_steps", memory_full_steps},
                                  {"max_nodes", is_despot ? effective.max_value_nodes : 0}};
    if (is_despot) {
      out["despot"] = {{"scenarios_k", effective.num_scenarios},
                       {"depth", effective.max_depth},
                       {"rollout_steps", effective.max_rollout_steps}};
      if (effective.max_trials) {
        out["despot"]["trials_per_step"] = *effective.max_trials;
      } else {
        out["despot"]["ms_per_step"] =
            std::chrono::duration_cast<std::chrono::milliseconds>(effective.time_per_step).count();
        out["despot"]["budget_depends_on_the_machine"] = true;
      }
    }
    if (perception) perception->AddToJson(&out);
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << fmt::format("{} on {}: {} runs\n", args.planner, args.scenario, args.runs);
  std::cout << fmt::format("  mean discounted reward {:.2f} (std {:.2f}), success rate {:.2f}\n", mean, stddev,
                           static_cast<double>(successes) / args.runs);
  std::cout << fmt::format("  mean steps {:.2f}, planning {:.2f} ms per step, step cap hit {} times\n",
                           mean_steps, ms_per_step, cap_hits);
  if (is_despot) {
    std::cout << fmt::format("  DESPOT node pools {} value and {} action nodes; {} of {} steps filled one{}\n",
                             effective.max_value_nodes, effective.max_action_nodes, memory_full_steps, steps,
                             memory_full_steps > 0 ? " (raise --max-nodes)" : "");
  }
  if (perception) std::cout << perception->Summary();
  std::cout << fmt::format("  clairvoyant value {:.2f}{}: {}\n", clairvoyant.value,
                           clairvoyant.exact ? "" : " (not exact)", PlanText(clairvoyant));
  std::cout << fmt::format("  clairvoyant value without the action filter {:.2f}{}: {}\n", unfiltered.value,
                           unfiltered.exact ? "" : " (not exact)", PlanText(unfiltered));
}

}  // namespace

void AddPlanCommands(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* plan = app.add_subcommand(
      "plan", "run a planner on a scene for N seeded runs, observations sampled from a table (or made by "
              "perception in the loop with --perception)");
  plan->add_option("--table", args->table,
                   "observation table (.ptab), or builtin:synthetic for the built-in synthetic table")
      ->required();
  plan->add_option("--scenario", args->scenario, "scene file (YAML)")->required();
  plan->add_option("--planner", args->planner, planner::PlannerNameList() + " (default despot)");
  plan->add_option("--runs", args->runs, "number of runs (default 100)");
  plan->add_option("--seed", args->seed, "seed of the runs (default 1)");
  plan->add_option("--trials", args->trials, "DESPOT budget: trials per step (reproducible)");
  plan->add_option("--time-ms", args->time_ms,
                   "DESPOT budget: milliseconds per step on the steady clock (default 1000; what that buys "
                   "depends on the machine, so give --trials for reproducible runs)");
  plan->add_option("--max-nodes", args->max_nodes,
                   "DESPOT value- and action-node pools, allocated up front (default from the budget: 8000 "
                   "per trial or 3000 per ms, at least 100000; ~110 bytes a node); a step that fills one "
                   "stops its search early and is counted in memory_full_steps");
  plan->add_option("--scenarios", args->scenarios,
                   "DESPOT scenarios K (default " + std::to_string(args->scenarios) + ")");
  plan->add_option("--depth", args->depth, "DESPOT search depth (default " + std::to_string(args->depth) + ")");
  plan->add_option("--rollout", args->rollout,
                   "DESPOT default-policy steps per rollout (default " + std::to_string(args->rollout) + ")");
  plan->add_option("--expand", args->expand,
                   "moves a DESPOT node expands: 0 every feasible move (default), N the top N by utility "
                   "(10: the paper's setting)");
  plan->add_option("--step-cap", args->step_cap, "steps after which a run is cut off (default 30)");
  plan->add_flag("--json", args->json, "print one JSON object on stdout");
  plan->add_option("--trace", args->trace_path,
                   "write every step (action, reward, observation, P(target) per object) as JSON lines");
  AddPerceptionOptions(*plan, args->perception, false);
  args->world.AddTo(*plan);
  plan->callback([args] { RunPlan(*args); });
}

}  // namespace actsee::apps
