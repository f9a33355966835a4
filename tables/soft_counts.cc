// Accumulation of the SVM's probability vectors into soft counts.
#include "tables/soft_counts.h"

#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace actsee::tables {

double SoftCounts::RowTotal(std::size_t row) const {
  double total = 0.0;
  for (int u = 0; u < shape.num_types; ++u) total += soft[row * shape.num_types + u];
  return total;
}

void ValidateClusters(const std::vector<CalibrationCluster>& clusters, const TableShape& shape) {
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    const CalibrationCluster& c = clusters[i];
    if (c.true_type < 0 || c.true_type >= shape.num_types) {
      throw InputError(fmt::format("calibration cluster {}: type {} outside 0..{}", i, c.true_type,
                                   shape.num_types - 1));
    }
    if (c.theta_level < 0 || c.theta_level >= shape.theta_levels) {
      throw InputError(fmt::format("calibration cluster {}: theta_level {} outside 0..{}", i,
                                   c.theta_level, shape.theta_levels - 1));
    }
    if (c.occlusion_level < 0 || c.occlusion_level >= shape.occlusion_levels) {
      throw InputError(fmt::format("calibration cluster {}: occlusion_level {} outside 0..{}", i,
                                   c.occlusion_level, shape.occlusion_levels - 1));
    }
    if (static_cast<int>(c.probabilities.size()) != shape.num_types) {
      throw InputError(fmt::format("calibration cluster {}: {} SVM probabilities, expected {}", i,
                                   c.probabilities.size(), shape.num_types));
    }
    double sum = 0.0;
    for (std::size_t u = 0; u < c.probabilities.size(); ++u) {
      const double p = c.probabilities[u];
      if (!std::isfinite(p) || p < 0.0) {
        throw InputError(fmt::format(
            "calibration cluster {}: SVM probability of type {} is {}, expected finite and >= 0",
            i, u, p));
      }
      sum += p;
    }
    if (std::abs(sum - 1.0) > 1e-3) {
      throw InputError(fmt::format(
          "calibration cluster {}: SVM probabilities sum to {:.6g}, expected 1 within 1e-3", i, sum));
    }
  }
}

SoftCounts AccumulateSoftCounts(const std::vector<CalibrationCluster>& clusters,
                                const TableShape& shape,
                                const std::vector<std::size_t>* indices) {
  SoftCounts counts;
  counts.shape = shape;
  counts.soft.assign(shape.rows() * shape.num_types, 0.0);
  counts.clusters.assign(shape.rows(), 0);
  auto add = [&](const CalibrationCluster& c) {
    if (c.merged) {
      ++counts.merged_left_out;
      return;
    }
    const std::size_t row = shape.RowIndex(c.true_type, c.theta_level, c.occlusion_level);
    double sum = 0.0;
    for (double p : c.probabilities) sum += p;
    for (int u = 0; u < shape.num_types; ++u) {
      counts.soft[row * shape.num_types + u] += c.probabilities[u] / sum;
    }
    ++counts.clusters[row];
    ++counts.used;
  };
  if (indices == nullptr) {
    for (const CalibrationCluster& c : clusters) add(c);
  } else {
    for (std::size_t i : *indices) add(clusters.at(i));
  }
  return counts;
}

}  // namespace actsee::tables
