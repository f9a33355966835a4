// The synthetic table of synthetic_table.h: one rule for the built-in table and
// `actsee tables synthetic`, its two-tone pairs found in the catalog's data.
#include "planner/synthetic_table.h"

#include <vector>

#include "core/error.h"
#include "core/occlusion.h"
#include "core/version.h"

namespace actsee::planner {
namespace {

// Each type's group: itself and its two-tone partners (itself alone when none).
std::vector<std::vector<int>> PairGroups(const core::Catalog& catalog) {
  std::vector<std::vector<int>> groups(catalog.size());
  for (int t = 0; t < catalog.size(); ++t) groups[t] = {t};
  for (const core::TwoTonePair& pair : catalog.TwoTonePairs()) {
    groups[pair.first].push_back(pair.second);
    groups[pair.second].push_back(pair.first);
  }
  return groups;
}

// The n type readings of type t with hidden fraction h, before the floor.
std::vector<double> RuleRow(int n, const std::vector<int>& group, int t, double h) {
  std::vector<double> row(n, 0.0);
  if (n == 1) {
    row[0] = 1.0;
  } else if (group.size() > 1) {
    row[t] = 1.0 - h;
    for (int u : group) row[u] += h / static_cast<double>(group.size());
  } else {
    for (int u = 0; u < n; ++u) row[u] = u == t ? 1.0 - h : h / (n - 1);
  }
  return row;
}

}  // namespace

bool SyntheticTableOptions::IsValid(std::string* why) const {
  if (floor >= 0.0 && floor <= 1.0) return true;
  if (why) *why = "floor: must be in [0, 1], got " + std::to_string(floor);
  return false;
}

ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels,
                                    const SyntheticTableOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("synthetic table options: " + why);
  const int n = catalog.size();
  ObservationTable table(catalog.Names(), theta_levels, core::kOcclusionLevels);
  const std::vector<std::vector<int>> groups = PairGroups(catalog);
  for (int t = 0; t < n; ++t) {
    for (int level = 0; level < core::kOcclusionLevels; ++level) {
      const double h = static_cast<double>(level) / core::kOcclusionLevels;
      const std::vector<double> row = RuleRow(n, groups[t], t, h);
      std::vector<float> out(n + 1, 0.0f);  // the last entry, P(not seen), stays 0
      for (int u = 0; u < n; ++u) {
        out[u] = static_cast<float>((1.0 - options.floor) * row[u] + options.floor / n);
      }
      for (int k = 0; k < theta_levels; ++k) table.SetRow(t, k, level, out);
    }
  }
  table.provenance()["kind"] = "synthetic";
  table.provenance()["synthetic.rule"] =
      "h = level / 10; a type of no two-tone pair read right with 1 - h, the rest spread over "
      "the other types; a pair's type read right with 1 - h plus h split evenly over itself "
      "and its partners (the catalog's pairs)";
  table.provenance()["synthetic.floor"] = std::to_string(options.floor);
  table.provenance()["tool_version"] = kVersion;
  return table;
}

}  // namespace actsee::planner
