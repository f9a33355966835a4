// The real stages of `actsee pipeline`, each a call of its stage's library.
#include "pipeline/stages.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/occlusion.h"
#include "core/yaml/world_files.h"
#include "datagen/config.h"
#include "datagen/coverage.h"
#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "evaluate/dataset_reports.h"
#include "evaluate/report_files.h"
#include "evaluate/table_one.h"
#include "pipeline/benchmark.h"
#include "pipeline/content_hash.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/report.h"
#include "planner/table_reader.h"
#include "tables/confusable.h"
#include "tables/fit_driver.h"
#include "tables/table_file.h"
#include "tables/table_picture.h"
#include "train/model_directory.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

std::string Join(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

void WriteFiles(const std::string& dir, const std::vector<evaluate::ReportFile>& files) {
  for (const evaluate::ReportFile& f : files) WriteFileAtomically(Join(dir, f.name), f.bytes);
}

// The samples a table cell needs before its fit says more than its prior
// (the coverage verdict of the tables-fit stage).
constexpr int kMinCellSamples = 20;

struct Context {
  PipelineOptions options;
  PipelineConfig config;
  ScaleSettings scale;
  datagen::World world;
  datagen::DatagenConfig datagen_config;
  std::string run_dir;
};

std::string Dir(const Context& c, const std::string& rel) { return Join(c.run_dir, rel); }

Stage DatagenStage(const Context& c, const std::string& which, std::uint64_t seed, int scenes) {
  Stage s;
  s.name = "datagen-" + which;
  s.output = "data/" + which;
  s.settings = {{"scenes", std::to_string(scenes)},
                {"seed", std::to_string(seed)},
                {"datagen_config", HashBytes(c.datagen_config.text)}};
  s.run = [&c, which, seed, scenes](const StageContext& sc) {
    datagen::RunSpec run;
    run.seed = seed;
    run.total_scenes = scenes;
    run.threads = c.options.threads;
    const datagen::Dataset d = datagen::GenerateDataset(
        c.world, c.datagen_config, run, [&sc](std::int64_t done, std::int64_t total) {
          sc.progress(total > 0 ? static_cast<double>(done) / total : 1.0,
                      fmt::format("{}/{} scenes", done, total));
        });
    datagen::WriteDataset(Join(sc.out_dir, which + ".h5"), d);
    std::size_t merged = 0;
    for (std::uint8_t m : d.clusters.merged) merged += m;
    WriteFileAtomically(Join(sc.out_dir, "summary.md"),
                        fmt::format("{} scenes (seed {}): {} clusters, {} of them merged.\n",
                                    scenes, seed, d.clusters.rows(), merged));
  };
  return s;
}

Stage TrainStage(const Context& c) {
  Stage s;
  s.name = "train";
  s.output = "models";
  s.inputs = {{"train_data", Dir(c, "data/train")}};
  s.settings = {{"svm_search_samples", std::to_string(c.scale.svm_search_samples)},
                {"svm_fine_grid", c.scale.svm_fine_grid ? "true" : "false"},
                {"seed", std::to_string(c.config.train_seed)}};
  s.run = [&c](const StageContext& sc) {
    // The run-relative name goes into the manifest: the model directory's
    // bytes are the same wherever the run directory lies.
    train::ModelDirectoryOptions o;
    o.data_path = Join(Dir(c, "data/train"), "train.h5");
    o.data_name = "data/train/train.h5";
    o.out_dir = sc.out_dir;
    o.type_names = c.world.catalog.Names();
    o.search_samples = static_cast<std::size_t>(c.scale.svm_search_samples);
    o.fine_grid = c.scale.svm_fine_grid;
    o.seed = c.config.train_seed;
    o.threads = c.options.threads;
    o.progress = sc.progress;
    const train::ModelDirectoryResult trained = train::TrainModelDirectory(o);
    const train::SvmTrainingResult& svm = trained.svm;
    const train::PositionTrainingResult& pos = trained.position;
    WriteFileAtomically(
        Join(sc.out_dir, "summary.md"),
        fmt::format("Colour SVM: {} rows, CV accuracy {:.3f} at log2 C = {}, log2 gamma = {}.  \n"
                    "Position regressor: depth {}, min count {}, validation error {:.2f} cm "
                    "(centroid baseline {:.2f} cm).\n",
                    svm.rows_used, svm.grid.best.cv_accuracy(), svm.grid.best.log2_c,
                    svm.grid.best.log2_gamma, pos.best.max_depth, pos.best.min_sample_count,
                    pos.best.validation_error_cm, pos.centroid_validation_error_cm));
  };
  return s;
}

Stage TablesStage(const Context& c) {
  Stage s;
  s.name = "tables-fit";
  s.output = "tables";
  s.inputs = {{"calibration_data", Dir(c, "data/calibration")}, {"models", Dir(c, "models")}};
  s.settings = {{"cross_validation", c.scale.table_cross_validation ? "true" : "false"},
                {"seed", std::to_string(c.config.calibration_seed)},
                {"look_pair_scenes", std::to_string(c.scale.look_pair_scenes)}};
  AddConfusableSettings(c.scale.confusable, &s.settings);
  s.run = [&c](const StageContext& sc) {
    // The driver `actsee tables fit` runs, on the run directory's files,
    // which the provenance names relative to it.
    tables::FitDriverOptions fo;
    fo.data_path = Join(Dir(c, "data/calibration"), "calibration.h5");
    fo.models_dir = Dir(c, "models");
    fo.out_path = Join(sc.out_dir, "table.ptab");
    fo.data_name = "data/calibration/calibration.h5";
    fo.models_name = "models";
    fo.seed = c.config.calibration_seed;
    fo.cross_validate = c.scale.table_cross_validation;
    fo.look_pair_scenes = c.scale.look_pair_scenes;
    fo.confusable = c.scale.confusable;
    fo.threads = c.options.threads;
    fo.look_pair_progress = [&sc](std::int64_t done, std::int64_t total) {
      sc.progress(0.05 + 0.05 * static_cast<double>(done) / static_cast<double>(total),
                  fmt::format("look pairs: {}/{} scenes re-rendered", done, total));
    };
    fo.progress = [&sc](tables::FitPhase phase, int fits) {
      switch (phase) {
        case tables::FitPhase::kClassifying:
          return sc.progress(0.05, "SVM over the calibration set");
        case tables::FitPhase::kLookPairs:
          return sc.progress(0.05, "look pairs: re-rendering the calibration scenes");
        case tables::FitPhase::kFitting:
          return sc.progress(0.1, "Ceres fit");
        case tables::FitPhase::kCrossValidation:
          return sc.progress(0.5, fmt::format("Ceres fit, cross-validation: {} fits", fits));
      }
    };
    const tables::FitDriverResult fit =
        tables::FitTableFromFiles(fo, c.world.catalog, c.world.shelf);
    const planner::ObservationTable& table = fit.table;
    const tables::EstimateReport& report = fit.report;
    const datagen::Dataset& d = fit.calibration;
    tables::WriteTablePicture(Join(sc.out_dir, "table.png"), table);
    // Does the calibration set fill the cells the table fits?
    const datagen::CoverageReport coverage =
        datagen::Coverage(d, c.world.catalog, c.world.shelf, c.world.camera);
    WriteFileAtomically(Join(sc.out_dir, "coverage.txt"),
                        datagen::CoverageText(coverage, kMinCellSamples));
    const int thin = coverage.CellsBelow(kMinCellSamples);
    const std::size_t impossible =
        coverage.impossible.size() -
        std::count(coverage.impossible.begin(), coverage.impossible.end(), std::string());
    const std::string excluded = fmt::format(
        "; {} of the {} observation cells are impossible by geometry and excluded (coverage.txt "
        "names each and why)",
        impossible, coverage.counts.size());
    const std::string verdict =
        thin == 0 ? fmt::format(
                        "Coverage: every reachable observation cell (type, theta, cell) "
                        "holds at least {} calibration samples (fewest {}){}.",
                        kMinCellSamples, coverage.MinReachableCount(), excluded)
                  : fmt::format(
                        "**Coverage: {} reachable observation cells (type, theta, cell) "
                        "hold fewer than {} calibration samples** (fewest {}{}): there "
                        "the table is mostly its prior; coverage.txt lists them. A larger "
                        "calibration set (calibration_scenes) fills them.",
                        thin, kMinCellSamples, coverage.MinReachableCount(), excluded);
    WriteFileAtomically(
        Join(sc.out_dir, "summary.md"),
        fmt::format(
            "Observation table fitted on {} calibration clusters ({} merged left out){}.\n\n{}\n\n"
            "```\n{}```\n",
            report.clusters_used, report.merged_left_out,
            fo.cross_validate ? ", prior strengths chosen by cross-validation over scenes" : "",
            verdict, tables::ConfusableTableText(table)));
  };
  return s;
}

// The options of the driver `actsee evaluate ...` runs, on the run
// directory's files, which the provenance names relative to it.
evaluate::DatasetReportOptions EvaluateOptions(const Context& c) {
  evaluate::DatasetReportOptions o;
  o.data_path = Join(Dir(c, "data/test"), "test.h5");
  o.data_name = "data/test/test.h5";
  o.models_dir = Dir(c, "models");
  o.models_name = "models";
  o.threads = c.options.threads;
  o.theta_levels = c.world.shelf.theta_levels;
  o.cell_cm = c.world.shelf.cell_cm;
  return o;
}

// A stage scoring the models on the test set: `make` is the driver, run
// with `options`; `summary` makes the line for summary.md.
template <typename Report>
Stage EvaluateStage(const Context& c, const std::string& name, const std::string& output,
                    evaluate::DatasetReport<Report> (*make)(const evaluate::DatasetReportOptions&),
                    std::function<std::string(const evaluate::DatasetReport<Report>&)> summary,
                    const evaluate::DatasetReportOptions& options) {
  Stage s;
  s.name = name;
  s.output = output;
  s.inputs = {{"test_data", Dir(c, "data/test")}, {"models", Dir(c, "models")}};
  s.run = [options, make, summary = std::move(summary)](const StageContext& sc) {
    const evaluate::DatasetReport<Report> r = make(options);
    WriteFiles(sc.out_dir, r.files);
    WriteFileAtomically(Join(sc.out_dir, "summary.md"), summary(r));
  };
  return s;
}

Stage ConfusionStage(const Context& c) {
  return EvaluateStage<evaluate::ConfusionReport>(
      c, "evaluate-confusion", "reports/confusion", &evaluate::MakeConfusionReportFromFiles,
      [](const evaluate::DatasetReport<evaluate::ConfusionReport>& r) {
        return fmt::format("Test accuracy {:.3f} (macro-F1 {:.3f}) over {} clusters.\n",
                           r.report.overall.accuracy, r.report.overall.macro_f1,
                           r.summary.clusters);
      },
      EvaluateOptions(c));
}

Stage PositionStage(const Context& c) {
  return EvaluateStage<evaluate::PositionReport>(
      c, "evaluate-position", "reports/position", &evaluate::MakePositionReportFromFiles,
      [](const evaluate::DatasetReport<evaluate::PositionReport>& r) {
        const evaluate::PositionGroup& all = r.report.overall;
        return fmt::format(
            "Position MAE {:.2f} cm (centroid baseline {:.2f} cm), {:.0f}% in the right cell.\n",
            all.model.mae_cm, all.centroid.mae_cm, 100.0 * all.model.in_cell);
      },
      EvaluateOptions(c));
}

Stage TableCalibrationStage(const Context& c) {
  evaluate::DatasetReportOptions o = EvaluateOptions(c);
  o.table_path = Join(Dir(c, "tables"), "table.ptab");
  o.table_name = "tables/table.ptab";
  o.calib_path = Join(Dir(c, "data/calibration"), "calibration.h5");
  o.calib_name = "data/calibration/calibration.h5";
  Stage s = EvaluateStage<evaluate::TableCalibrationReport>(
      c, "evaluate-tables", "reports/tables", &evaluate::MakeTablesReportFromFiles,
      [](const evaluate::DatasetReport<evaluate::TableCalibrationReport>& r) {
        return fmt::format(
            "Held-out log-likelihood per cluster: fitted table {:.4f}, add-one counts {:.4f} "
            "({} test clusters); expected calibration error {:.4f}.\n",
            r.report.table_log_likelihood, r.report.add_one_log_likelihood, r.report.samples,
            r.report.reliability.expected_calibration_error);
      },
      o);
  s.inputs = {{"test_data", Dir(c, "data/test")},
              {"calibration_data", Dir(c, "data/calibration")},
              {"models", Dir(c, "models")},
              {"table", Dir(c, "tables")}};
  return s;
}

Stage BenchmarkStage(const Context& c, bool perception) {
  Stage s;
  s.name = perception ? "benchmark-perception" : "benchmark-table";
  s.output = perception ? "benchmark/perception" : "benchmark/table";
  s.inputs = {{"table", Dir(c, "tables")}, {"scenarios", c.options.scenarios_dir}};
  s.settings = BenchmarkSettings(c.config, c.scale, perception);
  if (perception) {
    s.inputs["models"] = Dir(c, "models");
    s.settings["datagen_config"] = HashBytes(c.datagen_config.text);
    s.settings["on_segmentation_failure"] =
        perception::FailurePolicyName(perception::PerceptionOptions{}.on_failure);
  }
  s.run = [&c, perception](const StageContext& sc) {
    const std::string table_path = Join(Dir(c, "tables"), "table.ptab");
    const planner::ObservationTable table = planner::ReadObservationTable(table_path);
    const std::vector<evaluate::TableOneScenario> scenarios =
        LoadScenarios(c.options.scenarios_dir, c.world.catalog, c.world.shelf);
    // The one Table I harness (the paper's figures beside ours), its
    // observations sampled from the table or made by perception.
    const evaluate::TableOneOptions o =
        BenchmarkOptions(c.config, c.scale, perception, c.options.threads);
    evaluate::SourceFactory sources;
    evaluate::TracedRuns pictures;
    if (perception) {
      PerceptionSetup setup;
      setup.models_dir = Dir(c, "models");
      setup.camera = c.world.camera;
      setup.datagen_config = c.datagen_config;
      setup.pictures_dir = Join(sc.out_dir, "pictures");
      CheckPerceptionSetup(setup, c.world.catalog, c.world.shelf, table, "tables/table.ptab",
                           scenarios.front().scene.target_type);
      sources = PerceptionSources(setup);
      pictures = PerceptionPictures(setup);
    }
    const evaluate::TableOneResult result = evaluate::RunTableOne(
        c.world.catalog, c.world.shelf, table, scenarios, o,
        [&sc](long long done, long long total) {
          sc.progress(static_cast<double>(done) / total,
                      fmt::format("{}/{} episodes", done, total));
        },
        sources, pictures);
    const std::vector<evaluate::ReportFile> out =
        evaluate::TableOneFiles(result, "tables/table.ptab");
    WriteFiles(sc.out_dir, out);
    for (const evaluate::ReportFile& f : out) {
      if (f.name != "table1.md") continue;
      const std::string what =
          perception
              ? fmt::format(
                    "perception in the loop (segmentation failures: {})",
                    perception::FailurePolicyName(perception::PerceptionOptions{}.on_failure))
              : std::string("observations sampled from the fitted table");
      WriteFileAtomically(
          Join(sc.out_dir, "summary.md"),
          fmt::format("Table I, {}: {} runs per case and planner.\n\n{}", what, o.runs, f.bytes));
    }
  };
  return s;
}

}  // namespace

evaluate::TableOneOptions BenchmarkOptions(const PipelineConfig& config, const ScaleSettings& scale,
                                           bool perception, int threads) {
  evaluate::TableOneOptions o;
  o.runs = perception ? scale.perception_runs : scale.runs;
  o.seed = config.benchmark_seed;
  o.threads = threads;
  o.policy.despot.max_trials = scale.despot_trials;
  o.policy.despot.num_scenarios = scale.despot_scenarios;
  o.target_prior = scale.target_prior;
  o.discount = scale.discount.value_or(core::kDiscount);
  o.rewards = scale.rewards.value_or(core::Rewards::Paper());
  o.mode = perception ? "perception" : "table";
  return o;
}

void AddConfusableSettings(const tables::ConfusableOptions& options,
                           std::map<std::string, std::string>* settings) {
  auto& s = *settings;
  s["confusable"] = options.fit ? "fit" : "off";
  if (!options.fit) return;  // off: the numbers change nothing
  s["confusable_tau"] = fmt::format("{}", options.tau);
  s["confusable_clear_max"] = fmt::format("{}", options.clear_max);
  s["confusable_prior"] = fmt::format("{}", options.prior);
  s["confusable_alpha"] = fmt::format("{}", options.alpha);
}

std::map<std::string, std::string> BenchmarkSettings(const PipelineConfig& config,
                                                     const ScaleSettings& scale, bool perception) {
  std::map<std::string, std::string> settings = {
      {"runs", std::to_string(perception ? scale.perception_runs : scale.runs)},
      {"seed", std::to_string(config.benchmark_seed)},
      {"despot_trials", std::to_string(scale.despot_trials)},
      {"despot_scenarios", std::to_string(scale.despot_scenarios)}};
  // Only when set: a config without it keeps the records of earlier runs.
  if (scale.target_prior) settings["target_prior"] = fmt::format("{}", *scale.target_prior);
  if (scale.discount) settings["discount"] = fmt::format("{}", *scale.discount);
  // Only when not the paper's, named as the text reports name them: a change
  // reruns the benchmark stages, the paper's values keep earlier records.
  if (scale.rewards && *scale.rewards != core::Rewards::Paper())
    settings["rewards"] = scale.rewards->Describe();
  return settings;
}

PipelineResult RunPipeline(const PipelineOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (options.out.empty()) throw InputError("--out: a run directory is required");
  if (options.threads < 1)
    throw InputError("--threads: must be >= 1, got " + std::to_string(options.threads));
  Context c;
  c.options = options;
  c.config = options.config_path.empty() ? DefaultPipelineConfig()
                                         : LoadPipelineConfig(options.config_path);
  c.scale = ScaleOf(c.config, options.scale);
  c.datagen_config =
      datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<built-in datagen config>");
  c.run_dir = options.out;
  ScenarioFiles(options.scenarios_dir);  // fail early on a bad folder
  std::error_code ec;
  fs::create_directories(c.run_dir, ec);
  if (!fs::is_directory(c.run_dir, ec))
    throw InputError(c.run_dir + ": cannot create the run directory");

  std::vector<Stage> stages;
  stages.push_back(DatagenStage(c, "train", c.config.train_seed, c.scale.train_scenes));
  stages.push_back(
      DatagenStage(c, "calibration", c.config.calibration_seed, c.scale.calibration_scenes));
  stages.push_back(DatagenStage(c, "test", c.config.test_seed, c.scale.test_scenes));
  stages.push_back(TrainStage(c));
  stages.push_back(TablesStage(c));
  stages.push_back(ConfusionStage(c));
  stages.push_back(PositionStage(c));
  stages.push_back(TableCalibrationStage(c));
  stages.push_back(BenchmarkStage(c, false));
  if (c.scale.perception_runs > 0) stages.push_back(BenchmarkStage(c, true));

  RunnerOptions ro;
  ro.run_dir = c.run_dir;
  ro.force = options.force;
  ro.log = options.log;
  ro.terminal = options.terminal;
  ro.progress_out = options.progress_out;
  StageRunner runner(ro);
  for (std::size_t k = 0; k < stages.size(); ++k) {
    if (options.log) *options.log << fmt::format("stage {}/{}: ", k + 1, stages.size());
    runner.Run(stages[k]);
  }
  PipelineResult result;
  result.stages = runner.reports();
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ReportInfo info;
  info.title = fmt::format("actsee pipeline: {} (scale {})", c.run_dir, options.scale);
  info.notes.push_back(fmt::format("Seeds: train {}, calibration {}, test {}, benchmark {}.",
                                   c.config.train_seed, c.config.calibration_seed,
                                   c.config.test_seed, c.config.benchmark_seed));
  info.notes.push_back(
      fmt::format("This run took {:.1f} s with {} thread(s).", result.seconds, options.threads));
  WriteReports(c.run_dir, info, result.stages);
  result.report_md = Join(c.run_dir, "report.md");
  result.report_html = Join(c.run_dir, "report.html");
  return result;
}

}  // namespace actsee::pipeline
