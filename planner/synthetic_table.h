// The synthetic observation table (`--table builtin:synthetic`, `actsee tables
// synthetic` and the tests): a table with one documented rule that stands in for a
// calibration, so that the planner runs before any calibration exists and the fit's
// tests have a known table to recover (docs/tables.md, "The synthetic table").
#pragma once

#include <string>

#include "core/catalog.h"
#include "planner/observation_table.h"

namespace actsee::planner {

struct SyntheticTableOptions {
  // Mixes every row with the uniform distribution over the types by this
  // weight (0: none), so that every outcome has some probability.
  double floor = 0.0;

  bool IsValid(std::string* why) const;  // names the field
};

// One row per catalog type, theta_levels orientation levels (the rule does not
// depend on them) and the whole-object cells (the eq. 2 levels, W =
// core::kOcclusionLevels) for every type; P(not seen) is 0. With h = level / W
// the hidden fraction of the object:
//   * a type of no two-tone pair (core::Catalog::TwoTonePairs) is read right with
//     1 - h, the rest spread evenly over the other types;
//   * a type of a pair is, with probability h, seen only by what it shares with
//     its partners (the hidden part taken to be its distinguishing colour), and is
//     then read alike as itself or any of its partners (h / g each, g the group of
//     the type and its partners); otherwise it is read right. With one partner:
//     right 1 - h/2, as the partner h/2, so the likelihood ratio (2 - h) / h falls
//     from "read right" in view towards 1 (read alike) when hidden.
// A one-type catalog reads every object right. Counts are 0; the provenance says
// kind = synthetic, the rule, the floor and tool_version.
// @throws InputError naming the field when !options.IsValid().
ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels,
                                    const SyntheticTableOptions& options = {});

}  // namespace actsee::planner
