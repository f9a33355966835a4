// The synthetic table of synthetic_table.h: one rule for the built-in table and
// `actsee tables synthetic`.
#include "planner/synthetic_table.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/version.h"

namespace actsee::planner {
namespace {

// The partner of each type in a two-tone pair (-1 when none) and the level index
// (0 negative_y, 1 positive_y, as core::CellLevels) of its distinguishing region.
struct Partners {
  std::vector<int> partner;
  std::vector<int> distinguishing;
};

Partners PartnersOf(const core::Catalog& catalog) {
  Partners p{std::vector<int>(catalog.size(), -1), std::vector<int>(catalog.size(), 0)};
  for (const core::TwoTonePair& pair : catalog.TwoTonePairs()) {
    const int region = pair.shared == core::ColourRegion::kPositiveY ? 0 : 1;
    p.partner[pair.first] = pair.second;
    p.partner[pair.second] = pair.first;
    p.distinguishing[pair.first] = p.distinguishing[pair.second] = region;
  }
  return p;
}

// The row of type t at one cell, before the floor: n type readings, then P(not seen).
std::vector<double> RuleRow(const ObservationTable& table, const Partners& partners, int t,
                            int cell) {
  const int n = table.num_types();
  const core::CellScheme scheme = table.scheme(t);
  const std::array<int, 2> levels = core::CellLevels(scheme, cell, table.region_levels());
  // hidden: of the object (whether it is seen); hidden_read: of what tells
  // its type (the distinguishing region of a pair's type, else the object).
  double hidden = static_cast<double>(levels[0]) / table.whole_levels();
  double hidden_read = hidden;
  if (scheme == core::CellScheme::kRegions) {
    const double r = table.region_levels();
    hidden = hidden_read = 0.5 * (levels[0] / r + levels[1] / r);
    if (partners.partner[t] >= 0) hidden_read = levels[partners.distinguishing[t]] / r;
  }
  std::vector<double> row(n + 1, 0.0);
  row[n] = std::max(0.0, hidden - 0.5);
  const double seen = 1.0 - row[n];
  if (n == 1) {
    row[0] = seen;
    return row;
  }
  row[t] = seen * (1.0 - hidden_read);
  const double rest = seen * hidden_read;
  if (partners.partner[t] >= 0 && hidden_read >= 0.5) {
    row[partners.partner[t]] = rest;
  } else {
    for (int u = 0; u < n; ++u) {
      if (u != t) row[u] = rest / (n - 1);
    }
  }
  return row;
}

}  // namespace

std::string SyntheticTableOptions::Check() const {
  if (whole_levels < 1 || whole_levels > 360) {
    return "whole_levels: must be in 1..360, got " + std::to_string(whole_levels);
  }
  if (region_levels < 1 || region_levels > 10) {
    return "region_levels: must be in 1..10, got " + std::to_string(region_levels);
  }
  if (!(floor >= 0.0 && floor <= 1.0)) {
    return "floor: must be in [0, 1], got " + std::to_string(floor);
  }
  return "";
}

ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels,
                                    const SyntheticTableOptions& options) {
  if (const std::string error = options.Check(); !error.empty()) {
    throw InputError("synthetic table: " + error);
  }
  const int n = catalog.size();
  std::vector<core::CellScheme> schemes;
  for (int t = 0; t < n; ++t) schemes.push_back(core::CellSchemeOf(catalog.type(t)));
  ObservationTable table(catalog.Names(), schemes, theta_levels, options.whole_levels,
                         options.region_levels);
  const Partners partners = PartnersOf(catalog);
  for (int t = 0; t < n; ++t) {
    for (int cell = 0; cell < table.cells(t); ++cell) {
      const std::vector<double> row = RuleRow(table, partners, t, cell);
      std::vector<float> out(n + 1);
      for (int u = 0; u < n; ++u) {
        out[u] = static_cast<float>((1.0 - options.floor) * row[u] + options.floor / n);
      }
      out[n] = static_cast<float>((1.0 - options.floor) * row[n]);
      for (int k = 0; k < theta_levels; ++k) table.SetRow(t, k, cell, out);
    }
  }
  table.provenance()["kind"] = "synthetic";
  table.provenance()["synthetic.rule"] =
      "h = hidden fraction of the cell; P(not seen) = max(0, h - 1/2); read right with "
      "(1 - P(not seen)) (1 - d), d = h, or for a two-tone pair's type the hidden fraction of "
      "its distinguishing region; the rest spread over the other types, or all to the "
      "partner when d >= 1/2";
  table.provenance()["synthetic.floor"] = std::to_string(options.floor);
  table.provenance()["tool_version"] = kVersion;
  return table;
}

}  // namespace actsee::planner
