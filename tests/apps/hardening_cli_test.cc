// Attacks on the command line, each as a user would make it:
// seeds that wrap, usage errors that must exit 2, outputs that would
// destroy an input, a training file given as its own test set, previews
// that cannot be written, duplicate YAML keys. Each ends in one line on
// stderr naming the option or file, the right exit code, and no output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "datagen/dataset.h"
#include "tests/models/synthetic.h"
#include "tests/support/bad_world_json.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunActsee;
using testing::SplitResult;

const std::string kSource = ACTSEE_SOURCE_DIR;
const std::string kCase1 = kSource + "/scenarios/case1.yaml";

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Exit `code` with exactly one line on stderr holding `what`.
void ExpectRefused(const SplitResult& r, int code, const std::string& what) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_THAT(r.err, HasSubstr(what));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
}

class HardeningCli : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = dir_.File("data.h5");
    datagen::WriteDataset(data_, testing::DatasetOf(testing::Synthetic(60, 1)));
    models_ = dir_.File("models");
    fs::create_directories(models_);
    dir_.Write("models/manifest.json", "{}");
    table_ = dir_.Write("t.ptab", "not really a table: never read, the output check comes first");
  }
  std::string Bytes(const std::string& p) const { return testing::ReadFile(p); }
  testing::TempDir dir_;
  std::string data_, models_, table_;
};

TEST_F(HardeningCli, SeedsThatWouldWrapAreUsageErrorsEverywhere) {
  const std::string expected = "--seed: expected an integer in 0..18446744073709551615";
  const std::string commands[] = {
      "scene random",
      "datagen --config " + kSource + "/configs/datagen.yaml --scenes 1 --out " + dir_.File("o.h5"),
      "render " + kCase1 + " --out " + dir_.File("pics"),
      "train svm --data " + data_ + " --out " + dir_.File("m2"),
      "tables fit --data " + data_ + " --models " + models_ + " --out " + dir_.File("f.ptab"),
      "evaluate confusion --data " + data_ + " --models " + models_ + " --out " + dir_.File("r"),
      "plan --table builtin:synthetic --scenario " + kCase1,
      "benchmark --table builtin:synthetic --scenarios " + kSource + "/scenarios --out " +
          dir_.File("b"),
  };
  for (const std::string& command : commands) {
    for (const char* seed :
         {"-1", "18446744073709551616", "99999999999999999999999", "0x10", "1e3", "+5"}) {
      ExpectRefused(RunActsee(command + " --seed " + seed), 2, expected);
    }
  }
  EXPECT_FALSE(fs::exists(dir_.File("o.h5")));
}

TEST_F(HardeningCli, DifferentSeedsGiveDifferentScenesAndTheLargestIsKept) {
  const SplitResult max = RunActsee("scene random --seed 18446744073709551615");
  EXPECT_EQ(max.exit_code, 0) << max.err;
  EXPECT_THAT(max.out, HasSubstr("seed 18446744073709551615"));
  // A leading zero is decimal, not octal: 010 is 10.
  EXPECT_EQ(RunActsee("scene random --seed 010").out, RunActsee("scene random --seed 10").out);
  EXPECT_NE(RunActsee("scene random --seed 8").out, RunActsee("scene random --seed 10").out);
}

TEST_F(HardeningCli, OutOfRangeOptionsAreUsageErrorsWithShortMessages) {
  const std::string datagen =
      "datagen --config " + kSource + "/configs/datagen.yaml --out " + dir_.File("o.h5");
  ExpectRefused(RunActsee(datagen + " --scenes 0"), 2, "--scenes");
  ExpectRefused(RunActsee(datagen + " --scenes 1000000000"), 2, "--scenes");
  ExpectRefused(RunActsee("datagen --out " + dir_.File("o.h5") + " --scenes 3"), 2,
                "--config is required");
  ExpectRefused(RunActsee(datagen + " --scenes 3 --shard 3/2"), 2, "--shard");
  EXPECT_FALSE(fs::exists(dir_.File("o.h5")));
  const std::string plan = "plan --table builtin:synthetic --scenario " + kCase1;
  for (const char* bad :
       {"--runs 0", "--trials 0", "--time-ms 0", "--depth 0", "--step-cap 0", "--scenarios 0",
        "--max-nodes 0", "--rollout -1", "--expand -1", "--runs x"}) {
    const SplitResult r = RunActsee(plan + " " + bad);
    ExpectRefused(
        r, 2, std::string(bad).substr(0, std::string(bad).find(' ')) + ": must be an integer >= ");
  }
  const std::string benchmark = "benchmark --table builtin:synthetic --scenarios " + kSource +
                                "/scenarios --out " + dir_.File("b");
  for (const char* bad : {"--runs 0", "--trials 0", "--time-ms 0", "--max-nodes 0", "--runs -3"}) {
    const SplitResult r = RunActsee(benchmark + " " + bad);
    ExpectRefused(
        r, 2, std::string(bad).substr(0, std::string(bad).find(' ')) + ": must be an integer >= 1");
  }
  // Above the bounds too, in both commands: usage errors naming the option.
  for (const std::string& command : {plan, benchmark}) {
    ExpectRefused(RunActsee(command + " --max-nodes 20000001"), 2,
                  "--max-nodes: must be an integer <= 20000000, got '20000001'");
    ExpectRefused(RunActsee(command + " --trials 100000001"), 2,
                  "--trials: must be an integer <= 100000000");
    ExpectRefused(RunActsee(command + " --time-ms 100000001"), 2,
                  "--time-ms: must be an integer <= 100000000");
  }
  for (const char* bad : {"--target-prior 0", "--target-prior 1", "--target-prior 0.5x"}) {
    ExpectRefused(RunActsee(benchmark + " " + bad), 2,
                  "--target-prior: must be a number strictly between 0 and 1");
    ExpectRefused(RunActsee(plan + " " + bad), 2,
                  "--target-prior: must be a number strictly between 0 and 1");
  }
  for (const char* bad : {"--discount 0", "--discount 1", "--discount 1.5", "--discount nan",
                          "--discount 0.9x", "--discount high"}) {
    ExpectRefused(RunActsee(benchmark + " " + bad), 2,
                  "--discount: must be a number strictly between 0 and 1");
    ExpectRefused(RunActsee(plan + " " + bad), 2,
                  "--discount: must be a number strictly between 0 and 1");
  }
  EXPECT_FALSE(fs::exists(dir_.File("b")));
  for (const char* command : {"train svm", "train position"}) {
    const SplitResult r = RunActsee(std::string(command) + " --data " + data_ + " --out " +
                                    dir_.File("m3") + " --threads 0");
    ExpectRefused(r, 2, "--threads");
    EXPECT_LT(r.err.size(), 200u) << r.err;  // no 309-digit bound
  }
  ExpectRefused(RunActsee("pipeline --out " + dir_.File("run") + " --threads 0"), 2, "--threads");
  ExpectRefused(RunActsee("plan --table " + dir_.path().string() + " --scenario " + kCase1), 2,
                "is a directory, expected a file");
}

// The loop's table check (loop_table_check.csv) by the options' own rule:
// a bad value is one line naming the flag and the value, exit 1, before
// anything is read or written; a good one without --perception, whose runs
// alone are checked, is refused too.
TEST_F(HardeningCli, TheLoopCheckFlagsAreCheckedAndNeedPerception) {
  const std::string benchmark = "benchmark --table builtin:synthetic --scenarios " + kSource +
                                "/scenarios --runs 1 --out " + dir_.File("b") + " --perception " +
                                dir_.File("no-models");
  for (const auto& [bad, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--loop-check-min-views 0", "--loop-check-min-views: expected >= 1, got 0"},
           {"--loop-check-min-views -3", "--loop-check-min-views: expected >= 1, got -3"},
           {"--loop-check-far-threshold 0",
            "--loop-check-far-threshold: expected in (0, 1), got 0"},
           {"--loop-check-far-threshold 1",
            "--loop-check-far-threshold: expected in (0, 1), got 1"},
           {"--loop-check-far-threshold nan",
            "--loop-check-far-threshold: expected in (0, 1), got nan"}}) {
    ExpectRefused(RunActsee(benchmark + " " + bad), 1, "actsee: " + expected + "\n");
  }
  ExpectRefused(RunActsee(benchmark + " --loop-check-min-views x"), 2, "--loop-check-min-views");
  const std::string table_only = "benchmark --table builtin:synthetic --scenarios " + kSource +
                                 "/scenarios --runs 1 --out " + dir_.File("b");
  for (const char* flag : {"--loop-check-min-views 3", "--loop-check-far-threshold 0.5"}) {
    const std::string name = std::string(flag).substr(0, std::string(flag).find(' '));
    ExpectRefused(RunActsee(table_only + " " + flag), 1, name + ": needs --perception models/");
  }
  EXPECT_FALSE(fs::exists(dir_.File("b")));
}

// One parser (core/shard.h) behind both commands' --shard: the same text
// refused with the same line, as a usage error, and nothing written.
TEST_F(HardeningCli, BadShardsAreTheSameUsageErrorInDatagenAndBenchmark) {
  const std::string datagen = "datagen --config " + kSource + "/configs/datagen.yaml --scenes 4" +
                              " --out " + dir_.File("o.h5");
  const std::string benchmark = "benchmark --table builtin:synthetic --scenarios " + kSource +
                                "/scenarios --runs 1 --out " + dir_.File("b");
  for (const char* bad : {"0/0", "3/2", "-1/2", "a/b", "1/2x"}) {  // the rest: tests/core
    const std::string flag = std::string(" --shard=") + bad;
    const SplitResult d = RunActsee(datagen + flag), b = RunActsee(benchmark + flag);
    const std::string expected =
        "--shard: expected I/N with 0 <= I < N (0-based, e.g. 0/4), got '" + std::string(bad) + "'";
    ExpectRefused(d, 2, expected);
    ExpectRefused(b, 2, expected);
    EXPECT_EQ(d.err, b.err);
  }
  EXPECT_FALSE(fs::exists(dir_.File("o.h5")));
  EXPECT_FALSE(fs::exists(dir_.File("b")));
}

TEST_F(HardeningCli, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  const std::string data_bytes = Bytes(data_), table_bytes = Bytes(table_);
  ExpectRefused(
      RunActsee("tables fit --data " + data_ + " --models " + models_ + " --out " + data_), 1,
      "--out is the same file as the input --data");
  ExpectRefused(RunActsee("evaluate confusion --data " + data_ + " --models " + models_ +
                          " --out " + models_),
                1, "--out is the same file as the input --models");
  ExpectRefused(RunActsee("evaluate position --data " + data_ + " --models " + models_ + " --out " +
                          models_ + "/report"),
                1, "--out lies inside the input --models");
  ExpectRefused(
      RunActsee("plan --table " + table_ + " --scenario " + kCase1 + " --trace " + table_), 1,
      "--trace is the same file as the input --table");
  ExpectRefused(RunActsee("train svm --data " + data_ + " --out " + dir_.path().string()), 1,
                "--out contains the input --data");
  ExpectRefused(RunActsee("datagen merge --out " + data_ + " " + data_), 1,
                "--out is the same file as the input");
  fs::create_symlink(data_, dir_.File("link.h5"));
  ExpectRefused(RunActsee("tables fit --data " + dir_.File("link.h5") + " --models " + models_ +
                          " --out " + data_),
                1, "--out is the same file as the input --data");
  ExpectRefused(RunActsee("scene draw " + kCase1 + " --out " + kCase1), 1,
                "--out is the same file as the input");
  EXPECT_EQ(Bytes(data_), data_bytes);
  EXPECT_EQ(Bytes(table_), table_bytes);
  EXPECT_TRUE(fs::exists(models_ + "/manifest.json"));
}

// A dataset whose shelf_json lacks a key, holds one of the wrong kind or
// out of range: every command that reads a dataset refuses it in one line
// naming the file, /@shelf_json and the key (the dataset reader reads the
// shelf with datagen::ShelfFromJson), and writes nothing.
TEST_F(HardeningCli, ADatasetWithABadShelfIsRefusedByEveryReaderNamingTheKey) {
  const std::pair<std::function<void(nlohmann::json&)>, std::string> cases[] = {
      {[](nlohmann::json& j) { j.erase("cells_y"); }, "missing 'cells_y'"},
      {[](nlohmann::json& j) { j["width_cm"] = "34"; }, "width_cm: expected a number"},
      {[](nlohmann::json& j) { j["theta_levels"] = 361; },
       "theta_levels: must be in 1..360, got 361"},
  };
  const std::string bad = dir_.File("bad_shelf.h5"), out = dir_.File("out");
  for (const auto& [edit, message] : cases) {
    datagen::Dataset d = testing::DatasetOf(testing::Synthetic(60, 1));
    d.shelf_json = testing::ShelfJsonWith(edit);
    datagen::WriteDataset(bad, d);
    const std::string expected = bad + ": /@shelf_json: " + message;
    for (const std::string& command :
         {"train svm --data " + bad + " --out " + out,
          "tables fit --data " + bad + " --models " + models_ + " --out " + out,
          "evaluate confusion --data " + bad + " --models " + models_ + " --out " + out,
          "datagen merge --out " + out + " " + bad, "datagen coverage " + bad}) {
      const SplitResult r = RunActsee(command);
      ExpectRefused(r, 1, expected);
      EXPECT_EQ(r.err, "actsee: " + expected + "\n") << command;
      EXPECT_FALSE(fs::exists(out)) << command;
    }
  }
}

TEST_F(HardeningCli, TrainingDataGivenAsItsOwnTestSetIsRefused) {
  const std::string copy = dir_.File("copy.h5");
  fs::copy_file(data_, copy);
  for (const std::string& test : {data_, copy}) {
    ExpectRefused(
        RunActsee("train svm --data " + data_ + " --test " + test + " --out " + dir_.File("m4")), 1,
        "--test holds the training data");
    ExpectRefused(RunActsee("train position --data " + data_ + " --test " + test + " --out " +
                            dir_.File("m4")),
                  1, "--test holds the training data");
  }
  EXPECT_FALSE(fs::exists(dir_.File("m4")));
}

TEST_F(HardeningCli, PreviewsThatCannotBeWrittenFailBeforeTheDataset) {
  const std::string in_the_way = dir_.Write("a_file", "x");
  const std::string out = dir_.File("o.h5");
  const SplitResult r =
      RunActsee("datagen --config " + kSource + "/configs/datagen.yaml --scenes 1 --out " + out +
                " --previews " + in_the_way + "/pics");
  ExpectRefused(r, 1, "--previews: cannot create the directory");
  EXPECT_FALSE(fs::exists(out));  // refused before the dataset was generated
}

TEST_F(HardeningCli, DuplicateYamlKeysAndQuotedBooleansAreRefused) {
  const std::string scene = testing::ReadFile(kCase1);
  const std::string dup =
      dir_.Write("dup.yaml", scene + "target: yellow_blue\n");  // a second target
  const SplitResult r = RunActsee("scene check " + dup);
  ExpectRefused(r, 1, "duplicate key");
  const std::string pipeline = testing::ReadFile(kSource + "/configs/pipeline.yaml");
  const std::size_t at = pipeline.find("svm_fine_grid: ");
  ASSERT_NE(at, std::string::npos);
  std::string quoted = pipeline;
  const std::size_t end = quoted.find('\n', at);
  quoted.replace(at, end - at, "svm_fine_grid: 'yes'");
  const std::string config = dir_.Write("pipeline.yaml", quoted);
  ExpectRefused(
      RunActsee("pipeline --out " + dir_.File("run") + " --config " + config + " --scale smoke"), 1,
      "svm_fine_grid: expected true or false (a YAML boolean, unquoted), got the string 'yes'");
}

}  // namespace
}  // namespace actsee
