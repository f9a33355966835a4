// `actsee benchmark --shard I/N` and `actsee benchmark merge`:
// three shards merged are the unsharded files byte for byte (planning time
// aside), their DESPOT settings written as table1.json's, every run with
// how it ended; a missing,
// repeated or mismatched shard and bad run and planner arguments are one
// line, exit 1 (a bad --shard: exit 2).
#include "evaluate/table_one_shards.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/episode.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

namespace fs = std::filesystem;

class Shards : public ::testing::Test {
 protected:
  Shards() {
    fs::create_directories(dir_.path() / "scenes");
    for (const char* name : {"two_occluders", "no_target"}) {
      fs::copy_file(
          fs::path(ACTSEE_SOURCE_DIR) / "scenarios" / "examples" / (std::string(name) + ".yaml"),
          dir_.path() / "scenes" / (std::string(name) + ".yaml"));
    }
  }
  testing::SplitResult Benchmark(const std::string& extra, const std::string& out,
                                 int trials = 10) {
    return testing::RunActsee("benchmark --table builtin:synthetic --scenarios " +
                              dir_.File("scenes") + " --runs 3 --seed 5 --trials " +
                              std::to_string(trials) + " --random-scenes 2 " + extra + " --out " +
                              dir_.File(out));
  }
  testing::SplitResult Merge(const std::string& shards, const std::string& out) {
    return testing::RunActsee("benchmark merge --out " + dir_.File(out) + " " + shards);
  }
  void ExpectOneLine(const testing::SplitResult& r, int code, const std::string& text) {
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  testing::TempDir dir_;
};

TEST_F(Shards, ThreeShardsMergedAreTheUnshardedFiles) {
  ASSERT_EQ(Benchmark("--threads 2", "full").exit_code, 0);
  for (int i = 0; i < 3; ++i) {  // 0-based, as datagen's shards
    const auto r =
        Benchmark("--threads 1 --shard " + std::to_string(i) + "/3", "s" + std::to_string(i));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_.path() / ("s" + std::to_string(i)) / "shard.json"));
    EXPECT_FALSE(fs::exists(dir_.path() / ("s" + std::to_string(i)) / "table1.json"));
  }
  // Any order.
  const auto m = Merge(dir_.File("s1") + " " + dir_.File("s2") + " " + dir_.File("s0"), "merged");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir_.path() / "full")) {
    const std::string name = entry.path().filename().string();
    if (name == "table1_timing.csv" || name == "provenance.json") continue;  // wall clock
    EXPECT_EQ(testing::ReadFile(entry.path().string()),
              testing::ReadFile(dir_.File("merged/" + name)))
        << name;
    ++compared;
  }
  EXPECT_GE(compared, 6);
  EXPECT_TRUE(fs::exists(dir_.path() / "merged" / "table1_timing.csv"));
  // One writer of DESPOT's settings: a shard records them as table1.json does.
  const nlohmann::json table1 =
      nlohmann::json::parse(testing::ReadFile(dir_.File("full/table1.json")));
  const nlohmann::json shard = nlohmann::json::parse(testing::ReadFile(dir_.File("s0/shard.json")));
  EXPECT_EQ(shard.at("settings").at("options").at("despot"), table1.at("settings").at("despot"));
  EXPECT_EQ(table1.at("settings").at("despot").at("trials_per_step"), 10);
  // Each run carries how it ended; a shard whose run says otherwise is refused.
  int records = 0;
  for (const auto& scenario : shard.at("results")) {
    for (const auto& run : scenario.at("runs")) {
      EXPECT_TRUE(planner::EpisodeEndOf(run.at("end").get<std::string>()).has_value()) << run;
      ++records;
    }
  }
  ASSERT_GT(records, 0);
  // s0 with its first run's `key` replaced by edit(its value), merged with s1 and s2.
  const auto merge_spoiled = [&](const std::string& name, const std::string& key,
                                 const auto& edit) {
    nlohmann::json spoiled = shard;
    for (auto& scenario : spoiled.at("results")) {
      if (!scenario.at("runs").empty()) {
        auto& run = scenario.at("runs").at(0);
        run[key] = edit(run.at(key));
        break;
      }
    }
    fs::create_directories(dir_.path() / name);
    std::ofstream(dir_.File(name + "/shard.json")) << spoiled.dump(1) << "\n";
    return Merge(dir_.File(name) + " " + dir_.File("s1") + " " + dir_.File("s2"), "m_" + name);
  };
  const auto lost = merge_spoiled("spoiled", "end", [](const nlohmann::json&) { return "lost"; });
  ExpectOneLine(lost, 1, "end: expected one of found, none_right, wrong_find");
  ExpectOneLine(lost, 1, "got 'lost'");
  // A run whose success or step_cap_hit flag says otherwise than its end is
  // refused too (the record keeps only the end; the file's flags are checked).
  const auto flip = [](const nlohmann::json& flag) { return !flag.get<bool>(); };
  ExpectOneLine(merge_spoiled("contradicted", "success", flip), 1,
                "disagrees with success/step_cap_hit");
  ExpectOneLine(merge_spoiled("uncapped", "step_cap_hit", flip), 1,
                "disagrees with success/step_cap_hit");

  ExpectOneLine(Merge(dir_.File("s0") + " " + dir_.File("s2"), "m2"), 1, "shard 1/3 is missing");
  ExpectOneLine(Merge(dir_.File("s0") + " " + dir_.File("s1") + " " + dir_.File("s1"), "m3"), 1,
                "given twice");
  ASSERT_EQ(Benchmark("--shard 1/3", "other", 11).exit_code, 0);
  ExpectOneLine(Merge(dir_.File("s0") + " " + dir_.File("other") + " " + dir_.File("s2"), "m4"), 1,
                "settings differ from");
  ExpectOneLine(Merge(dir_.File("s0") + " " + dir_.File("other") + " " + dir_.File("s2"), "m4"), 1,
                "(options.despot.trials_per_step)");
  ExpectOneLine(Merge(dir_.File("s0") + " " + dir_.File("scenes"), "m5"), 1,
                "shard.json: cannot be read");
  EXPECT_FALSE(fs::exists(dir_.path() / "m2"));
}

TEST_F(Shards, TheDiscountIsASettingAndItsDefaultIsThePapers) {
  // At the default discount the files are those of --discount 0.95, byte for
  // byte (planning time aside); the settings say it.
  ASSERT_EQ(Benchmark("--threads 1", "default").exit_code, 0);
  ASSERT_EQ(Benchmark("--threads 1 --discount 0.95", "paper").exit_code, 0);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir_.path() / "default")) {
    const std::string name = entry.path().filename().string();
    if (name == "table1_timing.csv" || name == "provenance.json") continue;  // wall clock
    EXPECT_EQ(testing::ReadFile(entry.path().string()),
              testing::ReadFile(dir_.File("paper/" + name)))
        << name;
    ++compared;
  }
  EXPECT_GE(compared, 6);
  const nlohmann::json table1 =
      nlohmann::json::parse(testing::ReadFile(dir_.File("default/table1.json")));
  EXPECT_EQ(table1.at("settings").at("discount"), 0.95);
  EXPECT_NE(testing::ReadFile(dir_.File("default/table1.md")).find("; discount 0.95; "),
            std::string::npos);
  // Another discount: other rewards, and a shard of it does not merge with
  // shards of the paper's.
  ASSERT_EQ(Benchmark("--threads 1 --discount 0.5", "half").exit_code, 0);
  const nlohmann::json half =
      nlohmann::json::parse(testing::ReadFile(dir_.File("half/table1.json")));
  EXPECT_EQ(half.at("settings").at("discount"), 0.5);
  EXPECT_NE(testing::ReadFile(dir_.File("half/table1_runs.csv")),
            testing::ReadFile(dir_.File("default/table1_runs.csv")));
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(Benchmark("--shard " + std::to_string(i) + "/2", "p" + std::to_string(i)).exit_code,
              0);
  }
  ASSERT_EQ(Benchmark("--shard 1/2 --discount 0.5", "h1").exit_code, 0);
  const nlohmann::json shard = nlohmann::json::parse(testing::ReadFile(dir_.File("h1/shard.json")));
  EXPECT_EQ(shard.at("settings").at("options").at("discount"), 0.5);
  ExpectOneLine(Merge(dir_.File("p0") + " " + dir_.File("h1"), "mixed"), 1, "(options.discount)");
  ASSERT_EQ(Merge(dir_.File("p0") + " " + dir_.File("p1"), "merged").exit_code, 0);
  EXPECT_EQ(testing::ReadFile(dir_.File("merged/table1.md")),
            testing::ReadFile(dir_.File("default/table1.md")));
}

TEST_F(Shards, TheRewardsAreASettingAndTheirDefaultIsThePapers) {
  // Without --rewards no file records them (the files of the paper's
  // rewards are those written before they could change); with a file, the
  // settings list them, table1.md names the changed one, and a shard of
  // them does not merge with shards of the paper's.
  const std::string file = dir_.Write("rewards.yaml", "none_wrong: -1000\n");
  ASSERT_EQ(Benchmark("--threads 1", "rdefault").exit_code, 0);
  ASSERT_EQ(Benchmark("--threads 1 --rewards " + file, "rchanged").exit_code, 0);
  const nlohmann::json plain =
      nlohmann::json::parse(testing::ReadFile(dir_.File("rdefault/table1.json")));
  EXPECT_FALSE(plain.at("settings").contains("rewards"));
  EXPECT_EQ(testing::ReadFile(dir_.File("rdefault/table1.md")).find("rewards none_wrong"),
            std::string::npos);
  const nlohmann::json changed =
      nlohmann::json::parse(testing::ReadFile(dir_.File("rchanged/table1.json")));
  EXPECT_EQ(changed.at("settings").at("rewards").at("none_wrong"), -1000.0);
  EXPECT_EQ(changed.at("settings").at("rewards").at("move_outside"), -200.0);
  EXPECT_NE(testing::ReadFile(dir_.File("rchanged/table1.md"))
                .find("; discount 0.95; rewards none_wrong -1000; "),
            std::string::npos);
  ASSERT_EQ(Benchmark("--shard 0/2", "rp0").exit_code, 0);
  ASSERT_EQ(Benchmark("--shard 1/2 --rewards " + file, "rr1").exit_code, 0);
  const nlohmann::json shard =
      nlohmann::json::parse(testing::ReadFile(dir_.File("rr1/shard.json")));
  EXPECT_EQ(shard.at("settings").at("options").at("rewards").at("none_wrong"), -1000.0);
  ExpectOneLine(Merge(dir_.File("rp0") + " " + dir_.File("rr1"), "rmixed"), 1, "(options.rewards)");
  ASSERT_EQ(Benchmark("--shard 0/2 --rewards " + file, "rr0").exit_code, 0);
  ASSERT_EQ(Merge(dir_.File("rr0") + " " + dir_.File("rr1"), "rmerged").exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(testing::ReadFile(dir_.File("rmerged/table1.json")))
                .at("settings")
                .at("rewards"),
            changed.at("settings").at("rewards"));
  ExpectOneLine(Benchmark("--rewards " + dir_.Write("bad.yaml", "find_wrong: x\n"), "rbad"), 1,
                "bad.yaml:1: find_wrong: expected a finite number");
}

TEST_F(Shards, BadArgumentsAreOneLine) {
  // A bad --shard is a usage error (exit 2), as datagen's (core/shard.h).
  ExpectOneLine(Benchmark("--shard 2/2", "a"), 2, "--shard: expected I/N with 0 <= I < N");
  ExpectOneLine(Benchmark("--shard 3/2", "b"), 2, "got '3/2'");
  ExpectOneLine(Benchmark("--shard 0/0", "f"), 2, "got '0/0'");
  ExpectOneLine(Benchmark("--shard two", "c"), 2, "--shard");
  EXPECT_FALSE(fs::exists(dir_.path() / "b"));
  ExpectOneLine(testing::RunActsee("benchmark --table builtin:synthetic --scenarios " +
                                   dir_.File("scenes") + " --runs 0 --out " + dir_.File("d")),
                2, "--runs: must be an integer >= 1");
  ExpectOneLine(Benchmark("--planners despot,astar", "e"), 1, "unknown planner 'astar'");
  // Usage errors exit 2.
  EXPECT_EQ(testing::RunActsee("benchmark merge " + dir_.File("x")).exit_code, 2);
  EXPECT_EQ(
      testing::RunActsee("benchmark --table builtin:synthetic --out " + dir_.File("y")).exit_code,
      2);
}

}  // namespace
}  // namespace actsee::evaluate
