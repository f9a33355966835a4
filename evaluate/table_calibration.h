// How well an observation table p(t' | t, theta, cell) predicts held-out
// data (docs/design.md section 6): mean log-likelihood of the test
// clusters' observations under the table against the raw counts with
// add-one smoothing, a reliability diagram, and the cells where table and
// data disagree most, weighted by their sample counts.
//
// An observation is a type t' drawn from the classifier's distribution q
// (the planner's observation model, the paper's section III-B), so a
// cluster's log-likelihood is its expectation sum_t' q(t') log p(t'), and its
// empirical frequency of t' is q(t').
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/observation_table.h"

namespace actsee::evaluate {

struct CalibrationSample {
  int true_type = 0;
  int theta_level = 0;
  // The table's observation cell of the cluster (datagen::ClusterTable::cell;
  // the eq. 2 level for a whole-cell type), the name kept from version 1.
  int occlusion_level = 0;
  std::int64_t scene_id = 0;
  std::vector<double> probabilities;  // classifier's q(t'), num_types entries
};

// @throws InputError naming the sample index and field for a type or level
// outside the table, or a distribution of the wrong size, negative, NaN or
// not summing to 1 within 1e-3. Also for an empty set.
void ValidateSamples(const std::vector<CalibrationSample>& samples,
                     const planner::ObservationTable& table_shape);

// Rows (soft counts + 1) / (n + num_types) from the given samples (all when
// indices is null), counts = clusters per row; shape taken from `shape`.
planner::ObservationTable AddOneTable(const std::vector<CalibrationSample>& samples,
                                      const planner::ObservationTable& shape,
                                      const std::vector<std::size_t>* indices = nullptr);

// Mean over the samples (all when indices is null) of
// sum_t' q(t') log max(p(t'), 1e-12), in nats.
double MeanLogLikelihood(const planner::ObservationTable& table,
                         const std::vector<CalibrationSample>& samples,
                         const std::vector<std::size_t>* indices = nullptr);

// The add-one baseline evaluated by k-fold cross-validation over scenes
// (fold = scene_id mod folds): each fold scored by the table made from the
// others. Used when no separate calibration set is given.
double CrossValidatedAddOneLogLikelihood(const std::vector<CalibrationSample>& samples,
                                         const planner::ObservationTable& shape, int folds);

struct ReliabilityBin {
  double lower = 0.0, upper = 0.0;  // predicted-probability range
  double mean_predicted = 0.0;
  double mean_observed = 0.0;  // mean of q(t') over the bin's pairs
  std::int64_t pairs = 0;      // (cluster, t') pairs in the bin
};

struct ReliabilityDiagram {
  std::vector<ReliabilityBin> bins;
  double expected_calibration_error = 0.0;  // sum_b pairs_b |pred_b - obs_b| / pairs
};

// Every (cluster, t') pair: predicted p(t' | cell), observed q(t'); binned
// by predicted probability into `bins` equal bins over [0, 1].
ReliabilityDiagram MakeReliabilityDiagram(const planner::ObservationTable& table,
                                          const std::vector<CalibrationSample>& samples,
                                          int bins = 10);

struct CellDisagreement {
  int true_type = 0, theta_level = 0, occlusion_level = 0;
  std::int64_t test_samples = 0;     // test clusters in the cell
  std::uint32_t table_count = 0;     // the table's own sample count
  std::vector<double> table_row;     // p(. | cell)
  std::vector<double> observed_row;  // mean q over the cell's clusters
  double kl = 0.0;                   // KL(observed || table), nats
  double total_variation = 0.0;      // 0.5 sum |observed - table|
  double score = 0.0;                // test_samples * kl
};

// Cells with at least one test sample, sorted by score (largest first;
// ties by cell index).
std::vector<CellDisagreement> RankDisagreement(const planner::ObservationTable& table,
                                               const std::vector<CalibrationSample>& samples);

struct TableCalibrationReport {
  std::vector<std::string> type_names;
  std::int64_t samples = 0;
  double table_log_likelihood = 0.0;
  double add_one_log_likelihood = 0.0;
  std::string add_one_source;  // "calibration set" or "5-fold cross-validation over scenes"
  ReliabilityDiagram reliability;
  std::vector<CellDisagreement> disagreement;
};

// The whole report. With `calibration` non-empty the add-one baseline is fit
// on it; otherwise it is cross-validated over the test scenes.
TableCalibrationReport MakeTableCalibrationReport(
    const planner::ObservationTable& table, const std::vector<CalibrationSample>& test,
    const std::vector<CalibrationSample>& calibration = {}, int folds = 5, int bins = 10);

}  // namespace actsee::evaluate
