// `actsee plan` end to end: the JSON summary, the trace, and one-line
// errors with exit 1 for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>

#include "tests/support/temp_dir.h"

namespace {

struct CliResult {
  int exit_code;
  std::string out;
};

CliResult Actsee(const std::string& args) {
  const std::string cmd = std::string(ACTSEE_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

const std::string kCase2 = std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case2.yaml";

TEST(PlanCommand, JsonSummaryAndTrace) {
  const ::actsee::testing::TempDir dir;
  const std::string trace = dir.File("plan_trace.jsonl");
  const CliResult r = Actsee("plan --table builtin:synthetic --scenario " + kCase2 +
                             " --planner greedy --runs 3 --seed 2 --json --trace " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* key : {"\"planner\":\"greedy\"", "\"runs\":3", "\"mean_discounted_reward\":1.5",
                          "\"std_discounted_reward\"", "\"success_rate\":1.0", "\"mean_steps\":2.0",
                          "\"mean_planning_ms_per_step\"", "\"clairvoyant_value\":1.5",
                          "\"step_cap_hits\":0", "\"ends\":{\"found\":3}",
                          "\"clairvoyant_exact\":true", "\"clairvoyant_unfiltered_value\":1.5",
                          "\"clairvoyant_plan\":\"MOVE_INSIDE(1, 10, 5) DECLARE_FIND(0)\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  std::ifstream in(trace);
  std::string line;
  int lines = 0, initial = 0, looks = 0;
  while (std::getline(in, line)) {
    ++lines;
    if (line.find("\"prior\"") != std::string::npos) {
      // The run's first line: the prior and the first look.
      ++initial;
      EXPECT_NE(line.find("\"prior\":[0.5,0.0,0.0"), std::string::npos) << line;
      EXPECT_NE(line.find("\"look\":\"fused\""), std::string::npos) << line;
      continue;
    }
    EXPECT_NE(line.find("\"p_target\""), std::string::npos);
    if (line.find("\"look\":[") != std::string::npos) {
      // The move's look: each object's view key, cell and what the belief
      // did; P(confusable pose) 0 and no world z, the synthetic table having
      // no confusion.
      ++looks;
      for (const char* key :
           {"\"view_key\":", "\"cell\":", "\"posterior\":{", "\"p_confusable\":0.0"}) {
        EXPECT_NE(line.find(key), std::string::npos) << key << " in " << line;
      }
      EXPECT_EQ(line.find("world_confusable"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(initial, 3);
  EXPECT_EQ(looks, 3);  // the move's; the declaration has none
  EXPECT_EQ(lines, 9);  // 3 runs x (the first look, one move, the declaration)
}

TEST(PlanCommand, TargetPriorSetsTheBeliefsPriorAndIsReported) {
  const ::actsee::testing::TempDir dir;
  const std::string trace = dir.File("plan_trace.jsonl");
  const std::string base = "plan --table builtin:synthetic --scenario " + kCase2 +
                           " --planner greedy --runs 1 --seed 2 --json";
  const CliResult with = Actsee(base + " --target-prior 0.8 --trace " + trace);
  ASSERT_EQ(with.exit_code, 0) << with.out;
  EXPECT_NE(with.out.find("\"target_prior\":0.8"), std::string::npos) << with.out;
  std::ifstream in(trace);
  std::string first;
  ASSERT_TRUE(std::getline(in, first));
  EXPECT_NE(first.find("\"prior\":[0.8,0.0,0.0"), std::string::npos) << first;
  const CliResult without = Actsee(base);
  ASSERT_EQ(without.exit_code, 0) << without.out;
  EXPECT_NE(without.out.find("\"target_prior\":null"), std::string::npos) << without.out;
}

// The JSON summary without its wall-clock field.
std::string WithoutPlanningTime(const std::string& json) {
  return std::regex_replace(json, std::regex("\"mean_planning_ms_per_step\":[-0-9.e+]+,"), "");
}

TEST(PlanCommand, DiscountIsTheProblemsAndIsReported) {
  const std::string base = "plan --table builtin:synthetic --scenario " + kCase2 +
                           " --planner greedy --runs 3 --seed 2 --json";
  const CliResult plain = Actsee(base);
  const CliResult paper = Actsee(base + " --discount 0.95");
  const CliResult half = Actsee(base + " --discount 0.5");
  for (const CliResult* r : {&plain, &paper, &half}) ASSERT_EQ(r->exit_code, 0) << r->out;
  EXPECT_NE(plain.out.find("\"discount\":0.95"), std::string::npos) << plain.out;
  EXPECT_NE(half.out.find("\"discount\":0.5"), std::string::npos) << half.out;
  // The default is the paper's 0.95, to the byte.
  EXPECT_EQ(WithoutPlanningTime(plain.out), WithoutPlanningTime(paper.out));
  // Greedy makes the same moves at 0.5, an 8-cell move then the find; their
  // rewards and the clairvoyant bound are discounted by it: -8 + gamma 10,
  // 1.5 at 0.95 and -3 at 0.5.
  for (const char* key : {"\"mean_discounted_reward\":1.5", "\"clairvoyant_value\":1.5"})
    EXPECT_NE(plain.out.find(key), std::string::npos) << key << " in " << plain.out;
  for (const char* key :
       {"\"mean_discounted_reward\":-3.0", "\"clairvoyant_value\":-3.0", "\"mean_steps\":2.0"})
    EXPECT_NE(half.out.find(key), std::string::npos) << key << " in " << half.out;
  // The text summary says it beside the reward it discounts.
  const std::string text =
      "plan --table builtin:synthetic --scenario " + kCase2 + " --planner greedy --runs 3 --seed 2";
  const CliResult plain_text = Actsee(text), half_text = Actsee(text + " --discount 0.5");
  EXPECT_NE(plain_text.out.find("mean discounted reward 1.50 (std 0.00; discount 0.95)"),
            std::string::npos)
      << plain_text.out;
  EXPECT_NE(half_text.out.find("mean discounted reward -3.00 (std 0.00; discount 0.5)"),
            std::string::npos)
      << half_text.out;
}

TEST(PlanCommand, RewardsFileChangesTheRewardsAndIsReported) {
  const ::actsee::testing::TempDir dir;
  const std::string base =
      "plan --table builtin:synthetic --scenario " + kCase2 + " --planner greedy --runs 3 --seed 2";
  const std::string dear = dir.Write("dear.yaml", "move_inside_per_cell: -2\n");
  const std::string paper = dir.Write("paper.yaml", "none_wrong: -250\nfind_correct: 10\n");
  const CliResult plain = Actsee(base + " --json"),
                  same = Actsee(base + " --json --rewards " + paper);
  const CliResult twice = Actsee(base + " --json --rewards " + dear);
  for (const CliResult* r : {&plain, &same, &twice}) ASSERT_EQ(r->exit_code, 0) << r->out;
  // The paper's values written out are the default, to the byte: no "rewards" key.
  EXPECT_EQ(WithoutPlanningTime(plain.out), WithoutPlanningTime(same.out));
  EXPECT_EQ(plain.out.find("\"rewards\""), std::string::npos) << plain.out;
  // Greedy's 8-cell move at 2 a cell, then the find: -16 + 0.95 10 = -6.5,
  // the clairvoyant bound's too; every field is recorded.
  for (const char* key : {"\"mean_discounted_reward\":-6.5", "\"clairvoyant_value\":-6.5",
                          "\"move_inside_per_cell\":-2.0", "\"none_wrong\":-250.0"})
    EXPECT_NE(twice.out.find(key), std::string::npos) << key << " in " << twice.out;
  // The text summary names the changed one beside the discount.
  const CliResult text = Actsee(base + " --rewards " + dear);
  EXPECT_NE(text.out.find("mean discounted reward -6.50 (std 0.00; discount 0.95; rewards "
                          "move_inside_per_cell -2)"),
            std::string::npos)
      << text.out;
  // Each bad file: one line naming the file and the key, exit 1.
  const std::pair<std::string, std::string> bad[] = {
      {"bogus: 1\n", "bogus: unknown key"},
      {"none_wrong: abc\n", "none_wrong: expected a finite number"},
      {"none_wrong: 20\n", "none_wrong: must be < none_correct (10), got 20"},
      {"find_correct: -1\n", "find_correct: must be >= 0"},
      {"move_outside: 5\n", "move_outside: must be <= 0"},
      {"- 1\n", "expected a map"}};
  int n = 0;
  for (const auto& [yaml, message] : bad) {
    const std::string file = dir.Write("bad" + std::to_string(n++) + ".yaml", yaml);
    const CliResult r = Actsee(base + " --rewards " + file);
    EXPECT_EQ(r.exit_code, 1) << yaml << r.out;
    EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  const CliResult missing = Actsee(base + " --rewards " + dir.File("missing.yaml"));
  EXPECT_EQ(missing.exit_code, 1) << missing.out;
  EXPECT_NE(missing.out.find("missing.yaml"), std::string::npos) << missing.out;
}

TEST(PlanCommand, BadInputIsOneLineAndExitOne) {
  const std::string base = "plan --table builtin:synthetic --scenario " + kCase2;
  for (const std::string& args :
       {base + " --planner astar", base + " --trials 3 --time-ms 4",
        std::string("plan --table missing.ptab --scenario ") + kCase2,
        std::string("plan --table builtin:synthetic --scenario nowhere.yaml")}) {
    const CliResult r = Actsee(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  // Out-of-range numbers are usage errors (exit 2).
  for (const std::string& args :
       {base + " --trials -5", base + " --expand -1", base + " --time-ms 0",
        base + " --max-nodes 0", base + " --max-nodes lots", base + " --max-nodes 30000000",
        base + " --trials 100000001"}) {
    const CliResult r = Actsee(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  for (const char* flag : {"--target-prior", "--discount"}) {
    for (const char* value : {"0", "1", "1.5", "-0.2", "nan", "0.5x", "half"}) {
      const CliResult r = Actsee(base + " " + flag + " " + value);
      EXPECT_EQ(r.exit_code, 2) << flag << " " << value << ": " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
      EXPECT_NE(r.out.find(flag), std::string::npos) << r.out;
    }
  }
  EXPECT_NE(Actsee(base + " --planner astar").out.find("--planner"), std::string::npos);
  EXPECT_NE(Actsee(std::string("plan --table missing.ptab --scenario ") + kCase2)
                .out.find("missing.ptab"),
            std::string::npos);
}

TEST(PlanCommand, FilteredAndUnfilteredBoundsOnCase8) {
  // The orange block's one-move reveal leaves it behind the cylinder: only
  // the unfiltered search may take it (docs/planner.md).
  const CliResult r =
      Actsee("plan --table builtin:synthetic --scenario " + std::string(ACTSEE_SOURCE_DIR) +
             "/scenarios/case8.yaml --planner out-only --runs 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"clairvoyant_value\":-11.37"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"clairvoyant_unfiltered_value\":-6.5"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find(
          "\"clairvoyant_plan\":\"MOVE_INSIDE(2, 6, 1) MOVE_INSIDE(1, 10, 4) DECLARE_FIND(0)\""),
      std::string::npos)
      << r.out;
}

TEST(PlanCommand, NodePoolsFollowTheBudgetAndAFilledPoolIsCounted) {
  // Case 4 (a chain of two moves): the root alone expands every feasible
  // move, some fifty action nodes. The default pools (8000 a trial, at
  // least 100 000) hold a search; 40 nodes do not, and the steps that
  // filled them are counted.
  const std::string base = "plan --table builtin:synthetic --scenario " +
                           std::string(ACTSEE_SOURCE_DIR) +
                           "/scenarios/case4.yaml --runs 1 --seed 3";
  const CliResult few = Actsee(base + " --trials 3 --json");
  ASSERT_EQ(few.exit_code, 0) << few.out;
  EXPECT_NE(few.out.find("\"memory_full_steps\":0"), std::string::npos) << few.out;
  EXPECT_NE(few.out.find("\"max_nodes\":100000"), std::string::npos) << few.out;
  const CliResult more = Actsee(base + " --trials 20 --json");
  ASSERT_EQ(more.exit_code, 0) << more.out;
  EXPECT_NE(more.out.find("\"memory_full_steps\":0"), std::string::npos) << more.out;
  EXPECT_NE(more.out.find("\"max_nodes\":160000"), std::string::npos) << more.out;
  const CliResult tight = Actsee(base + " --trials 3 --max-nodes 40 --json");
  ASSERT_EQ(tight.exit_code, 0) << tight.out;
  EXPECT_NE(tight.out.find("\"max_nodes\":40"), std::string::npos) << tight.out;
  EXPECT_EQ(tight.out.find("\"memory_full_steps\":0"), std::string::npos) << tight.out;
  const CliResult text = Actsee(base + " --trials 3 --max-nodes 40");
  EXPECT_NE(text.out.find("(raise --max-nodes)"), std::string::npos) << text.out;
  EXPECT_EQ(Actsee(base + " --trials 3").out.find("(raise --max-nodes)"), std::string::npos);
}

}  // namespace
