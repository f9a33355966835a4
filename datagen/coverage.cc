// Coverage counts, and which cells no scene can reach: an object of height h
// is covered up to the tallest occluder's height at most, so its ratio (eq.
// 2) cannot exceed min(1, h_max / h).
#include "datagen/coverage.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "core/occlusion.h"

namespace actsee::datagen {

int CoverageReport::CellsBelow(int min_count) const {
  int n = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (impossible[i].empty() && counts[i] < min_count) ++n;
  }
  return n;
}

int CoverageReport::MinReachableCount() const {
  int m = -1;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (impossible[i].empty()) m = m < 0 ? counts[i] : std::min(m, counts[i]);
  }
  return std::max(m, 0);
}

CoverageReport Coverage(const Dataset& d, const core::Catalog& catalog, int theta_levels) {
  if (d.type_names != catalog.Names()) {
    throw InputError(d.path + ": /@type_names: the dataset's types differ from the catalog's");
  }
  CoverageReport r;
  r.type_names = d.type_names;
  r.theta_levels = theta_levels;
  r.occlusion_levels = core::kOcclusionLevels;
  const int types = catalog.size();
  r.counts.assign(static_cast<std::size_t>(types) * theta_levels * r.occlusion_levels, 0);
  r.impossible.assign(r.counts.size(), "");
  double tallest = 0.0;
  for (const core::ObjectType& t : catalog.types()) tallest = std::max(tallest, t.height_cm);
  for (int t = 0; t < types; ++t) {
    const double h = catalog.type(t).height_cm;
    const double max_ratio = std::min(1.0, tallest / h);
    for (int l = 1; l < r.occlusion_levels; ++l) {
      if (l / 10.0 > max_ratio + 1e-9) {
        std::ostringstream why;
        why << "ratio " << l / 10.0 << " needs occluders " << l / 10.0 * h
            << " cm tall; the tallest type is " << tallest << " cm";
        for (int k = 0; k < theta_levels; ++k) r.impossible[r.Index(t, k, l)] = why.str();
      }
    }
  }
  const ClusterTable& c = d.clusters;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    if (c.merged[i]) {
      ++r.merged_rows;
      continue;
    }
    if (c.theta_level[i] >= theta_levels) {
      throw InputError(d.path + ": /clusters/theta_level: row " + std::to_string(i) +
                       ": level " + std::to_string(c.theta_level[i]) + " outside 0.." +
                       std::to_string(theta_levels - 1));
    }
    ++r.counts[r.Index(c.type[i], c.theta_level[i], c.occlusion_level[i])];
  }
  return r;
}

std::string CoverageText(const CoverageReport& r, int min_count) {
  std::ostringstream s;
  int impossible = 0, total = 0;
  for (std::size_t i = 0; i < r.counts.size(); ++i) {
    impossible += !r.impossible[i].empty();
    total += r.counts[i];
  }
  s << "cells: " << r.counts.size() << " (" << r.type_names.size() << " types x "
    << r.theta_levels << " theta levels x " << r.occlusion_levels << " occlusion levels)\n"
    << "rows counted: " << total << " (merged rows left out: " << r.merged_rows << ")\n"
    << "fewest samples in a reachable cell: " << r.MinReachableCount() << "\n"
    << "reachable cells under " << min_count << " samples: " << r.CellsBelow(min_count) << "\n"
    << "impossible cells: " << impossible << "\n";
  s << "\nsamples per occlusion level (all types and orientations):\n";
  for (int l = 0; l < r.occlusion_levels; ++l) {
    int n = 0;
    for (std::size_t t = 0; t < r.type_names.size(); ++t) {
      for (int k = 0; k < r.theta_levels; ++k) n += r.counts[r.Index(static_cast<int>(t), k, l)];
    }
    s << "  level " << l << ": " << n << "\n";
  }
  s << "\nper type, fewest samples over (theta, level):\n";
  for (std::size_t t = 0; t < r.type_names.size(); ++t) {
    int m = -1;
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int l = 0; l < r.occlusion_levels; ++l) {
        const int i = r.Index(static_cast<int>(t), k, l);
        if (r.impossible[i].empty()) m = m < 0 ? r.counts[i] : std::min(m, r.counts[i]);
      }
    }
    s << "  " << r.type_names[t] << ": " << std::max(m, 0) << "\n";
  }
  int listed = 0;
  for (std::size_t t = 0; t < r.type_names.size(); ++t) {
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int l = 0; l < r.occlusion_levels; ++l) {
        const int i = r.Index(static_cast<int>(t), k, l);
        if (!r.impossible[i].empty()) {
          s << "impossible: " << r.type_names[t] << " theta " << k << " level " << l << ": "
            << r.impossible[i] << "\n";
        } else if (r.counts[i] < min_count && listed < 50) {
          ++listed;
          s << "under " << min_count << ": " << r.type_names[t] << " theta " << k << " level "
            << l << ": " << r.counts[i] << "\n";
        }
      }
    }
  }
  const int below = r.CellsBelow(min_count);
  if (below > listed) {
    s << "... and " << below - listed << " more cells under " << min_count
      << " (the first " << listed << " listed; --json gives every cell)\n";
  }
  return s.str();
}

}  // namespace actsee::datagen
