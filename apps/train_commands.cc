// `actsee train svm|position`: fit the colour SVM (CV grid search, then a
// probability refit) or the position trees on a datagen dataset, write them
// into a model directory with the manifest and the reports, and print the
// targets (docs/models.md): on a held-out --test set when one is given, else from
// out-of-fold predictions (folds grouped by scene) on the training data.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_paths.h"
#include "core/progress.h"
#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "train/model_directory.h"
#include "train/out_of_fold.h"
#include "train/position_training.h"
#include "train/svm_training.h"

namespace actsee::apps {
namespace {

struct TrainArgs {
  std::string data_path;
  std::string out_dir;
  std::string test_path;
  int folds = 5;
  std::string grid = "fine";
  std::string kernel = "rbf";
  std::string scaling = "minmax";
  std::size_t max_samples = 0;
  std::size_t search_samples = 4000;
  std::uint64_t seed = 1;
  int threads = 1;
};

bool Terminal() { return ::isatty(::fileno(stderr)) != 0; }

std::string Join(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

// The held-out test set, read and checked before any training time is spent.
std::optional<datagen::Dataset> ReadTestSet(const TrainArgs& args, const datagen::Dataset& train) {
  if (args.test_path.empty()) return std::nullopt;
  datagen::Dataset test = datagen::ReadDataset(args.test_path);
  if (SameFile(args.test_path, args.data_path) || test.content_hash == train.content_hash) {
    throw InputError(args.test_path + ": --test holds the training data " + args.data_path +
                     " (content hash " + test.content_hash +
                     "); held-out targets need a separate dataset (a test split)");
  }
  const std::string difference =
      models::FeatureSpecDifference(train.clusters.spec, test.clusters.spec);
  if (!difference.empty()) {
    throw InputError(args.test_path + ": feature spec differs from the training data " +
                     args.data_path + ": " + difference);
  }
  if (test.type_names != train.type_names) {
    throw InputError(args.test_path + ": type_names differ from the training data " +
                     args.data_path);
  }
  return test;
}

// Distinct scenes among the rows: out-of-fold targets need one per fold.
std::size_t SceneCount(const datagen::ClusterTable& t, const std::vector<std::size_t>& rows) {
  std::vector<std::int64_t> scenes;
  for (std::size_t r : rows) scenes.push_back(t.scene_id[r]);
  std::sort(scenes.begin(), scenes.end());
  return static_cast<std::size_t>(std::unique(scenes.begin(), scenes.end()) - scenes.begin());
}

train::OutOfFoldOptions OutOfFoldFor(const TrainArgs& args, bool terminal) {
  train::OutOfFoldOptions o;
  o.folds = args.folds;
  o.seed = args.seed;
  o.threads = args.threads;
  if (terminal) {
    auto line = std::make_shared<core::ProgressLine>("out-of-fold", "fits", &std::cerr, true);
    o.progress = [line](int done, int total) {
      line->Update(done, total);
      if (done == total) line->Finish();
    };
  }
  return o;
}

// What the targets were measured on, for the JSON report and the printout.
struct TargetSource {
  std::string kind;    // "held_out", "out_of_fold" or "none"
  std::string header;  // the line above the targets
  nlohmann::ordered_json json;
  std::string label() const { return kind == "held_out" ? "held-out" : "out-of-fold"; }
};

// The targets on the --test set when one is given (held_out()); else from
// out-of-fold predictions over the training rows (out_of_fold(), which
// `model` at `parameters` describes); else, with fewer scenes than folds,
// nothing, and *source says why.
template <typename HeldOut, typename OutOfFold>
auto MeasureTargets(const TrainArgs& args, bool has_test, const datagen::ClusterTable& data,
                    const std::vector<std::size_t>& rows, const std::string& model,
                    const std::string& parameters, HeldOut&& held_out, OutOfFold&& out_of_fold,
                    TargetSource* source) -> std::optional<decltype(held_out())> {
  if (has_test) {
    *source = {"held_out",
               "targets on the held-out test set " + args.test_path + ":\n",
               {{"data", args.test_path}}};
    return held_out();
  }
  const std::size_t scenes = SceneCount(data, rows);
  if (scenes < static_cast<std::size_t>(args.folds)) {
    *source = {"none",
               fmt::format("targets: not measured: out-of-fold targets need at least {} scenes "
                           "(one per fold), the "
                           "training rows come from {}; give --test TEST.h5 (held-out data)\n",
                           args.folds, scenes),
               nlohmann::ordered_json::object()};
    return std::nullopt;
  }
  const auto start = std::chrono::steady_clock::now();
  auto evaluation = out_of_fold();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  *source = {
      "out_of_fold",
      fmt::format(
          "targets out of fold (no --test given): {} folds grouped by scene over the {} training "
          "clusters of {} scenes, each fold predicted by {} refitted on the other folds at {} "
          "({:.1f} "
          "s; the parameters were chosen on this data, so the figure leans optimistic; give --test "
          "TEST.h5 for a held-out one):\n",
          args.folds, rows.size(), scenes, model, parameters, seconds),
      {{"folds", args.folds},
       {"grouped_by", "scene_id"},
       {"scenes", scenes},
       {"seconds", seconds}}};
  return evaluation;
}

// The report's record of the targets: "test" (held out) or "out_of_fold".
void AddTargets(const TargetSource& source, const std::optional<std::string>& evaluation_json,
                nlohmann::ordered_json* report) {
  (*report)["targets_source"] = source.kind;
  if (!evaluation_json) return;
  nlohmann::ordered_json targets = nlohmann::ordered_json::parse(*evaluation_json);
  for (const auto& [key, value] : source.json.items()) targets[key] = value;
  (*report)[source.kind == "held_out" ? "test" : "out_of_fold"] = targets;
}

// The two-tone pairs of the catalog the dataset was made with (its
// catalog_json), for the confusion lines of the report. A dataset that
// records no catalog (catalog_json "{}", as datasets not written by datagen
// may) has none; a catalog_json that is not a catalog is refused.
std::vector<core::TwoTonePair> TwoTonePairsOf(const datagen::Dataset& d) {
  if (d.catalog_json == "{}") return {};
  try {
    return datagen::CatalogFromJson(d.catalog_json).TwoTonePairs();
  } catch (const InputError& e) {
    throw InputError(d.path + ": " + e.what());
  }
}

train::SvmTrainingOptions SvmOptionsOf(const TrainArgs& args, models::SvmKernel kernel,
                                       bool terminal) {
  train::SvmTrainingOptions options;
  options.grid.kernel = kernel;
  options.grid.min_max_scaling = args.scaling == "minmax";
  options.grid.folds = args.folds;
  options.grid.fine = args.grid == "fine";
  options.grid.seed = args.seed;
  options.grid.threads = args.threads;
  options.max_samples = args.max_samples;
  options.search_samples = args.search_samples;
  if (terminal) {
    auto line = std::make_shared<core::ProgressLine>("SVM grid search", "fits", &std::cerr, true);
    options.grid.progress = [line](int done, int total, const std::string& stage) {
      line->Update(done, total, stage + " grid");
      if (done == total) line->Finish();
    };
  }
  return options;
}

// svm_training.json, less the targets.
nlohmann::ordered_json SvmReport(const TrainArgs& args, const train::SvmTrainingResult& result) {
  return {{"data", args.data_path},
          {"kernel", args.kernel},
          {"scaling", args.scaling},
          {"log2_c", result.grid.best.log2_c},
          {"log2_gamma", result.grid.best.log2_gamma},
          {"cv_accuracy", result.grid.best.cv_accuracy()},
          {"cv_folds", result.grid.folds},
          {"cv_rows", result.grid.rows},
          {"rows_used", result.rows_used},
          {"merged_left_out", result.merged_left_out},
          {"class_counts", result.class_counts},
          {"class_weights", result.class_weights},
          {"support_vectors", result.svm.num_support_vectors()},
          {"search_seconds", result.search_seconds},
          {"fit_seconds", result.fit_seconds},
          {"seed", args.seed}};
}

// The lines `train svm` prints before the targets.
std::string SvmSummary(const TrainArgs& args, const train::SvmTrainingResult& result) {
  return fmt::format(
      "colour SVM ({}): log2 C {}, log2 gamma {}, {}-fold CV accuracy {:.4f} on {} clusters\n"
      "refit with probabilities on {} clusters ({} merged left out{}): {} support vectors\n"
      "grid search {:.1f} s, refit {:.1f} s; wrote {}\n",
      args.kernel, result.grid.best.log2_c, result.grid.best.log2_gamma, result.grid.folds,
      result.grid.best.cv_accuracy(), result.grid.rows, result.rows_used, result.merged_left_out,
      result.class_weights.empty() ? "" : ", classes weighted", result.svm.num_support_vectors(),
      result.search_seconds, result.fit_seconds, args.out_dir);
}

void RunSvm(const TrainArgs& args) {
  const auto kernel = models::ParseSvmKernel(args.kernel);
  if (!kernel) throw InputError("--kernel: expected rbf, linear or rbf-sqrt, got " + args.kernel);
  const datagen::Dataset data = datagen::ReadDataset(args.data_path);
  if (data.type_names.size() < 2) {
    throw InputError(args.data_path +
                     ": type_names: expected the catalog's type names (at least two)");
  }
  const std::optional<datagen::Dataset> test = ReadTestSet(args, data);
  models::CheckModelDirectory(args.out_dir);
  const std::vector<core::TwoTonePair> pairs = TwoTonePairsOf(data);
  const int num_types = static_cast<int>(data.type_names.size());

  const bool terminal = Terminal();
  const train::SvmTrainingOptions options = SvmOptionsOf(args, *kernel, terminal);
  train::SvmTrainingResult result;
  try {
    result = train::TrainColourSvm(data.clusters, num_types, options);
  } catch (const InputError& e) {
    throw InputError(args.data_path + ": " + e.what());
  }

  TargetSource source;
  const std::optional<train::SvmEvaluation> evaluation = MeasureTargets(
      args, test.has_value(), data.clusters, result.rows, "an SVM",
      fmt::format("log2 C {}, log2 gamma {}", result.grid.best.log2_c, result.grid.best.log2_gamma),
      [&] { return train::EvaluateColourSvm(result.svm, test->clusters); },
      [&] {
        const train::OutOfFold<int> oof =
            train::PredictColourSvmOutOfFold(data.clusters, result.rows, num_types,
                                             result.svm.options(), OutOfFoldFor(args, terminal));
        return train::EvaluateSvmPredictions(data.clusters, oof.rows, oof.predicted, num_types);
      },
      &source);

  // The model directory as the pipeline writes it (its manifest holds only
  // what the inputs fix: tables fit records its hash); the other figures
  // and the times go to svm_training.json and stdout.
  train::SaveColourSvm(args.out_dir, {data, data.type_names, args.data_path}, result, options.grid);
  nlohmann::ordered_json report = SvmReport(args, result);
  AddTargets(source,
             evaluation ? std::optional<std::string>(
                              train::SvmEvaluationToJson(*evaluation, data.type_names))
                        : std::nullopt,
             &report);
  WriteFileAtomically(Join(args.out_dir, "svm_training.json"), report.dump(2) + "\n");

  std::cout << SvmSummary(args, result);
  std::cout << source.header;
  if (evaluation) {
    std::cout << train::FormatSvmTargets(*evaluation, data.type_names, pairs, source.label());
  }
}

void RunPosition(const TrainArgs& args) {
  const datagen::Dataset data = datagen::ReadDataset(args.data_path);
  const std::optional<datagen::Dataset> test = ReadTestSet(args, data);
  models::CheckModelDirectory(args.out_dir);
  train::PositionTrainingOptions options;
  options.seed = args.seed;
  options.threads = args.threads;
  options.max_samples = args.max_samples;
  const bool terminal = Terminal();
  if (terminal) {
    auto line = std::make_shared<core::ProgressLine>("position regressor", "tree candidates",
                                                     &std::cerr, true);
    options.progress = [line](int done, int total) {
      line->Update(done, total);
      if (done == total) line->Finish();
    };
  }
  train::PositionTrainingResult result;
  try {
    result = train::TrainPositionRegressor(data.clusters, options);
  } catch (const InputError& e) {
    throw InputError(args.data_path + ": " + e.what());
  }
  TargetSource source;
  const std::optional<train::PositionEvaluation> evaluation = MeasureTargets(
      args, test.has_value(), data.clusters, result.rows, "trees",
      fmt::format("max depth {}, min sample count {}", result.best.max_depth,
                  result.best.min_sample_count),
      [&] { return train::EvaluatePositionRegressor(result.model, test->clusters); },
      [&] {
        const train::OutOfFold<models::PositionCm> oof = train::PredictPositionOutOfFold(
            data.clusters, result.rows, result.model.options(), OutOfFoldFor(args, terminal));
        return train::EvaluatePositionPredictions(data.clusters, oof.rows, oof.predicted);
      },
      &source);

  nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
  for (const auto& c : result.candidates) {
    candidates.push_back({{"max_depth", c.max_depth},
                          {"min_sample_count", c.min_sample_count},
                          {"validation_error_cm", c.validation_error_cm}});
  }
  nlohmann::ordered_json report = {
      {"data", args.data_path},
      {"max_depth", result.best.max_depth},
      {"min_sample_count", result.best.min_sample_count},
      {"validation_error_cm", result.best.validation_error_cm},
      {"centroid_validation_error_cm", result.centroid_validation_error_cm},
      {"train_rows", result.train_rows},
      {"validation_rows", result.validation_rows},
      {"merged_left_out", result.merged_left_out},
      {"seconds", result.seconds},
      {"seed", args.seed},
      {"candidates", candidates}};
  AddTargets(source,
             evaluation ? std::optional<std::string>(train::PositionEvaluationToJson(*evaluation))
                        : std::nullopt,
             &report);
  train::SavePositionRegressor(args.out_dir, {data, data.type_names, args.data_path}, result);
  WriteFileAtomically(Join(args.out_dir, "position_training.json"), report.dump(2) + "\n");
  std::cout << fmt::format(
      "position trees: max depth {}, min sample count {}; validation error {:.3f} cm (centroid "
      "{:.3f} cm) on {} "
      "clusters held out by scene; {:.1f} s; wrote {}\n",
      result.best.max_depth, result.best.min_sample_count, result.best.validation_error_cm,
      result.centroid_validation_error_cm, result.validation_rows, result.seconds, args.out_dir);
  std::cout << source.header;
  if (evaluation) {
    std::cout << train::FormatPositionTargets(*evaluation, source.label());
  }
}

void AddCommon(CLI::App& cmd, TrainArgs& args) {
  cmd.add_option("--data", args.data_path, "training dataset (HDF5, from `actsee datagen`)")
      ->required();
  cmd.add_option("--out", args.out_dir, "model directory to write (created if needed)")->required();
  cmd.add_option("--test", args.test_path,
                 "held-out dataset: report the targets on it (without it: out-of-fold, "
                 "grouped by scene)");
  cmd.add_option("--max-samples", args.max_samples,
                 "cap on the training rows, stratified by type (0: all)");
  AddSeedOption(cmd, args.seed,
                "seed of every random choice (folds, subsamples, libsvm's shuffle)");
  cmd.add_option("--threads", args.threads, "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 256));
}

}  // namespace

void AddTrainCommands(CLI::App& app) {
  CLI::App* train = app.add_subcommand("train", "fit the perception models on a dataset");
  train->require_subcommand(1);
  auto args = std::make_shared<TrainArgs>();

  CLI::App* svm = train->add_subcommand(
      "svm", "colour-histogram SVM: CV grid search, then a probability refit");
  AddCommon(*svm, *args);
  svm->add_option("--folds", args->folds,
                  "cross-validation folds, grouped by scene (grid search and out-of-fold targets)")
      ->check(CLI::Range(2, 100));
  svm->add_option("--grid", args->grid,
                  "coarse: the libsvm guide's grid; fine: then a finer one around the best")
      ->check(CLI::IsMember({"coarse", "fine"}));
  svm->add_option("--kernel", args->kernel,
                  "rbf, linear or rbf-sqrt (RBF on the square-root histogram)")
      ->check(CLI::IsMember({"rbf", "linear", "rbf-sqrt"}));
  svm->add_option(
         "--scaling", args->scaling,
         "minmax: each bin to [0, 1] on the training set; none: the L1-normalised histogram as is")
      ->check(CLI::IsMember({"minmax", "none"}));
  svm->add_option("--search-samples", args->search_samples,
                  "cap on the rows of the grid search, stratified (0: all training rows)");
  svm->callback([svm, args] {
    CheckOutputsApart(*svm, {"--out"});
    RunSvm(*args);
  });

  CLI::App* position =
      train->add_subcommand("position", "decision-tree position regressor (x, y in cm)");
  AddCommon(*position, *args);
  position
      ->add_option("--folds", args->folds, "folds of the out-of-fold targets (grouped by scene)")
      ->check(CLI::Range(2, 100));
  position->callback([position, args] {
    CheckOutputsApart(*position, {"--out"});
    RunPosition(*args);
  });
}

}  // namespace actsee::apps
