// Every row of table1_runs.csv replays with `actsee plan --episode-seed`:
// the case rows on their scene file, the random<I> rows on `actsee scene
// random --seed S --index I`, each giving the row's reward, steps and end.
// The row's seed is not `plan --seed`'s (that is the cell seed the runs'
// seeds are drawn from), and scene I is not scene 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "planner/registry.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

struct Row {
  std::string scenario, planner, seed, end;
  double reward = 0;
  double steps = 0;
};

std::vector<Row> ReadRuns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "scenario,planner,run,seed,reward,success,steps,step_cap_hit,memory_full_steps,"
            "end");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    EXPECT_EQ(f.size(), 10u) << line;
    if (f.size() != 10u) continue;
    rows.push_back({f[0], f[1], f[3], f[9], std::stod(f[4]), std::stod(f[6])});
  }
  return rows;
}

const std::string kPlan = "plan --table builtin:synthetic --trials 3 --json";

nlohmann::json PlanJson(const std::string& args) {
  const testing::SplitResult r = testing::RunActsee(kPlan + " " + args);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(Replay, TheSeedsOfAnEpisodeSeedAreTheRunsSeeds) {
  for (std::uint64_t seed : {0ULL, 3ULL, 18446744073709551615ULL}) {
    for (int run : {0, 1, 1000002}) {
      const planner::RunSeeds a = planner::SeedsOfRun(seed, run);
      const planner::RunSeeds b = planner::SeedsOfEpisode(a.episode);
      EXPECT_EQ(b.episode, a.episode);
      EXPECT_EQ(b.policy, a.policy);
    }
  }
}

TEST(Replay, EveryRowOfTheRunsCsvReplaysWithPlanEpisodeSeed) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir.path() / "scenes");
  // case7 and case8: scenes whose runs end differently from seed to seed
  // with the synthetic table, so a wrong seed shows.
  for (const char* name : {"case7.yaml", "case8.yaml"}) {
    std::filesystem::copy_file(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/" + name,
                               dir.path() / "scenes" / name);
  }
  const testing::SplitResult bench = testing::RunActsee(
      "benchmark --table builtin:synthetic --scenarios " + dir.File("scenes") +
      " --planners despot,greedy --runs 3 --seed 3 --trials 3 --random-scenes 3 --out " +
      dir.File("out"));
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const std::vector<Row> rows = ReadRuns(dir.File("out/table1_runs.csv"));
  ASSERT_EQ(rows.size(), 2u * 2 * 3 + 3 * 2);
  int random_rows = 0;
  int seed_flag_differs = 0;
  for (const Row& row : rows) {
    std::string scene;
    if (row.scenario.rfind("random", 0) == 0) {
      ++random_rows;
      const std::string index = row.scenario.substr(6);
      scene = dir.File(row.scenario + ".yaml");
      const auto r =
          testing::RunActsee("scene random --seed 3 --index " + index + " --out " + scene);
      ASSERT_EQ(r.exit_code, 0) << r.err;
    } else {
      scene = dir.File("scenes/" + row.scenario + ".yaml");
    }
    const std::string common = "--scenario " + scene + " --planner " + row.planner;
    const nlohmann::json plan = PlanJson(common + " --episode-seed " + row.seed);
    const std::string what = row.scenario + " " + row.planner + " seed " + row.seed;
    EXPECT_EQ(plan.value("runs", 0), 1) << what;
    EXPECT_EQ(plan.value("episode_seed", std::uint64_t{0}), std::stoull(row.seed)) << what;
    EXPECT_EQ(plan.value("mean_discounted_reward", 0.0), row.reward) << what;
    EXPECT_EQ(plan.value("mean_steps", 0.0), row.steps) << what;
    EXPECT_EQ(plan["ends"], nlohmann::json({{row.end, 1}})) << what;
    // The same number as --seed is another draw: some row must tell.
    if (row.scenario == "case7" && row.planner == "despot") {
      const nlohmann::json other = PlanJson(common + " --seed " + row.seed + " --runs 1");
      EXPECT_FALSE(other.contains("episode_seed")) << what;
      seed_flag_differs += other.value("mean_discounted_reward", 0.0) != row.reward;
    }
  }
  EXPECT_EQ(random_rows, 6);
  EXPECT_GT(seed_flag_differs, 0);
  // Scene I of the stream is not scene 0 (the bytes past the header).
  const auto zero = testing::RunActsee("scene random --seed 3");
  const auto two = testing::RunActsee("scene random --seed 3 --index 2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(zero.out.substr(zero.out.find("objects:")), two.out.substr(two.out.find("objects:")));
}

// --episode-seed is one run: with --seed, with --runs other than 1, or not
// a decimal 64-bit integer, it is a usage error (one line naming the flag,
// exit 2); --runs 1 is accepted.
TEST(Replay, EpisodeSeedWithOtherRunFlagsIsAUsageError) {
  const std::string plan = "plan --table builtin:synthetic --trials 3 --scenario " +
                           std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case7.yaml ";
  for (const auto& [flags, named] :
       {std::pair<std::string, std::string>{"--episode-seed 5 --seed 3", "--episode-seed"},
        {"--episode-seed 5 --runs 3", "--runs"},
        {"--episode-seed -1", "--episode-seed"},
        {"--episode-seed 18446744073709551616", "--episode-seed"}}) {
    const testing::SplitResult r = testing::RunActsee(plan + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << flags << ": " << r.err;
  }
  const testing::SplitResult one = testing::RunActsee(plan + "--episode-seed 5 --runs 1");
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(one.out.find(": 1 runs, episode seed 5\n"), std::string::npos) << one.out;
}

}  // namespace
}  // namespace actsee::evaluate
