// The one writer of a model directory, for the pipeline's train stage and
// for `actsee train svm|position`: each model's manifest entry
// (SvmProvenance, PositionProvenance), the model files with the SVM grid
// search's svm_grid.json and svm_grid.png (SaveColourSvm,
// SavePositionRegressor), and the pipeline's driver over both
// (TrainModelDirectory: CV grid search on a capped, stratified sample, a
// probability refit, then the position regressor). The directory's bytes
// depend only on the dataset's content, the training options (less threads
// and progress) and the recorded data name: no times and no paths but that
// name go into it, so two runs of the same inputs in two directories write
// the same files (and a table fitted on them is the same).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "datagen/dataset.h"
#include "models/model_provenance.h"
#include "train/position_training.h"
#include "train/svm_grid_search.h"
#include "train/svm_training.h"

namespace actsee::train {

// What a model directory records about the data a model was trained on.
struct TrainedOn {
  const datagen::Dataset& data;         // its feature spec and content hash
  std::vector<std::string> type_names;  // index = type id
  // training_data.path (the pipeline's run-relative "data/train/train.h5");
  // empty: the path the dataset was read from.
  std::string data_name;
};

// The manifest entries: the feature spec, the type names, the dataset by
// its recorded name, the rows the final fit used and only the figures the
// inputs fix (SVM: cv_accuracy; trees: validation_error_cm and
// centroid_validation_error_cm), never a time. The other figures and the
// times belong in a report beside the models.
models::ModelProvenance SvmProvenance(const TrainedOn& on, const SvmTrainingResult& svm);
models::ModelProvenance PositionProvenance(const TrainedOn& on,
                                           const PositionTrainingResult& position);

// colour_svm.model and its manifest section, then svm_grid.json and
// svm_grid.png (the search `grid` describes).
// @throws InputError when the directory cannot be written.
void SaveColourSvm(const std::string& out_dir, const TrainedOn& on, const SvmTrainingResult& svm,
                   const SvmGridOptions& grid);
// position_trees.yml and its manifest section.
void SavePositionRegressor(const std::string& out_dir, const TrainedOn& on,
                           const PositionTrainingResult& position);

struct ModelDirectoryOptions {
  std::string data_path;  // training dataset (HDF5, from datagen)
  // What the manifest records as training_data.path (the pipeline's
  // run-relative "data/train/train.h5"); empty: data_path as given.
  std::string data_name;
  std::string out_dir;                  // model directory, created if needed
  std::vector<std::string> type_names;  // the catalog's, index = type id; at least two
  std::size_t search_samples = 4000;    // cap on the grid search's rows (0: all)
  bool fine_grid = false;               // a fine grid around the coarse optimum
  std::uint64_t seed = 1;               // folds, subsamples, libsvm's shuffle, trees' split
  int threads = 1;                      // the files do not depend on it
  // fraction in [0, 1] of the training done and what runs now; the
  // measured times are told here (never written to a file).
  std::function<void(double fraction, const std::string& what)> progress;
};

struct ModelDirectoryResult {
  SvmTrainingResult svm;
  PositionTrainingResult position;
};

// @throws InputError for an unreadable dataset, fewer than two type names,
// data the trainers refuse (naming data_path), or a model directory that
// cannot be written.
ModelDirectoryResult TrainModelDirectory(const ModelDirectoryOptions& options);

}  // namespace actsee::train
