// Case 1 with perception in the loop, the regression that the rule of
// repeated looks is for (docs/planner.md, "One look per view, and repeated
// looks"): both two-tone boxes show only blue, and a filter that fused
// every look at an unchanged view as new, independent evidence let a
// planner collect "fresh" looks by moving an unrelated object, and drove
// P(target) where the table's cells said (docs/decisions-planner.md, "What
// one look per view does in the loop"). On a small seeded pipeline's table
// and models (the default scale's SVM search, 3 000 calibration scenes, the
// look concentration fitted from all their look pairs) this test checks,
// over six runs each: Greedy finds the target in every run, and DESPOT
// declares "none" in none and finds the target in at least four. Checked
// against the rule before one look per view (a throwaway build whose view
// memory called every look fresh): Greedy then found the target in none of
// the six runs (it moved object 4 back and forth to the 30-step cap), so
// the test fails on that code. Label slow: a pipeline of 300 training and
// 3 000 calibration scenes and twelve perception runs, about 90 s on two
// cores.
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
    svm_search_samples: 2000
    svm_fine_grid: false
    table_cross_validation: false
    look_pair_scenes: 3000
    runs: 1
    perception_runs: 0
    despot_trials: 5
    despot_scenarios: 10
)";

// The last action of each run, from a trace's step lines.
std::map<int, std::string> LastActions(const std::string& trace) {
  std::map<int, std::string> last_action;
  std::istringstream lines(testing::ReadFile(trace));
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json step = nlohmann::json::parse(line);
    if (step.at("step").is_null()) continue;  // the initial look
    last_action[step.at("run").get<int>()] = step.at("action").get<std::string>();
  }
  return last_action;
}

TEST(CaseOnePerception, NeitherPlannerLosesTheTargetWhileItIsOnTheShelf) {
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
  for (const std::string planner : {"despot", "greedy"}) {
    SCOPED_TRACE(planner);
    const std::string trace = dir.File(planner + ".jsonl");
    const std::string json = dir.File(planner + ".json");
    ASSERT_EQ(RunActsee("plan --table " + run + "/tables/table.ptab --scenario " + case1.string() +
                            " --planner " + planner + " --runs " + std::to_string(runs) +
                            " --seed 4404 --trials 1000 --scenarios 200 --perception " + run +
                            "/models --json --trace " + trace,
                        json),
              0)
        << testing::ReadFile(json);
    const std::map<int, std::string> last_action = LastActions(trace);
    ASSERT_EQ(static_cast<int>(last_action.size()), runs);
    int found = 0;
    for (const auto& [r, action] : last_action) {
      EXPECT_NE(action, "DECLARE_NONE") << "run " << r << " declared none with the target present";
      if (action == "DECLARE_FIND(0)") ++found;
    }
    // Greedy, whose one-step look-ahead values a move by the fresh looks it
    // buys, finds the target every time; DESPOT may reach the step cap.
    EXPECT_GE(found, planner == "greedy" ? runs : runs - 2);
    const nlohmann::json plan = nlohmann::json::parse(testing::ReadFile(json));
    EXPECT_DOUBLE_EQ(plan.at("success_rate").get<double>(), static_cast<double>(found) / runs);
  }
}

}  // namespace
}  // namespace actsee
