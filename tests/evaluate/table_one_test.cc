// Tests of evaluate/table_one.h: the harness gives, for the same seeds,
// exactly what `actsee plan` gives; its numbers do not depend on the thread
// count; the Markdown carries the paper's figures; bad input is refused.
#include "evaluate/table_one.h"

#include <sys/wait.h>

#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "core/yaml/world_files.h"
#include "planner/synthetic_table.h"

namespace actsee::evaluate {
namespace {

std::string RunActsee(const std::string& args, int* exit_code) {
  const std::string command = std::string(ACTSEE_BINARY) + " " + args + " 2>&1";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

class TableOneTest : public ::testing::Test {
 protected:
  TableOneTest()
      : catalog_(core::Catalog::Default()),
        shelf_(),
        table_(planner::MakeSyntheticTable(catalog_, shelf_.theta_levels)) {
    for (const char* name : {"two_occluders", "no_target"}) {
      const std::string path = std::string(ACTSEE_SOURCE_DIR) + "/scenarios/examples/" + name + ".yaml";
      TableOneScenario scenario;
      scenario.name = name;
      scenario.path = path;
      scenario.scene = yaml::LoadScene(path, catalog_, shelf_);
      scenarios_.push_back(std::move(scenario));
    }
    options_.runs = 5;
    options_.seed = 7;
    options_.policy.despot.max_trials = 30;
    options_.policy.despot.num_scenarios = 50;
    options_.policy.despot.max_depth = 10;
    options_.threads = 2;
  }

  core::Catalog catalog_;
  core::Shelf shelf_;
  planner::ObservationTable table_;
  std::vector<TableOneScenario> scenarios_;
  TableOneOptions options_;
};

TEST_F(TableOneTest, EqualsActseePlanForTheSameSeeds) {
  const TableOneResult result = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  ASSERT_EQ(result.scenarios.size(), 2u);
  for (const ScenarioResult& s : result.scenarios) {
    for (std::size_t p = 0; p < options_.planners.size(); ++p) {
      int code = -1;
      const std::string out = RunActsee(
          "plan --table builtin:synthetic --scenario " + scenarios_[&s - &result.scenarios[0]].path +
              " --planner " + options_.planners[p] + " --runs 5 --seed 7 --trials 30 --scenarios 50"
              " --depth 10 --json",
          &code);
      ASSERT_EQ(code, 0) << out;
      const auto j = nlohmann::json::parse(out);
      const CellStats& c = s.cells[p];
      EXPECT_EQ(j["mean_discounted_reward"].get<double>(), c.mean_reward) << s.name << " " << options_.planners[p];
      EXPECT_EQ(j["std_discounted_reward"].get<double>(), c.std_reward) << s.name;
      EXPECT_EQ(j["success_rate"].get<double>(), c.success_rate) << s.name;
      EXPECT_EQ(j["clairvoyant_value"].get<double>(), s.clairvoyant) << s.name;
      EXPECT_EQ(j["step_cap_hits"].get<int>(), c.step_cap_hits) << s.name;
    }
  }
}

TEST_F(TableOneTest, ThreadCountDoesNotChangeTheNumbers) {
  options_.runs = 3;
  options_.threads = 1;
  const TableOneResult one = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  options_.threads = 3;
  const TableOneResult three = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  for (std::size_t s = 0; s < one.scenarios.size(); ++s) {
    EXPECT_EQ(one.scenarios[s].rewards, three.scenarios[s].rewards);
  }
  // The files are the same bytes too.
  const auto a = TableOneFiles(one, "t.ptab"), b = TableOneFiles(three, "t.ptab");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].bytes, b[i].bytes) << a[i].name;
}

TEST_F(TableOneTest, MarkdownShowsThePapersFigures) {
  TableOneResult fake;
  fake.options.runs = 1;
  ScenarioResult s;
  s.name = "case1";
  s.clairvoyant = -9.5;
  for (int p = 0; p < 3; ++p) {
    CellStats c;
    c.runs = 1;
    c.mean_reward = -1.25 - p;
    c.success_rate = 1.0;
    s.cells.push_back(c);
    s.rewards.push_back({c.mean_reward});
  }
  fake.scenarios.push_back(s);
  s.name = "case7";
  fake.scenarios.push_back(s);
  const auto files = TableOneFiles(fake, "t.ptab");
  ASSERT_EQ(files[0].name, "table1.md");
  const std::string& md = files[0].bytes;
  EXPECT_NE(md.find("| | (1) | (7) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| DESPOT | -1.25 (0.00) | -1.25 (0.00) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| *paper* | -11.87 (4.41) | -190.50 (0.00) |"), std::string::npos) << md;
  // The paper has no greedy figures for case 7.
  EXPECT_NE(md.find("| *paper* | -12.43 (0.00) | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Clairvoyant bound | -9.50 | -9.50 |"), std::string::npos) << md;
  EXPECT_EQ(PaperTableOne(8, "despot")->success_rate, 0.83);
  EXPECT_FALSE(PaperTableOne(8, "greedy").has_value());
  EXPECT_FALSE(PaperTableOne(9, "despot").has_value());
}

TEST_F(TableOneTest, RandomScenesArePooledIntoOneColumn) {
  options_.runs = 2;
  options_.planners = {"greedy", "out-only"};
  std::vector<TableOneScenario> all = scenarios_;
  for (auto& s : RandomScenarios(catalog_, shelf_, 3, 4)) all.push_back(std::move(s));
  const TableOneResult r = RunTableOne(catalog_, shelf_, table_, all, options_);
  ASSERT_EQ(r.scenarios.size(), 2u);
  ASSERT_EQ(r.pools.size(), 1u);
  EXPECT_EQ(r.pools[0].name, "random (4 scenes)");
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(r.pools[0].cells[p].runs, 4);  // one run per random scene
    EXPECT_EQ(r.pools[0].rewards[p].size(), 4u);
    EXPECT_EQ(r.scenarios[0].cells[p].runs, 2);
  }
  // Each pooled reward is that scene's own single run.
  std::vector<TableOneScenario> one = {RandomScenarios(catalog_, shelf_, 3, 4)[2]};
  one[0].pool.clear();
  const TableOneResult alone = RunTableOne(catalog_, shelf_, table_, one, options_);
  EXPECT_EQ(alone.scenarios[0].rewards[0][0], r.pools[0].rewards[0][2]);
  const auto files = TableOneFiles(r, "t.ptab");
  EXPECT_NE(files[0].bytes.find("| random (4 scenes) |"), std::string::npos) << files[0].bytes;
}

TEST_F(TableOneTest, BadInputIsRefused) {
  options_.planners = {"despot", "astar"};
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, scenarios_, options_), InputError);
  options_.planners = {"greedy"};
  options_.runs = 0;
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, scenarios_, options_), InputError);
  options_.runs = 1;
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, {}, options_), InputError);
  // A table without the scene's types.
  const planner::ObservationTable other({"a", "b"}, shelf_.theta_levels, 10);
  try {
    RunTableOne(catalog_, shelf_, other, scenarios_, options_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two_occluders.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::evaluate
