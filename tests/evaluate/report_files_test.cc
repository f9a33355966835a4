// Tests of evaluate/report_files.h: the JSON holds the report's numbers,
// the CSVs have one row per entry, the PNGs are there, and CSV quoting.
#include "evaluate/report_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

namespace actsee::evaluate {
namespace {

std::map<std::string, std::string> ByName(const std::vector<ReportFile>& files) {
  std::map<std::string, std::string> out;
  for (const auto& f : files) out[f.name] = f.bytes;
  return out;
}

std::size_t Lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

const std::vector<std::string> kNames = {"a", "b", "c"};

TEST(ReportFilesTest, ConfusionFilesCarryTheReport) {
  std::vector<ClassifiedCluster> clusters;
  for (int i = 0; i < 90; ++i) {
    ClassifiedCluster c;
    c.true_type = i % 3;
    c.predicted_type = (i % 5 == 0) ? (i + 1) % 3 : i % 3;
    c.occlusion_level = i % 10;
    c.theta_level = (i / 10) % 10;
    c.visib_fract = 0.99 - 0.1 * (i % 10);
    c.scene_id = i / 4;
    clusters.push_back(c);
  }
  ConfusionOptions options;
  options.bootstrap.replicates = 50;
  const ConfusionReport r = MakeConfusionReport(clusters, kNames, options);
  const auto files = ByName(ConfusionReportFiles(r, {{"dataset", "test.h5"}}));
  for (const char* name :
       {"confusion.json", "confusion_by_occlusion.csv", "confusion_by_visibility.csv",
        "accuracy_by_group.csv", "accuracy_by_type_theta.csv", "accuracy_by_type_occlusion.csv",
        "confusion_by_occlusion.png", "confusion_by_visibility.png", "accuracy_by_occlusion.png",
        "accuracy_by_visibility.png", "accuracy_by_type_theta.png"}) {
    ASSERT_EQ(files.count(name), 1u) << name;
  }
  const auto j = nlohmann::json::parse(files.at("confusion.json"));
  EXPECT_EQ(j["provenance"]["dataset"], "test.h5");
  EXPECT_DOUBLE_EQ(j["overall"]["accuracy"].get<double>(), r.overall.accuracy);
  EXPECT_EQ(j["overall"]["samples"].get<int>(), 90);
  ASSERT_EQ(j["by_occlusion"].size(), 10u);
  for (int level = 0; level < 10; ++level) {
    for (int t = 0; t < 3; ++t) {
      for (int p = 0; p < 3; ++p) {
        EXPECT_EQ(j["by_occlusion"][level]["counts"][t][p].get<std::int64_t>(),
                  r.by_occlusion[level].matrix.Count(t, p));
      }
    }
  }
  EXPECT_EQ(j["accuracy_by_type_theta"][1][2]["samples"].get<std::int64_t>(),
            r.TypeTheta(1, 2).samples);
  EXPECT_EQ(Lines(files.at("confusion_by_occlusion.csv")), 1u + 10 * 9);
  EXPECT_EQ(Lines(files.at("accuracy_by_group.csv")), 1u + 1 + 10 + 10);
  EXPECT_EQ(Lines(files.at("accuracy_by_type_theta.csv")), 1u + 3 * 10);
  // Labels with a comma are quoted in the CSV.
  EXPECT_NE(files.at("accuracy_by_group.csv").find("\"visib_fract [0.0, 0.1)\""),
            std::string::npos);
}

TEST(ReportFilesTest, PositionAndTablesFiles) {
  std::vector<PositionSample> samples(4);
  for (int i = 0; i < 4; ++i) {
    samples[i].occlusion_level = i;
    samples[i].predicted_x_cm = 0.1 * i;
  }
  const auto pos = ByName(PositionReportFiles(MakePositionReport(samples), {}));
  ASSERT_EQ(pos.count("position_error.png"), 1u);
  const auto pj = nlohmann::json::parse(pos.at("position.json"));
  EXPECT_NEAR(pj["by_occlusion"][3]["model"]["mae_cm"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(Lines(pos.at("position.csv")), 1u + 10 + 1);

  planner::ObservationTable table(kNames, 2, 2);
  std::vector<CalibrationSample> test(6);
  for (int i = 0; i < 6; ++i) {
    test[i].true_type = i % 3;
    test[i].theta_level = i % 2;
    test[i].scene_id = i;
    test[i].probabilities = {0.0, 0.0, 0.0};
    test[i].probabilities[i % 3] = 1.0;
  }
  const TableCalibrationReport r = MakeTableCalibrationReport(table, test);
  const auto tab = ByName(TableCalibrationFiles(r, {}, 3));
  const auto tj = nlohmann::json::parse(tab.at("tables.json"));
  EXPECT_NEAR(tj["log_likelihood"]["table"].get<double>(), std::log(1.0 / 3.0), 1e-6);
  EXPECT_EQ(tj["disagreement"].size(), 3u);
  EXPECT_EQ(tj["disagreement_cells"].get<std::size_t>(), 6u);
  EXPECT_EQ(Lines(tab.at("disagreement.csv")), 1u + 6);
  EXPECT_EQ(tab.count("reliability.png"), 1u);
  EXPECT_EQ(tab.count("disagreement.png"), 1u);
}

TEST(ReportFilesTest, CsvQuotingAndNumbers) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"x\""), "\"say \"\"x\"\"\"");
  EXPECT_EQ(CsvNumber(0.1), "0.1");
  EXPECT_EQ(CsvNumber(std::nan("")), "");
  EXPECT_EQ(std::stod(CsvNumber(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace actsee::evaluate
