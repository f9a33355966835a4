// The pipeline's scale presets (configs/pipeline.yaml): how many scenes each
// dataset gets, how hard the training searches, how many runs the benchmark
// makes, and the seeds that keep the train, calibration and test sets apart.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/rewards.h"
#include "tables/confusable.h"

namespace actsee::pipeline {

struct ScaleSettings {
  int train_scenes = 0;
  int calibration_scenes = 0;
  int test_scenes = 0;
  int svm_search_samples = 0;           // rows of the SVM's grid search
  bool svm_fine_grid = false;           // a fine grid around the coarse optimum
  bool table_cross_validation = false;  // choose the table prior by CV
  // Scenes of the calibration run re-rendered for the look concentration
  // (tables fit --look-pair-scenes; 0: across views).
  int look_pair_scenes = 0;
  int runs = 0;              // table-sampled runs per case and planner
  int perception_runs = 0;   // perception-in-the-loop runs per case and planner
  int despot_trials = 0;     // DESPOT trials per step (reproducible budget)
  int despot_scenarios = 0;  // DESPOT's K
  // The belief's prior P(target type) of the two benchmark stages
  // (planner::ObjectSearchOptions::target_prior); absent or null in the
  // file: uniform over each shape class (ours: the paper states no initial
  // belief).
  std::optional<double> target_prior;
  // The benchmark stages' discount (planner::ObjectSearchOptions::discount),
  // in (0, 1); absent in the file: the paper's 0.95.
  std::optional<double> discount;
  // The benchmark stages' rewards (planner::ObjectSearchOptions::rewards):
  // key rewards, a mapping of any of core::Rewards' fields
  // (yaml::RewardsOf); absent in the file: the paper's.
  std::optional<core::Rewards> rewards;
  // The tables-fit stage's confusable-pose weights (tables fit --confusable,
  // --confusable-tau, --confusable-clear-max, --confusable-prior; keys
  // confusable: fit|off, confusable_tau, confusable_clear_max,
  // confusable_prior, confusable_alpha); each absent key: tables::ConfusableOptions{}.
  tables::ConfusableOptions confusable;
};

struct PipelineConfig {
  std::uint64_t train_seed = 0;
  std::uint64_t calibration_seed = 0;
  std::uint64_t test_seed = 0;
  std::uint64_t benchmark_seed = 0;
  std::map<std::string, ScaleSettings> scales;  // smoke, default, paper
};

// @throws InputError naming the file, line and field.
PipelineConfig LoadPipelineConfig(const std::string& path);
// The built-in config, identical in content to configs/pipeline.yaml.
PipelineConfig DefaultPipelineConfig();
// @throws InputError naming the flag and the known scales.
const ScaleSettings& ScaleOf(const PipelineConfig& config, const std::string& scale);

}  // namespace actsee::pipeline
