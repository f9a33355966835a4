// Out-of-fold predictions for the train commands' targets when no held-out
// test set is given: k folds grouped by scene, so that the clusters
// of one scene, which share lighting, sensor noise and occluders, never sit
// on both sides of a split; each fold is predicted by a model fitted, at the
// chosen hyper-parameters, on the other folds only.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"

namespace actsee::train {

// Fold in [0, folds) of each entry of scene_ids, the same for every entry of
// one scene: the distinct scenes are shuffled (seeded) and each goes to the
// fold with the fewest rows so far (ties: the lower fold), which keeps the
// folds' sizes close. @throws InputError for folds < 2 or fewer distinct
// scenes than folds.
std::vector<int> SceneGroupedFolds(const std::vector<std::int64_t>& scene_ids, int folds,
                                   std::uint64_t seed);

struct OutOfFoldOptions {
  int folds = 5;
  std::uint64_t seed = 1;  // the fold assignment
  int threads = 1;         // folds fitted in parallel; results do not depend on it
  std::function<void(int done, int total)> progress;  // serialised, after each fold
};

// rows[i] was predicted predicted[i] by the model of fold[i], which never saw
// a row of rows[i]'s scene.
template <typename Prediction>
struct OutOfFold {
  std::vector<std::size_t> rows;
  std::vector<int> fold;
  std::vector<Prediction> predicted;
  int folds = 0;
};

// The colour SVM at `fit` (fitted without probability estimates: libsvm's
// decision does not use them) on table rows `rows`. A training fold holding
// a single class predicts that class. @throws InputError as
// SceneGroupedFolds and ColourSvm::Fit.
OutOfFold<int> PredictColourSvmOutOfFold(const datagen::ClusterTable& table,
                                         const std::vector<std::size_t>& rows, int num_types,
                                         const models::ColourSvmOptions& fit,
                                         const OutOfFoldOptions& options);

// The position trees at `fit` on table rows `rows`.
OutOfFold<models::PositionCm> PredictPositionOutOfFold(const datagen::ClusterTable& table,
                                                       const std::vector<std::size_t>& rows,
                                                       const models::PositionRegressorOptions& fit,
                                                       const OutOfFoldOptions& options);

}  // namespace actsee::train
