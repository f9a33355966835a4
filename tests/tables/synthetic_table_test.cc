// Simulated calibration data follows the table it is drawn from (the
// synthetic table's own rule is tested in tests/planner/synthetic_table_test.cc).
#include "tables/synthetic_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/catalog.h"
#include "core/shelf.h"
#include "planner/synthetic_table.h"

namespace actsee::tables {
namespace {

TEST(SyntheticTableTest, SimulatedObservationsFollowTheTable) {
  const ObservationTable truth =
      planner::MakeSyntheticTable(core::Catalog::Default(), core::Shelf{}.theta_levels);
  std::mt19937_64 rng(3);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 50, false, 30, rng);
  ASSERT_EQ(clusters.size(), truth.num_rows() * 50);
  // pink_blue at occlusion level 5 (h = 1/2, a type of a two-tone pair):
  // read right with 1 - h + h/2 = 0.75 at every theta, over 500 clusters.
  int correct = 0, total = 0;
  std::vector<bool> seen_scene(30, false);
  for (const CalibrationCluster& c : clusters) {
    seen_scene[c.scene_id] = true;
    if (c.true_type == 0 && c.cell == 5) {
      ++total;
      correct += !c.missed && c.probabilities[0] == 1.0 ? 1 : 0;
    }
  }
  EXPECT_EQ(total, 500);
  EXPECT_NEAR(correct / 500.0, 0.75, 0.06);  // about 3 standard deviations (0.019)
  for (bool s : seen_scene) EXPECT_TRUE(s);
  std::mt19937_64 rng2(3);
  EXPECT_EQ(SimulateCalibration(truth, 50, false, 30, rng2).size(), clusters.size());
}

}  // namespace
}  // namespace actsee::tables
