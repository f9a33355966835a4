// The synthetic observation table (`--table builtin:synthetic`, `actsee tables
// synthetic` and the tests): a table with a documented rule that stands in for a
// calibration, so that the planner runs before any calibration exists and the fit's
// tests have a known table to recover. The rule is docs/tables.md's "The synthetic
// table".
#pragma once

#include <string>

#include "core/catalog.h"
#include "core/occlusion.h"
#include "core/region_occlusion.h"
#include "planner/observation_table.h"

namespace actsee::planner {

struct SyntheticTableOptions {
  int whole_levels = core::kOcclusionLevels;  // W: cells of a one-colour type
  int region_levels = core::kRegionLevels;    // R: levels per colour region of a two-tone type
  // Mixes every row's type readings with the uniform distribution over the types
  // (0: none); P(not seen) is scaled by 1 - floor.
  double floor = 0.0;

  // Empty when valid; otherwise what is wrong, naming the field.
  std::string Check() const;
  bool IsValid() const { return Check().empty(); }
};

// One row per catalog type, with format 2's cells: core::CellSchemeOf(type) (a
// two-tone type's cells are its two regions' levels, every other type's the eq. 2
// levels), theta_levels orientation levels (the rule does not depend on them).
// With h the hidden fraction of a cell (level / W for a one-colour type, the mean
// of the two regions' level / R for a two-tone one) and d the hidden fraction of
// what tells the type (for a type of a two-tone pair, core::Catalog::TwoTonePairs,
// its distinguishing region's level / R; otherwise h):
//   P(not seen)       = max(0, h - 1/2),
//   p(read right)     = (1 - P(not seen)) * (1 - d),
//   the rest, (1 - P(not seen)) * d, spread evenly over the other types, except
//   that a pair's type with d >= 1/2 gives all of it to its partner (what shows
//   is the region the two share).
// A one-type catalog reads every seen object right. Counts are 0; the provenance
// says kind = synthetic, the rule, the floor and tool_version.
// @throws actsee::InputError when the options are not valid.
ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels,
                                    const SyntheticTableOptions& options = {});

}  // namespace actsee::planner
