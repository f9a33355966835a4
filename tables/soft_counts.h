// Soft counts for the observation table (DESIGN.md section 6): each
// calibration cluster adds the SVM's probability vector over observed types
// t' to the row (true type t, theta level, model occlusion level). That
// matches how the planner observes: a type sampled from the SVM's output.
// Plain inputs only, so that the estimation is tested without HDF5 or libsvm.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace actsee::tables {

struct TableShape {
  int num_types = 0;
  int theta_levels = 0;
  int occlusion_levels = 0;

  std::size_t rows() const {
    return static_cast<std::size_t>(num_types) * theta_levels * occlusion_levels;
  }
  std::size_t RowIndex(int t, int theta, int occl) const {
    return (static_cast<std::size_t>(t) * theta_levels + theta) * occlusion_levels + occl;
  }
};

// One calibration cluster, as the estimation needs it.
struct CalibrationCluster {
  int true_type = 0;
  int theta_level = 0;
  int occlusion_level = 0;      // model level of eq. 2
  bool merged = false;          // spans two objects: left out, and counted
  std::int64_t scene_id = 0;    // folds of the cross-validation are scenes
  std::vector<double> probabilities;  // the SVM's p(t' | features), num_types entries
};

struct SoftCounts {
  TableShape shape;
  std::vector<double> soft;              // [row][t'], rows() * num_types
  std::vector<std::uint32_t> clusters;   // clusters behind each row
  std::size_t used = 0;                  // clusters counted
  std::size_t merged_left_out = 0;       // merged clusters skipped

  double RowTotal(std::size_t row) const;
};

// Checks every cluster. @throws InputError naming the cluster index and the
// field: a type, theta or occlusion level out of range, a probability vector
// of the wrong size, NaN, negative, or not summing to 1 within 1e-3.
void ValidateClusters(const std::vector<CalibrationCluster>& clusters, const TableShape& shape);

// Soft counts over the given cluster indices (all when `indices` is null);
// merged clusters are skipped and counted. Clusters must be valid.
SoftCounts AccumulateSoftCounts(const std::vector<CalibrationCluster>& clusters,
                                const TableShape& shape,
                                const std::vector<std::size_t>* indices = nullptr);

}  // namespace actsee::tables
