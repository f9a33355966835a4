// The `actsee train svm` driver: picks the training rows (merged
// clusters left out, an optional stratified cap), weighs unbalanced classes,
// runs the CV grid search (folds grouped by scene) on a stratified
// subsample, refits once with probability estimates on all chosen rows, and
// evaluates a classifier on a held-out table by occlusion level (the targets
// of docs/models.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "train/svm_grid_search.h"

namespace actsee::train {

struct SvmTrainingOptions {
  SvmGridOptions grid;                // kernel, folds, coarse/fine, threads, seed, progress
  std::size_t max_samples = 0;        // cap on the rows of the final fit; 0: all
  std::size_t search_samples = 4000;  // cap on the rows of the grid search; 0: all
  // Classes count as unbalanced when the largest has more than this many
  // times the rows of the smallest; then C is weighted by n / (k n_c).
  double imbalance_ratio = 1.5;
};

struct SvmTrainingResult {
  models::ColourSvm svm;
  SvmGridResult grid;
  std::vector<double> class_weights;      // empty when the classes are balanced
  std::vector<std::size_t> class_counts;  // rows per type in the final fit
  std::size_t merged_left_out = 0;
  std::size_t rows_used = 0;
  std::vector<std::size_t> rows;  // table rows of the final fit (rows_used of them)
  double search_seconds = 0;
  double fit_seconds = 0;
};

// Stratified, seeded subsample of `rows` keeping at most `cap` of them (each
// type keeps its share, rounded, at least one row); all of them when cap is 0
// or not smaller. The result is sorted.
std::vector<std::size_t> StratifiedSubsample(const std::vector<std::size_t>& rows,
                                             const std::vector<std::int32_t>& types,
                                             std::size_t cap, std::uint64_t seed);

// @throws InputError when the table lacks histograms, has fewer than two
// classes after merged clusters are left out, or holds a type >= num_types.
SvmTrainingResult TrainColourSvm(const datagen::ClusterTable& table, int num_types,
                                 const SvmTrainingOptions& options);

// Accuracy of a classifier on a held-out table (merged clusters left out).
struct SvmEvaluation {
  int num_types = 0;
  std::vector<int> rows_by_level, correct_by_level;  // occlusion levels 0..9
  int rows_level0_theta0 = 0, correct_level0_theta0 = 0;
  // confusion[level][t * num_types + t']: rows of true type t predicted t'.
  std::vector<std::vector<int>> confusion;
  int rows = 0, correct = 0;
  double accuracy() const { return rows > 0 ? static_cast<double>(correct) / rows : 0.0; }
};
SvmEvaluation EvaluateColourSvm(const models::ColourSvm& svm, const datagen::ClusterTable& table);
// The same counts from given predictions: predicted[i] is the type predicted
// for table row rows[i] (merged rows are skipped, as above).
// @throws InputError for a type outside [0, num_types).
SvmEvaluation EvaluateSvmPredictions(const datagen::ClusterTable& table,
                                     const std::vector<std::size_t>& rows,
                                     const std::vector<int>& predicted, int num_types);
std::string SvmEvaluationToJson(const SvmEvaluation& e, const std::vector<std::string>& type_names);
// Lines for a person: the curve by level, the level-0/theta-0 target (98 %)
// and, for each of `pairs` (the catalog's two-tone pairs, which a view of
// the shared half cannot tell apart: core::Catalog::TwoTonePairs), the two
// confusion rates by level. `source` names where the predictions come from
// ("held-out", "out-of-fold").
std::string FormatSvmTargets(const SvmEvaluation& e, const std::vector<std::string>& type_names,
                             const std::vector<core::TwoTonePair>& pairs,
                             const std::string& source = "held-out");

}  // namespace actsee::train
