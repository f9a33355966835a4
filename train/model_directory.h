// The driver behind the pipeline's train stage: from a training dataset to
// a model directory holding the colour SVM (CV grid search on a capped,
// stratified sample, then a probability refit), the position regressor,
// their manifest and the grid search's svm_grid.json and svm_grid.png.
// The directory's bytes depend only on the dataset's content, the options
// below (less threads and progress) and data_name: no times and no paths
// but data_name go into it, so two runs of the same inputs in two
// directories write the same files (and a table fitted on them is the same).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "train/position_training.h"
#include "train/svm_training.h"

namespace actsee::train {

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
