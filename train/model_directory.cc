// The model directory's writer: the manifest entries, the model and grid
// files, and TrainModelDirectory (the SVM, then the position regressor).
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

models::ModelProvenance SvmProvenance(const TrainedOn& on, const SvmTrainingResult& svm) {
  models::ModelProvenance p;
  p.feature_spec = on.data.clusters.spec;
  p.type_names = on.type_names;
  p.training_data = {on.data_name.empty() ? on.data.path : on.data_name, svm.rows_used,
                     on.data.content_hash};
  p.metrics = {{"cv_accuracy", svm.grid.best.cv_accuracy()}};
  return p;
}

models::ModelProvenance PositionProvenance(const TrainedOn& on,
                                           const PositionTrainingResult& position) {
  models::ModelProvenance p;
  p.feature_spec = on.data.clusters.spec;
  p.type_names = on.type_names;
  p.training_data = {on.data_name.empty() ? on.data.path : on.data_name,
                     position.train_rows + position.validation_rows, on.data.content_hash};
  p.metrics = {{"validation_error_cm", position.best.validation_error_cm},
               {"centroid_validation_error_cm", position.centroid_validation_error_cm}};
  return p;
}

void SaveColourSvm(const std::string& out_dir, const TrainedOn& on, const SvmTrainingResult& svm,
                   const SvmGridOptions& grid) {
  svm.svm.Save(out_dir, SvmProvenance(on, svm));
  WriteFileAtomically(Join(out_dir, "svm_grid.json"), GridToJson(svm.grid, grid));
  WriteFileAtomically(Join(out_dir, "svm_grid.png"), GridHeatmapPng(svm.grid, grid.kernel));
}

void SavePositionRegressor(const std::string& out_dir, const TrainedOn& on,
                           const PositionTrainingResult& position) {
  position.model.Save(out_dir, PositionProvenance(on, position));
}

ModelDirectoryResult TrainModelDirectory(const ModelDirectoryOptions& options) {
  if (options.type_names.size() < 2) {
    throw InputError("type_names: expected the catalog's type names (at least two)");
  }
  const auto progress = [&options](double fraction, const std::string& what) {
    if (options.progress) options.progress(fraction, what);
  };
  const datagen::Dataset d = datagen::ReadDataset(options.data_path);
  models::CheckModelDirectory(options.out_dir);
  const TrainedOn on{d, options.type_names, options.data_name};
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
  // The wall times go to the progress line only.
  SaveColourSvm(options.out_dir, on, svm, so.grid);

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
  SavePositionRegressor(options.out_dir, on, pos);
  progress(1.0, fmt::format("position regressor: {:.1f} s", pos.seconds));
  return result;
}

}  // namespace actsee::train
