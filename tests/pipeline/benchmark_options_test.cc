// The benchmark stages' Table I options and provenance settings from the
// pipeline config: a scale's target_prior reaches the harness's options,
// the stages' settings (so a change reruns them) and table1.json; without
// it the settings are those runs made before the key existed recorded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "core/catalog.h"
#include "core/shelf.h"
#include "evaluate/table_one.h"
#include "pipeline/benchmark.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/stages.h"
#include "planner/synthetic_table.h"
#include "tests/support/temp_dir.h"

namespace actsee::pipeline {
namespace {

std::string Shipped() {
  return testing::ReadFile(std::string(ACTSEE_SOURCE_DIR) + "/configs/pipeline.yaml");
}

// configs/pipeline.yaml with the smoke scale's target_prior set to `value`.
PipelineConfig WithSmokePrior(const testing::TempDir& dir, const std::string& value) {
  std::string yaml = Shipped();
  const std::string key = "target_prior: null";
  const std::size_t at = yaml.find(key);  // the first scale's: smoke
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, key.size(), "target_prior: " + value);
  return LoadPipelineConfig(dir.Write("pipeline.yaml", yaml));
}

// configs/pipeline.yaml with `lines` added to the smoke scale (after its
// target_prior), written to dir/name.
PipelineConfig WithSmokeLines(const testing::TempDir& dir, const std::string& lines,
                              const std::string& name = "pipeline.yaml") {
  std::string yaml = Shipped();
  const std::string key = "target_prior: null\n";
  const std::size_t at = yaml.find(key);  // the first scale's: smoke
  EXPECT_NE(at, std::string::npos);
  yaml.insert(at + key.size(), lines);
  return LoadPipelineConfig(dir.Write(name, yaml));
}

TEST(BenchmarkOptionsTest, WithoutATargetPriorTheSettingsAreTheEarlierOnes) {
  const PipelineConfig config = DefaultPipelineConfig();
  const ScaleSettings& smoke = ScaleOf(config, "smoke");
  for (bool perception : {false, true}) {
    const evaluate::TableOneOptions o = BenchmarkOptions(config, smoke, perception, 2);
    EXPECT_FALSE(o.target_prior.has_value());
    EXPECT_EQ(o.discount, 0.95);                   // unset: the paper's, and no setting of its own
    EXPECT_EQ(o.rewards, core::Rewards::Paper());  // likewise
    EXPECT_EQ(o.runs, perception ? smoke.perception_runs : smoke.runs);
    EXPECT_EQ(o.mode, perception ? "perception" : "table");
    EXPECT_EQ(o.threads, 2);
    const std::map<std::string, std::string> expected = {
        {"runs", std::to_string(perception ? 2 : 5)},
        {"seed", "4404"},
        {"despot_trials", "50"},
        {"despot_scenarios", "100"}};
    EXPECT_EQ(BenchmarkSettings(config, smoke, perception), expected);
  }
}

TEST(BenchmarkOptionsTest, ASetTargetPriorReachesTheOptionsTheSettingsAndTableOneJson) {
  testing::TempDir dir;
  const PipelineConfig config = WithSmokePrior(dir, "0.25");
  const ScaleSettings& smoke = ScaleOf(config, "smoke");
  EXPECT_FALSE(ScaleOf(config, "default").target_prior.has_value());
  const std::filesystem::path scenarios = dir.path() / "scenarios";
  std::filesystem::create_directories(scenarios);
  std::filesystem::copy_file(
      std::filesystem::path(ACTSEE_SOURCE_DIR) / "scenarios/examples/two_in_a_row.yaml",
      scenarios / "two_in_a_row.yaml");
  for (bool perception : {false, true}) {
    const evaluate::TableOneOptions o = BenchmarkOptions(config, smoke, perception, 1);
    EXPECT_EQ(o.target_prior, 0.25);
    std::string why;
    EXPECT_TRUE(o.IsValid(&why)) << why;
    EXPECT_EQ(BenchmarkSettings(config, smoke, perception).at("target_prior"), "0.25");

    // table1.json's settings report the prior the harness ran with (one
    // Greedy run of one scenario on the synthetic table, to keep it short).
    evaluate::TableOneOptions one = o;
    one.runs = 1;
    one.planners = {"greedy"};
    const core::Catalog catalog = core::Catalog::Default();
    const core::Shelf shelf;
    const evaluate::TableOneResult result = evaluate::RunTableOne(
        catalog, shelf, planner::MakeSyntheticTable(catalog, shelf.theta_levels),
        LoadScenarios(scenarios.string(), catalog, shelf), one);
    int found = 0;
    for (const evaluate::ReportFile& f : evaluate::TableOneFiles(result, "tables/table.ptab")) {
      if (f.name != "table1.json") continue;
      const nlohmann::json j = nlohmann::json::parse(f.bytes);
      EXPECT_EQ(j.at("settings").at("target_prior").get<double>(), 0.25);
      ++found;
    }
    EXPECT_EQ(found, 1);
  }
  // Another value is another setting: the stages rerun.
  const PipelineConfig other = WithSmokePrior(dir, "0.5");
  EXPECT_EQ(BenchmarkSettings(other, ScaleOf(other, "smoke"), false).at("target_prior"), "0.5");
}

TEST(BenchmarkOptionsTest, ASetDiscountReachesTheOptionsAndTheSettings) {
  testing::TempDir dir;
  const PipelineConfig config = WithSmokeLines(dir, "    discount: 0.99\n");
  EXPECT_FALSE(ScaleOf(config, "default").discount.has_value());
  for (bool perception : {false, true}) {
    const evaluate::TableOneOptions o =
        BenchmarkOptions(config, ScaleOf(config, "smoke"), perception, 1);
    EXPECT_EQ(o.discount, 0.99);
    EXPECT_EQ(BenchmarkSettings(config, ScaleOf(config, "smoke"), perception).at("discount"),
              "0.99");
  }
}

TEST(BenchmarkOptionsTest, SetRewardsReachTheOptionsAndTheSettings) {
  testing::TempDir dir;
  const PipelineConfig config = WithSmokeLines(dir, "    rewards:\n      none_wrong: -1000\n");
  EXPECT_FALSE(ScaleOf(config, "default").rewards.has_value());
  for (bool perception : {false, true}) {
    const evaluate::TableOneOptions o =
        BenchmarkOptions(config, ScaleOf(config, "smoke"), perception, 1);
    EXPECT_EQ(o.rewards.none_wrong, -1000.0);
    EXPECT_EQ(o.rewards.find_wrong, core::kRewardFindWrong);
    EXPECT_EQ(BenchmarkSettings(config, ScaleOf(config, "smoke"), perception).at("rewards"),
              "none_wrong -1000");
  }
  // The paper's values written out are the paper's rewards: no setting, so
  // earlier records stand.
  const PipelineConfig paper =
      WithSmokeLines(dir, "    rewards:\n      none_wrong: -250\n", "paper.yaml");
  EXPECT_EQ(BenchmarkSettings(paper, ScaleOf(paper, "smoke"), false).count("rewards"), 0u);
}

}  // namespace
}  // namespace actsee::pipeline
