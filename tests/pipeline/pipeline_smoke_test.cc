// `actsee pipeline --scale smoke` end to end from an empty directory: every
// stage runs, every report exists and parses, a run in another directory
// with another thread count makes the same data, models, table and Table I,
// the evaluate stages' reports are `actsee evaluate`'s bytes, and a second
// run skips every stage; a changed scenario folder re-runs only the
// benchmark stages; a changed confusable key re-runs the tables fit and the
// stages after it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "planner/observation_table.h"
#include "planner/table_reader.h"
#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Runs actsee in `cwd` (empty: the test's own), its output into the file `out`.
int RunActsee(const std::string& args, const std::string& out, const std::string& cwd = "") {
  const std::string command = (cwd.empty() ? std::string() : "cd '" + cwd + "' && ") +
                              std::string(ACTSEE_BINARY) + " " + args + " >" + out + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Every file below `dir` but the runner's provenance.json, by relative path.
std::map<std::string, std::string> FilesBelow(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "provenance.json") continue;
    files[fs::relative(entry.path(), dir).generic_string()] =
        testing::ReadFile(entry.path().string());
  }
  return files;
}

nlohmann::json ParseJson(const fs::path& p) {
  EXPECT_TRUE(fs::exists(p)) << p;
  return nlohmann::json::parse(testing::ReadFile(p.string()));
}

TEST(PipelineSmoke, EndToEndThenUpToDate) {
  testing::TempDir dir;
  // A copy of two scenario files, so that the test can change the folder.
  fs::create_directories(dir.path() / "scenarios");
  for (const char* name : {"two_in_a_row.yaml", "no_target.yaml"}) {
    fs::copy_file(fs::path(ACTSEE_SOURCE_DIR) / "scenarios" / "examples" / name,
                  dir.path() / "scenarios" / name);
  }
  const std::string run = dir.File("run");
  const std::string args =
      "pipeline --scale smoke --threads 2 --out " + run + " --scenarios " + dir.File("scenarios");
  ASSERT_EQ(RunActsee(args, dir.File("log1")), 0) << testing::ReadFile(dir.File("log1"));
  const std::string log1 = testing::ReadFile(dir.File("log1"));
  EXPECT_EQ(Count(log1, "] running: first run"), 10) << log1;
  EXPECT_THAT(log1, HasSubstr("report: "));

  const fs::path r(run);
  const std::string md = testing::ReadFile((r / "report.md").string());
  const std::string html = testing::ReadFile((r / "report.html").string());
  for (const char* file :
       {"benchmark/table/table1.json", "benchmark/perception/table1.json",
        "reports/confusion/confusion.json", "reports/position/position.json",
        "reports/tables/tables.json", "tables/table.png", "models/svm_grid.png"}) {
    EXPECT_THAT(md, HasSubstr(std::string("(") + file + ")")) << file;
    EXPECT_THAT(html, HasSubstr(std::string("href=\"") + file + "\"")) << file;
    EXPECT_TRUE(fs::exists(r / file)) << file;
  }
  for (const char* file : {"reports/confusion/confusion.json", "reports/position/position.json",
                           "reports/tables/tables.json"}) {
    EXPECT_NO_THROW(ParseJson(r / file)) << file;
  }
  const nlohmann::json table1 = ParseJson(r / "benchmark/table/table1.json");
  ASSERT_EQ(table1.at("scenarios").size(), 2u);
  for (const auto& scenario : table1.at("scenarios")) {
    ASSERT_EQ(scenario.at("planners").size(), 3u);
    for (const auto& cell : scenario.at("planners")) {
      EXPECT_GE(cell.at("success_rate").get<double>(), 0.0);
      EXPECT_LE(cell.at("success_rate").get<double>(), 1.0);
    }
  }
  const nlohmann::json perception = ParseJson(r / "benchmark/perception/table1.json");
  EXPECT_EQ(perception.at("mode"), "perception");
  // One schema in both modes; the perception cells add the source's counts.
  EXPECT_EQ(perception.at("scenarios").size(), table1.at("scenarios").size());
  EXPECT_TRUE(perception.at("scenarios")
                  .at(0)
                  .at("planners")
                  .at(0)
                  .contains("runs_with_segmentation_failure"));
  EXPECT_TRUE(
      perception.at("scenarios").at(0).at("planners").at(0).at("source_counts").contains("misses"));
  EXPECT_TRUE(fs::exists(r / "benchmark/perception/pictures/two_in_a_row_despot.png"));
  // The posterior's calibration: each planner's rows in the benchmark's
  // order, then the pooled ("all") ones, each bin with the runs behind it.
  {
    std::istringstream csv(
        testing::ReadFile((r / "benchmark/perception/posterior_reliability.csv").string()));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line.rfind("planner,bin_lower,bin_upper,pairs,runs,", 0), 0u) << line;
    std::vector<std::string> order;
    while (std::getline(csv, line)) {
      const std::string planner = line.substr(0, line.find(','));
      if (order.empty() || order.back() != planner) order.push_back(planner);
    }
    EXPECT_EQ(order, (std::vector<std::string>{"despot", "greedy", "out-only", "all"}));
  }
  // The stage's summary is table1.md, whose last section is the top bins per
  // object by views fused.
  EXPECT_NE(testing::ReadFile((r / "benchmark/perception/summary.md").string())
                .find("## Posterior at P >= 0.9, per object, by views fused"),
            std::string::npos);
  // The table against the loop's first looks: the real SVM's vectors, per
  // planner then pooled, each true type's views pooled; in the summary too.
  {
    const std::string csv =
        testing::ReadFile((r / "benchmark/perception/loop_table_check.csv").string());
    EXPECT_EQ(csv.rfind("planner,scope,true_type,theta,cell,cell_label,row_index,views,runs,", 0),
              0u);
    EXPECT_NE(csv.find("\nall,type,pink_blue,"), std::string::npos) << csv;
    EXPECT_NE(testing::ReadFile((r / "benchmark/perception/summary.md").string())
                  .find("## The table in the loop"),
              std::string::npos);
  }
  for (const char* stage : {"data/train", "models", "tables", "benchmark/perception"}) {
    EXPECT_TRUE(fs::exists(r / stage / "provenance.json")) << stage;
  }

  // The same config in another directory (relative --out, another working
  // directory, one thread): the data, the models and the table are the same
  // bytes, so the stages after them record the same input hashes.
  fs::create_directories(dir.path() / "elsewhere");
  ASSERT_EQ(RunActsee("pipeline --scale smoke --threads 1 --out again --scenarios " +
                          dir.File("scenarios"),
                      dir.File("log_again"), dir.File("elsewhere")),
            0)
      << testing::ReadFile(dir.File("log_again"));
  const fs::path again = dir.path() / "elsewhere" / "again";
  for (const char* stage : {"data/train", "data/calibration", "models", "tables"}) {
    const std::map<std::string, std::string> a = FilesBelow(r / stage),
                                             b = FilesBelow(again / stage);
    EXPECT_FALSE(a.empty()) << stage;
    ASSERT_EQ(a.size(), b.size()) << stage;
    for (const auto& [name, bytes] : a) {
      ASSERT_EQ(b.count(name), 1u) << stage << "/" << name;
      EXPECT_TRUE(bytes == b.at(name)) << stage << "/" << name << " differs between the two runs";
    }
  }
  for (const char* stage : {"tables", "benchmark/table"}) {
    EXPECT_EQ(ParseJson(r / stage / "provenance.json").at("inputs"),
              ParseJson(again / stage / "provenance.json").at("inputs"))
        << stage;
  }
  EXPECT_EQ(testing::ReadFile((r / "benchmark/table/table1.json").string()),
            testing::ReadFile((again / "benchmark/table/table1.json").string()));
  for (const char* name : {"posterior_reliability.csv", "posterior_declarations.csv",
                           "posterior_reliability_by_views.csv", "posterior_top_by_views.csv",
                           "loop_table_check.csv"}) {
    const fs::path file = fs::path("benchmark/perception") / name;
    EXPECT_EQ(testing::ReadFile((r / file).string()), testing::ReadFile((again / file).string()))
        << name << ": threads 2 and 1";
  }

  // The evaluate stages run the drivers `actsee evaluate ...` runs: in the
  // run directory, on the same inputs, the commands write the stages'
  // report files byte for byte (summary.md is the stage's own).
  const std::vector<std::pair<std::string, std::string>> evaluations = {
      {"confusion", ""},
      {"position", ""},
      {"tables", " --table tables/table.ptab --calib data/calibration/calibration.h5"}};
  for (const auto& [report, extra] : evaluations) {
    const std::string out = dir.File("cli_" + report);
    ASSERT_EQ(RunActsee("evaluate " + report + " --data data/test/test.h5 --models models" + extra +
                            " --out " + out,
                        dir.File("cli_" + report + ".log"), run),
              0)
        << testing::ReadFile(dir.File("cli_" + report + ".log"));
    int files = 0;
    for (const auto& entry : fs::directory_iterator(out)) {
      const fs::path stage = r / "reports" / report / entry.path().filename();
      EXPECT_EQ(testing::ReadFile(entry.path().string()), testing::ReadFile(stage.string()))
          << stage;
      ++files;
    }
    EXPECT_GE(files, 4) << report;
  }

  // The run's models and table drive `actsee plan --perception --pictures`.
  const std::string plan = "plan --table " + run + "/tables/table.ptab --scenario " +
                           std::string(ACTSEE_SOURCE_DIR) +
                           "/scenarios/case2.yaml --planner greedy --runs 2 --json --perception " +
                           run + "/models --pictures " + dir.File("pictures");
  ASSERT_EQ(RunActsee(plan, dir.File("plan")), 0) << testing::ReadFile(dir.File("plan"));
  const std::string plan_out = testing::ReadFile(dir.File("plan"));
  const nlohmann::json plan_json = nlohmann::json::parse(
      plan_out.substr(plan_out.find('{'), plan_out.rfind('}') - plan_out.find('{') + 1));
  EXPECT_TRUE(plan_json.at("perception").contains("segmentation_failure_runs"));
  EXPECT_EQ(plan_json.at("runs"), 2);
  EXPECT_TRUE(fs::exists(dir.path() / "pictures" / "run_000.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "pictures" / "run_001.png"));
  EXPECT_EQ(
      RunActsee("plan --table builtin:synthetic --scenario " + std::string(ACTSEE_SOURCE_DIR) +
                    "/scenarios/case2.yaml --pictures " + dir.File("p2"),
                dir.File("plan2")),
      1);
  EXPECT_THAT(testing::ReadFile(dir.File("plan2")), HasSubstr("--pictures: needs --perception"));

  // Each DESPOT row of the perception Table I's runs CSV replays alone with
  // `actsee plan --perception --episode-seed <its seed>` and the smoke
  // scale's budget (configs/pipeline.yaml: 50 trials, 100 scenarios): the
  // row's reward, steps and end.
  std::istringstream rows(
      testing::ReadFile((r / "benchmark" / "perception" / "table1_runs.csv").string()));
  std::string row;
  std::getline(rows, row);
  int replayed = 0;
  while (std::getline(rows, row)) {
    std::vector<std::string> f;
    std::istringstream fields(row);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 10u) << row;
    if (f[1] != "despot") continue;
    const std::string out = dir.File("replay" + std::to_string(replayed++));
    ASSERT_EQ(RunActsee("plan --table " + run + "/tables/table.ptab --scenario " +
                            dir.File("scenarios/" + f[0] + ".yaml") +
                            " --planner despot --trials 50 --scenarios 100 --json --episode-seed " +
                            f[3] + " --perception " + run + "/models",
                        out),
              0)
        << testing::ReadFile(out);
    const std::string text = testing::ReadFile(out);
    const nlohmann::json j =
        nlohmann::json::parse(text.substr(text.find('{'), text.rfind('}') - text.find('{') + 1));
    EXPECT_EQ(j.at("mean_discounted_reward").get<double>(), std::stod(f[4])) << row;
    EXPECT_EQ(j.at("mean_steps").get<double>(), std::stod(f[6])) << row;
    EXPECT_EQ(j.at("ends"), nlohmann::json({{f[9], 1}})) << row;
  }
  EXPECT_EQ(replayed, 4);  // two scenes, two perception runs each

  // A table of other types does not fit the run's models: one line, exit 1,
  // before any episode runs (plan and benchmark alike).
  std::string catalog = testing::ReadFile(std::string(ACTSEE_SOURCE_DIR) + "/configs/catalog.yaml");
  catalog.replace(catalog.find("name: green_block"), 17, "name: lime_block");
  const std::string other_catalog = dir.Write("catalog.yaml", catalog);
  ASSERT_EQ(
      RunActsee("tables synthetic --catalog " + other_catalog + " --out " + dir.File("other.ptab"),
                dir.File("synthetic")),
      0)
      << testing::ReadFile(dir.File("synthetic"));
  EXPECT_EQ(RunActsee("benchmark --table " + dir.File("other.ptab") + " --scenarios " +
                          dir.File("scenarios") + " --runs 1 --random-scenes 0 --perception " +
                          run + "/models --out " + dir.File("b"),
                      dir.File("bad_benchmark")),
            1);
  EXPECT_THAT(testing::ReadFile(dir.File("bad_benchmark")),
              HasSubstr("reads type green_block, which the table"));
  EXPECT_EQ(Count(testing::ReadFile(dir.File("bad_benchmark")), "\n"), 1);
  EXPECT_EQ(RunActsee("plan --table " + dir.File("other.ptab") + " --scenario " +
                          std::string(ACTSEE_SOURCE_DIR) +
                          "/scenarios/case4.yaml --runs 1 --perception " + run + "/models",
                      dir.File("bad_plan")),
            1);
  EXPECT_THAT(testing::ReadFile(dir.File("bad_plan")), HasSubstr("which the table"));

  // Unchanged: nothing runs.
  ASSERT_EQ(RunActsee(args, dir.File("log2")), 0);
  const std::string log2 = testing::ReadFile(dir.File("log2"));
  EXPECT_EQ(Count(log2, "up to date, skipped"), 10) << log2;
  EXPECT_EQ(Count(log2, "] running:"), 0) << log2;

  // One more scenario: only the two benchmark stages are stale.
  fs::copy_file(fs::path(ACTSEE_SOURCE_DIR) / "scenarios" / "examples" / "two_occluders.yaml",
                dir.path() / "scenarios" / "two_occluders.yaml");
  ASSERT_EQ(RunActsee(args, dir.File("log3")), 0);
  const std::string log3 = testing::ReadFile(dir.File("log3"));
  EXPECT_EQ(Count(log3, "] running: input 'scenarios' changed"), 2) << log3;
  EXPECT_EQ(Count(log3, "up to date, skipped"), 8) << log3;
  EXPECT_EQ(ParseJson(r / "benchmark/table/table1.json").at("scenarios").size(), 3u);
  EXPECT_EQ(ParseJson(r / "benchmark/perception/table1.json").at("scenarios").size(), 3u);

  // The fitted table's eps table is in the stage's summary and the report:
  // per grouped type eps at each theta, pooled, and the capped count.
  const std::string summary = testing::ReadFile((r / "tables/summary.md").string());
  EXPECT_THAT(summary, HasSubstr("confusable pose eps(t, theta)")) << summary;
  EXPECT_THAT(summary, HasSubstr("pooled\n")) << summary;
  EXPECT_THAT(summary, HasSubstr("\npink_blue ")) << summary;
  EXPECT_THAT(summary, HasSubstr(" of (type, theta) capped at eps = 0.5\n")) << summary;
  EXPECT_THAT(testing::ReadFile((r / "report.md").string()),
              HasSubstr("confusable pose eps(t, theta)"));
  EXPECT_EQ(ParseJson(r / "tables/provenance.json").at("settings").at("confusable"), "fit");

  // A tuned confusable key reruns the tables fit and the stages that read
  // its table, and is recorded in both provenances; `confusable: off` too,
  // and its table has every eps 0. (One table-sampled run, no perception
  // stage, to keep the test short.)
  std::string config = testing::ReadFile(std::string(ACTSEE_SOURCE_DIR) + "/configs/pipeline.yaml");
  const std::string runs = "    runs: 5\n    perception_runs: 2\n";
  const std::string tau = "    confusable_tau: 0.35\n";
  config.replace(config.find(runs), runs.size(), "    runs: 1\n    perception_runs: 0\n" + tau);
  const std::string tuned = dir.Write("tuned.yaml", config);
  ASSERT_EQ(RunActsee(args + " --config " + tuned, dir.File("log4")), 0)
      << testing::ReadFile(dir.File("log4"));
  const std::string log4 = testing::ReadFile(dir.File("log4"));
  EXPECT_THAT(log4,
              HasSubstr("[tables-fit] running: setting 'confusable_tau' changed: 0.3 -> 0.35"))
      << log4;
  EXPECT_THAT(log4, HasSubstr("[evaluate-tables] running: input 'table' changed")) << log4;
  EXPECT_THAT(log4, HasSubstr("[benchmark-table] running:")) << log4;
  EXPECT_EQ(Count(log4, "] running:"), 3) << log4;
  EXPECT_EQ(Count(log4, "up to date, skipped"), 6) << log4;
  EXPECT_EQ(ParseJson(r / "tables/provenance.json").at("settings").at("confusable_tau"), "0.35");
  const planner::ObservationTable tuned_table =
      planner::ReadObservationTable((r / "tables/table.ptab").string());
  EXPECT_EQ(tuned_table.provenance().at("fit.confusable_tau"), "0.35");

  config.replace(config.find(tau), tau.size(), "    confusable: off\n");
  const std::string off = dir.Write("off.yaml", config);
  ASSERT_EQ(RunActsee(args + " --config " + off, dir.File("log5")), 0)
      << testing::ReadFile(dir.File("log5"));
  const std::string log5 = testing::ReadFile(dir.File("log5"));
  EXPECT_THAT(log5, HasSubstr("[tables-fit] running: setting 'confusable' changed: fit -> off"))
      << log5;
  EXPECT_EQ(Count(log5, "] running:"), 3) << log5;
  const nlohmann::json settings = ParseJson(r / "tables/provenance.json").at("settings");
  EXPECT_EQ(settings.at("confusable"), "off");
  EXPECT_FALSE(settings.contains("confusable_tau"));
  const planner::ObservationTable off_table =
      planner::ReadObservationTable((r / "tables/table.ptab").string());
  EXPECT_EQ(off_table.provenance().at("fit.confusable_method"), "off");
  EXPECT_FALSE(off_table.has_confusion());
  // The groups are still written: pink_blue and yellow_blue share a shape.
  EXPECT_NE(off_table.ConfusionGroup(0), 0);
  EXPECT_THAT(testing::ReadFile((r / "tables/summary.md").string()),
              HasSubstr("fitted with --confusable off (every eps 0)"));
}

TEST(PipelineSmoke, BadScaleIsOneLineExitOne) {
  testing::TempDir dir;
  EXPECT_EQ(RunActsee("pipeline --scale huge --out " + dir.File("run"), dir.File("log")), 1);
  EXPECT_THAT(testing::ReadFile(dir.File("log")), HasSubstr("--scale: unknown scale 'huge'"));
}

}  // namespace
}  // namespace actsee
