// Tests of evaluate/position_report.h with errors worked out by hand.
#include "evaluate/position_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

TEST(PositionReportTest, HandWorkedErrorsAndCells) {
  // Object at cell (2, 3): centre x = 5, y = 7 cm.
  std::vector<PositionSample> s(3);
  for (auto& p : s) {
    p.true_x_cm = 5.0;
    p.true_y_cm = 7.0;
  }
  // Level 0: regressor off by (0.6, 0.8) = 1.0 cm, stays in cell;
  // centroid off by (3, 4) = 5 cm, leaves it.
  s[0].predicted_x_cm = 5.6;
  s[0].predicted_y_cm = 7.8;
  s[0].centroid_x_cm = 8.0;
  s[0].centroid_y_cm = 11.0;
  // Level 2: regressor off by (0, -3) = 3 cm (cell 2 in y: out);
  // centroid exact.
  s[1].occlusion_level = 2;
  s[1].predicted_x_cm = 5.0;
  s[1].predicted_y_cm = 4.0;
  s[1].centroid_x_cm = 5.0;
  s[1].centroid_y_cm = 7.0;
  s[2] = s[1];
  s[2].predicted_y_cm = 7.0;  // exact
  const PositionReport r = MakePositionReport(s);
  ASSERT_EQ(r.by_occlusion.size(), 10u);
  EXPECT_EQ(r.by_occlusion[0].samples, 1);
  EXPECT_NEAR(r.by_occlusion[0].model.mae_cm, 1.0, 1e-12);
  EXPECT_NEAR(r.by_occlusion[0].centroid.rmse_cm, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.by_occlusion[0].model.in_cell, 1.0);
  EXPECT_DOUBLE_EQ(r.by_occlusion[0].centroid.in_cell, 0.0);
  EXPECT_EQ(r.by_occlusion[2].samples, 2);
  EXPECT_NEAR(r.by_occlusion[2].model.mae_cm, 1.5, 1e-12);
  EXPECT_NEAR(r.by_occlusion[2].model.rmse_cm, std::sqrt(4.5), 1e-12);
  EXPECT_DOUBLE_EQ(r.by_occlusion[2].model.in_cell, 0.5);
  EXPECT_DOUBLE_EQ(r.by_occlusion[2].centroid.mae_cm, 0.0);
  EXPECT_EQ(r.by_occlusion[1].samples, 0);
  EXPECT_EQ(r.overall.samples, 3);
  EXPECT_NEAR(r.overall.model.mae_cm, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.overall.model.rmse_cm, std::sqrt(10.0 / 3.0), 1e-12);
  EXPECT_NEAR(r.overall.centroid.in_cell, 2.0 / 3.0, 1e-12);
}

TEST(PositionReportTest, CellBoundaries) {
  EXPECT_EQ(CellOf(0.0, 2.0), 0);
  EXPECT_EQ(CellOf(1.999, 2.0), 0);
  EXPECT_EQ(CellOf(2.0, 2.0), 1);
  EXPECT_EQ(CellOf(-0.1, 2.0), -1);
}

TEST(PositionReportTest, BadInput) {
  EXPECT_THROW(MakePositionReport({}), InputError);
  std::vector<PositionSample> s(2);
  s[1].predicted_x_cm = std::nan("");
  try {
    MakePositionReport(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1: predicted x_cm"), std::string::npos)
        << e.what();
  }
  s[1].predicted_x_cm = 0;
  s[0].occlusion_level = -1;
  EXPECT_THROW(MakePositionReport(s), InputError);
}

}  // namespace
}  // namespace actsee::evaluate
