// Coverage of the observation table's cells by a dataset (docs/design.md section
// 4): sample counts per (type, theta level, observation cell), with the
// missed objects of each cell beside them, and the cells the geometry makes
// impossible, with the reason. A type's cells follow its core::CellScheme
// (10 whole-object levels, or 4 x 4 colour-region levels).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/region_occlusion.h"
#include "core/shelf.h"
#include "datagen/dataset.h"

namespace actsee::datagen {

struct CoverageReport {
  std::vector<std::string> type_names;
  std::vector<core::CellScheme> schemes;  // per type
  int theta_levels = 0;
  std::vector<int> cells;               // per type: its number of cells
  std::vector<int> first_row;           // per type: Index(t, 0, 0)
  std::vector<int> counts;              // [type][theta][cell], non-merged cluster rows
  std::vector<int> missed;              // same index: missed-object rows
  std::vector<std::string> impossible;  // same index; empty when reachable
  int merged_rows = 0;                  // rows left out (segmentation failures)

  int Index(int t, int k, int c) const { return first_row[t] + k * cells[t] + c; }
  // Reachable cells with fewer than min_count samples (clusters and missed
  // objects: the rows behind a table row).
  int CellsBelow(int min_count) const;
  int MinReachableCount() const;
  int Samples(int i) const { return counts[i] + missed[i]; }
};

// The least region level ([0] negative_y, [1] positive_y) to which the
// own other half of a two-colour type at theta level `theta` hides each of
// its colour regions through `camera`, over every grid cell of the shelf:
// the region cells below it are impossible at that orientation.
std::array<int, 2> LeastSelfOcclusionLevels(const core::ObjectType& type, const core::Shelf& shelf,
                                            const core::Camera& camera, int theta);

// `camera` is the one the dataset was rendered with: it decides how much of
// a two-tone box its own other half can hide (the impossible region cells).
// @throws InputError when the dataset's type names differ from the catalog's
// or a theta level or cell is outside the table.
CoverageReport Coverage(const Dataset& dataset, const core::Catalog& catalog,
                        const core::Shelf& shelf, const core::Camera& camera);

// A person's summary: totals, the least covered cells, the impossible ones.
std::string CoverageText(const CoverageReport& report, int min_count);

}  // namespace actsee::datagen
