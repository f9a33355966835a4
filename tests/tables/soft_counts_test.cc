// Soft counts: each cluster's SVM probability vector lands in its row;
// merged clusters are left out and counted; bad clusters are named.
#include "tables/soft_counts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"

namespace actsee::tables {
namespace {

const TableShape kShape{3, 2, 4};

CalibrationCluster Cluster(int t, int h, int o, std::vector<double> p, bool merged = false,
                           std::int64_t scene = 0) {
  CalibrationCluster c;
  c.true_type = t;
  c.theta_level = h;
  c.cell = o;
  c.probabilities = std::move(p);
  c.merged = merged;
  c.scene_id = scene;
  return c;
}

std::string ErrorOf(const std::vector<CalibrationCluster>& clusters) {
  try {
    ValidateClusters(clusters, kShape);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SoftCountsTest, AddsProbabilityVectorsToTheirRows) {
  const std::vector<CalibrationCluster> clusters = {
      Cluster(1, 0, 2, {0.2, 0.5, 0.3}), Cluster(1, 0, 2, {0.0, 1.0, 0.0}),
      Cluster(2, 1, 3, {0.1, 0.1, 0.8}), Cluster(0, 1, 0, {0.3, 0.3, 0.4}, /*merged=*/true)};
  ValidateClusters(clusters, kShape);
  const SoftCounts counts = AccumulateSoftCounts(clusters, kShape);
  EXPECT_EQ(counts.used, 3u);
  EXPECT_EQ(counts.merged_left_out, 1u);
  const std::size_t row = kShape.RowIndex(1, 0, 2);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + 0], 0.2);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + 1], 1.5);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + 2], 0.3);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + 3], 0.0);  // not seen
  EXPECT_DOUBLE_EQ(counts.RowTotal(row), 2.0);
  EXPECT_EQ(counts.clusters[row], 2u);
  EXPECT_EQ(counts.clusters[kShape.RowIndex(2, 1, 3)], 1u);
  EXPECT_EQ(counts.clusters[kShape.RowIndex(0, 1, 0)], 0u);  // merged: not counted
  double total = 0.0;
  for (double v : counts.soft) total += v;
  EXPECT_NEAR(total, 3.0, 1e-12);
}

TEST(SoftCountsTest, CountsOnlyTheGivenIndices) {
  const std::vector<CalibrationCluster> clusters = {
      Cluster(0, 0, 0, {1, 0, 0}), Cluster(0, 0, 0, {0, 1, 0}), Cluster(0, 0, 0, {0, 0, 1})};
  const std::vector<std::size_t> indices = {0, 2};
  const SoftCounts counts = AccumulateSoftCounts(clusters, kShape, &indices);
  EXPECT_EQ(counts.used, 2u);
  EXPECT_DOUBLE_EQ(counts.soft[0], 1.0);
  EXPECT_DOUBLE_EQ(counts.soft[1], 0.0);
  EXPECT_DOUBLE_EQ(counts.soft[2], 1.0);
}

TEST(SoftCountsTest, AMissedObjectCountsOneNotSeenInItsRow) {
  CalibrationCluster missed = Cluster(2, 1, 3, {});
  missed.missed = true;
  const std::vector<CalibrationCluster> clusters = {missed, missed, Cluster(2, 1, 3, {0, 0, 1})};
  ValidateClusters(clusters, kShape);
  const SoftCounts counts = AccumulateSoftCounts(clusters, kShape);
  const std::size_t row = kShape.RowIndex(2, 1, 3);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + kShape.not_seen()], 2.0);
  EXPECT_DOUBLE_EQ(counts.soft[row * 4 + 2], 1.0);
  EXPECT_EQ(counts.clusters[row], 3u);
  EXPECT_EQ(counts.missed, 2u);
  EXPECT_EQ(counts.used, 3u);
  missed.probabilities = {1, 0, 0};
  EXPECT_THROW(ValidateClusters({missed}, kShape), InputError);
}

TEST(SoftCountsTest, RegionCellsHaveTheirOwnRowsAndGridNeighbours) {
  const TableShape shape({core::CellScheme::kWhole, core::CellScheme::kRegions}, 2, 3, 2);
  EXPECT_EQ(shape.cells(0), 3);
  EXPECT_EQ(shape.cells(1), 4);
  EXPECT_EQ(shape.rows(), 2u * 3 + 2u * 4);
  EXPECT_EQ(shape.RowIndex(1, 1, 2), 6u + 4 + 2);
  EXPECT_EQ(shape.Neighbours(0), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
  // 2 x 2 region levels: (n0p0, n0p1), (n0p0, n1p0), (n0p1, n1p1), (n1p0, n1p1).
  EXPECT_EQ(shape.Neighbours(1),
            (std::vector<std::pair<int, int>>{{0, 2}, {0, 1}, {1, 3}, {2, 3}}));
  EXPECT_NE(
      [&] {
        try {
          ValidateClusters({Cluster(0, 0, 3, {1, 0})}, shape);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }()
          .find("cell 3 outside 0..2"),
      std::string::npos);
  ValidateClusters({Cluster(1, 0, 3, {1, 0})}, shape);
}

TEST(SoftCountsTest, NamesTheClusterAndFieldThatIsWrong) {
  std::vector<CalibrationCluster> ok = {Cluster(0, 0, 0, {1, 0, 0})};
  EXPECT_EQ(ErrorOf(ok), "");
  auto with = [&](CalibrationCluster c) {
    std::vector<CalibrationCluster> v = ok;
    v.push_back(std::move(c));
    return ErrorOf(v);
  };
  EXPECT_NE(with(Cluster(3, 0, 0, {1, 0, 0})).find("cluster 1: type 3 outside 0..2"),
            std::string::npos);
  EXPECT_NE(with(Cluster(0, 2, 0, {1, 0, 0})).find("theta_level 2"), std::string::npos);
  EXPECT_NE(with(Cluster(0, 0, -1, {1, 0, 0})).find("cell -1"), std::string::npos);
  EXPECT_NE(with(Cluster(0, 0, 0, {1, 0})).find("2 SVM probabilities, expected 3"),
            std::string::npos);
  EXPECT_NE(with(Cluster(0, 0, 0, {std::nan(""), 0, 1})).find("expected finite"),
            std::string::npos);
  EXPECT_NE(with(Cluster(0, 0, 0, {-0.5, 0.5, 1})).find("expected finite and >= 0"),
            std::string::npos);
  EXPECT_NE(with(Cluster(0, 0, 0, {0.5, 0.2, 0.2})).find("sum to 0.9"), std::string::npos);
}

}  // namespace
}  // namespace actsee::tables
