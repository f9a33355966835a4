// The `actsee train position` driver: chooses the trees' depth and
// minimum sample count on a validation split made by scene (so clusters of
// one scene never sit on both sides), refits on all rows with the choice,
// and evaluates a regressor against the cluster-centroid baseline by
// occlusion level (the targets of docs/models.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "datagen/dataset.h"
#include "models/position_regressor.h"

namespace actsee::train {

struct PositionTrainingOptions {
  std::vector<int> depths = {4, 6, 8, 10, 12, 15, 20, 25};
  std::vector<int> min_sample_counts = {2, 5, 10, 20};
  double validation_fraction = 0.2;  // of the scenes
  std::size_t max_samples = 0;       // cap on the rows used; 0: all
  int threads = 1;
  std::uint64_t seed = 1;
  std::function<void(int done, int total)> progress;  // serialised
  bool IsValid(std::string* why) const;
};

struct PositionCandidate {
  int max_depth = 0;
  int min_sample_count = 0;
  double validation_error_cm = 0;  // mean Euclidean error on the validation split
};

struct PositionTrainingResult {
  models::PositionRegressor model;
  std::vector<PositionCandidate> candidates;
  PositionCandidate best;  // smallest error; ties: shallower, then larger min count
  double centroid_validation_error_cm = 0;
  std::size_t train_rows = 0, validation_rows = 0, merged_left_out = 0;
  std::vector<std::size_t> rows;  // table rows of the final fit (train + validation)
  double seconds = 0;
};

// @throws InputError when the table lacks the needed columns or is too small
// to split (fewer than 2 scenes or rows).
PositionTrainingResult TrainPositionRegressor(const datagen::ClusterTable& table,
                                              const PositionTrainingOptions& options);

struct PositionEvaluation {
  // By occlusion level 0..9: rows, mean Euclidean error (cm) of the model and
  // of the centroid baseline, and the model's mean absolute error per axis.
  std::vector<int> rows;
  std::vector<double> model_error_cm, centroid_error_cm, model_abs_x_cm, model_abs_y_cm;
  int rows_levels_0_2 = 0;
  double model_error_levels_0_2_cm = 0, centroid_error_levels_0_2_cm = 0;
};
PositionEvaluation EvaluatePositionRegressor(const models::PositionRegressor& model,
                                             const datagen::ClusterTable& table);
// The same from given predictions: predicted[i] is the centre predicted for
// table row rows[i] (merged rows are skipped, as above).
PositionEvaluation EvaluatePositionPredictions(const datagen::ClusterTable& table,
                                               const std::vector<std::size_t>& rows,
                                               const std::vector<models::PositionCm>& predicted);
std::string PositionEvaluationToJson(const PositionEvaluation& e);
// The targets: error <= 1.0 cm at levels 0-2, below the centroid baseline at
// every level with at least 50 rows. `source` names where the predictions
// come from ("held-out", "out-of-fold").
std::string FormatPositionTargets(const PositionEvaluation& e,
                                  const std::string& source = "held-out");

}  // namespace actsee::train
