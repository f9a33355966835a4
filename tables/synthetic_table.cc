// A simulator of calibration data drawn from a known table (synthetic_table.h).
#include "tables/synthetic_table.h"

#include <cmath>

#include "core/error.h"

namespace actsee::tables {

std::vector<CalibrationCluster> SimulateCalibration(const ObservationTable& truth, double per_row,
                                                    bool poisson, int scenes,
                                                    std::mt19937_64& rng) {
  ACTSEE_DEMAND(scenes >= 1 && per_row >= 0.0, "SimulateCalibration: bad arguments");
  const int n = truth.num_types();
  std::vector<CalibrationCluster> clusters;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> scene(0, scenes - 1);
  for (int t = 0; t < n; ++t) {
    for (int h = 0; h < truth.theta_levels(); ++h) {
      for (int o = 0; o < truth.cells(t); ++o) {
        int k = static_cast<int>(std::lround(per_row));
        if (poisson) k = std::poisson_distribution<int>(per_row)(rng);
        for (int i = 0; i < k; ++i) {
          CalibrationCluster c;
          c.true_type = t;
          c.theta_level = h;
          c.cell = o;
          c.scene_id = scene(rng);
          // The outcome drawn from the row with ObservationTable::Sample:
          // a type (a one-hot SVM output) or "not seen" (a missed object).
          const int observed = truth.Sample(t, h, o, uniform(rng));
          if (observed == planner::kNotSeen) {
            c.missed = true;
          } else {
            c.probabilities.assign(n, 0.0);
            c.probabilities[observed] = 1.0;
          }
          clusters.push_back(std::move(c));
        }
      }
    }
  }
  return clusters;
}

}  // namespace actsee::tables
