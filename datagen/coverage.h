// Coverage of the observation table's cells by a dataset (DESIGN.md section
// 4): sample counts per (type, theta level, occlusion level), and the cells
// the geometry makes impossible, with the reason.
#pragma once

#include <string>
#include <vector>

#include "core/catalog.h"
#include "datagen/dataset.h"

namespace actsee::datagen {

struct CoverageReport {
  std::vector<std::string> type_names;
  int theta_levels = 0;
  int occlusion_levels = 0;
  std::vector<int> counts;            // [type][theta][level], non-merged rows
  std::vector<std::string> impossible;  // same index; empty when reachable
  int merged_rows = 0;                // rows left out (segmentation failures)

  int Index(int t, int k, int l) const { return (t * theta_levels + k) * occlusion_levels + l; }
  // Reachable cells with fewer than min_count samples.
  int CellsBelow(int min_count) const;
  int MinReachableCount() const;
};

// @throws InputError when the dataset's type names differ from the catalog's
// or a theta level is outside 0..theta_levels-1.
CoverageReport Coverage(const Dataset& dataset, const core::Catalog& catalog, int theta_levels);

// A person's summary: totals, the least covered cells, the impossible ones.
std::string CoverageText(const CoverageReport& report, int min_count);

}  // namespace actsee::datagen
