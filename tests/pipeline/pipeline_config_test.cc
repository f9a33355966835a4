// configs/pipeline.yaml: the shipped file equals the built-in defaults, and
// bad files are refused naming the field.
#include "pipeline/pipeline_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

void ExpectSame(const ScaleSettings& a, const ScaleSettings& b) {
  EXPECT_EQ(a.train_scenes, b.train_scenes);
  EXPECT_EQ(a.calibration_scenes, b.calibration_scenes);
  EXPECT_EQ(a.test_scenes, b.test_scenes);
  EXPECT_EQ(a.svm_search_samples, b.svm_search_samples);
  EXPECT_EQ(a.svm_fine_grid, b.svm_fine_grid);
  EXPECT_EQ(a.table_cross_validation, b.table_cross_validation);
  EXPECT_EQ(a.look_pair_scenes, b.look_pair_scenes);
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.perception_runs, b.perception_runs);
  EXPECT_EQ(a.despot_trials, b.despot_trials);
  EXPECT_EQ(a.despot_scenarios, b.despot_scenarios);
  EXPECT_EQ(a.target_prior, b.target_prior);
  EXPECT_EQ(a.discount, b.discount);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.confusable.fit, b.confusable.fit);
  EXPECT_EQ(a.confusable.tau, b.confusable.tau);
  EXPECT_EQ(a.confusable.clear_max, b.confusable.clear_max);
  EXPECT_EQ(a.confusable.prior, b.confusable.prior);
  EXPECT_EQ(a.confusable.alpha, b.confusable.alpha);
}

TEST(PipelineConfigTest, ShippedFileEqualsBuiltIn) {
  const PipelineConfig file =
      LoadPipelineConfig(std::string(ACTSEE_SOURCE_DIR) + "/configs/pipeline.yaml");
  const PipelineConfig builtin = DefaultPipelineConfig();
  EXPECT_EQ(file.train_seed, builtin.train_seed);
  EXPECT_EQ(file.test_seed, builtin.test_seed);
  ASSERT_EQ(file.scales.size(), 3u);
  for (const char* name : {"smoke", "default", "paper"})
    ExpectSame(ScaleOf(file, name), ScaleOf(builtin, name));
  for (const char* name : {"smoke", "default", "paper"})
    EXPECT_FALSE(ScaleOf(file, name).target_prior.has_value()) << name;  // uniform
  EXPECT_LT(ScaleOf(file, "smoke").train_scenes, ScaleOf(file, "default").train_scenes);
  EXPECT_LT(ScaleOf(file, "default").train_scenes, ScaleOf(file, "paper").train_scenes);
}

TEST(PipelineConfigTest, UnknownScaleListsKnownOnes) {
  try {
    ScaleOf(DefaultPipelineConfig(), "huge");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: default, paper, smoke"), std::string::npos)
        << e.what();
  }
}

// One file per test and process: ctest runs the tests of this file at once,
// and other worktrees' builds may run them too.
fs::path ConfigFile() {
  return fs::temp_directory_path() /
         ("actsee_pipeline_config_test_" +
          std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
          std::to_string(::getpid()) + ".yaml");
}

std::string ErrorOf(const std::string& yaml) {
  const fs::path p = ConfigFile();
  std::ofstream(p) << yaml;
  try {
    LoadPipelineConfig(p.string());
  } catch (const InputError& e) {
    fs::remove(p);
    return e.what();
  }
  fs::remove(p);
  return "";
}

PipelineConfig Load(const std::string& yaml) {
  const fs::path p = ConfigFile();
  std::ofstream(p) << yaml;
  PipelineConfig config = LoadPipelineConfig(p.string());
  fs::remove(p);
  return config;
}

// A valid config's two parts: its seeds and one small scale "s".
const std::string kSeeds = "seeds: {train: 1, calibration: 2, test: 3, benchmark: 4}\n";
const std::string kScale =
    "scales:\n  s:\n    train_scenes: 10\n    calibration_scenes: 10\n    test_scenes: 10\n"
    "    svm_search_samples: 100\n    svm_fine_grid: false\n    table_cross_validation: false\n"
    "    look_pair_scenes: 0\n    runs: 1\n    perception_runs: 0\n    despot_trials: 5\n    "
    "despot_scenarios: 5\n";

TEST(PipelineConfigTest, BadFilesNameTheField) {
  EXPECT_EQ(ErrorOf(kSeeds + kScale), "");
  EXPECT_NE(ErrorOf(kSeeds + kScale + "extra: 1\n").find("extra"), std::string::npos);
  std::string bad = kScale;
  bad.replace(bad.find("runs: 1"), 7, "runs: 0");
  EXPECT_NE(ErrorOf(kSeeds + bad).find("scales.s.runs"), std::string::npos)
      << ErrorOf(kSeeds + bad);
  EXPECT_NE(ErrorOf("seeds: {train: 1, calibration: 1, test: 3, benchmark: 4}\n" + kScale)
                .find("different seeds"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kSeeds).find("scales"), std::string::npos);
}

TEST(PipelineConfigTest, TargetPriorIsOptionalAndChecked) {
  EXPECT_FALSE(ScaleOf(Load(kSeeds + kScale), "s").target_prior.has_value());
  EXPECT_FALSE(
      ScaleOf(Load(kSeeds + kScale + "    target_prior: null\n"), "s").target_prior.has_value());
  EXPECT_EQ(ScaleOf(Load(kSeeds + kScale + "    target_prior: 0.25\n"), "s").target_prior, 0.25);
  for (const char* bad : {"0", "1", "1.5", "-0.2", "abc", "[0.5]"}) {
    const std::string error = ErrorOf(kSeeds + kScale + "    target_prior: " + bad + "\n");
    // One line naming the file and the key.
    EXPECT_NE(error.find(ConfigFile().string()), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("scales.s.target_prior"), std::string::npos) << bad << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    target_prior: 1.5\n").find("strictly between 0 and 1"),
            std::string::npos);
}

TEST(PipelineConfigTest, DiscountIsOptionalAndChecked) {
  EXPECT_FALSE(ScaleOf(Load(kSeeds + kScale), "s").discount.has_value());  // the paper's 0.95
  EXPECT_EQ(ScaleOf(Load(kSeeds + kScale + "    discount: 0.99\n"), "s").discount, 0.99);
  for (const char* bad : {"0", "1", "1.5", "-0.2", "nan", "abc", "[0.5]"}) {
    const std::string error = ErrorOf(kSeeds + kScale + "    discount: " + bad + "\n");
    EXPECT_NE(error.find(ConfigFile().string()), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("scales.s.discount"), std::string::npos) << bad << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    discount: 1\n").find("strictly between 0 and 1"),
            std::string::npos);
}

TEST(PipelineConfigTest, RewardsAreOptionalAndChecked) {
  EXPECT_FALSE(ScaleOf(Load(kSeeds + kScale), "s").rewards.has_value());  // the paper's
  const ScaleSettings s =
      ScaleOf(Load(kSeeds + kScale + "    rewards:\n      none_wrong: -1000\n"), "s");
  ASSERT_TRUE(s.rewards.has_value());
  EXPECT_EQ(s.rewards->none_wrong, -1000.0);
  EXPECT_EQ(s.rewards->move_outside, core::kRewardMoveOutside);  // the rest the paper's
  // Each bad key or value: one line naming the file and the key.
  const std::pair<const char*, const char*> bad[] = {
      {"      bogus: 1\n", "scales.s.rewards"},
      {"      none_wrong: abc\n", "scales.s.rewards.none_wrong"},
      {"      none_wrong: 50\n", "scales.s.rewards.none_wrong"},
      {"      move_outside: 5\n", "scales.s.rewards.move_outside"},
      {"      find_wrong: -20000\n", "scales.s.rewards"}};  // invalid must be <= find_wrong
  for (const auto& [line, key] : bad) {
    const std::string error = ErrorOf(kSeeds + kScale + "    rewards:\n" + line);
    EXPECT_NE(error.find(ConfigFile().string()), std::string::npos) << line << ": " << error;
    EXPECT_NE(error.find(key), std::string::npos) << line << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    rewards:\n      bogus: 1\n").find("bogus"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    rewards: 3\n").find("expected a map"),
            std::string::npos);
}

// The tables fit's confusable options: each key optional, defaulting to
// tables::ConfusableOptions{}, each number checked by its IsValid.
TEST(PipelineConfigTest, ConfusableKeysAreOptionalAndChecked) {
  const tables::ConfusableOptions defaults;
  const tables::ConfusableOptions none = ScaleOf(Load(kSeeds + kScale), "s").confusable;
  EXPECT_TRUE(none.fit);
  EXPECT_EQ(none.tau, defaults.tau);
  EXPECT_EQ(none.clear_max, defaults.clear_max);
  EXPECT_EQ(none.prior, defaults.prior);
  const tables::ConfusableOptions set =
      ScaleOf(Load(kSeeds + kScale +
                   "    confusable: off\n    confusable_tau: 0.4\n    confusable_clear_max: 1\n"
                   "    confusable_prior: 0\n    confusable_alpha: 1\n"),
              "s")
          .confusable;
  EXPECT_FALSE(set.fit);
  EXPECT_EQ(set.tau, 0.4);
  EXPECT_EQ(set.clear_max, 1.0);
  EXPECT_EQ(set.prior, 0.0);
  EXPECT_EQ(set.alpha, 1.0);
  EXPECT_EQ(none.alpha, defaults.alpha);
  EXPECT_TRUE(ScaleOf(Load(kSeeds + kScale + "    confusable: fit\n"), "s").confusable.fit);
  // The shipped presets leave every key at its default.
  for (const char* name : {"smoke", "default", "paper"}) {
    const tables::ConfusableOptions o = ScaleOf(DefaultPipelineConfig(), name).confusable;
    EXPECT_TRUE(o.fit && o.tau == defaults.tau && o.clear_max == defaults.clear_max &&
                o.prior == defaults.prior && o.alpha == defaults.alpha)
        << name;
  }
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"confusable", "on"},          {"confusable", "true"},          {"confusable", "[fit]"},
      {"confusable_tau", "0"},       {"confusable_tau", "1"},         {"confusable_tau", "abc"},
      {"confusable_clear_max", "0"}, {"confusable_clear_max", "1.5"}, {"confusable_prior", "-1"},
      {"confusable_prior", ".inf"},  {"confusable_prior", "[1]"},     {"confusable_alpha", "0"},
      {"confusable_alpha", "1.5"}};
  for (const auto& [key, value] : bad) {
    const std::string error = ErrorOf(kSeeds + kScale + "    " + key + ": " + value + "\n");
    // One line naming the file and the key.
    EXPECT_NE(error.find(ConfigFile().string()), std::string::npos) << key << ": " << error;
    EXPECT_NE(error.find("scales.s." + key + ":"), std::string::npos) << key << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    confusable_tau: 1\n").find("expected in (0, 1)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kSeeds + kScale + "    confusable: on\n").find("expected fit or off"),
            std::string::npos);
}

}  // namespace
}  // namespace actsee::pipeline
