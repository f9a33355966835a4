// `actsee evaluate confusion|position|tables`: the three dataset reports on a
// held-out test set, and `actsee benchmark`: the paper's Table I over the
// scenario files (docs/evaluate.md lists every file they write).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/perception_plan.h"
#include "apps/world_options.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/yaml/world_files.h"
#include "evaluate/dataset_reports.h"
#include "evaluate/table_one.h"
#include "evaluate/table_one_shards.h"
#include "pipeline/benchmark.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"

namespace actsee::apps {
namespace {

void AddCommon(CLI::App& command, evaluate::DatasetReportOptions& o) {
  command.add_option("--data", o.data_path, "held-out test dataset (HDF5, from actsee datagen)")
      ->required();
  command.add_option("--models", o.models_dir, "model directory (from actsee train)")->required();
  command
      .add_option("--out", o.out_dir,
                  "report directory; written whole (temporary directory + rename), an "
                  "existing one is replaced")
      ->required();
  command.add_option("--threads", o.threads, "classifier threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  command.add_flag("--allow-training-data", o.allow_training_data,
                   "evaluate even when --data is the models' training set (refused without: its "
                   "figures are not held out); the report records on_training_data: true");
}

void Print(const std::string& what, const evaluate::DatasetReportOptions& o,
           const evaluate::DatasetReportSummary& s) {
  std::cout << what << ": " << s.clusters << " clusters";
  if (s.merged_left_out > 0) std::cout << " (" << s.merged_left_out << " merged left out)";
  std::cout << ", " << s.headline << "; wrote " << o.out_dir << "\n";
}

struct BenchmarkArgs {
  WorldOptions world;
  std::string table;
  std::string scenarios_dir;
  std::string out_dir;
  std::string planners = "despot,greedy,out-only";
  int random_scenes = 100;
  evaluate::TableOneOptions options;
  std::string trials, time_ms,
      max_nodes;  // DESPOT's budget and pools (parsed by hand: a bad one is exit 1)
  int scenarios_k = 0, depth = 0;  // 0: the registry's default
  std::string target_prior;        // --target-prior; empty: uniform (ParseTargetPrior)
  std::string discount;            // --discount; empty: 0.95 (ParseDiscount)
  std::string rewards;             // --rewards FILE; empty: the paper's (ParseRewards)
  PerceptionPlanArgs perception;   // --perception models/ (apps/perception_plan.h)
  std::string shard;               // "I/N", empty: all
  // The --loop-check-* flags given (options.loop_check holds their values):
  // refused without --perception, whose runs alone are checked.
  std::vector<std::string> loop_check_flags;
};

constexpr const char* kLoopCheckFlags[] = {"--loop-check-min-views", "--loop-check-far-threshold"};

struct BenchmarkMergeArgs {
  std::string out_dir;
  std::vector<std::string> shards;
};

// What shards of one run must share besides the harness's settings.
evaluate::ShardContext ShardContextOf(const BenchmarkArgs& a) {
  return {{"catalog", a.world.catalog_path},
          {"shelf", a.world.shelf_path},
          {"camera", a.world.camera_path},
          {"random_scenes", std::to_string(a.random_scenes)},
          {"perception_models", a.perception.models},
          {"datagen_config", a.perception.datagen_config},
          {"on_segmentation_failure", a.perception.on_failure}};
}

void RunBenchmark(const BenchmarkArgs& args) {
  evaluate::CheckReportDirectory(args.out_dir);
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  evaluate::TableOneOptions options = args.options;
  options.planners.clear();
  std::stringstream list(args.planners);
  for (std::string name; std::getline(list, name, ',');) {
    if (!name.empty()) options.planners.push_back(name);
  }
  planner::DespotOptions& despot = options.policy.despot;
  if (!args.trials.empty() && !args.time_ms.empty())
    throw InputError("--trials and --time-ms: give one budget, not both");
  if (!args.time_ms.empty()) {
    despot.max_trials.reset();
    despot.time_per_step = std::chrono::milliseconds(ParseBudgetCount("--time-ms", args.time_ms));
  }
  if (!args.trials.empty()) despot.max_trials = ParseBudgetCount("--trials", args.trials);
  if (!args.max_nodes.empty())
    options.policy.max_nodes = ParseBudgetCount("--max-nodes", args.max_nodes);
  if (args.scenarios_k > 0) despot.num_scenarios = args.scenarios_k;
  if (args.depth > 0) despot.max_depth = args.depth;
  options.target_prior = ParseTargetPrior(args.target_prior);
  options.discount = ParseDiscount(args.discount);
  options.rewards = ParseRewards(args.rewards);
  options.shard = CheckedShard(args.shard);
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const planner::ObservationTable table =
      args.table == "builtin:synthetic" ? planner::MakeSyntheticTable(catalog, shelf.theta_levels)
                                        : planner::ReadObservationTable(args.table);
  auto scenarios = pipeline::LoadScenarios(args.scenarios_dir, catalog, shelf);
  const std::size_t files = scenarios.size();
  for (auto& s : evaluate::RandomScenarios(catalog, shelf, options.seed, args.random_scenes)) {
    scenarios.push_back(std::move(s));
  }
  evaluate::SourceFactory sources;
  evaluate::TracedRuns pictures;
  if (!args.perception.models.empty()) {
    if (args.table == "builtin:synthetic")
      throw InputError("--perception: needs a table file, not builtin:synthetic");
    options.mode = "perception";
    pipeline::PerceptionSetup setup = PerceptionSetupOf(args.perception, args.world);
    setup.pictures_dir = args.out_dir + ".partial-pictures";
    std::error_code ec;
    std::filesystem::remove_all(setup.pictures_dir, ec);
    pipeline::CheckPerceptionSetup(setup, catalog, shelf, table, args.table,
                                   scenarios.front().scene.target_type);
    sources = pipeline::PerceptionSources(setup);
    pictures = pipeline::PerceptionPictures(setup);
  } else {
    RefusePerceptionFlags(args.perception);
    if (!args.loop_check_flags.empty()) {
      throw InputError(args.loop_check_flags.front() +
                       ": needs --perception models/ (the table is checked on the "
                       "classifier's looks)");
    }
  }
  core::ProgressLine line("benchmark", "episodes", &std::cerr, ::isatty(STDERR_FILENO) != 0);
  const evaluate::TableOneResult result = evaluate::RunTableOne(
      catalog, shelf, table, scenarios, options,
      [&line](long long done, long long total) { line.Update(done, total); }, sources, pictures);
  line.Finish();
  std::vector<evaluate::ReportFile> out;
  if (options.shard.count > 1) {
    out.push_back({"shard.json", evaluate::ShardJson(result, scenarios, args.table, table,
                                                     ShardContextOf(args))});
  } else {
    out = evaluate::TableOneFiles(result, args.table);
  }
  AddPictureFiles(args.out_dir + ".partial-pictures", &out);
  evaluate::WriteReportDirectory(args.out_dir, out);
  std::cout << "benchmark (" << options.mode << "): " << files << " scenarios + "
            << args.random_scenes << " random scenes x " << options.planners.size()
            << " planners x " << options.runs << " runs"
            << (options.shard.count > 1 ? "; shard " + args.shard : std::string())
            << (options.rewards == core::Rewards::Paper()
                    ? std::string()
                    : "; rewards " + options.rewards.Describe())
            << "; wrote " << args.out_dir << "\n";
}

void RunBenchmarkMerge(const BenchmarkMergeArgs& args) {
  evaluate::CheckReportDirectory(args.out_dir);
  evaluate::MergedShards merged = evaluate::MergeShards(args.shards);
  std::vector<evaluate::ReportFile> out = evaluate::TableOneFiles(merged.result, merged.table_path);
  for (evaluate::ReportFile& f : merged.pictures) out.push_back(std::move(f));
  evaluate::WriteReportDirectory(args.out_dir, out);
  std::cout << "benchmark merge: " << args.shards.size() << " shards; wrote " << args.out_dir
            << "\n";
}

// `actsee evaluate confusion|position|tables`: the held-out reports.
void AddReportCommands(CLI::App& app) {
  CLI::App* evaluate =
      app.add_subcommand("evaluate",
                         "reports on held-out data: classifier confusion by occlusion, position "
                         "error, table calibration (JSON, CSV, PNG)");
  evaluate->require_subcommand(1);

  auto confusion_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* confusion = evaluate->add_subcommand(
      "confusion",
      "6x6 confusion of true against most likely type per occlusion level and per "
      "visib_fract tenth; accuracy (Wilson 95%) and macro-F1 (scene bootstrap 95%)");
  AddCommon(*confusion, *confusion_args);
  confusion
      ->add_option("--bootstrap", confusion_args->bootstrap_replicates,
                   "bootstrap replicates for the macro-F1 interval (default 1000)")
      ->check(CLI::Range(1, 100000));
  AddSeedOption(*confusion, confusion_args->seed, "bootstrap seed (default 1)");
  confusion->callback([confusion, confusion_args] {
    CheckOutputsApart(*confusion, {"--out"});
    Print("confusion", *confusion_args, evaluate::RunConfusionReport(*confusion_args));
  });

  auto position_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* position = evaluate->add_subcommand(
      "position",
      "MAE and RMSE (cm) of the position regressor by occlusion level against the "
      "cluster-centroid baseline, and the share in the right grid cell");
  AddCommon(*position, *position_args);
  position->callback([position, position_args] {
    CheckOutputsApart(*position, {"--out"});
    Print("position", *position_args, evaluate::RunPositionReport(*position_args));
  });

  auto tables_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* tables = evaluate->add_subcommand(
      "tables",
      "held-out log-likelihood of a table against add-one counts, reliability "
      "diagram, cells ranked by disagreement x sample count");
  AddCommon(*tables, *tables_args);
  tables->add_option("--table", tables_args->table_path, "observation table (.ptab)")->required();
  tables->add_option("--calib", tables_args->calib_path,
                     "calibration dataset for the add-one baseline (default: k-fold "
                     "cross-validation over the test scenes); refused when it is the SVM's "
                     "training set");
  tables->get_option("--allow-training-data")
      ->description(
          "evaluate even when --data is the SVM's training set or the table's calibration set, "
          "or --calib the SVM's training set (each refused without: not held out); the report "
          "records on_training_data, on_calibration_data or calibration_on_training_data: true");
  tables->add_option("--folds", tables_args->folds, "folds without --calib (default 5)")
      ->check(CLI::Range(2, 100));
  tables->callback([tables, tables_args] {
    CheckOutputsApart(*tables, {"--out"});
    Print("tables", *tables_args, evaluate::RunTablesReport(*tables_args));
  });
}

// `actsee benchmark` (Table I) and `actsee benchmark merge`. Over 100 lines: one
// statement per flag, in --help's order, which a split would only scatter.
void AddBenchmarkCommands(CLI::App& app) {
  auto bench = std::make_shared<BenchmarkArgs>();
  CLI::App* benchmark =
      app.add_subcommand("benchmark",
                         "the paper's Table I: every scenario x planner for N seeded runs "
                         "(mean discounted reward (std), success rate, clairvoyant bound)");
  // Required unless `benchmark merge` is given (checked in the callback).
  benchmark->add_option("--table", bench->table,
                        "observation table (.ptab), or builtin:synthetic (required)");
  benchmark->add_option(
      "--scenarios", bench->scenarios_dir,
      "directory of scene files (case1.yaml .. case8.yaml, others after) (required)");
  benchmark->add_option(
      "--out", bench->out_dir,
      "report directory (table1.md, .json, .csv, _runs.csv, _paired.csv, _timing.csv, .png; with "
      "--shard: shard.json), written whole (required)");
  benchmark->add_option("--runs", bench->options.runs, "runs per cell (default 100)");
  AddShardOption(*benchmark, bench->shard,
                 "I/N: run shard I of N (0-based, as datagen's) of the bounds and (planner, "
                 "scenario, run) cells and write "
                 "shard.json to --out; join the N with `actsee benchmark merge`");
  AddSeedOption(*benchmark, bench->options.seed, "seed (default 1; run r as actsee plan)");
  benchmark->add_option("--threads", bench->options.threads, "threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  benchmark->add_option(
      "--planners", bench->planners,
      "comma-separated planners, of " + planner::PlannerNameList() + " (default all)");
  benchmark->add_option("--trials", bench->trials,
                        "DESPOT budget: trials per step (default " +
                            std::to_string(planner::kDefaultTableOneTrials) +
                            "; a fixed budget is reproducible)");
  benchmark->add_option(
      "--time-ms", bench->time_ms,
      "DESPOT budget: milliseconds per step instead of trials (depends on the machine)");
  benchmark->add_option(
      "--max-nodes", bench->max_nodes,
      "DESPOT value- and action-node pools (default from the budget, as actsee plan)");
  benchmark
      ->add_option("--scenarios-k", bench->scenarios_k,
                   "DESPOT scenarios K (default " +
                       std::to_string(planner::DefaultDespotOptions().num_scenarios) + ")")
      ->check(CLI::Range(1, 1000000));
  benchmark
      ->add_option("--depth", bench->depth,
                   "DESPOT search depth (default " +
                       std::to_string(planner::DefaultDespotOptions().max_depth) + ")")
      ->check(CLI::Range(1, 1000));
  benchmark
      ->add_option("--step-cap", bench->options.step_cap, "steps before a run is cut (default 30)")
      ->check(CLI::Range(1, 100000));
  AddTargetPriorOption(*benchmark, bench->target_prior);
  AddDiscountOption(*benchmark, bench->discount);
  AddRewardsOption(*benchmark, bench->rewards);
  benchmark
      ->add_option("--random-scenes", bench->random_scenes,
                   "seeded random scenes, one run each, pooled into one column "
                   "(default 100; 0: none)")
      ->check(CLI::Range(0, 1000000));
  AddPerceptionOptions(*benchmark, bench->perception, true);
  const evaluate::LoopTableCheckOptions loop_defaults;
  benchmark->add_option("--loop-check-min-views", bench->options.loop_check.min_views,
                        "with --perception: loop_table_check.csv checks a table row seen in at "
                        "least this many first looks, >= 1 (default " +
                            std::to_string(loop_defaults.min_views) + ")");
  benchmark->add_option("--loop-check-far-threshold", bench->options.loop_check.far_threshold,
                        "with --perception: a first look is far from its row when it gives the "
                        "row's worst wrong outcome more than this, in (0, 1) (default " +
                            fmt::format("{:g}", loop_defaults.far_threshold) + ")");
  bench->world.AddTo(*benchmark);
  // Usage errors (exit 2) as in `actsee plan`, before anything runs.
  RequireAtLeast(*benchmark, 1, {"--runs", "--trials", "--time-ms", "--max-nodes"});
  RequireBudgetsAtMost(*benchmark);
  benchmark->require_subcommand(0, 1);

  auto merge_args = std::make_shared<BenchmarkMergeArgs>();
  CLI::App* merge = benchmark->add_subcommand(
      "merge",
      "join the N shard directories of one benchmark run into the files the unsharded run writes");
  merge->add_option("--out", merge_args->out_dir, "report directory, written whole")->required();
  merge->add_option("shards", merge_args->shards, "shard directories (each with shard.json)")
      ->required();
  merge->callback([merge, merge_args] {
    CheckOutputsApart(*merge, {"--out"});
    RunBenchmarkMerge(*merge_args);
  });

  benchmark->callback([benchmark, bench] {
    if (!benchmark->get_subcommands().empty()) return;
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string*>{"--table", &bench->table},
          {"--scenarios", &bench->scenarios_dir},
          {"--out", &bench->out_dir}}) {
      if (value->empty()) throw CLI::RequiredError(flag);
    }
    CheckOutputsApart(*benchmark, {"--out"});
    for (const char* flag : kLoopCheckFlags) {
      if (benchmark->count(flag) > 0) bench->loop_check_flags.push_back(flag);
    }
    RunBenchmark(*bench);
  });
}

}  // namespace

void AddEvaluateCommands(CLI::App& app) {
  AddReportCommands(app);
  AddBenchmarkCommands(app);
}

}  // namespace actsee::apps
