// planner_bench with tiny arguments: its JSON has every field with sane
// values, a fixed trial budget gives the same figures on one thread and on
// two, and bad arguments get one line and exit 1. Speed itself is never
// checked here (the benchmark prints it).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

using BenchRun = actsee::testing::CommandResult;  // out: stdout only

// Runs planner_bench with args; stderr goes to err_path when given.
BenchRun Bench(const std::string& args, const std::string& err_path = "/dev/null") {
  return actsee::testing::RunCommand(std::string(ACTSEE_PLANNER_BENCH) + " " + args + " 2>" +
                                     err_path);
}

using actsee::testing::ReadFile;

const std::string kCase = std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case2.yaml";

void ExpectStepFigures(const nlohmann::json& r, const std::string& where) {
  for (const char* field :
       {"steps", "mean_steps", "trials_per_step", "trials_per_second", "wall_ms_per_step",
        "max_wall_ms_per_step", "cpu_ms_per_step", "max_cpu_ms_per_step", "memory_full_steps",
        "max_particles_used", "max_value_nodes_used", "stderr", "mean_return"}) {
    ASSERT_TRUE(r.contains(field)) << where << " lacks " << field;
    ASSERT_TRUE(r[field].is_number()) << where << " " << field;
    EXPECT_TRUE(std::isfinite(r[field].get<double>())) << where << " " << field;
  }
  EXPECT_GE(r["steps"].get<int>(), 1) << where;
  // A step whose root bounds meet at once (a sure declaration) needs no
  // trial; the others run at least one.
  EXPECT_GT(r["trials_per_step"].get<double>(), 0.0) << where;
  EXPECT_GT(r["trials_per_second"].get<double>(), 0.0) << where;
  EXPECT_GT(r["wall_ms_per_step"].get<double>(), 0.0) << where;
  EXPECT_GE(r["max_wall_ms_per_step"].get<double>(), r["wall_ms_per_step"].get<double>()) << where;
  EXPECT_GT(r["cpu_ms_per_step"].get<double>(), 0.0) << where;
  EXPECT_GE(r["max_cpu_ms_per_step"].get<double>(), r["cpu_ms_per_step"].get<double>()) << where;
  EXPECT_GE(r["stderr"].get<double>(), 0.0) << where;
  EXPECT_EQ(r["memory_full_steps"].get<int>(), 0) << where;
  EXPECT_GT(r["max_particles_used"].get<int>(), 0) << where;
}

TEST(PlannerBench, TinyRunPrintsEveryField) {
  const actsee::testing::TempDir dir;
  const std::string out = dir.File("bench.json");
  const BenchRun run = Bench(
      "--episodes 2 --budgets-ms 1 --case-runs 1 --case-budgets-ms 1 --max-particles 200000 "
      "--out " +
      out + " " + kCase);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(out)), j) << "--out holds what was printed";
  for (const char* field : {"command", "threads", "hardware_threads", "loadavg_start",
                            "loadavg_end", "wall_seconds", "peak_rss_mb"}) {
    EXPECT_TRUE(j.contains(field)) << field;
  }
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 0.0);
  ASSERT_TRUE(j["rocksample"].is_array());
  ASSERT_EQ(j["rocksample"].size(), 2u);  // RockSample(7,8) and (11,11) at 1 ms
  EXPECT_EQ(j["rocksample"][0]["model"], "RockSample(7,8)");
  EXPECT_EQ(j["rocksample"][1]["model"], "RockSample(11,11)");
  for (const auto& r : j["rocksample"]) {
    const std::string where = r["model"].get<std::string>();
    EXPECT_EQ(r["budget_ms"], 1) << where;
    EXPECT_TRUE(r["trials_budget"].is_null()) << where;
    EXPECT_EQ(r["episodes"], 2) << where;
    EXPECT_EQ(r["scenarios"], 500) << where;
    ExpectStepFigures(r, where);
    // Returns of RockSample lie between -100/(1-0.95) and the most there is
    // to collect (every rock and the exit, undiscounted).
    EXPECT_GT(r["mean_return"].get<double>(), -2000.0) << where;
    EXPECT_LT(r["mean_return"].get<double>(), 120.0) << where;
    EXPECT_GE(r["exit_rate"].get<double>(), 0.0) << where;
    EXPECT_LE(r["exit_rate"].get<double>(), 1.0) << where;
  }
  ASSERT_TRUE(j["object_search"].is_array());
  ASSERT_EQ(j["object_search"].size(), 1u);
  const auto& c = j["object_search"][0];
  EXPECT_EQ(c["case"], "case2.yaml");
  EXPECT_EQ(c["budget_ms"], 1);
  EXPECT_EQ(c["runs"], 1);
  ExpectStepFigures(c, "case2");
  ASSERT_TRUE(c["clairvoyant"].is_number());
  // No planner beats the clairvoyant bound.
  EXPECT_LE(c["mean_return"].get<double>(), c["clairvoyant"].get<double>() + 1e-6);
  EXPECT_GE(c["success_rate"].get<double>(), 0.0);
  EXPECT_LE(c["success_rate"].get<double>(), 1.0);
}

TEST(PlannerBench, FixedTrialsGiveTheSameFiguresOnOneAndTwoThreads) {
  const std::string args = "--episodes 3 --models 7x8 --trials 3 --max-particles 200000";
  const BenchRun one = Bench(args + " --threads 1");
  const BenchRun two = Bench(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0);
  ASSERT_EQ(two.exit_code, 0);
  const auto a = nlohmann::json::parse(one.out)["rocksample"][0];
  const auto b = nlohmann::json::parse(two.out)["rocksample"][0];
  EXPECT_EQ(a["trials_budget"], 3);
  EXPECT_TRUE(a["budget_ms"].is_null());
  for (const char* field : {"mean_return", "stderr", "exit_rate", "steps", "trials_per_step",
                            "max_particles_used", "max_value_nodes_used"}) {
    EXPECT_EQ(a[field], b[field]) << field;
  }
}

TEST(PlannerBench, BadArgumentsGetOneLineAndExitOne) {
  const actsee::testing::TempDir dir;
  const std::string err = dir.File("err.txt");
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {Case{"--episodes x", "--episodes"},
                        Case{"--budgets-ms 10,-5", "--budgets-ms"}, Case{"--models 9x9", "9x9"},
                        Case{"--lambda -1", "--lambda"}, Case{"--frobnicate", "--frobnicate"},
                        Case{"--models none --case-runs 1 --case-budgets-ms 1 no/such/case.yaml",
                             "no/such/case.yaml"}}) {
    const BenchRun r = Bench(c.args, err);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    const std::string text = ReadFile(err);
    EXPECT_NE(text.find(c.names), std::string::npos) << c.args << ": " << text;
    EXPECT_EQ(text.find("planner_bench: "), 0u) << c.args << ": " << text;
  }
}

}  // namespace
