// The planner registry behind every entry point: each registered
// name is accepted by `actsee plan`, `actsee benchmark` and the harness the
// pipeline's benchmark stages run (RunTableOne), and any other name is
// refused by all three; plan and benchmark give the same numbers for the
// same case, planner, seed and budget.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "evaluate/table_one.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

const std::string kScene =
    std::string(ACTSEE_SOURCE_DIR) + "/scenarios/examples/two_occluders.yaml";

class EntryPoints : public ::testing::Test {
 protected:
  EntryPoints() {
    std::filesystem::create_directories(dir_.path() / "scenes");
    std::filesystem::copy_file(kScene, dir_.path() / "scenes" / "two_occluders.yaml");
  }
  int Plan(const std::string& planner) {
    return testing::RunActsee("plan --table builtin:synthetic --scenario " + kScene +
                              " --planner '" + planner + "' --runs 2 --seed 3 --trials 10 --json")
        .exit_code;
  }
  int Benchmark(const std::string& planner, const std::string& out) {
    return testing::RunActsee("benchmark --table builtin:synthetic --scenarios " +
                              dir_.File("scenes") + " --planners '" + planner +
                              "' --runs 2 --seed 3 --trials 10 --random-scenes 0 --out " +
                              dir_.File(out))
        .exit_code;
  }
  bool Harness(const std::string& planner) {
    const core::Catalog catalog = core::Catalog::Default();
    const core::Shelf shelf;
    TableOneScenario s;
    s.name = "two_occluders";
    s.path = kScene;
    s.scene = yaml::LoadScene(kScene, catalog, shelf);
    TableOneOptions o;
    o.planners = {planner};
    o.runs = 1;
    o.threads = 1;
    o.policy.despot.max_trials = 5;
    try {
      RunTableOne(catalog, shelf, planner::MakeSyntheticTable(catalog, shelf.theta_levels), {s}, o);
      return true;
    } catch (const InputError&) {
      return false;
    }
  }
  testing::TempDir dir_;
};

TEST_F(EntryPoints, EveryNameIsAcceptedEverywhereOrRefusedEverywhere) {
  std::vector<std::string> names = planner::PlannerNames();
  names.insert(names.end(), {"astar", "Greedy"});
  int k = 0;
  for (const std::string& name : names) {
    const bool known = planner::IsPlannerName(name);
    EXPECT_EQ(Plan(name), known ? 0 : 1) << name;
    EXPECT_EQ(Benchmark(name, "b" + std::to_string(k++)), known ? 0 : 1) << name;
    EXPECT_EQ(Harness(name), known) << name;
  }
  // The pipeline's stages run every registered planner.
  EXPECT_EQ(TableOneOptions{}.planners, planner::PlannerNames());
}

TEST_F(EntryPoints, PlanAndBenchmarkGiveTheSameNumbers) {
  ASSERT_EQ(Benchmark("despot,greedy,out-only", "all"), 0);
  std::ifstream in(dir_.File("all/table1.json"));
  const nlohmann::json table = nlohmann::json::parse(in);
  const nlohmann::json& cells = table["scenarios"][0]["planners"];
  ASSERT_EQ(cells.size(), 3u);
  for (const nlohmann::json& cell : cells) {
    const std::string planner = cell["planner"];
    const testing::SplitResult r =
        testing::RunActsee("plan --table builtin:synthetic --scenario " + kScene + " --planner " +
                           planner + " --runs 2 --seed 3 --trials 10 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json plan = nlohmann::json::parse(r.out);
    EXPECT_EQ(plan["mean_discounted_reward"].get<double>(),
              cell["mean_discounted_reward"].get<double>())
        << planner;
    EXPECT_EQ(plan["std_discounted_reward"].get<double>(),
              cell["std_discounted_reward"].get<double>())
        << planner;
    EXPECT_EQ(plan["success_rate"].get<double>(), cell["success_rate"].get<double>()) << planner;
    EXPECT_EQ(plan["memory_full_steps"].get<int>(), cell["memory_full_steps"].get<int>())
        << planner;
    EXPECT_EQ(plan["mean_steps"].get<double>(), cell["mean_steps"].get<double>()) << planner;
  }
}

}  // namespace
}  // namespace actsee::evaluate
