// A synthetic observation table built in memory (`--table builtin:synthetic`
// and the tests), standing in for a learned one: the type is read right
// with probability 1 - occl/10; the rest is spread evenly over the other
// types, except that a pink_blue at least half hidden (occlusion level >= 5)
// is taken to show only its blue half and is read as yellow_blue with all
// of the rest. Orientation does not matter in this table, every type has
// the whole-object cells (the eq. 2 levels) and P(not seen) is 0.
#pragma once

#include "core/catalog.h"
#include "planner/observation_table.h"

namespace actsee::planner {

// One row per catalog type, shelf.theta_levels orientation levels and
// core::kOcclusionLevels occlusion levels. Counts are left at 0 and the
// provenance says "synthetic". The pink_blue rule applies when the catalog
// has both pink_blue and yellow_blue.
ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels);

}  // namespace actsee::planner
