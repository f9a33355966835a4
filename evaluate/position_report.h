// The report of the position regressor: MAE and RMSE of the
// estimated object centre (cm, in the shelf's x-y plane) by model occlusion
// level, against the baseline of the cluster's centroid (docs/design.md section
// 5), and the share of estimates that fall in the object's grid cell.
#pragma once

#include <cstdint>
#include <vector>

namespace actsee::evaluate {

struct PositionSample {
  int occlusion_level = 0;
  double true_x_cm = 0.0, true_y_cm = 0.0;            // object centre
  double predicted_x_cm = 0.0, predicted_y_cm = 0.0;  // regressor's estimate
  double centroid_x_cm = 0.0, centroid_y_cm = 0.0;    // baseline
};

// Errors of one estimator over one group of samples. The error of a sample
// is the Euclidean distance in x-y.
struct PositionErrors {
  double mae_cm = 0.0;
  double rmse_cm = 0.0;
  double in_cell = 0.0;  // share whose estimate lies in the true centre's cell
};

struct PositionGroup {
  int level = -1;  // occlusion level; -1 for all samples
  std::int64_t samples = 0;
  PositionErrors model;
  PositionErrors centroid;
};

struct PositionOptions {
  int occlusion_levels = 10;
  double cell_cm = 2.0;  // shelf grid cell (core::Shelf::cell_cm)
};

struct PositionReport {
  PositionOptions options;
  PositionGroup overall;
  std::vector<PositionGroup> by_occlusion;  // empty levels have samples == 0
};

// Cell index along one axis: floor(v / cell_cm).
int CellOf(double v_cm, double cell_cm);

// @throws InputError for an empty set, a level out of range or a
// non-finite coordinate (naming the sample index and the field).
PositionReport MakePositionReport(const std::vector<PositionSample>& samples,
                                  const PositionOptions& options = {});

}  // namespace actsee::evaluate
