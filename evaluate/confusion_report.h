// The report of "evaluate classifier confusion by occlusion":
// for each model occlusion level of eq. 2, and separately for each tenth of
// the rendered visible fraction, the confusion matrix of true type against
// the classifier's most likely type, with accuracy and macro-F1 and their
// 95% intervals; and accuracy per (type, theta level) and (type, level).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evaluate/stats.h"

namespace actsee::evaluate {

// One test cluster as the confusion report needs it.
struct ClassifiedCluster {
  int true_type = 0;
  int predicted_type = 0;  // argmax of the classifier's distribution
  int theta_level = 0;
  int occlusion_level = 0;   // model level of eq. 2
  double visib_fract = 1.0;  // BOP: px_count_visib / px_count_all, in [0, 1]
  std::int64_t scene_id = 0;
};

struct ConfusionOptions {
  int theta_levels = 10;
  int occlusion_levels = 10;
  int visibility_bins = 10;    // bins of width 1 / visibility_bins over [0, 1]
  BootstrapOptions bootstrap;  // for the macro-F1 interval
  double z = 1.96;             // Wilson interval of the accuracy
};

// A group of clusters (a level, a bin, or all) and its statistics.
struct GroupConfusion {
  std::string label;   // "occlusion 3", "visib_fract [0.3, 0.4)", "all"
  double lower = 0.0;  // the group's range (level, or visib_fract bounds)
  double upper = 0.0;
  ConfusionMatrix matrix;
  double accuracy = 0.0;
  Interval accuracy_ci;
  double macro_f1 = 0.0;
  Interval macro_f1_ci;
};

// Accuracy of one cell of a breakdown (type x theta, type x occlusion).
struct CellAccuracy {
  std::int64_t samples = 0;
  std::int64_t correct = 0;
  double accuracy = 0.0;  // 0 when samples == 0
  Interval ci;
};

struct ConfusionReport {
  std::vector<std::string> type_names;
  ConfusionOptions options;
  GroupConfusion overall;
  std::vector<GroupConfusion> by_occlusion;   // options.occlusion_levels groups
  std::vector<GroupConfusion> by_visibility;  // options.visibility_bins groups
  // [type][theta], [type][occl]: row-major.
  std::vector<CellAccuracy> by_type_theta;
  std::vector<CellAccuracy> by_type_occlusion;

  const CellAccuracy& TypeTheta(int type, int theta) const {
    return by_type_theta[static_cast<std::size_t>(type) * options.theta_levels + theta];
  }
  const CellAccuracy& TypeOcclusion(int type, int occl) const {
    return by_type_occlusion[static_cast<std::size_t>(type) * options.occlusion_levels + occl];
  }
};

// Bin of a visible fraction: min(bins - 1, floor(bins * v)).
int VisibilityBin(double visib_fract, int bins);

// Builds the report. @throws InputError when there are no clusters, or a
// cluster's type, level or visible fraction is out of range (naming the
// cluster's index and the field).
ConfusionReport MakeConfusionReport(const std::vector<ClassifiedCluster>& clusters,
                                    const std::vector<std::string>& type_names,
                                    const ConfusionOptions& options = {});

}  // namespace actsee::evaluate
