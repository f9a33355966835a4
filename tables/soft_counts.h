// Soft counts for the observation table (docs/design.md section 6):
// each calibration cluster adds the SVM's probability vector over observed
// types t' to the row (true type t, theta level, observation cell), and each
// missed object (no cluster showed it) adds one to that row's last outcome,
// "not seen". That matches how the planner observes: a type sampled from the
// SVM's output, or no reading at all. Plain inputs only, so that the
// estimation is tested without HDF5 or libsvm.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/region_occlusion.h"

namespace actsee::tables {

// The rows of a table: per true type t, theta_levels x cells(t) rows (its
// core::CellScheme decides the cells), in ObservationTable's order; each row
// a distribution over outcomes() = num_types + 1 outcomes (the observed
// types, then "not seen").
class TableShape {
 public:
  TableShape() = default;
  // Every type of the kWhole scheme with `whole_levels` cells.
  TableShape(int num_types, int theta_levels, int whole_levels);
  TableShape(std::vector<core::CellScheme> schemes, int theta_levels,
             int whole_levels = core::kOcclusionLevels, int region_levels = core::kRegionLevels);

  int num_types = 0;
  int theta_levels = 0;
  int whole_levels = 0;
  int region_levels = 0;
  std::vector<core::CellScheme> schemes;

  int outcomes() const { return num_types + 1; }
  int not_seen() const { return num_types; }  // the outcome index of "not seen"
  int cells(int t) const { return core::CellCount(schemes[t], whole_levels, region_levels); }
  std::size_t rows() const { return rows_; }
  std::size_t RowIndex(int t, int theta, int cell) const {
    return first_row_[t] + static_cast<std::size_t>(theta) * cells(t) + cell;
  }
  // The neighbouring cells of type t, the edges of the smoothing prior
  // along the occlusion axes: (l, l + 1) for whole levels; for region cells
  // the neighbours along each region's level.
  std::vector<std::pair<int, int>> Neighbours(int t) const;

 private:
  void Layout();
  std::vector<std::size_t> first_row_;
  std::size_t rows_ = 0;
};

// One calibration sample, as the estimation needs it: a cluster, or a
// missed object (no cluster matched it: the outcome "not seen").
struct CalibrationCluster {
  int true_type = 0;
  int theta_level = 0;
  int cell = 0;                       // observation cell (core::ObservationCell)
  bool merged = false;                // spans two objects: left out, and counted
  bool missed = false;                // no cluster: counts as "not seen", no probabilities
  std::int64_t scene_id = 0;          // folds of the cross-validation are scenes
  std::vector<double> probabilities;  // the SVM's p(t' | features), num_types entries
};

struct SoftCounts {
  TableShape shape;
  std::vector<double> soft;             // [row][outcome], rows() * outcomes()
  std::vector<std::uint32_t> clusters;  // clusters and missed objects behind each row
  std::size_t used = 0;                 // clusters and missed objects counted
  std::size_t missed = 0;               // of which missed objects
  std::size_t merged_left_out = 0;      // merged clusters skipped

  double RowTotal(std::size_t row) const;
};

// Checks every sample. @throws InputError naming the sample index and the
// field: a type, theta or cell out of range, a probability vector of the
// wrong size, NaN, negative, or not summing to 1 within 1e-3 (a missed
// object has none).
void ValidateClusters(const std::vector<CalibrationCluster>& clusters, const TableShape& shape);

// Soft counts over the given indices (all when `indices` is null); merged
// clusters are skipped and counted. Samples must be valid.
SoftCounts AccumulateSoftCounts(const std::vector<CalibrationCluster>& clusters,
                                const TableShape& shape,
                                const std::vector<std::size_t>* indices = nullptr);

}  // namespace actsee::tables
