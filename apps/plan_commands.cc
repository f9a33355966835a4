// `actsee plan`: runs a planner (despot, greedy, out-only) on a scene file
// for N seeded runs, observations sampled from an observation table, and
// prints the summary (text or one JSON object) beside the clairvoyant bound.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/yaml/world_files.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/policies.h"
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
  int scenarios = 100;
  int depth = 20;
  int rollout = 3;
  int expand = 0;  // moves a DESPOT node expands: 0 all, N the top N by utility
  int step_cap = 30;
  bool json = false;
  std::string trace_path;
  PerceptionPlanArgs perception;  // --perception models/ (apps/perception_plan.h)
};

constexpr long kMaxNodes = 20000000;  // --max-nodes at most (~2.2 GB of nodes)

// DespotPolicy that counts the steps whose search filled a pool.
class PoolWatch : public planner::SearchPolicy {
 public:
  explicit PoolWatch(planner::DespotPolicy& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  planner::SearchAction Act(const planner::TypeBelief& belief, const planner::SearchState& geometry,
                            int step) override {
    const planner::SearchAction a = inner_.Act(belief, geometry, step);
    if (inner_.last_result().status == planner::SearchStatus::kMemoryFull) ++memory_full_steps;
    return a;
  }
  int memory_full_steps = 0;

 private:
  planner::DespotPolicy& inner_;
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

nlohmann::ordered_json TraceLine(int run, const planner::TraceStep& t, const planner::ObservationTable& table) {
  nlohmann::ordered_json observed = nlohmann::ordered_json::array();
  for (int o : t.observed_types) {
    observed.push_back(o >= 0 ? nlohmann::ordered_json(table.type_names()[o]) : nlohmann::ordered_json());
  }
  return {{"run", run},         {"step", t.step},         {"action", planner::ActionName(t.action)},
          {"reward", t.reward}, {"observed", observed},   {"p_target", t.p_target},
          {"planning_ms", t.planning_ms}};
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
  if (args.planner != "despot" && args.planner != "greedy" && args.planner != "out-only") {
    throw InputError("--planner: unknown planner '" + args.planner + "' (expected despot, greedy or out-only)");
  }
  if (args.runs < 1) throw InputError("--runs: must be >= 1, got " + std::to_string(args.runs));
  if (args.scenarios < 1) throw InputError("--scenarios: must be >= 1, got " + std::to_string(args.scenarios));
  if (args.depth < 1) throw InputError("--depth: must be >= 1, got " + std::to_string(args.depth));
  if (args.rollout < 0) throw InputError("--rollout: must be >= 0, got " + std::to_string(args.rollout));
  if (args.expand < 0) throw InputError("--expand: must be >= 0, got " + std::to_string(args.expand));
  if (args.step_cap < 1) throw InputError("--step-cap: must be >= 1, got " + std::to_string(args.step_cap));
  planner::DespotOptions despot_options;
  despot_options.num_scenarios = args.scenarios;
  despot_options.max_depth = args.depth;
  despot_options.max_rollout_steps = args.rollout;
  despot_options.max_particles = 1000000;
  if (!args.trials.empty() && !args.time_ms.empty()) {
    throw InputError("--trials and --time-ms: give one budget, not both");
  }
  if (!args.trials.empty()) {
    despot_options.max_trials = ParseBudget("--trials", args.trials);
  } else {
    const int ms = args.time_ms.empty() ? 1000 : ParseBudget("--time-ms", args.time_ms);
    despot_options.time_per_step = std::chrono::milliseconds(ms);
  }
  const int nodes = args.max_nodes.empty() ? planner::ObjectSearchNodePool(despot_options)
                                           : ParseBudget("--max-nodes", args.max_nodes);
  if (nodes > kMaxNodes) {
    throw InputError("--max-nodes: at most " + std::to_string(kMaxNodes) + ", got " + args.max_nodes);
  }
  despot_options.max_value_nodes = nodes;
  despot_options.max_action_nodes = nodes;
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

  std::unique_ptr<planner::SearchPolicy> policy;
  std::unique_ptr<planner::DespotPolicy> despot_policy;
  planner::DespotPolicy* despot = nullptr;
  PoolWatch* pools = nullptr;
  if (args.planner == "despot") {
    std::string why;
    if (!despot_options.IsValid(&why)) throw InputError("despot options: " + why);
    despot_policy = std::make_unique<planner::DespotPolicy>(model, despot_options, args.seed);
    despot = despot_policy.get();
    auto watch = std::make_unique<PoolWatch>(*despot);
    pools = watch.get();
    policy = std::move(watch);
  } else if (args.planner == "greedy") {
    policy = std::make_unique<planner::GreedyPolicy>(model);
  } else {
    policy = std::make_unique<planner::OutOnlyPolicy>(model);
  }

  std::unique_ptr<PerceptionPlan> perception = MakePerceptionPlan(args.perception, model, args.world);
  planner::EpisodeOptions episode_options;
  episode_options.step_cap = args.step_cap;
  episode_options.record_trace = !args.trace_path.empty();
  std::vector<double> rewards;
  int successes = 0, cap_hits = 0;
  long long steps = 0;
  double planning_ms = 0.0;
  std::ostringstream trace;
  for (int run = 0; run < args.runs; ++run) {
    const std::uint64_t run_seed = planner::internal::SplitMix64(args.seed * 1000003ULL + run);
    if (despot) despot->set_seed(planner::internal::SplitMix64(run_seed));
    const planner::EpisodeResult r =
        perception ? perception->Run(model, truth, *policy, run, run_seed, episode_options)
                   : planner::RunEpisode(model, truth, *policy, run_seed, episode_options);
    rewards.push_back(r.discounted_reward);
    successes += r.success ? 1 : 0;
    cap_hits += r.step_cap_hit ? 1 : 0;
    steps += r.steps;
    planning_ms += r.planning_ms;
    for (const planner::TraceStep& t : r.trace) trace << TraceLine(run, t, model.table()).dump() << "\n";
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
                                  {"memory_full_steps", pools ? pools->memory_full_steps : 0},
                                  {"max_nodes", args.planner == "despot" ? despot_options.max_value_nodes : 0}};
    if (perception) perception->AddToJson(&out);
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << fmt::format("{} on {}: {} runs\n", args.planner, args.scenario, args.runs);
  std::cout << fmt::format("  mean discounted reward {:.2f} (std {:.2f}), success rate {:.2f}\n", mean, stddev,
                           static_cast<double>(successes) / args.runs);
  std::cout << fmt::format("  mean steps {:.2f}, planning {:.2f} ms per step, step cap hit {} times\n",
                           mean_steps, ms_per_step, cap_hits);
  if (pools) {
    std::cout << fmt::format("  DESPOT node pools {} value and {} action nodes; {} of {} steps filled one{}\n",
                             despot_options.max_value_nodes, despot_options.max_action_nodes,
                             pools->memory_full_steps, steps,
                             pools->memory_full_steps > 0 ? " (raise --max-nodes)" : "");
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
      "plan", "run a planner on a scene for N seeded runs with observations sampled from a table");
  plan->add_option("--table", args->table,
                   "observation table (.ptab), or builtin:synthetic for the built-in synthetic table")
      ->required();
  plan->add_option("--scenario", args->scenario, "scene file (YAML)")->required();
  plan->add_option("--planner", args->planner, "despot, greedy or out-only (default despot)");
  plan->add_option("--runs", args->runs, "number of runs (default 100)");
  AddSeedOption(*plan, args->seed, "seed of the runs (default 1)");
  plan->add_option("--trials", args->trials, "DESPOT budget: trials per step (reproducible)");
  plan->add_option("--time-ms", args->time_ms, "DESPOT budget: milliseconds per step (default 1000)");
  plan->add_option("--max-nodes", args->max_nodes,
                   "DESPOT value- and action-node pools, allocated up front (default from the budget: 8000 "
                   "per trial or 3000 per ms, at least 100000; ~110 bytes a node); a step that fills one "
                   "stops its search early and is counted in memory_full_steps");
  plan->add_option("--scenarios", args->scenarios, "DESPOT scenarios K (default 100)");
  plan->add_option("--depth", args->depth, "DESPOT search depth (default 20)");
  plan->add_option("--rollout", args->rollout, "DESPOT default-policy steps per rollout (default 3)");
  plan->add_option("--expand", args->expand,
                   "moves a DESPOT node expands: 0 every feasible move (default), N the top N by utility "
                   "(10: the paper's setting)");
  plan->add_option("--step-cap", args->step_cap, "steps after which a run is cut off (default 30)");
  plan->add_flag("--json", args->json, "print one JSON object on stdout");
  plan->add_option("--trace", args->trace_path,
                   "write every step (action, reward, observation, P(target) per object) as JSON lines");
  AddPerceptionPlanOptions(*plan, args->perception);
  args->world.AddTo(*plan);
  RequireAtLeast(*plan, 1, {"--runs", "--trials", "--time-ms", "--max-nodes", "--scenarios", "--depth", "--step-cap"});
  RequireAtLeast(*plan, 0, {"--rollout", "--expand"});
  RefuseDirectories(*plan, {"--table", "--scenario"});
  plan->callback([plan, args] { CheckOutputsApart(*plan, {"--trace", "--pictures"}), RunPlan(*args); });
}

}  // namespace actsee::apps
