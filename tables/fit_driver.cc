// The one table-fit driver: from the two input paths to the written table,
// with the checks that the dataset, the SVM and the catalog belong together.
#include "tables/fit_driver.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "core/error.h"
#include "models/colour_svm.h"
#include "tables/calibration_input.h"
#include "tables/look_pairs.h"
#include "tables/table_file.h"

namespace actsee::tables {
namespace {

// The colour SVM of `options.models_dir`, checked against the dataset
// (LoadCalibrationSvm) and the catalog; its provenance in `model`.
models::ColourSvm LoadCheckedSvm(const FitDriverOptions& options, const datagen::Dataset& data,
                                 const core::Catalog& catalog, models::ModelProvenance* model) {
  models::ColourSvm svm = LoadCalibrationSvm(options.models_dir, data, model);
  CheckRegionCellsCamera(data, catalog);
  if (model->type_names != catalog.Names()) {
    throw InputError(
        fmt::format("{}: the model's types are not the catalog's", options.models_dir));
  }
  return svm;
}

EstimateOptions EstimateOptionsOf(const FitDriverOptions& options, const core::Catalog& catalog) {
  EstimateOptions o;
  o.cv.seed = options.seed;
  o.cv.folds = options.folds;
  o.cross_validate = options.cross_validate;
  o.confusion_groups = ConfusionGroupsOf(core::ShapeClassOf(catalog));
  o.confusable = options.confusable;
  if (options.progress) {
    o.cv.progress = [progress = options.progress](int fits) {
      progress(FitPhase::kCrossValidation, fits);
    };
  }
  if (options.tie_round_theta) {
    for (const core::ObjectType& type : catalog.types()) {
      o.fit.tie_theta.push_back(core::TraitsOf(type.shape).round);
    }
  }
  return o;
}

void AddInputProvenance(const FitDriverOptions& options, const datagen::Dataset& data,
                        const models::ModelProvenance& model, const EstimateReport& report,
                        ObservationTable* table) {
  auto& p = table->provenance();
  p["calibration.path"] = options.data_name.empty() ? options.data_path : options.data_name;
  p["calibration.content_hash"] = data.content_hash;
  p["calibration.clusters"] = std::to_string(data.clusters.rows());
  p["calibration.merged_left_out"] = std::to_string(report.merged_left_out);
  p["calibration.missed_objects"] = std::to_string(data.missed.rows());
  p["calibration.seed"] = std::to_string(data.seed);
  p["model.directory"] = options.models_name.empty() ? options.models_dir : options.models_name;
  p["model.manifest_hash"] = FileHash(options.models_dir + "/manifest.json");
  p["model.training_content_hash"] = model.training_data.content_hash;
}

}  // namespace

bool FitDriverOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (data_path.empty()) return bad("data: a calibration dataset is required");
  if (models_dir.empty()) return bad("models: a model directory is required");
  if (look_pair_scenes < 0) {
    return bad(fmt::format("look_pair_scenes: must be >= 0, got {}", look_pair_scenes));
  }
  if (threads < 0) return bad(fmt::format("threads: must be >= 0, got {}", threads));
  if (folds < 2 || folds > 100) {
    return bad(fmt::format("folds: must be between 2 and 100, got {}", folds));
  }
  std::string confusable_why;
  if (!confusable.IsValid(&confusable_why)) return bad("confusable " + confusable_why);
  return true;
}

FitDriverResult FitTableFromFiles(const FitDriverOptions& options, const core::Catalog& catalog,
                                  const core::Shelf& shelf) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  FitDriverResult result;
  result.calibration = datagen::ReadDataset(options.data_path);
  const datagen::Dataset& data = result.calibration;
  models::ModelProvenance model;
  const models::ColourSvm svm = LoadCheckedSvm(options, data, catalog, &model);
  if (options.progress) options.progress(FitPhase::kClassifying, 0);
  const std::vector<CalibrationCluster> clusters = ClustersFromDataset(
      data.clusters, svm.PredictProba(data.clusters), svm.num_types(), data.missed);

  const TableShape shape = ShapeForCatalog(catalog, shelf.theta_levels);
  EstimateOptions estimate = EstimateOptionsOf(options, catalog);
  LookPairs pairs;
  std::int64_t pair_scenes = 0;
  if (options.look_pair_scenes > 0) {
    if (options.progress) options.progress(FitPhase::kLookPairs, 0);
    LookPairOptions lo;
    lo.scenes = options.look_pair_scenes;
    lo.threads = options.threads;
    lo.progress = options.look_pair_progress;
    pairs = RenderCalibrationLookPairs(data, svm, shape, lo);
    pair_scenes = std::min(options.look_pair_scenes, data.total_scenes);
    estimate.look_pairs = &pairs.views;
  }

  if (options.progress) options.progress(FitPhase::kFitting, 0);
  result.table = EstimateTable(clusters, catalog.Names(), shape, estimate, &result.report);
  AddInputProvenance(options, data, model, result.report, &result.table);
  result.table.provenance()["fit.concentration_look_pair_scenes"] = std::to_string(pair_scenes);
  if (!options.out_path.empty()) WriteTableFile(options.out_path, result.table);
  return result;
}

}  // namespace actsee::tables
