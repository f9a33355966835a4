// TrainModelDirectory: the SVM, then the position regressor, into one
// model directory with the provenance of the dataset they were trained on.
#include "train/model_directory.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "train/svm_grid_search.h"

namespace actsee::train {
namespace {

std::string Join(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

ModelDirectoryResult TrainModelDirectory(const ModelDirectoryOptions& options) {
  if (options.type_names.size() < 2) {
    throw InputError("type_names: expected the catalog's type names (at least two)");
  }
  const auto progress = [&options](double fraction, const std::string& what) {
    if (options.progress) options.progress(fraction, what);
  };
  const datagen::Dataset d = datagen::ReadDataset(options.data_path);
  models::CheckModelDirectory(options.out_dir);
  const int num_types = static_cast<int>(options.type_names.size());
  SvmTrainingOptions so;
  so.search_samples = options.search_samples;
  so.grid.fine = options.fine_grid;
  so.grid.threads = options.threads;
  so.grid.seed = options.seed;
  so.grid.progress = [&progress](int done, int total, const std::string& stage) {
    progress(0.8 * done / std::max(1, total), "SVM grid search (" + stage + ")");
  };
  ModelDirectoryResult result;
  try {
    result.svm = TrainColourSvm(d.clusters, num_types, so);
  } catch (const InputError& e) {
    throw InputError(options.data_path + ": " + e.what());
  }
  const SvmTrainingResult& svm = result.svm;
  // Only what the inputs fix: the wall times go to the progress line.
  models::ModelProvenance mp;
  mp.feature_spec = d.clusters.spec;
  mp.type_names = options.type_names;
  mp.training_data = {options.data_name.empty() ? options.data_path : options.data_name,
                      svm.rows_used, d.content_hash};
  mp.metrics = {{"cv_accuracy", svm.grid.best.cv_accuracy()}};
  svm.svm.Save(options.out_dir, mp);
  WriteFileAtomically(Join(options.out_dir, "svm_grid.json"), GridToJson(svm.grid, so.grid));
  WriteFileAtomically(Join(options.out_dir, "svm_grid.png"),
                      GridHeatmapPng(svm.grid, so.grid.kernel));

  progress(0.85, fmt::format("position regressor (SVM: grid search {:.1f} s, refit {:.1f} s)",
                             svm.search_seconds, svm.fit_seconds));
  PositionTrainingOptions po;
  po.threads = options.threads;
  po.seed = options.seed;
  try {
    result.position = TrainPositionRegressor(d.clusters, po);
  } catch (const InputError& e) {
    throw InputError(options.data_path + ": " + e.what());
  }
  const PositionTrainingResult& pos = result.position;
  models::ModelProvenance pp = mp;
  pp.training_data.rows = pos.train_rows + pos.validation_rows;
  pp.metrics = {{"validation_error_cm", pos.best.validation_error_cm},
                {"centroid_validation_error_cm", pos.centroid_validation_error_cm}};
  pos.model.Save(options.out_dir, pp);
  progress(1.0, fmt::format("position regressor: {:.1f} s", pos.seconds));
  return result;
}

}  // namespace actsee::train
