// The table's row layout, and the accumulation of the SVM's probability
// vectors and the missed objects into soft counts.
#include "tables/soft_counts.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"

namespace actsee::tables {

TableShape::TableShape(int types, int thetas, int whole)
    : num_types(types),
      theta_levels(thetas),
      whole_levels(whole),
      region_levels(core::kRegionLevels),
      schemes(static_cast<std::size_t>(std::max(types, 0)), core::CellScheme::kWhole) {
  Layout();
}

TableShape::TableShape(std::vector<core::CellScheme> s, int thetas, int whole, int region)
    : num_types(static_cast<int>(s.size())),
      theta_levels(thetas),
      whole_levels(whole),
      region_levels(region),
      schemes(std::move(s)) {
  Layout();
}

void TableShape::Layout() {
  first_row_.clear();
  rows_ = 0;
  for (int t = 0; t < num_types; ++t) {
    first_row_.push_back(rows_);
    rows_ += static_cast<std::size_t>(theta_levels) * cells(t);
  }
}

std::vector<std::pair<int, int>> TableShape::Neighbours(int t) const {
  std::vector<std::pair<int, int>> edges;
  if (schemes[t] == core::CellScheme::kWhole) {
    for (int l = 0; l + 1 < whole_levels; ++l) edges.emplace_back(l, l + 1);
    return edges;
  }
  const int r = region_levels;
  for (int a = 0; a < r; ++a) {
    for (int b = 0; b < r; ++b) {
      if (a + 1 < r) edges.emplace_back(a * r + b, (a + 1) * r + b);
      if (b + 1 < r) edges.emplace_back(a * r + b, a * r + b + 1);
    }
  }
  return edges;
}

double SoftCounts::RowTotal(std::size_t row) const {
  double total = 0.0;
  const int k = shape.outcomes();
  for (int u = 0; u < k; ++u) total += soft[row * k + u];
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
    if (c.cell < 0 || c.cell >= shape.cells(c.true_type)) {
      throw InputError(fmt::format("calibration cluster {}: cell {} outside 0..{} ({} cells)", i,
                                   c.cell, shape.cells(c.true_type) - 1,
                                   core::CellSchemeName(shape.schemes[c.true_type])));
    }
    if (c.missed) {
      if (!c.probabilities.empty()) {
        throw InputError(
            fmt::format("calibration cluster {}: a missed object has no SVM output", i));
      }
      continue;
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
            "calibration cluster {}: SVM probability of type {} is {}, expected finite and >= 0", i,
            u, p));
      }
      sum += p;
    }
    if (std::abs(sum - 1.0) > 1e-3) {
      throw InputError(fmt::format(
          "calibration cluster {}: SVM probabilities sum to {:.6g}, expected 1 within 1e-3", i,
          sum));
    }
  }
}

SoftCounts AccumulateSoftCounts(const std::vector<CalibrationCluster>& clusters,
                                const TableShape& shape, const std::vector<std::size_t>* indices) {
  SoftCounts counts;
  counts.shape = shape;
  const int k = shape.outcomes();
  counts.soft.assign(shape.rows() * k, 0.0);
  counts.clusters.assign(shape.rows(), 0);
  auto add = [&](const CalibrationCluster& c) {
    if (c.merged) {
      ++counts.merged_left_out;
      return;
    }
    const std::size_t row = shape.RowIndex(c.true_type, c.theta_level, c.cell);
    if (c.missed) {
      counts.soft[row * k + shape.not_seen()] += 1.0;
      ++counts.missed;
    } else {
      double sum = 0.0;
      for (double p : c.probabilities) sum += p;
      for (int u = 0; u < shape.num_types; ++u) {
        counts.soft[row * k + u] += c.probabilities[u] / sum;
      }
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
