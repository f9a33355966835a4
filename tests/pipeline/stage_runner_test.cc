// The stage runner with fake stages: skipped when nothing changed, re-run
// when an input, a setting or an output changes (saying why), and resumed
// after an interrupted stage without trusting its half-written output.
#include "pipeline/stage_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "pipeline/content_hash.h"
#include "pipeline/report.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

class StageRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("actsee_stage_runner_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
    Write(dir_ / "in" / "source.txt", "3 4 5\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // "sum": reads the source, writes its sum times the factor setting.
  Stage Sum(int factor) {
    Stage s;
    s.name = "sum";
    s.output = "out/sum";
    s.inputs = {{"source", (dir_ / "in" / "source.txt").string()}};
    s.settings = {{"factor", std::to_string(factor)}};
    s.run = [this, factor](const StageContext& c) {
      ++sum_runs_;
      std::istringstream in(Read(dir_ / "in" / "source.txt"));
      int total = 0, x = 0;
      while (in >> x) total += x;
      Write(fs::path(c.out_dir) / "sum.txt", std::to_string(total * factor));
    };
    return s;
  }
  // "double": reads sum's output directory, doubles it; can be made to fail
  // half-way (an interrupted run).
  Stage Double() {
    Stage s;
    s.name = "double";
    s.output = "out/double";
    s.inputs = {{"sum", (dir_ / "out" / "sum").string()}};
    s.run = [this](const StageContext& c) {
      ++double_runs_;
      const int v = std::stoi(Read(dir_ / "out" / "sum" / "sum.txt"));
      Write(fs::path(c.out_dir) / "double.txt", std::to_string(v));  // half-written
      if (interrupt_) throw std::runtime_error("interrupted");
      Write(fs::path(c.out_dir) / "double.txt", std::to_string(2 * v));
    };
    return s;
  }

  StageRunner Runner(std::ostream* log = nullptr) {
    RunnerOptions o;
    o.run_dir = dir_.string();
    o.log = log;
    return StageRunner(o);
  }

  fs::path dir_;
  int sum_runs_ = 0;
  int double_runs_ = 0;
  bool interrupt_ = false;
};

TEST_F(StageRunnerTest, FirstRunRunsEveryStageAndWritesProvenance) {
  StageRunner runner = Runner();
  const StageReport a = runner.Run(Sum(1));
  const StageReport b = runner.Run(Double());
  EXPECT_TRUE(a.ran);
  EXPECT_EQ(a.reason, "first run");
  EXPECT_TRUE(b.ran);
  EXPECT_EQ(Read(dir_ / "out" / "double" / "double.txt"), "24");
  const Provenance p = ParseProvenance(Read(dir_ / "out" / "sum" / kProvenanceFile), "p");
  EXPECT_EQ(p.stage, "sum");
  EXPECT_EQ(p.settings.at("factor"), "1");
  EXPECT_EQ(p.inputs.at("source"), HashPath((dir_ / "in" / "source.txt").string()));
  EXPECT_EQ(p.outputs.at("sum.txt"), HashBytes("12"));
}

TEST_F(StageRunnerTest, UnchangedStagesAreSkipped) {
  Runner().Run(Sum(1));
  Runner().Run(Double());
  std::ostringstream log;
  StageRunner again = Runner(&log);
  EXPECT_FALSE(again.Run(Sum(1)).ran);
  EXPECT_FALSE(again.Run(Double()).ran);
  EXPECT_EQ(sum_runs_, 1);
  EXPECT_EQ(double_runs_, 1);
  EXPECT_NE(log.str().find("[sum] up to date"), std::string::npos) << log.str();
}

TEST_F(StageRunnerTest, ChangedInputReRunsTheStageAndItsDependants) {
  Runner().Run(Sum(1));
  Runner().Run(Double());
  Write(dir_ / "in" / "source.txt", "3 4 6\n");
  StageRunner again = Runner();
  const StageReport a = again.Run(Sum(1));
  EXPECT_TRUE(a.ran);
  EXPECT_EQ(a.reason, "input 'source' changed");
  const StageReport b = again.Run(Double());
  EXPECT_TRUE(b.ran);
  EXPECT_EQ(b.reason, "input 'sum' changed");
  EXPECT_EQ(Read(dir_ / "out" / "double" / "double.txt"), "26");
}

TEST_F(StageRunnerTest, SameBytesRewrittenIsNotAChange) {
  Runner().Run(Sum(1));
  Write(dir_ / "in" / "source.txt", "3 4 5\n");  // new time stamp, same content
  EXPECT_FALSE(Runner().Run(Sum(1)).ran);
}

TEST_F(StageRunnerTest, ChangedSettingSaysWhichAndHow) {
  Runner().Run(Sum(1));
  StageRunner again = Runner();
  EXPECT_EQ(again.StaleReasonOf(Sum(3)), "setting 'factor' changed: 1 -> 3");
  EXPECT_TRUE(again.Run(Sum(3)).ran);
  EXPECT_EQ(Read(dir_ / "out" / "sum" / "sum.txt"), "36");
  // The setting's stage changed its output; the next stage sees that.
  EXPECT_EQ(Runner().StaleReasonOf(Double()), "first run");
}

TEST_F(StageRunnerTest, OlderToolVersionIsStale) {
  Runner().Run(Sum(1));
  const fs::path file = dir_ / "out" / "sum" / kProvenanceFile;
  Provenance p = ParseProvenance(Read(file), file.string());
  p.tool_version = "0.0.1";
  Write(file, ProvenanceToJson(p));
  EXPECT_NE(Runner().StaleReasonOf(Sum(1)).find("made by actsee 0.0.1"), std::string::npos);
}

TEST_F(StageRunnerTest, TamperedOrMissingOutputIsStale) {
  Runner().Run(Sum(1));
  Write(dir_ / "out" / "sum" / "sum.txt", "13");
  EXPECT_EQ(Runner().StaleReasonOf(Sum(1)),
            "output file 'sum.txt' changed since the stage wrote it");
  fs::remove(dir_ / "out" / "sum" / "sum.txt");
  EXPECT_EQ(Runner().StaleReasonOf(Sum(1)), "output file 'sum.txt' is missing");
  fs::remove(dir_ / "out" / "sum" / kProvenanceFile);
  EXPECT_NE(Runner().StaleReasonOf(Sum(1)).find("no provenance record"), std::string::npos);
  Write(dir_ / "out" / "sum" / kProvenanceFile, "{ not json");
  EXPECT_NE(Runner().StaleReasonOf(Sum(1)).find("unreadable provenance record"), std::string::npos);
}

TEST_F(StageRunnerTest, InterruptedStageLeavesNoOutputAndResumes) {
  StageRunner first = Runner();
  first.Run(Sum(1));
  interrupt_ = true;
  EXPECT_THROW(first.Run(Double()), std::runtime_error);
  // Nothing that looks finished, and no temporary directory left behind.
  EXPECT_FALSE(fs::exists(dir_ / "out" / "double"));
  for (const auto& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  }
  interrupt_ = false;
  StageRunner second = Runner();
  EXPECT_FALSE(second.Run(Sum(1)).ran);  // the complete stage is not redone
  const StageReport d = second.Run(Double());
  EXPECT_TRUE(d.ran);
  EXPECT_EQ(Read(dir_ / "out" / "double" / "double.txt"), "24");
  EXPECT_EQ(sum_runs_, 1);
}

TEST_F(StageRunnerTest, KilledRunLeftoversAreNotTrustedAndAreCleanedUp) {
  // A process killed mid-stage leaves "<output>.partial-<pid>" with no
  // provenance; the final name never existed.
  Write(dir_ / "out" / "sum.partial-99999" / "sum.txt", "garbage");
  StageRunner runner = Runner();
  const StageReport r = runner.Run(Sum(1));
  EXPECT_TRUE(r.ran);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sum.partial-99999"));
  EXPECT_EQ(Read(dir_ / "out" / "sum" / "sum.txt"), "12");
}

TEST_F(StageRunnerTest, ForceRunsEvenWhenUpToDate) {
  Runner().Run(Sum(1));
  RunnerOptions o;
  o.run_dir = dir_.string();
  o.force = true;
  StageRunner forced(o);
  EXPECT_TRUE(forced.Run(Sum(1)).ran);
  EXPECT_EQ(sum_runs_, 2);
}

TEST_F(StageRunnerTest, MissingInputNamesStageAndLabel) {
  Stage s = Sum(1);
  s.inputs["extra"] = (dir_ / "nope.txt").string();
  try {
    Runner().Run(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stage sum: input 'extra'"), std::string::npos)
        << e.what();
  }
}

TEST_F(StageRunnerTest, ReportLinksEveryOutputFile) {
  StageRunner runner = Runner();
  runner.Run(Sum(1));
  Write(dir_ / "extra" / "unused.txt", "x");
  Stage pic;
  pic.name = "picture";
  pic.output = "out/picture";
  pic.run = [](const StageContext& c) {
    Write(fs::path(c.out_dir) / "plot.png", "not really a png");
    Write(fs::path(c.out_dir) / "summary.md", "| a | b |\n|---|---|\n| 1 | 2 |\n");
  };
  runner.Run(pic);
  ReportInfo info;
  info.title = "test run";
  WriteReports(dir_.string(), info, runner.reports());
  const std::string md = Read(dir_ / "report.md");
  EXPECT_NE(md.find("[out/sum/sum.txt](out/sum/sum.txt)"), std::string::npos) << md;
  EXPECT_NE(md.find("![out/picture/plot.png](out/picture/plot.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 2 |"), std::string::npos);
  EXPECT_EQ(md.find("unused.txt"), std::string::npos);
  const std::string html = Read(dir_ / "report.html");
  EXPECT_NE(html.find("<img src=\"out/picture/plot.png\""), std::string::npos);
  EXPECT_NE(html.find("<a href=\"out/sum/provenance.json\">"), std::string::npos);
}

TEST(HashPathTest, DirectoryHashIgnoresProvenanceAndSeesRenames) {
  const fs::path d = fs::temp_directory_path() / "actsee_hash_path_test";
  fs::remove_all(d);
  Write(d / "a.txt", "1");
  const std::string h1 = HashPath(d.string());
  Write(d / kProvenanceFile, "{}");
  EXPECT_EQ(HashPath(d.string()), h1);
  fs::rename(d / "a.txt", d / "b.txt");
  EXPECT_NE(HashPath(d.string()), h1);
  EXPECT_THROW(HashPath((d / "missing").string()), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace actsee::pipeline
