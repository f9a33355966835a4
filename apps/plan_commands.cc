// `actsee plan`: runs a planner of the registry (planner/registry.h) on a
// scene file for N seeded runs of the one episode loop (planner/plan_runs.h,
// shared with the Python module), observations sampled from an observation
// table or made by perception in the loop, and prints the summary (text or
// one JSON object) beside the clairvoyant bound.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/perception_plan.h"
#include "apps/world_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/yaml/world_files.h"
#include "pipeline/plan_json.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/plan_runs.h"
#include "planner/policies.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"

namespace actsee::apps {
namespace {

struct PlanArgs {
  WorldOptions world;
  std::string table;
  std::string scenario;
  std::string planner = "despot";
  int runs = 100;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> episode_seed;  // --episode-seed: one run, a CSV row's seed
  std::string trials;                         // parsed by hand so that a bad budget is exit 1
  std::string time_ms;
  std::string
      max_nodes;  // DESPOT's node pools; empty: from the budget (planner::ObjectSearchNodePool)
  int scenarios = planner::DefaultDespotOptions().num_scenarios;
  int depth = planner::DefaultDespotOptions().max_depth;
  int rollout = planner::DefaultDespotOptions().max_rollout_steps;
  int expand = 0;  // moves a DESPOT node expands: 0 all, N the top N by utility
  int step_cap = 30;
  std::string target_prior;  // --target-prior; empty: uniform (ParseTargetPrior)
  std::string discount;      // --discount; empty: 0.95 (ParseDiscount)
  std::string rewards;       // --rewards FILE; empty: the paper's (ParseRewards)
  bool json = false;
  std::string trace_path;
  PerceptionPlanArgs perception;  // --perception models/ (apps/perception_plan.h)
};

// The planner's options from the flags, each checked (naming the flag).
planner::RobotPlannerOptions PlannerOptionsOf(const PlanArgs& args) {
  if (!planner::IsPlannerName(args.planner)) {
    throw InputError("--planner: unknown planner '" + args.planner + "' (expected " +
                     planner::PlannerNameList() + ")");
  }
  if (args.runs < 1) throw InputError("--runs: must be >= 1, got " + std::to_string(args.runs));
  if (args.scenarios < 1)
    throw InputError("--scenarios: must be >= 1, got " + std::to_string(args.scenarios));
  if (args.depth < 1) throw InputError("--depth: must be >= 1, got " + std::to_string(args.depth));
  if (args.rollout < 0)
    throw InputError("--rollout: must be >= 0, got " + std::to_string(args.rollout));
  if (args.expand < 0)
    throw InputError("--expand: must be >= 0, got " + std::to_string(args.expand));
  if (args.step_cap < 1)
    throw InputError("--step-cap: must be >= 1, got " + std::to_string(args.step_cap));
  // The runs themselves are planner/plan_runs.h's, which the Python module's
  // actsee.plan calls too: the same numbers for the same arguments.
  planner::RobotPlannerOptions planner_options;
  planner_options.planner = args.planner;
  planner_options.scenarios = args.scenarios;
  planner_options.depth = args.depth;
  planner_options.rollout = args.rollout;
  planner_options.expand = args.expand;
  planner_options.target_prior = ParseTargetPrior(args.target_prior);
  planner_options.discount = ParseDiscount(args.discount);
  planner_options.rewards = ParseRewards(args.rewards);
  planner_options.seed = args.seed;
  if (!args.trials.empty() && !args.time_ms.empty()) {
    throw InputError("--trials and --time-ms: give one budget, not both");
  }
  if (!args.trials.empty()) {
    planner_options.trials = ParseBudgetCount("--trials", args.trials);
  } else if (!args.time_ms.empty()) {
    planner_options.time_ms = ParseBudgetCount("--time-ms", args.time_ms);
  }
  if (!args.max_nodes.empty()) {
    // At most planner::kMaxNodePool: a usage error at parse time (RequireBudgetsAtMost).
    planner_options.max_nodes = ParseBudgetCount("--max-nodes", args.max_nodes);
  }
  return planner_options;
}

// The text summary: rewards, steps, DESPOT's pools, perception's counts and
// the clairvoyant bound.
void PrintSummary(const PlanArgs& args, const planner::PlanRunsSummary& s,
                  const PerceptionPlan* perception) {
  long long steps = 0;
  for (const planner::EpisodeResult& e : s.episodes) steps += e.steps;
  const planner::DespotOptions& effective = s.despot;
  std::cout << fmt::format("{} on {}: {} runs{}\n", args.planner, args.scenario, args.runs,
                           s.episode_seed ? fmt::format(", episode seed {}", *s.episode_seed) : "");
  std::cout << fmt::format(
      "  mean discounted reward {:.2f} (std {:.2f}; discount {}{}), success rate {:.2f}\n",
      s.mean_discounted_reward, s.std_discounted_reward, s.discount,
      s.rewards == core::Rewards::Paper() ? "" : "; rewards " + s.rewards.Describe(),
      s.success_rate);
  std::cout << fmt::format(
      "  mean steps {:.2f}, planning {:.2f} ms per step, step cap hit {} times\n", s.mean_steps,
      s.mean_planning_ms_per_step, s.step_cap_hits);
  if (s.is_despot) {
    std::cout << fmt::format(
        "  DESPOT node pools {} value and {} action nodes; {} of {} steps filled one{}\n",
        effective.max_value_nodes, effective.max_action_nodes, s.memory_full_steps, steps,
        s.memory_full_steps > 0 ? " (raise --max-nodes)" : "");
  }
  if (perception) std::cout << perception->Summary();
  std::cout << fmt::format("  clairvoyant value {:.2f}{}: {}\n", s.clairvoyant.value,
                           s.clairvoyant.exact ? "" : " (not exact)",
                           planner::PlanText(s.clairvoyant));
  std::cout << fmt::format("  clairvoyant value without the action filter {:.2f}{}: {}\n",
                           s.clairvoyant_unfiltered.value,
                           s.clairvoyant_unfiltered.exact ? "" : " (not exact)",
                           planner::PlanText(s.clairvoyant_unfiltered));
}

void RunPlan(const PlanArgs& args) {
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  const planner::RobotPlannerOptions planner_options = PlannerOptionsOf(args);
  planner::PlanRunsOptions runs_options;
  runs_options.runs = args.runs;
  runs_options.seed = args.seed;
  runs_options.episode_seed = args.episode_seed;
  runs_options.step_cap = args.step_cap;
  runs_options.record_trace = !args.trace_path.empty();
  const core::Scene scene = yaml::LoadScene(args.scenario, catalog, shelf);
  planner::ObservationTable table =
      planner::LoadTableArgument(args.table, catalog, shelf.theta_levels);
  const planner::ObservationTable trace_table =
      table;  // the trace names readings after RunPlanRuns has the table

  std::unique_ptr<PerceptionPlan> perception;
  const auto make_perception = [&](const planner::ObjectSearchModel& model) {
    perception = MakePerceptionPlan(args.perception, model, args.world, args.table);
  };
  const planner::EpisodeRunner runner =
      [&](const planner::ObjectSearchModel& model, const planner::SearchState& truth,
          planner::SearchPolicy& policy, int run, std::uint64_t seed,
          const planner::EpisodeOptions& options) {
        return perception ? perception->Run(model, truth, policy, run, seed, options)
                          : planner::RunEpisode(model, truth, policy, seed, options);
      };
  const planner::PlanRunsSummary s =
      planner::RunPlanRuns(catalog, shelf, scene, std::move(table), planner_options, runs_options,
                           args.scenario, args.table, runner, make_perception);
  if (!args.trace_path.empty()) {
    WriteFileAtomically(args.trace_path, pipeline::PlanTraceJsonLines(s, catalog, trace_table));
  }
  if (args.json) {
    // One writer of this document, which actsee.plan in Python parses too.
    const pipeline::PlanPerceptionJson looks =
        perception ? perception->JsonPart() : pipeline::PlanPerceptionJson{};
    std::cout << pipeline::PlanJson(args.planner, args.scenario, args.runs, s,
                                    perception ? &looks : nullptr)
              << "\n";
    return;
  }
  PrintSummary(args, s, perception.get());
}

}  // namespace

void AddPlanCommands(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* plan = app.add_subcommand(
      "plan",
      "run a planner on a scene for N seeded runs, observations sampled from a table (or made by "
      "perception in the loop with --perception)");
  plan->add_option(
          "--table", args->table,
          "observation table (.ptab), or builtin:synthetic for the built-in synthetic table")
      ->required();
  plan->add_option("--scenario", args->scenario, "scene file (YAML)")->required();
  plan->add_option("--planner", args->planner, planner::PlannerNameList() + " (default despot)");
  plan->add_option("--runs", args->runs, "number of runs (default 100)");
  CLI::Option* seed = AddSeedOption(*plan, args->seed, "seed of the runs (default 1)");
  auto episode_seed = std::make_shared<std::uint64_t>(0);
  AddSeedOption(*plan, *episode_seed,
                "one run with this episode seed (policy seed SplitMix64 of it): the run of the "
                "table1_runs.csv row whose seed column it is; --runs is 1 (another count is a "
                "usage error)",
                "--episode-seed")
      ->excludes(seed);
  plan->add_option("--trials", args->trials, "DESPOT budget: trials per step (reproducible)");
  plan->add_option(
      "--time-ms", args->time_ms,
      "DESPOT budget: milliseconds per step on the steady clock (default 1000; what that buys "
      "depends on the machine, so give --trials for reproducible runs)");
  plan->add_option(
      "--max-nodes", args->max_nodes,
      "DESPOT value- and action-node pools, reserved up front and resident only as far as a "
      "search fills them (default from the budget: 8000 "
      "per trial or 3000 per ms, at least 100000; ~110 bytes a node); a step that fills one "
      "stops its search early and is counted in memory_full_steps");
  plan->add_option("--scenarios", args->scenarios,
                   "DESPOT scenarios K (default " + std::to_string(args->scenarios) + ")");
  plan->add_option("--depth", args->depth,
                   "DESPOT search depth (default " + std::to_string(args->depth) + ")");
  plan->add_option(
      "--rollout", args->rollout,
      "DESPOT default-policy steps per rollout (default " + std::to_string(args->rollout) + ")");
  plan->add_option(
      "--expand", args->expand,
      "moves a DESPOT node expands: 0 every feasible move at the root and the top 10 worth making "
      "below it (default), N the top N by utility at every node (10: the paper's setting)");
  plan->add_option("--step-cap", args->step_cap, "steps after which a run is cut off (default 30)");
  AddTargetPriorOption(*plan, args->target_prior);
  AddDiscountOption(*plan, args->discount);
  AddRewardsOption(*plan, args->rewards);
  plan->add_flag("--json", args->json, "print one JSON object on stdout");
  plan->add_option(
      "--trace", args->trace_path,
      "write every step (action, reward, observation, P(target) per object) as JSON lines");
  AddPerceptionOptions(*plan, args->perception, false);
  args->world.AddTo(*plan);
  RequireAtLeast(
      *plan, 1,
      {"--runs", "--trials", "--time-ms", "--max-nodes", "--scenarios", "--depth", "--step-cap"});
  RequireAtLeast(*plan, 0, {"--rollout", "--expand"});
  RequireBudgetsAtMost(*plan);
  RefuseDirectories(*plan, {"--table", "--scenario"});
  plan->callback([plan, args, episode_seed] {
    if (plan->count("--episode-seed") > 0) {
      if (plan->count("--runs") > 0 && args->runs != 1) {
        throw CLI::ValidationError(
            "--runs", "must be 1 with --episode-seed, got " + std::to_string(args->runs));
      }
      args->runs = 1;
      args->episode_seed = *episode_seed;
    }
    CheckOutputsApart(*plan, {"--trace", "--pictures"}), RunPlan(*args);
  });
}

}  // namespace actsee::apps
