// `actsee evaluate confusion|position|tables`: the reports of issue 7 on a
// held-out test set, and `actsee benchmark`: the paper's Table I over the
// scenario files (docs/evaluate.md lists every file they write).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/perception_plan.h"
#include "apps/world_options.h"
#include "core/error.h"
#include "core/yaml/world_files.h"
#include "evaluate/dataset_reports.h"
#include "evaluate/table_one.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"

namespace actsee::apps {
namespace {

void AddCommon(CLI::App& command, evaluate::DatasetReportOptions& o) {
  command.add_option("--data", o.data_path, "held-out test dataset (HDF5, from actsee datagen)")
      ->required();
  command.add_option("--models", o.models_dir, "model directory (from actsee train)")->required();
  command.add_option("--out", o.out_dir,
                     "report directory; written whole (temporary directory + rename), an "
                     "existing one is replaced")
      ->required();
  command.add_option("--threads", o.threads, "classifier threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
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
  std::string perception_models;  // --perception (apps/perception_plan.h)
};

// caseN files first, by N, then the others by name.
bool ScenarioOrder(const std::string& a, const std::string& b) {
  const auto number = [](const std::string& s) {
    if (s.size() > 4 && s.compare(0, 4, "case") == 0 &&
        std::all_of(s.begin() + 4, s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::stoi(s.substr(4));
    }
    return 1 << 30;
  };
  const int na = number(a), nb = number(b);
  return na != nb ? na < nb : a < b;
}

std::vector<evaluate::TableOneScenario> LoadScenarios(const std::string& dir,
                                                      const core::Catalog& catalog,
                                                      const core::Shelf& shelf) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": --scenarios: not a directory");
  std::vector<std::string> stems;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      stems.push_back(entry.path().stem().string());
    }
  }
  if (stems.empty()) throw InputError(dir + ": --scenarios: no .yaml scene files");
  std::sort(stems.begin(), stems.end(), ScenarioOrder);
  std::vector<evaluate::TableOneScenario> out;
  for (const std::string& stem : stems) {
    const std::string path = (fs::path(dir) / (stem + ".yaml")).string();
    evaluate::TableOneScenario scenario;
    scenario.name = stem;
    scenario.path = path;
    scenario.scene = yaml::LoadScene(path, catalog, shelf);
    out.push_back(std::move(scenario));
  }
  return out;
}

void RunBenchmark(const BenchmarkArgs& args) {
  evaluate::CheckReportDirectory(args.out_dir);
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  const planner::ObservationTable table =
      args.table == "builtin:synthetic"
          ? planner::MakeSyntheticTable(catalog, shelf.theta_levels)
          : planner::ReadObservationTable(args.table);
  evaluate::TableOneOptions options = args.options;
  options.planners.clear();
  std::stringstream list(args.planners);
  for (std::string name; std::getline(list, name, ',');) {
    if (!name.empty()) options.planners.push_back(name);
  }
  auto scenarios = LoadScenarios(args.scenarios_dir, catalog, shelf);
  if (!args.perception_models.empty()) {
    std::vector<std::string> paths;
    for (const auto& s : scenarios) paths.push_back(s.path);
    RunPerceptionBenchmark(args.perception_models, args.table, paths, options.planners, options.runs, options.seed,
                           options.trials, options.num_scenarios, options.threads, args.out_dir);
    return;
  }
  const std::size_t files = scenarios.size();
  for (auto& s : evaluate::RandomScenarios(catalog, shelf, options.seed, args.random_scenes)) {
    scenarios.push_back(std::move(s));
  }
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const evaluate::Progress progress = [terminal](long long done, long long total) {
    if (!terminal) return;
    if (done % 10 == 0 || done == total) {
      std::fprintf(stderr, "\rbenchmark: %lld / %lld episodes%s", done, total,
                   done == total ? "\n" : "");
    }
  };
  const evaluate::TableOneResult result =
      evaluate::RunTableOne(catalog, shelf, table, scenarios, options, progress);
  evaluate::WriteReportDirectory(args.out_dir, evaluate::TableOneFiles(result, args.table));
  std::cout << "benchmark: " << files << " scenarios + " << args.random_scenes
            << " random scenes x " << options.planners.size()
            << " planners x " << options.runs << " runs; wrote " << args.out_dir << "\n";
}

}  // namespace

void AddEvaluateCommands(CLI::App& app) {
  CLI::App* evaluate = app.add_subcommand(
      "evaluate", "reports on held-out data: classifier confusion by occlusion, position "
                  "error, table calibration (JSON, CSV, PNG)");
  evaluate->require_subcommand(1);

  auto confusion_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* confusion = evaluate->add_subcommand(
      "confusion", "6x6 confusion of true against most likely type per occlusion level and per "
                   "visib_fract tenth; accuracy (Wilson 95%) and macro-F1 (scene bootstrap 95%)");
  AddCommon(*confusion, *confusion_args);
  confusion->add_option("--bootstrap", confusion_args->bootstrap_replicates,
                        "bootstrap replicates for the macro-F1 interval (default 1000)")
      ->check(CLI::Range(1, 100000));
  AddSeedOption(*confusion, confusion_args->seed, "bootstrap seed (default 1)");
  confusion->callback([confusion, confusion_args] {
    CheckOutputsApart(*confusion, {"--out"});
    Print("confusion", *confusion_args, evaluate::RunConfusionReport(*confusion_args));
  });

  auto position_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* position = evaluate->add_subcommand(
      "position", "MAE and RMSE (cm) of the position regressor by occlusion level against the "
                  "cluster-centroid baseline, and the share in the right grid cell");
  AddCommon(*position, *position_args);
  position->callback([position, position_args] {
    CheckOutputsApart(*position, {"--out"});
    Print("position", *position_args, evaluate::RunPositionReport(*position_args));
  });

  auto tables_args = std::make_shared<evaluate::DatasetReportOptions>();
  CLI::App* tables = evaluate->add_subcommand(
      "tables", "held-out log-likelihood of a table against add-one counts, reliability "
                "diagram, cells ranked by disagreement x sample count");
  AddCommon(*tables, *tables_args);
  tables->add_option("--table", tables_args->table_path, "observation table (.ptab)")->required();
  tables->add_option("--calib", tables_args->calib_path,
                     "calibration dataset for the add-one baseline (default: k-fold "
                     "cross-validation over the test scenes)");
  tables->add_option("--folds", tables_args->folds, "folds without --calib (default 5)")
      ->check(CLI::Range(2, 100));
  tables->callback([tables, tables_args] {
    CheckOutputsApart(*tables, {"--out"});
    Print("tables", *tables_args, evaluate::RunTablesReport(*tables_args));
  });

  auto bench = std::make_shared<BenchmarkArgs>();
  CLI::App* benchmark = app.add_subcommand(
      "benchmark", "the paper's Table I: every scenario x planner for N seeded runs "
                   "(mean discounted reward (std), success rate, clairvoyant bound)");
  benchmark->add_option("--table", bench->table,
                        "observation table (.ptab), or builtin:synthetic")->required();
  benchmark->add_option("--scenarios", bench->scenarios_dir,
                        "directory of scene files (case1.yaml .. case8.yaml, others after)")
      ->required();
  benchmark->add_option("--out", bench->out_dir,
                        "report directory (table1.md, .json, .csv, .png), written whole")
      ->required();
  benchmark->add_option("--runs", bench->options.runs, "runs per cell (default 100)")
      ->check(CLI::Range(1, 1000000));
  AddSeedOption(*benchmark, bench->options.seed, "seed (default 1; run r as actsee plan)");
  benchmark->add_option("--threads", bench->options.threads, "threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  benchmark->add_option("--planners", bench->planners,
                        "comma-separated planners (default despot,greedy,out-only)");
  benchmark->add_option("--trials", bench->options.trials,
                        "DESPOT trials per step (default 300; a fixed budget is reproducible)")
      ->check(CLI::Range(1, 100000000));
  benchmark->add_option("--scenarios-k", bench->options.num_scenarios,
                        "DESPOT scenarios K (default 500)")
      ->check(CLI::Range(1, 1000000));
  benchmark->add_option("--depth", bench->options.depth, "DESPOT search depth (default 20)")
      ->check(CLI::Range(1, 1000));
  benchmark->add_option("--step-cap", bench->options.step_cap, "steps before a run is cut (default 30)")
      ->check(CLI::Range(1, 100000));
  benchmark->add_option("--random-scenes", bench->random_scenes,
                        "seeded random scenes, one run each, pooled into one column "
                        "(default 100; 0: none)")
      ->check(CLI::Range(0, 1000000));
  benchmark->add_option("--perception", bench->perception_models,
                         "model directory: observations made by perception in the loop; Table I then counts the "
                         "runs with segmentation failures");
  bench->world.AddTo(*benchmark);
  benchmark->callback([benchmark, bench] { CheckOutputsApart(*benchmark, {"--out"}), RunBenchmark(*bench); });
}

}  // namespace actsee::apps
