// `actsee train svm|position` end to end on small synthetic HDF5 datasets
// and on a small generated one: the model directory loads and predicts, the
// same seed rewrites the same bytes, the commands write what the pipeline's
// driver (train::TrainModelDirectory) writes, the targets are printed with and
// without --test (out of fold, matching a direct computation), and every
// bad input is one line on stderr with exit 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"
#include "train/model_directory.h"
#include "train/out_of_fold.h"
#include "train/position_training.h"
#include "train/svm_training.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun Actsee(const std::string& args, const fs::path&) {
  const testing::SplitResult r = testing::RunActsee(args);
  return {r.exit_code, r.out, r.err};
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class TrainCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = ::actsee::testing::MakeTempDirectory("actsee_train_cli");
    // train.h5 records the default catalog, as datagen writes it: the report's
    // two-tone pair lines come from it (the other files record none, "{}").
    datagen::Dataset train = testing::DatasetOf(testing::Synthetic(300, 61, 0.5), 61);
    train.catalog_json = datagen::CatalogJson(core::Catalog::Default());
    datagen::WriteDataset((dir_ / "train.h5").string(), train);
    datagen::WriteDataset((dir_ / "test.h5").string(),
                          testing::DatasetOf(testing::Synthetic(300, 62, 0.5), 62));
    datagen::WriteDataset(
        (dir_ / "one.h5").string(),
        testing::DatasetOf(testing::Synthetic(60, 63, 0.5, std::vector<int>{4}), 63));
    auto other = testing::Synthetic(60, 64, 0.5);
    other.spec.value_bins = 4;
    other.histogram.assign(
        other.rows() * other.spec.histogram_size(),
        1.0f / static_cast<float>(other.spec.histogram_size()));  // L1-normalised
    datagen::WriteDataset((dir_ / "other_spec.h5").string(), testing::DatasetOf(other, 64));
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Svm(const std::string& out, const std::string& extra = "") {
    return "train svm --data " + (dir_ / "train.h5").string() + " --out " + (dir_ / out).string() +
           " --folds 3 --grid coarse --seed 4 " + extra;
  }
  static fs::path dir_;
};
fs::path TrainCliTest::dir_;

TEST_F(TrainCliTest, SvmWritesALoadableDirectoryAndTheSameSeedTheSameBytes) {
  const CliRun run = Actsee(Svm("m1", "--test " + (dir_ / "test.h5").string()), dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err, "");  // not a terminal: no progress
  EXPECT_NE(run.out.find("3-fold CV accuracy"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("target: accuracy >= 0.98 at occlusion level 0, theta level 0"),
            std::string::npos);
  EXPECT_NE(run.out.find("pink_blue->yellow_blue"), std::string::npos);
  for (const char* f : {"manifest.json", "colour_svm.model", "svm_grid.json", "svm_grid.png",
                        "svm_training.json"}) {
    EXPECT_TRUE(fs::exists(dir_ / "m1" / f)) << f;
  }
  const datagen::Dataset test = datagen::ReadDataset((dir_ / "test.h5").string());
  models::ModelProvenance p;
  const models::ColourSvm svm =
      models::ColourSvm::Load((dir_ / "m1").string(), test.clusters.spec, &p);
  EXPECT_EQ(p.type_names[0], "pink_blue");
  EXPECT_EQ(p.training_data.rows, 300u);
  EXPECT_EQ(p.training_data.content_hash,
            datagen::ReadDataset((dir_ / "train.h5").string()).content_hash);
  int correct = 0;
  for (std::size_t r = 0; r < test.clusters.rows(); ++r) {
    correct +=
        svm.Predict(test.clusters.histogram.data() + r * svm.width()) == test.clusters.type[r];
  }
  EXPECT_GE(correct, 285);
  const auto report = nlohmann::json::parse(ReadAll(dir_ / "m1" / "svm_training.json"));
  EXPECT_EQ(report["test"]["rows"].get<int>(), 300);
  EXPECT_EQ(report["targets_source"], "held_out");
  const auto grid = nlohmann::json::parse(ReadAll(dir_ / "m1" / "svm_grid.json"));
  EXPECT_EQ(grid["folds_grouped_by"], "scene_id");
  EXPECT_NE(run.out.find("targets on the held-out test set " + (dir_ / "test.h5").string()),
            std::string::npos);
  EXPECT_NE(run.out.find("held-out accuracy"), std::string::npos);
  EXPECT_EQ(run.out.find("out of fold"), std::string::npos);

  ASSERT_EQ(Actsee(Svm("m2"), dir_).code, 0);
  EXPECT_EQ(ReadAll(dir_ / "m1" / "colour_svm.model"), ReadAll(dir_ / "m2" / "colour_svm.model"));
  EXPECT_EQ(ReadAll(dir_ / "m1" / "svm_grid.json"), ReadAll(dir_ / "m2" / "svm_grid.json"));
  EXPECT_TRUE(ReadAll(dir_ / "m1" / "svm_grid.png") == ReadAll(dir_ / "m2" / "svm_grid.png"));
  // The manifest (whose hash a fitted table records) holds no times: the
  // same bytes too. The times are in svm_training.json.
  EXPECT_EQ(ReadAll(dir_ / "m1" / "manifest.json"), ReadAll(dir_ / "m2" / "manifest.json"));
  EXPECT_EQ(ReadAll(dir_ / "m1" / "manifest.json").find("seconds"), std::string::npos);
  EXPECT_TRUE(report.contains("fit_seconds"));
}

// The commands write the model directory the pipeline's driver writes:
// given the driver's options (5 folds, the coarse grid, its search cap and
// seed), `train svm` then `train position` leave the same model, grid and
// manifest bytes. Every seventh cluster is merged, so the rows the
// manifest records (those the fits used) are not the dataset's.
TEST_F(TrainCliTest, TheCommandsWriteWhatThePipelinesDriverWrites) {
  datagen::ClusterTable table = testing::Synthetic(240, 71);
  std::size_t unmerged = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    table.merged[r] = r % 7 == 0;
    unmerged += table.merged[r] == 0;
  }
  const std::string data = (dir_ / "merged.h5").string();
  datagen::WriteDataset(data, testing::DatasetOf(table, 71));
  train::ModelDirectoryOptions o;
  o.data_path = data;
  o.out_dir = (dir_ / "driver").string();
  o.type_names = testing::DefaultTypeNames();
  o.search_samples = 150;
  o.seed = 6;
  train::TrainModelDirectory(o);

  const std::string common = " --data " + data + " --out " + (dir_ / "cli").string() +
                             " --seed 6 --test " + (dir_ / "test.h5").string();
  const CliRun svm =
      Actsee("train svm" + common + " --folds 5 --grid coarse --search-samples 150", dir_);
  ASSERT_EQ(svm.code, 0) << svm.err;
  const CliRun pos = Actsee("train position" + common, dir_);
  ASSERT_EQ(pos.code, 0) << pos.err;
  for (const char* f : {"manifest.json", "colour_svm.model", "position_trees.yml", "svm_grid.json",
                        "svm_grid.png"}) {
    const std::string bytes = ReadAll(dir_ / "driver" / f);
    EXPECT_FALSE(bytes.empty()) << f;
    EXPECT_TRUE(bytes == ReadAll(dir_ / "cli" / f)) << f << " differs";
  }
  const auto m = nlohmann::json::parse(ReadAll(dir_ / "cli" / "manifest.json"));
  for (const char* section : {"colour_svm", "position_regressor"}) {
    EXPECT_EQ(m.at(section).at("training_data").at("rows").get<std::size_t>(), unmerged) << section;
    EXPECT_EQ(m.at(section).at("training_data").at("path"), data) << section;
  }
  EXPECT_LT(unmerged, table.rows());
  // The commands' other figures are in their reports.
  const auto svm_report = nlohmann::json::parse(ReadAll(dir_ / "cli" / "svm_training.json"));
  EXPECT_EQ(svm_report.at("merged_left_out").get<std::size_t>(), table.rows() - unmerged);
  EXPECT_EQ(svm_report.at("cv_folds").get<int>(), 5);
  const auto pos_report = nlohmann::json::parse(ReadAll(dir_ / "cli" / "position_training.json"));
  EXPECT_EQ(pos_report.at("train_rows").get<std::size_t>() +
                pos_report.at("validation_rows").get<std::size_t>(),
            unmerged);
}

// Rows the train commands use: every cluster not flagged as merged.
std::vector<std::size_t> Unmerged(const datagen::ClusterTable& t) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.merged[r] == 0) rows.push_back(r);
  }
  return rows;
}

// Without --test, on a dataset from `actsee datagen`: the targets are
// printed, said to be out of fold, and the report's figures are those of
// models refitted per scene-grouped fold at the chosen parameters.
TEST_F(TrainCliTest, WithoutTestTheTargetsComeFromOutOfFoldPredictions) {
  const std::string data = (dir_ / "generated.h5").string();
  const CliRun gen =
      Actsee("datagen --config " + std::string(ACTSEE_SOURCE_DIR) +
                 "/configs/datagen.yaml --scenes 40 --seed 5 --threads 2 --out " + data,
             dir_);
  ASSERT_EQ(gen.code, 0) << gen.err;
  const datagen::Dataset d = datagen::ReadDataset(data);
  const std::vector<std::size_t> rows = Unmerged(d.clusters);
  ASSERT_GT(rows.size(), 60u);

  const std::string models_dir = (dir_ / "oof").string();
  const CliRun svm = Actsee(
      "train svm --data " + data + " --out " + models_dir + " --folds 3 --grid coarse --seed 2",
      dir_);
  ASSERT_EQ(svm.code, 0) << svm.err;
  EXPECT_EQ(svm.err, "");
  for (const char* needle :
       {"targets out of fold (no --test given): 3 folds grouped by scene", "out-of-fold accuracy",
        "target: accuracy >= 0.98 at occlusion level 0, theta level 0", "pink_blue->yellow_blue"}) {
    EXPECT_NE(svm.out.find(needle), std::string::npos) << needle << "\n" << svm.out;
  }
  const auto report = nlohmann::json::parse(ReadAll(fs::path(models_dir) / "svm_training.json"));
  EXPECT_EQ(report["targets_source"], "out_of_fold");
  EXPECT_FALSE(report.contains("test"));
  const auto& oof = report["out_of_fold"];
  EXPECT_EQ(oof["folds"].get<int>(), 3);
  EXPECT_EQ(oof["grouped_by"], "scene_id");
  // Direct computation: the same folds and fits through the library.
  const models::ColourSvm model = models::ColourSvm::Load(models_dir);
  train::OutOfFoldOptions o;
  o.folds = 3;
  o.seed = 2;
  const auto direct = train::PredictColourSvmOutOfFold(d.clusters, rows, 6, model.options(), o);
  const train::SvmEvaluation e =
      train::EvaluateSvmPredictions(d.clusters, direct.rows, direct.predicted, 6);
  EXPECT_EQ(oof["rows"].get<int>(), static_cast<int>(rows.size()));
  EXPECT_EQ(oof["rows"].get<int>(), e.rows);
  EXPECT_DOUBLE_EQ(oof["accuracy"].get<double>(), e.accuracy());
  int level0_theta0 = 0;
  for (std::size_t r : rows)
    level0_theta0 += d.clusters.occlusion_level[r] == 0 && d.clusters.theta_level[r] == 0;
  EXPECT_EQ(oof["level0_theta0"]["rows"].get<int>(), level0_theta0);
  EXPECT_EQ(oof["level0_theta0"]["rows"].get<int>(), e.rows_level0_theta0);
  int level_rows = 0;
  for (int l = 0; l < 10; ++l) {
    const auto& level = oof["by_occlusion_level"][l];
    EXPECT_EQ(level["rows"].get<int>(), e.rows_by_level[l]) << l;
    EXPECT_EQ(level["confusion"].get<std::vector<int>>(), e.confusion[l]) << l;
    level_rows += level["rows"].get<int>();
  }
  EXPECT_EQ(level_rows, e.rows);

  const CliRun pos = Actsee(
      "train position --data " + data + " --out " + models_dir + " --folds 3 --seed 2", dir_);
  ASSERT_EQ(pos.code, 0) << pos.err;
  EXPECT_EQ(pos.err, "");
  for (const char* needle : {"targets out of fold (no --test given): 3 folds grouped by scene",
                             "target: mean error <= 1.0 cm at occlusion levels 0-2",
                             "below the centroid baseline at every level with >= 50 clusters"}) {
    EXPECT_NE(pos.out.find(needle), std::string::npos) << needle << "\n" << pos.out;
  }
  const auto pos_report =
      nlohmann::json::parse(ReadAll(fs::path(models_dir) / "position_training.json"));
  EXPECT_EQ(pos_report["targets_source"], "out_of_fold");
  const models::PositionRegressor trees = models::PositionRegressor::Load(models_dir);
  const auto direct_pos = train::PredictPositionOutOfFold(d.clusters, rows, trees.options(), o);
  const train::PositionEvaluation pe =
      train::EvaluatePositionPredictions(d.clusters, direct_pos.rows, direct_pos.predicted);
  const auto& levels = pos_report["out_of_fold"]["levels_0_2"];
  EXPECT_EQ(levels["rows"].get<int>(), pe.rows_levels_0_2);
  EXPECT_DOUBLE_EQ(levels["model_error_cm"].get<double>(), pe.model_error_levels_0_2_cm);
  EXPECT_DOUBLE_EQ(levels["centroid_error_cm"].get<double>(), pe.centroid_error_levels_0_2_cm);
  int low = 0;
  for (std::size_t r : rows) low += d.clusters.occlusion_level[r] <= 2;
  EXPECT_EQ(levels["rows"].get<int>(), low);
}

TEST_F(TrainCliTest, PositionJoinsTheSameManifest) {
  ASSERT_EQ(Actsee(Svm("m3"), dir_).code, 0);
  const CliRun run = Actsee("train position --data " + (dir_ / "train.h5").string() + " --out " +
                                (dir_ / "m3").string() + " --test " + (dir_ / "test.h5").string(),
                            dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("target: mean error <= 1.0 cm at occlusion levels 0-2"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("below the centroid baseline at every level with >= 50 clusters: met"),
            std::string::npos)
      << run.out;
  const auto manifest = nlohmann::json::parse(ReadAll(dir_ / "m3" / "manifest.json"));
  EXPECT_TRUE(manifest.contains("colour_svm"));
  EXPECT_TRUE(manifest.contains("position_regressor"));
  EXPECT_NO_THROW(models::ColourSvm::Load((dir_ / "m3").string()));
  EXPECT_NO_THROW(models::PositionRegressor::Load((dir_ / "m3").string()));
  // Without --test and with fewer scenes (20) than folds, the targets are
  // not measured, and the output says why rather than print a figure.
  const CliRun few = Actsee("train position --data " + (dir_ / "one.h5").string() + " --out " +
                                (dir_ / "m4").string() + " --folds 30",
                            dir_);
  ASSERT_EQ(few.code, 0) << few.err;
  EXPECT_NE(
      few.out.find(
          "targets: not measured: out-of-fold targets need at least 30 scenes (one per fold), the "
          "training rows come from 20"),
      std::string::npos)
      << few.out;
  EXPECT_EQ(few.out.find("target: mean error"), std::string::npos) << few.out;
  const auto report = nlohmann::json::parse(ReadAll(dir_ / "m4" / "position_training.json"));
  EXPECT_EQ(report["targets_source"], "none");
  EXPECT_FALSE(report.contains("out_of_fold"));
}

TEST_F(TrainCliTest, BadInputIsOneLineAndExitOne) {
  auto expect_error = [&](const std::string& args, const std::string& message, int code = 1) {
    const CliRun run = Actsee(args, dir_);
    EXPECT_EQ(run.code, code) << args;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  };
  expect_error(
      "train svm --data " + (dir_ / "missing.h5").string() + " --out " + (dir_ / "x").string(),
      "missing.h5");
  expect_error("train svm --data " + (dir_ / "one.h5").string() + " --out " +
                   (dir_ / "x").string() + " --folds 3 --grid coarse",
               "1 class(es)");
  expect_error(Svm("x", "--test " + (dir_ / "other_spec.h5").string()),
               "feature spec differs from the training data");
  expect_error(Svm("x", "--test " + (dir_ / "other_spec.h5").string()),
               "feature_spec.value_bins: model has 2, data has 4");
  EXPECT_FALSE(fs::exists(dir_ / "x" / "manifest.json"));  // nothing half-written
  expect_error(Svm("x", "--grid medium"), "--grid", 2);
  fs::create_directories(dir_ / "y");
  std::ofstream(dir_ / "y" / "manifest.json") << "{ not json";
  expect_error(Svm("y"), "manifest.json: not valid JSON");
  EXPECT_FALSE(fs::exists(dir_ / "y" / "colour_svm.model"));
  std::ofstream(dir_ / "garbage.h5") << "not hdf5";
  expect_error(
      "train position --data " + (dir_ / "garbage.h5").string() + " --out " + (dir_ / "x").string(),
      "garbage.h5");
}

}  // namespace
}  // namespace actsee
