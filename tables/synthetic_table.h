// A synthetic observation table for tests and demos (not a calibration): it
// lets the planner run from a real file before any calibration exists, and
// gives the estimation tests a known table to recover.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/catalog.h"
#include "core/shelf.h"
#include "tables/soft_counts.h"
#include "tables/table_file.h"

namespace actsee::tables {

// p(correct) = 1 - occl / O_levels (O_levels = 10 by default), the rest spread
// evenly over the other types; a pink_blue whose pink half faces away from
// the camera (its local +y, blue, axis within 45 degrees of the camera's
// direction, world +x) is read as yellow_blue with 3/4 of the correct mass.
// `floor` mixes every row with the uniform distribution (0: none).
// Every type has the whole-object cells (the eq. 2 levels) and P(not seen)
// is 0. Provenance: kind = synthetic, tool_version.
ObservationTable SyntheticTable(const core::Catalog& catalog, const core::Shelf& shelf,
                                int occlusion_levels = 10, double floor = 0.0);

// Whether the pink half of a two-tone box at theta level k is hidden from a
// camera looking along -x (its +y half is turned towards the camera).
bool NegativeHalfHidden(const core::Shelf& shelf, int theta_level);

// Simulated calibration samples drawn from a known table: for each row,
// `per_row` samples (a Poisson number with that mean when `poisson`), each
// an outcome drawn from the row: a type, given as a one-hot SVM probability
// vector (so that the expected soft count is the row itself), or "not seen",
// given as a missed object; spread over `scenes` scene ids.
std::vector<CalibrationCluster> SimulateCalibration(const ObservationTable& truth, double per_row,
                                                    bool poisson, int scenes, std::mt19937_64& rng);

}  // namespace actsee::tables
