// Integration tests of `actsee evaluate confusion|position|tables` on a
// small synthetic dataset and models trained on its twins: the reports are
// written whole, agree with the library, every kind of bad input gets
// one line, exit 1 and no report directory, and so does a set that is not
// held out (a model's own training set, a table's calibration set as the
// tables test set, the SVM's training set as --calib) unless
// --allow-training-data, which the report records.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "tables/table_file.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

namespace fs = std::filesystem;

using Result = ::actsee::testing::CommandResult;
Result RunActsee(const std::string& args) { return ::actsee::testing::RunActseeMerged(args); }

const std::vector<std::string> kNames = {"pink_blue",     "yellow_blue", "orange_block",
                                         "pink_cylinder", "green_block", "purple_cup"};

using ::actsee::testing::DatasetOf;

class EvaluateCommandsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new actsee::testing::TempDir();
    // The SVM and the regressor each trained on a file of its own, which
    // their manifest sections record as `actsee train` does: the SVM's by
    // the name given (relative: the content hash identifies it), the
    // regressor's by an absolute path.
    const datagen::ClusterTable train = actsee::testing::Synthetic(300, 1, 0.6);
    datagen::WriteDataset(SvmTrain(), DatasetOf(train));
    models::ModelProvenance p;
    p.feature_spec = train.spec;
    p.type_names = kNames;
    p.training_data = {"svm_train.h5", train.rows(), datagen::ReadDataset(SvmTrain()).content_hash};
    models::ColourSvmOptions options;
    models::ColourSvm::Fit(train.histogram, train.spec.histogram_size(), train.type, 6, options)
        .Save(Models(), p);
    const datagen::ClusterTable position_train = actsee::testing::Synthetic(300, 5, 0.6);
    datagen::WriteDataset(PositionTrain(), DatasetOf(position_train));
    p.training_data = {PositionTrain(), position_train.rows(),
                       datagen::ReadDataset(PositionTrain()).content_hash};
    models::PositionRegressor::Fit(position_train, {}, {}).Save(Models(), p);
    datagen::ClusterTable test = actsee::testing::Synthetic(240, 2, 0.6);
    test.merged[5] = 1;  // one merge, to be left out
    datagen::WriteDataset(Data(), DatasetOf(test));
    tables::WriteTableFile(Table(), planner::ObservationTable(kNames, 10, 10));
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string Models() { return dir_->File("models"); }
  static std::string Data() { return dir_->File("test.h5"); }
  static std::string SvmTrain() { return dir_->File("svm_train.h5"); }
  static std::string PositionTrain() { return dir_->File("position_train.h5"); }
  static std::string Table() { return dir_->File("uniform.ptab"); }
  static std::string Common() { return " --data " + Data() + " --models " + Models(); }

  static actsee::testing::TempDir* dir_;
};

actsee::testing::TempDir* EvaluateCommandsTest::dir_ = nullptr;

TEST_F(EvaluateCommandsTest, ConfusionWritesTheWholeReport) {
  const std::string out = dir_->File("confusion");
  const Result r = RunActsee("evaluate confusion --bootstrap 100" + Common() + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("239 clusters (1 merged left out)"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(actsee::testing::ReadFile(out + "/confusion.json"));
  EXPECT_EQ(j["overall"]["samples"].get<int>(), 239);
  EXPECT_EQ(j["type_names"].get<std::vector<std::string>>(), kNames);
  int by_level = 0;
  for (const auto& g : j["by_occlusion"]) by_level += g["samples"].get<int>();
  EXPECT_EQ(by_level, 239);
  // The SVM was trained on the same distribution: well above chance.
  EXPECT_GT(j["overall"]["accuracy"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(out + "/confusion_by_occlusion.png"));
  // Same seed: same bytes; threads do not matter.
  const std::string again = dir_->File("confusion_again");
  ASSERT_EQ(
      RunActsee("evaluate confusion --bootstrap 100 --threads 1" + Common() + " --out " + again)
          .exit_code,
      0);
  EXPECT_EQ(actsee::testing::ReadFile(out + "/confusion.json"),
            actsee::testing::ReadFile(again + "/confusion.json"));
}

TEST_F(EvaluateCommandsTest, PositionAndTablesReports) {
  const std::string pos = dir_->File("position");
  const Result p = RunActsee("evaluate position" + Common() + " --out " + pos);
  ASSERT_EQ(p.exit_code, 0) << p.out;
  const auto pj = nlohmann::json::parse(actsee::testing::ReadFile(pos + "/position.json"));
  EXPECT_EQ(pj["overall"]["samples"].get<int>(), 239);
  // The synthetic centroid is biased; the trees learn the bias.
  EXPECT_LT(pj["overall"]["model"]["mae_cm"].get<double>(),
            pj["overall"]["centroid"]["mae_cm"].get<double>());

  const std::string tab = dir_->File("tables");
  const Result t =
      RunActsee("evaluate tables" + Common() + " --table " + Table() + " --out " + tab);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  const auto tj = nlohmann::json::parse(actsee::testing::ReadFile(tab + "/tables.json"));
  // A uniform table scores exactly log(1/6) whatever the data.
  EXPECT_NEAR(tj["log_likelihood"]["table"].get<double>(), std::log(1.0 / 6.0), 1e-6);
  EXPECT_GT(tj["log_likelihood"]["add_one"].get<double>(), std::log(1.0 / 6.0));
  EXPECT_TRUE(fs::exists(tab + "/reliability.png"));
}

TEST_F(EvaluateCommandsTest, MissingParentsOfOutAreCreated) {
  // As `train --out` and `pipeline --out` do: reports/x with no reports/.
  const std::string out = dir_->File("new_reports/x");
  ASSERT_FALSE(fs::exists(dir_->File("new_reports")));
  const Result r = RunActsee("evaluate position" + Common() + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::exists(out + "/position.json")) << r.out;
}

void ExpectOneLineFailure(const Result& r, const std::string& fragment, const std::string& out) {
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(fragment), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST_F(EvaluateCommandsTest, BadInputGetsOneLineAndNoReport) {
  const std::string out = dir_->File("bad");
  // Dataset and models that do not belong together: another feature spec.
  datagen::FeatureSpec spec = actsee::testing::SmallSpec();
  spec.hue_bins = 4;
  actsee::testing::SyntheticOptions o;
  o.rows = 30;
  datagen::WriteDataset(dir_->File("other_spec.h5"),
                        DatasetOf(actsee::testing::MakeSyntheticTable(o, spec)));
  ExpectOneLineFailure(RunActsee("evaluate confusion --data " + dir_->File("other_spec.h5") +
                                 " --models " + Models() + " --out " + out),
                       "hue_bins", out);
  // Same spec, other type names.
  std::vector<std::string> renamed = kNames;
  renamed[5] = "blue_mug";
  datagen::WriteDataset(dir_->File("renamed.h5"),
                        DatasetOf(actsee::testing::Synthetic(30, 3), 1, renamed));
  ExpectOneLineFailure(RunActsee("evaluate confusion --data " + dir_->File("renamed.h5") +
                                 " --models " + Models() + " --out " + out),
                       "type names", out);
  // A table whose type names differ from the models'.
  std::vector<std::string> other = kNames;
  other[0] = "red_box";
  tables::WriteTableFile(dir_->File("other.ptab"), planner::ObservationTable(other, 10, 10));
  ExpectOneLineFailure(RunActsee("evaluate tables" + Common() + " --table " +
                                 dir_->File("other.ptab") + " --out " + out),
                       "type names", out);
  // An empty test set.
  datagen::ClusterTable empty = actsee::testing::Synthetic(0, 4);
  datagen::WriteDataset(dir_->File("empty.h5"), DatasetOf(empty));
  ExpectOneLineFailure(RunActsee("evaluate confusion --data " + dir_->File("empty.h5") +
                                 " --models " + Models() + " --out " + out),
                       "empty", out);
  // An output directory that cannot be written (its parent is a file).
  dir_->Write("plain_file", "x");
  ExpectOneLineFailure(
      RunActsee("evaluate position" + Common() + " --out " + dir_->File("plain_file/report")),
      dir_->File("plain_file") + " is not a directory", dir_->File("plain_file/report"));
  // A missing dataset.
  ExpectOneLineFailure(RunActsee("evaluate confusion --data " + dir_->File("none.h5") +
                                 " --models " + Models() + " --out " + out),
                       "none.h5", out);
}

TEST_F(EvaluateCommandsTest, AModelsTrainingSetIsRefusedUnlessAllowedAndTheReportSaysSo) {
  const std::string table = " --table " + Table();
  const std::string copy = dir_->File("svm_train_copy.h5");
  fs::copy_file(SvmTrain(), copy);
  const std::string hint = "pass --allow-training-data";
  // confusion and tables check the SVM's section, position the
  // regressor's: each refuses its model's training set, by content hash
  // (a relative recorded name, a copy) or by the recorded absolute path.
  const struct {
    std::string command, data, match;
  } refused[] = {
      {"confusion", SvmTrain(), "content hash"},
      {"confusion", copy, "content hash"},
      {"tables", SvmTrain(), "content hash"},
      {"position", PositionTrain(), "this is the file the position regressor was trained on"},
  };
  int k = 0;
  for (const auto& r : refused) {
    const std::string out = dir_->File("on_train" + std::to_string(k++));
    const std::string args = "evaluate " + r.command + " --data " + r.data + " --models " +
                             Models() + (r.command == "tables" ? table : "") + " --out " + out;
    const Result result = RunActsee(args);
    ExpectOneLineFailure(result, "actsee: " + r.data + ": " + r.match, out);
    const std::string model = r.command == "position" ? "position regressor" : "SVM";
    EXPECT_NE(result.out.find(model), std::string::npos) << args << "\n" << result.out;
    EXPECT_NE(result.out.find(hint), std::string::npos) << args << "\n" << result.out;

    const Result allowed = RunActsee(args + " --allow-training-data");
    ASSERT_EQ(allowed.exit_code, 0) << args << "\n" << allowed.out;
    const std::string file = (r.command == "tables" ? std::string("tables") : r.command) + ".json";
    const auto j = nlohmann::json::parse(actsee::testing::ReadFile(out + "/" + file));
    EXPECT_EQ(j.at("provenance").value("on_training_data", nlohmann::json()), nlohmann::json(true))
        << args;
  }
  // The other model's training set is held-out data for this one.
  for (const std::string& args :
       {"evaluate position --data " + SvmTrain() + " --models " + Models(),
        "evaluate confusion --data " + PositionTrain() + " --models " + Models(),
        "evaluate tables --data " + PositionTrain() + " --models " + Models() + table}) {
    const Result r = RunActsee(args + " --out " + dir_->File("other_models_training_set"));
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.out;
  }
  // On held-out data the flag changes no byte, and the report has no key.
  const std::string commands[] = {"confusion --bootstrap 50", "position", "tables" + table};
  for (const std::string& command : commands) {
    const std::string plain = dir_->File("plain"), flagged = dir_->File("flagged");
    ASSERT_EQ(RunActsee("evaluate " + command + Common() + " --out " + plain).exit_code, 0);
    ASSERT_EQ(
        RunActsee("evaluate " + command + Common() + " --allow-training-data --out " + flagged)
            .exit_code,
        0);
    for (const auto& entry : fs::directory_iterator(plain)) {
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(actsee::testing::ReadFile(entry.path().string()),
                actsee::testing::ReadFile(flagged + "/" + name))
          << command << ": " << name;
      if (entry.path().extension() == ".json") {
        const auto j = nlohmann::json::parse(actsee::testing::ReadFile(entry.path().string()));
        for (const char* mark :
             {"on_training_data", "on_calibration_data", "calibration_on_training_data"}) {
          EXPECT_FALSE(j.at("provenance").contains(mark)) << command << ": " << mark;
        }
      }
    }
  }
}

// The provenance of a table fit on `path` (hashed as `tables fit` does),
// recording it as `recorded_path`; no hash when `hashed` is false.
void WriteTableFitOn(const std::string& table, const std::string& path,
                     const std::string& recorded_path, bool hashed) {
  planner::ObservationTable t(kNames, 10, 10);
  t.provenance()["calibration.path"] = recorded_path;
  if (hashed) t.provenance()["calibration.content_hash"] = datagen::ReadDataset(path).content_hash;
  tables::WriteTableFile(table, t);
}

nlohmann::json ProvenanceOf(const std::string& report) {
  return nlohmann::json::parse(actsee::testing::ReadFile(report + "/tables.json")).at("provenance");
}

TEST_F(EvaluateCommandsTest, TablesRefusesTheTablesCalibrationSetUnlessAllowed) {
  // A calibration set apart from the models' training sets and the test set,
  // and two tables fit on it as its provenance says: one recording it by a
  // relative name (the content hash decides), one by its absolute path only.
  const std::string calib = dir_->File("calib.h5");
  datagen::WriteDataset(calib, DatasetOf(actsee::testing::Synthetic(240, 7, 0.6)));
  const std::string by_hash = dir_->File("fit_by_hash.ptab");
  const std::string by_path = dir_->File("fit_by_path.ptab");
  WriteTableFitOn(by_hash, calib, "calib.h5", true);
  WriteTableFitOn(by_path, calib, calib, false);
  const std::string hash = datagen::ReadDataset(calib).content_hash;
  const struct {
    std::string table, match;
  } refused[] = {
      {by_hash, "content hash " + hash + " equals table " + by_hash +
                    "'s calibration data (calib.h5); evaluate the table on a held-out test set"},
      {by_path, "this is the file table " + by_path + " was fit on (calibration.path " + calib +
                    "); evaluate the table on a held-out test set"},
  };
  int k = 0;
  for (const auto& r : refused) {
    const std::string out = dir_->File("on_calibration" + std::to_string(k++));
    const std::string args = "evaluate tables --data " + calib + " --models " + Models() +
                             " --table " + r.table + " --out " + out;
    const Result result = RunActsee(args);
    ExpectOneLineFailure(result, "actsee: " + calib + ": " + r.match, out);
    EXPECT_NE(result.out.find("pass --allow-training-data"), std::string::npos) << result.out;
    // The one flag lets it through, and the report says so (and nothing
    // about the SVM's training set, which this is not).
    const Result allowed = RunActsee(args + " --allow-training-data");
    ASSERT_EQ(allowed.exit_code, 0) << args << "\n" << allowed.out;
    const nlohmann::json p = ProvenanceOf(out);
    EXPECT_EQ(p.value("on_calibration_data", nlohmann::json()), nlohmann::json(true)) << args;
    EXPECT_FALSE(p.contains("on_training_data")) << args;
    EXPECT_FALSE(p.contains("calibration_on_training_data")) << args;
  }
  // The held-out test set against the same tables: no mark, and the flag
  // changes no byte. The table's calibration set is the fair --calib.
  for (const std::string& table : {by_hash, by_path}) {
    const std::string args =
        "evaluate tables" + Common() + " --table " + table + " --calib " + calib + " --out ";
    const std::string plain = dir_->File("held_out" + std::to_string(k));
    const std::string flagged = dir_->File("held_out_flagged" + std::to_string(k++));
    const Result r = RunActsee(args + plain);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.out;
    ASSERT_EQ(RunActsee(args + flagged + " --allow-training-data").exit_code, 0) << args;
    EXPECT_FALSE(ProvenanceOf(plain).contains("on_calibration_data")) << table;
    EXPECT_FALSE(ProvenanceOf(plain).contains("calibration_on_training_data")) << table;
    for (const auto& entry : fs::directory_iterator(plain)) {
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(actsee::testing::ReadFile(entry.path().string()),
                actsee::testing::ReadFile(flagged + "/" + name))
          << table << ": " << name;
    }
  }
}

TEST_F(EvaluateCommandsTest, TablesRefusesACalibSetThatIsTheSvmsTrainingSetUnlessAllowed) {
  // --calib feeds only the add-one baseline, but a baseline fit on the SVM's
  // training set is no longer the table's fair comparison.
  const std::string out = dir_->File("calib_on_train");
  const std::string args = "evaluate tables" + Common() + " --table " + Table() + " --calib " +
                           SvmTrain() + " --out " + out;
  const Result r = RunActsee(args);
  ExpectOneLineFailure(r,
                       "actsee: " + SvmTrain() + ": content hash " +
                           datagen::ReadDataset(SvmTrain()).content_hash +
                           " equals the SVM's training data (svm_train.h5); fit the add-one "
                           "baseline (--calib) on a set the SVM was not trained on",
                       out);
  EXPECT_NE(r.out.find("pass --allow-training-data"), std::string::npos) << r.out;
  const Result allowed = RunActsee(args + " --allow-training-data");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.out;
  const nlohmann::json p = ProvenanceOf(out);
  EXPECT_EQ(p.value("calibration_on_training_data", nlohmann::json()), nlohmann::json(true));
  // The test set is held out: only the baseline's set is marked.
  EXPECT_FALSE(p.contains("on_training_data"));
  EXPECT_FALSE(p.contains("on_calibration_data"));
  // The regressor's training set is not the SVM's: a --calib like any other.
  const Result other = RunActsee("evaluate tables" + Common() + " --table " + Table() +
                                 " --calib " + PositionTrain() + " --out " + out);
  ASSERT_EQ(other.exit_code, 0) << other.out;
  EXPECT_FALSE(ProvenanceOf(out).contains("calibration_on_training_data"));
}

}  // namespace
}  // namespace actsee::evaluate
