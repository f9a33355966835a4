// Case 1 with perception in the loop, the regression that one look per view
// fixed (docs/planner.md, "One look per view"): both two-tone boxes show
// only blue, the SVM reads the hidden pink_blue as yellow_blue at most
// looks, and a filter that fused every look at an unchanged view as new,
// independent evidence drove P(target) down for every object until DESPOT
// declared "none" with the target on the shelf (2 of 5 runs at the default
// scale, 3 of 4 in a seeded check, docs/planner.md). This test pins the
// behaviour the rule gives: on a small seeded pipeline's table and models,
// DESPOT declares "none" in no run of six, and finds the target in at least
// four (5 of 6 when written; the sixth reaches the step cap at P = 0.989).
// It was written after the rule landed and has not been run against the
// code before it. Label slow: a pipeline of 300 training and 3 000
// calibration scenes and six perception runs, about 80 s on two cores.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

int RunActsee(const std::string& args, const std::string& out) {
  const std::string command = std::string(ACTSEE_BINARY) + " " + args + " >" + out + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A scale of the pipeline just large enough for the region cells that case 1
// looks at (the default scale fits 30 000 calibration scenes).
constexpr const char* kScale = R"(seeds:
  train: 1101
  calibration: 2202
  test: 3303
  benchmark: 4404
scales:
  regression:
    train_scenes: 300
    calibration_scenes: 3000
    test_scenes: 20
    svm_search_samples: 400
    svm_fine_grid: false
    table_cross_validation: false
    runs: 1
    perception_runs: 0
    despot_trials: 5
    despot_scenarios: 10
)";

TEST(CaseOnePerception, DespotDoesNotDeclareNoneWhileTheTargetIsOnTheShelf) {
  testing::TempDir dir;
  fs::create_directories(dir.path() / "scenarios");
  const fs::path case1 = fs::path(ACTSEE_SOURCE_DIR) / "scenarios" / "case1.yaml";
  fs::copy_file(case1, dir.path() / "scenarios" / "case1.yaml");
  const std::string config = dir.Write("pipeline.yaml", kScale);
  const std::string run = dir.File("run");
  ASSERT_EQ(RunActsee("pipeline --config " + config + " --scale regression --threads 2 --out " +
                          run + " --scenarios " + dir.File("scenarios"),
                      dir.File("pipeline.log")),
            0)
      << testing::ReadFile(dir.File("pipeline.log"));

  const int runs = 6;
  const std::string trace = dir.File("trace.jsonl");
  ASSERT_EQ(RunActsee("plan --table " + run + "/tables/table.ptab --scenario " + case1.string() +
                          " --planner despot --runs " + std::to_string(runs) +
                          " --seed 4404 --trials 100 --scenarios 200 --perception " + run +
                          "/models --json --trace " + trace,
                      dir.File("plan.json")),
            0)
      << testing::ReadFile(dir.File("plan.json"));

  // The last action of each run, from the trace's step lines.
  std::map<int, std::string> last_action;
  std::istringstream lines(testing::ReadFile(trace));
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json step = nlohmann::json::parse(line);
    if (step.at("step").is_null()) continue;  // the initial look
    last_action[step.at("run").get<int>()] = step.at("action").get<std::string>();
  }
  ASSERT_EQ(static_cast<int>(last_action.size()), runs);
  int found = 0;
  for (const auto& [r, action] : last_action) {
    EXPECT_NE(action, "DECLARE_NONE") << "run " << r << " declared none with the target present";
    if (action == "DECLARE_FIND(0)") ++found;
  }
  EXPECT_GE(found, runs - 2);
  const nlohmann::json plan = nlohmann::json::parse(testing::ReadFile(dir.File("plan.json")));
  EXPECT_DOUBLE_EQ(plan.at("success_rate").get<double>(), static_cast<double>(found) / runs);
}

}  // namespace
}  // namespace actsee
