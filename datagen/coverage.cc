// Coverage counts, and which cells no scene can reach: an object of height h
// is covered up to the tallest occluder's height at most, so its ratio (eq.
// 2) cannot exceed min(1, h_max / h). A colour region can also be hidden by
// the object's own other half (of its own height), so every region cell is
// reachable, except below the level its own other half hides it to at a
// given orientation wherever it stands (self-occlusion, through the camera).
#include "datagen/coverage.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <sstream>

#include "core/error.h"
#include "core/occlusion.h"

namespace actsee::datagen {
namespace {

// A two-colour type turned by theta hides part of one region behind the
// other by itself: a region can never be less hidden than it is with the
// object alone on the shelf. Through the camera that depends on where the
// object stands, so a cell is impossible at a theta level when it lies below
// the least self-occlusion over every grid cell of the shelf.
void MarkSelfOccluded(const core::Catalog& catalog, const core::Shelf& shelf,
                      const core::Camera& camera, int t, CoverageReport* r) {
  for (int k = 0; k < r->theta_levels; ++k) {
    const std::array<int, 2> least = LeastSelfOcclusionLevels(catalog.type(t), shelf, camera, k);
    for (int c = 0; c < r->cells[t]; ++c) {
      const std::array<int, 2> levels = core::CellLevels(r->schemes[t], c);
      for (int h = 0; h < 2; ++h) {
        if (levels[h] >= least[h]) continue;
        std::ostringstream why;
        why << "at theta level " << k << " the object's own other half hides its "
            << (h == 0 ? "negative_y" : "positive_y") << " region to level " << least[h]
            << " at least, wherever it stands";
        r->impossible[r->Index(t, k, c)] = why.str();
      }
    }
  }
}

void MarkImpossible(const core::Catalog& catalog, const core::Shelf& shelf,
                    const core::Camera& camera, CoverageReport* r) {
  double tallest = 0.0;
  for (const core::ObjectType& t : catalog.types()) tallest = std::max(tallest, t.height_cm);
  for (int t = 0; t < catalog.size(); ++t) {
    if (r->schemes[t] == core::CellScheme::kRegions) MarkSelfOccluded(catalog, shelf, camera, t, r);
    if (r->schemes[t] != core::CellScheme::kWhole) continue;
    const double h = catalog.type(t).height_cm;
    const double max_ratio = std::min(1.0, tallest / h);
    for (int l = 1; l < r->cells[t]; ++l) {
      if (l / 10.0 > max_ratio + 1e-9) {
        std::ostringstream why;
        why << "ratio " << l / 10.0 << " needs occluders " << l / 10.0 * h
            << " cm tall; the tallest type is " << tallest << " cm";
        for (int k = 0; k < r->theta_levels; ++k) r->impossible[r->Index(t, k, l)] = why.str();
      }
    }
  }
}

// Checks a row's theta level and cell; `where` names the column group.
void CheckRow(const CoverageReport& r, const Dataset& d, const std::string& where, std::size_t i,
              int type, int theta, int cell) {
  if (theta < 0 || theta >= r.theta_levels) {
    throw InputError(d.path + ": " + where + "/theta_level: row " + std::to_string(i) + ": level " +
                     std::to_string(theta) + " outside 0.." + std::to_string(r.theta_levels - 1));
  }
  if (cell < 0 || cell >= r.cells[type]) {
    throw InputError(d.path + ": " + where + "/cell: row " + std::to_string(i) + ": cell " +
                     std::to_string(cell) + " outside 0.." + std::to_string(r.cells[type] - 1) +
                     " of " + r.type_names[type] + " (" + core::CellSchemeName(r.schemes[type]) +
                     " cells)");
  }
}

}  // namespace

std::array<int, 2> LeastSelfOcclusionLevels(const core::ObjectType& type, const core::Shelf& shelf,
                                            const core::Camera& camera, int theta) {
  const std::vector<core::BackPlaneRect> alone{core::BackPlaneRect{}};  // no other object
  std::array<int, 2> least{core::kRegionLevels - 1, core::kRegionLevels - 1};
  for (int i = 0; i < shelf.cells_x; ++i) {
    for (int j = 0; j < shelf.cells_y; ++j) {
      const Eigen::Vector2d centre(shelf.CellCentreXCm(i), shelf.CellCentreYCm(j));
      const auto regions = core::RegionRects(type, centre, shelf.ThetaRad(theta));
      for (int h = 0; h < 2; ++h) {
        least[h] =
            std::min(least[h],
                     core::RegionLevelOf(core::RegionOcclusionRatio(camera, alone, 0, regions, h)));
      }
    }
  }
  return least;
}

int CoverageReport::CellsBelow(int min_count) const {
  int n = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (impossible[i].empty() && Samples(static_cast<int>(i)) < min_count) ++n;
  }
  return n;
}

int CoverageReport::MinReachableCount() const {
  int m = -1;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const int n = Samples(static_cast<int>(i));
    if (impossible[i].empty()) m = m < 0 ? n : std::min(m, n);
  }
  return std::max(m, 0);
}

CoverageReport Coverage(const Dataset& d, const core::Catalog& catalog, const core::Shelf& shelf,
                        const core::Camera& camera) {
  const int theta_levels = shelf.theta_levels;
  if (d.type_names != catalog.Names()) {
    throw InputError(d.path + ": /@type_names: the dataset's types differ from the catalog's");
  }
  CoverageReport r;
  r.type_names = d.type_names;
  r.theta_levels = theta_levels;
  int rows = 0;
  for (const core::ObjectType& t : catalog.types()) {
    r.schemes.push_back(core::CellSchemeOf(t));
    r.cells.push_back(core::CellCount(r.schemes.back()));
    r.first_row.push_back(rows);
    rows += theta_levels * r.cells.back();
  }
  r.counts.assign(static_cast<std::size_t>(rows), 0);
  r.missed.assign(r.counts.size(), 0);
  r.impossible.assign(r.counts.size(), "");
  MarkImpossible(catalog, shelf, camera, &r);
  const ClusterTable& c = d.clusters;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    if (c.merged[i]) {
      ++r.merged_rows;
      continue;
    }
    CheckRow(r, d, "/clusters", i, c.type[i], c.theta_level[i], c.cell[i]);
    ++r.counts[r.Index(c.type[i], c.theta_level[i], c.cell[i])];
  }
  const MissedTable& m = d.missed;
  for (std::size_t i = 0; i < m.rows(); ++i) {
    CheckRow(r, d, "/missed", i, m.type[i], m.theta_level[i], m.cell[i]);
    ++r.missed[r.Index(m.type[i], m.theta_level[i], m.cell[i])];
  }
  return r;
}

std::string CoverageText(const CoverageReport& r, int min_count) {
  std::ostringstream s;
  int impossible = 0, total = 0, missed = 0;
  for (std::size_t i = 0; i < r.counts.size(); ++i) {
    impossible += !r.impossible[i].empty();
    total += r.counts[i];
    missed += r.missed[i];
  }
  s << "cells: " << r.counts.size() << " (" << r.type_names.size() << " types x " << r.theta_levels
    << " theta levels x their observation cells)\n"
    << "rows counted: " << total << " clusters (merged rows left out: " << r.merged_rows << "), "
    << missed << " missed objects\n"
    << "fewest samples in a reachable cell: " << r.MinReachableCount() << "\n"
    << "reachable cells under " << min_count << " samples: " << r.CellsBelow(min_count) << "\n"
    << "impossible cells: " << impossible << "\n";
  s << "\nper type: cells, fewest samples over (theta, cell), cells under " << min_count
    << ", missed objects:\n";
  for (std::size_t t = 0; t < r.type_names.size(); ++t) {
    int m = -1, under = 0, lost = 0;
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int c = 0; c < r.cells[t]; ++c) {
        const int i = r.Index(static_cast<int>(t), k, c);
        lost += r.missed[i];
        if (!r.impossible[i].empty()) continue;
        m = m < 0 ? r.Samples(i) : std::min(m, r.Samples(i));
        under += r.Samples(i) < min_count;
      }
    }
    s << "  " << r.type_names[t] << ": " << r.cells[t] << " " << core::CellSchemeName(r.schemes[t])
      << " cells, fewest " << std::max(m, 0) << ", " << under << " under, " << lost << " missed\n";
  }
  int listed = 0;
  for (std::size_t t = 0; t < r.type_names.size(); ++t) {
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int c = 0; c < r.cells[t]; ++c) {
        const int i = r.Index(static_cast<int>(t), k, c);
        const std::string cell = core::CellLabel(r.schemes[t], c);
        if (!r.impossible[i].empty()) {
          s << "impossible: " << r.type_names[t] << " theta " << k << " cell " << cell << ": "
            << r.impossible[i] << "\n";
        } else if (r.Samples(i) < min_count && listed < 50) {
          ++listed;
          s << "under " << min_count << ": " << r.type_names[t] << " theta " << k << " cell "
            << cell << ": " << r.counts[i] << " clusters + " << r.missed[i] << " missed\n";
        }
      }
    }
  }
  const int below = r.CellsBelow(min_count);
  if (below > listed) {
    s << "... and " << below - listed << " more cells under " << min_count << " (the first "
      << listed << " listed; --json gives every cell)\n";
  }
  return s.str();
}

}  // namespace actsee::datagen
