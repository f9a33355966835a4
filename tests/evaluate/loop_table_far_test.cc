// Tests of the far-view columns of evaluate/loop_table_check.h: a
// hand-built row whose far views are counted by hand, and the summary line
// (the Beta tail itself: tests/core/look_tail_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "evaluate/loop_table_check.h"
#include "tests/planner/test_world.h"

namespace actsee::evaluate {
namespace {

// Types a and b; row a/1/1 is [0.5, 0.4, 0.1] with a = 2.5: its worst wrong
// outcome is b, x_b ~ Beta(1, 1.5). 10 views in 2 runs: 3 with x_b = 0.5
// (far), 2 with x_b = 0.3 (not: the threshold is strict), 5 with x_b = 0.1.
planner::ObservationTable FarTable(float a) {
  planner::ObservationTable table({"a", "b"}, 2, 2);
  table.SetRow(0, 1, 1, {0.5f, 0.4f, 0.1f});
  table.SetConcentration(0, 1, 1, a);
  return table;
}

std::vector<LoopLookRun> FarRuns() {
  std::vector<LoopLookRun> runs(2);
  for (int k = 0; k < 10; ++k) {
    const double b = k < 3 ? 0.5 : k < 5 ? 0.3 : 0.1;
    runs[static_cast<std::size_t>(k % 2)].looks.push_back({k, k, 0, 1, 1, {0.9 - b, b, 0.1}});
  }
  return runs;
}

TEST(LoopTableFar, RowByHand) {
  const planner::ObservationTable table = FarTable(2.5f);
  const std::vector<LoopTableCheck> checks = ComputeLoopTableChecks(table, {"p"}, FarRuns());
  ASSERT_EQ(checks.size(), 2u);
  ASSERT_EQ(checks[1].rows.size(), 1u);
  const LoopTableRow r = checks[1].rows[0];  // a copy: checks is ours, but stay safe
  EXPECT_EQ(r.views, 10);
  EXPECT_EQ(r.far_outcome, 1);
  EXPECT_EQ(r.loop_far, 3);
  EXPECT_NEAR(r.loop_share_far, 0.3, 1e-12);
  const double model = std::pow(1.0 - 0.3, 1.5);  // the floats' 0.4 is 0.4 within 1e-8
  EXPECT_NEAR(r.model_share_far, model, 1e-7);
  EXPECT_NEAR(r.far_ratio, 0.3 / model, 1e-6);
  // The pooled type line: the same views, the same numbers.
  const LoopTableRow type = checks[1].types.at(0);
  EXPECT_EQ(type.loop_far, 3);
  EXPECT_NEAR(type.model_share_far, model, 1e-7);

  // The CSV's last columns.
  std::istringstream csv(LoopTableCheckCsv(table, checks));
  std::string header, line;
  std::getline(csv, header);
  std::getline(csv, line);
  const std::string tail =
      ",far_threshold,far_outcome,loop_far,loop_share_far,model_share_far,far_ratio";
  EXPECT_EQ(header.substr(header.size() - tail.size()), tail) << header;
  const std::string values = ",0.3,b,3,0.3,0.585662,0.512241";
  EXPECT_EQ(line.substr(line.size() - values.size()), values) << line;

  // The summary line and the row's line in the five.
  const std::string md = LoopTableCheckMarkdown(table, checks);
  EXPECT_NE(md.find("(x[w] > 0.3, w the row's worst wrong outcome): loop 3 of 10 (30.00%), "
                    "look model expects 5.9 (58.57%)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 0.300 (3 views) | 0.586 | -0.286 |"), std::string::npos) << md;

  // Another threshold: none far in the loop, the model's tail at 0.6.
  LoopTableCheckOptions options;
  options.far_threshold = 0.6;
  const LoopTableRow high = ComputeLoopTableChecks(table, {"p"}, FarRuns(), options)[1].rows.at(0);
  EXPECT_EQ(high.loop_far, 0);
  EXPECT_NEAR(high.model_share_far, std::pow(0.4, 1.5), 1e-7);
  EXPECT_NEAR(high.far_ratio, 0.0, 1e-12);
  options.far_threshold = 1.0;
  EXPECT_THROW(ComputeLoopTableChecks(table, {"p"}, FarRuns(), options), InputError);
}

TEST(LoopTableFar, NoConcentrationIsOneHot) {
  const planner::ObservationTable table = FarTable(0.0f);
  const std::vector<LoopTableCheck> checks = ComputeLoopTableChecks(table, {"p"}, FarRuns());
  const LoopTableRow r = checks[1].rows.at(0);
  EXPECT_EQ(r.loop_far, 3);
  EXPECT_NEAR(r.model_share_far, 0.4, 1e-7);  // p_w
  EXPECT_NEAR(r.far_ratio, 0.3 / 0.4, 1e-6);
  // A row whose worst wrong outcome has probability 0: the ratio is "inf"
  // when the loop has far views, empty when it has none.
  planner::ObservationTable sure({"a", "b"}, 2, 2);
  sure.SetRow(0, 1, 1, {1.0f, 0.0f, 0.0f});
  const std::vector<LoopTableCheck> inf = ComputeLoopTableChecks(sure, {"p"}, FarRuns());
  EXPECT_TRUE(std::isinf(inf[1].rows.at(0).far_ratio));
  std::istringstream csv(LoopTableCheckCsv(sure, inf));
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  EXPECT_EQ(line.substr(line.size() - 4), ",inf") << line;
  std::vector<LoopLookRun> near = FarRuns();
  for (LoopLookRun& run : near) {
    for (LoopLook& l : run.looks) l.x = {1.0, 0.0, 0.0};
  }
  const std::vector<LoopTableCheck> none = ComputeLoopTableChecks(sure, {"p"}, near);
  EXPECT_TRUE(std::isnan(none[1].rows.at(0).far_ratio));
  std::istringstream empty(LoopTableCheckCsv(sure, none));
  std::getline(empty, line);
  std::getline(empty, line);
  EXPECT_EQ(line.substr(line.size() - 7), ",0,0,0,") << line;
}

}  // namespace
}  // namespace actsee::evaluate
