// Tests of the far-view columns of evaluate/loop_table_check.h: a
// hand-built row whose far views are counted by hand, and the summary line
// (the Beta tail itself: tests/core/look_tail_test.cc); Table I's own
// options of the check (TableOneOptions::loop_check), used, recorded and
// carried through shards.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "evaluate/loop_table_check.h"
#include "evaluate/table_one.h"
#include "evaluate/table_one_shards.h"
#include "tests/evaluate/loop_source.h"
#include "tests/evaluate/scenarios.h"
#include "tests/planner/test_world.h"
#include "tests/support/temp_dir.h"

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

// Column `name` of the CSV's data lines that start with `prefix`.
std::vector<std::string> Column(const std::string& csv, const std::string& name,
                                const std::string& prefix = "") {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int at = 0;
  while (std::getline(header, cell, ',') && cell != name) ++at;
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream row(line);
    for (int k = 0; k <= at; ++k) std::getline(row, cell, ',');
    out.push_back(cell);
  }
  return out;
}

// `actsee benchmark --loop-check-min-views/--loop-check-far-threshold`: the
// harness's options reach loop_table_check.csv and the section of table1.md,
// table1.json records them, and shards carry them to `benchmark merge`.
TEST(LoopTableFar, TableOneUsesRecordsAndShardsItsOptions) {
  const std::vector<TableOneScenario> scenarios = testing::HiddenAndOpenScenarios();
  TableOneOptions options;
  options.mode = "perception";
  options.planners = {"greedy"};
  options.runs = 3;
  options.threads = 1;
  const auto files = [&](const TableOneOptions& o) {
    const TableOneResult result =
        RunTableOne(core::Catalog::Default(), core::Shelf{}, planner::testing::NoisyBoxTable(),
                    scenarios, o, {}, [](const planner::ObjectSearchModel&) {
                      return std::make_unique<testing::RowVectorSource>();
                    });
    std::map<std::string, std::string> m;
    for (const ReportFile& f : TableOneFiles(result, "builtin:noisy")) m[f.name] = f.bytes;
    return m;
  };
  const auto defaults = files(options);
  options.loop_check.far_threshold = 0.05;  // below the boxes' 0.1 of each other
  options.loop_check.min_views = 1000;      // no row has so many
  const auto changed = files(options);
  const std::string& before = defaults.at("loop_table_check.csv");
  const std::string& after = changed.at("loop_table_check.csv");
  // Each view of a box reads the other box with the row's 0.1: far at 0.05,
  // not at 0.3; rows of 10 views are checked by default, none of 1000.
  ASSERT_FALSE(Column(before, "far_threshold").empty());
  for (const std::string& t : Column(before, "far_threshold")) EXPECT_EQ(t, "0.3");
  for (const std::string& t : Column(after, "far_threshold")) EXPECT_EQ(t, "0.05");
  EXPECT_FALSE(Column(before, "views", "greedy,row,").empty()) << before;
  EXPECT_TRUE(Column(after, "views", "greedy,row,").empty()) << after;
  EXPECT_EQ(Column(after, "views", "all,type,"), Column(before, "views", "all,type,"));
  const std::string pink = "all,type,pink_blue,";
  ASSERT_EQ(Column(after, "loop_far", pink).size(), 1u) << after;
  EXPECT_EQ(Column(before, "loop_far", pink), std::vector<std::string>{"0"});
  EXPECT_EQ(Column(after, "loop_far", pink), Column(after, "views", pink));  // every view far
  EXPECT_NE(changed.at("table1.md").find("rows with at least 1000 views checked"),
            std::string::npos);
  const nlohmann::json settings = nlohmann::json::parse(changed.at("table1.json")).at("settings");
  EXPECT_EQ(settings.at("loop_check"),
            nlohmann::json({{"min_views", 1000}, {"far_threshold", 0.05}}));
  EXPECT_EQ(nlohmann::json::parse(defaults.at("table1.json")).at("settings").at("loop_check"),
            nlohmann::json({{"min_views", 10}, {"far_threshold", 0.3}}));

  // Two shards merged: the same file as the unsharded run.
  actsee::testing::TempDir dir;
  std::vector<std::string> dirs;
  for (int i = 0; i < 2; ++i) {
    options.shard = {i, 2};
    dirs.push_back(dir.File("s" + std::to_string(i)));
    std::filesystem::create_directories(dirs.back());
    std::ofstream(dirs.back() + "/shard.json")
        << ShardJson(RunTableOne(core::Catalog::Default(), core::Shelf{},
                                 planner::testing::NoisyBoxTable(), scenarios, options, {},
                                 [](const planner::ObjectSearchModel&) {
                                   return std::make_unique<testing::RowVectorSource>();
                                 }),
                     scenarios, "builtin:noisy", planner::testing::NoisyBoxTable(), {});
  }
  const MergedShards merged = MergeShards(dirs);
  EXPECT_EQ(merged.result.options.loop_check.far_threshold, 0.05);
  EXPECT_EQ(merged.result.options.loop_check.min_views, 1000);
  for (const ReportFile& f : TableOneFiles(merged.result, merged.table_path)) {
    if (f.name == "loop_table_check.csv") EXPECT_EQ(f.bytes, after);
  }
}

}  // namespace
}  // namespace actsee::evaluate
