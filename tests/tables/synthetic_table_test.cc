// The demo table follows its documented rule, and simulated calibration
// data follows the table it is drawn from.
#include "tables/synthetic_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace actsee::tables {
namespace {

TEST(SyntheticTableTest, PinkHalfIsHiddenOnlyWhenTheBlueHalfFacesTheCamera) {
  const core::Shelf shelf;
  std::vector<int> hidden;
  for (int k = 0; k < shelf.theta_levels; ++k) {
    if (NegativeHalfHidden(shelf, k)) hidden.push_back(k);
  }
  // Local +y is (-sin theta, cos theta): within 45 degrees of +x for theta
  // in (225, 315) degrees, i.e. levels 7 (252) and 8 (288).
  EXPECT_EQ(hidden, (std::vector<int>{7, 8}));
}

TEST(SyntheticTableTest, FollowsTheDocumentedRule) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const ObservationTable table = SyntheticTable(catalog, shelf);
  const int pink_blue = *catalog.Find("pink_blue");
  const int yellow_blue = *catalog.Find("yellow_blue");
  ASSERT_EQ(table.num_types(), 6);
  EXPECT_EQ(table.provenance().at("kind"), "synthetic");
  for (int t = 0; t < 6; ++t) {
    for (int h = 0; h < 10; ++h) {
      for (int o = 0; o < 10; ++o) {
        const float* row = table.Row(t, h, o);
        double sum = 0.0;
        for (int u = 0; u < 6; ++u) sum += row[u];
        EXPECT_NEAR(sum, 1.0, 1e-6);
        EXPECT_EQ(table.NotSeenProbability(t, h, o), 0.0);
        const double correct = 1.0 - o / 10.0;
        const bool hidden = t == pink_blue && (h == 7 || h == 8);
        EXPECT_NEAR(row[t], hidden ? 0.25 * correct : correct, 1e-6) << t << " " << h << " " << o;
        const int other = t == 4 ? 5 : 4;  // a type that is never the confusion
        EXPECT_NEAR(row[other], (1.0 - correct) / 5.0, 1e-6);
        if (hidden) {
          EXPECT_NEAR(row[yellow_blue], 0.75 * correct + (1.0 - correct) / 5.0, 1e-6);
        }
      }
    }
  }
}

TEST(SyntheticTableTest, FloorMixesWithUniform) {
  const ObservationTable table = SyntheticTable(core::Catalog::Default(), core::Shelf{}, 10, 0.06);
  EXPECT_NEAR(table.Row(2, 0, 0)[2], 0.94 + 0.01, 1e-6);
  EXPECT_NEAR(table.Row(2, 0, 0)[3], 0.01, 1e-6);
}

TEST(SyntheticTableTest, SimulatedObservationsFollowTheTable) {
  const ObservationTable truth = SyntheticTable(core::Catalog::Default(), core::Shelf{});
  std::mt19937_64 rng(3);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 50, false, 30, rng);
  ASSERT_EQ(clusters.size(), truth.num_rows() * 50);
  // Pooled over theta, pink_blue at occlusion 5: p(correct) =
  // (8 * 0.5 + 2 * 0.125) / 10 = 0.425 over 500 clusters.
  int correct = 0, total = 0;
  std::vector<bool> seen_scene(30, false);
  for (const CalibrationCluster& c : clusters) {
    seen_scene[c.scene_id] = true;
    if (c.true_type == 0 && c.cell == 5) {
      ++total;
      correct += c.probabilities[0] == 1.0 ? 1 : 0;
    }
  }
  EXPECT_EQ(total, 500);
  EXPECT_NEAR(correct / 500.0, 0.425, 0.07);  // about 3 standard deviations
  for (bool s : seen_scene) EXPECT_TRUE(s);
  std::mt19937_64 rng2(3);
  EXPECT_EQ(SimulateCalibration(truth, 50, false, 30, rng2).size(), clusters.size());
}

}  // namespace
}  // namespace actsee::tables
