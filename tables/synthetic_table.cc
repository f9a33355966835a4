// The demo table of the two-tone story (pink_blue read as yellow_blue when
// only its blue half is seen) and a simulator of calibration data.
#include "tables/synthetic_table.h"

#include <cmath>

#include "core/error.h"
#include "core/version.h"

namespace actsee::tables {

bool NegativeHalfHidden(const core::Shelf& shelf, int theta_level) {
  // The local y axis is (-sin theta, cos theta) in the shelf frame
  // (core/footprint.cc); the camera looks along -x from x > 0.
  const double toward_camera = -std::sin(shelf.ThetaRad(theta_level));
  return toward_camera > std::cos(M_PI / 4.0);
}

ObservationTable SyntheticTable(const core::Catalog& catalog, const core::Shelf& shelf,
                                int occlusion_levels, double floor) {
  ObservationTable table(catalog.Names(), shelf.theta_levels, occlusion_levels);
  const int n = table.num_types();
  const std::optional<int> pink_blue = catalog.Find("pink_blue");
  const std::optional<int> yellow_blue = catalog.Find("yellow_blue");
  for (int t = 0; t < n; ++t) {
    for (int h = 0; h < table.theta_levels(); ++h) {
      for (int o = 0; o < occlusion_levels; ++o) {
        std::vector<double> row(n, 0.0);
        const double correct = 1.0 - static_cast<double>(o) / occlusion_levels;
        if (n == 1) {
          row[0] = 1.0;
        } else {
          for (int u = 0; u < n; ++u) row[u] = u == t ? correct : (1.0 - correct) / (n - 1);
          if (pink_blue && yellow_blue && t == *pink_blue && NegativeHalfHidden(shelf, h)) {
            row[*yellow_blue] += 0.75 * correct;
            row[t] -= 0.75 * correct;
          }
        }
        std::vector<float> out(n + 1, 0.0f);  // P(not seen) stays 0
        for (int u = 0; u < n; ++u) {
          out[u] = static_cast<float>((1.0 - floor) * row[u] + floor / n);
        }
        table.SetRow(t, h, o, out);
      }
    }
  }
  table.provenance()["kind"] = "synthetic";
  table.provenance()["synthetic.rule"] =
      "p(correct) = 1 - occl/levels, rest spread over the other types; pink_blue read as "
      "yellow_blue when its pink half is hidden";
  table.provenance()["synthetic.floor"] = std::to_string(floor);
  table.provenance()["tool_version"] = kVersion;
  return table;
}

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
