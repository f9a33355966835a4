// Simulated calibration data drawn from a known table (the synthetic table of
// planner/synthetic_table.h, in the tests and benchmarks), so that the fit's
// tests can check that it recovers the table it was given.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "tables/soft_counts.h"
#include "tables/table_file.h"

namespace actsee::tables {

// Simulated calibration samples drawn from a known table: for each row,
// `per_row` samples (a Poisson number with that mean when `poisson`), each
// an outcome drawn from the row: a type, given as a one-hot SVM probability
// vector (so that the expected soft count is the row itself), or "not seen",
// given as a missed object; spread over `scenes` scene ids.
std::vector<CalibrationCluster> SimulateCalibration(const ObservationTable& truth, double per_row,
                                                    bool poisson, int scenes, std::mt19937_64& rng);

}  // namespace actsee::tables
