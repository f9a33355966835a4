// `actsee tables fit` on a real HDF5 calibration file and a real saved SVM:
// the table's provenance names both, the same inputs and seed give the same
// bytes, the command's table is the fit driver's (tables/fit_driver.h, which
// the pipeline runs too), the dataset's missed objects become P(not seen),
// and the SVM's training set and a dataset without the per-region labels
// (format 1) are refused.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "planner/table_reader.h"
#include "tables/calibration_input.h"
#include "tables/fit_driver.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/error_of.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using Result = ::actsee::testing::CommandResult;
Result RunActsee(const std::string& args) { return ::actsee::testing::RunActseeMerged(args); }

class TablesFitCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::actsee::testing::MakeTempDirectory("actsee_tables_fit_test");
    const auto train = actsee::testing::Synthetic(240, 1);
    auto calib = actsee::testing::Synthetic(1500, 2, /*noise=*/0.9);
    for (std::size_t r = 0; r < calib.rows(); r += 50) calib.merged[r] = 1;
    train_path_ = (dir_ / "train.h5").string();
    calib_path_ = (dir_ / "calib.h5").string();
    actsee::datagen::WriteDataset(train_path_, actsee::testing::DatasetOf(train, 1));
    actsee::datagen::WriteDataset(calib_path_, actsee::testing::DatasetOf(calib, 2));
    calib_hash_ = actsee::datagen::ContentHash(calib);
    merged_ = (calib.rows() + 49) / 50;
    rows_ = calib.rows();

    const actsee::models::ColourSvm svm = actsee::models::ColourSvm::Fit(
        train.histogram, train.spec.histogram_size(), train.type, 6, {});
    actsee::models::ModelProvenance p;
    p.feature_spec = train.spec;
    p.type_names = actsee::core::Catalog::Default().Names();
    p.training_data = {train_path_, train.rows(), actsee::datagen::ContentHash(train)};
    models_ = (dir_ / "models").string();
    svm.Save(models_, p);
  }
  void TearDown() override {
    if (std::getenv("ACTSEE_KEEP_TEST_FILES") == nullptr) fs::remove_all(dir_);
  }

  fs::path dir_;
  std::string train_path_, calib_path_, calib_hash_, models_;
  std::size_t merged_ = 0, rows_ = 0;
};

TEST_F(TablesFitCommandTest, FitsAReproducibleTableWithItsProvenance) {
  const std::string a = (dir_ / "a.ptab").string(), b = (dir_ / "b.ptab").string();
  const std::string args = "tables fit --folds 3 --seed 4 --look-pair-scenes 0 --data " +
                           calib_path_ + " --models " + models_;
  const Result r = RunActsee(args + " --out " + a);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("held-out mean log-likelihood per cluster: fitted table"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(std::to_string(merged_) + " merged left out"), std::string::npos) << r.out;
  const actsee::planner::ObservationTable table = actsee::planner::ReadObservationTable(a);
  EXPECT_EQ(table.provenance().at("kind"), "fit");
  EXPECT_EQ(table.provenance().at("calibration.content_hash"), calib_hash_);
  EXPECT_EQ(table.provenance().at("calibration.merged_left_out"), std::to_string(merged_));
  EXPECT_EQ(table.provenance().at("fit.cv_folds"), "3");
  EXPECT_EQ(table.provenance().at("model.manifest_hash").rfind("fnv1a64:", 0), 0u);
  std::uint64_t counted = 0;
  for (std::uint32_t c : table.counts()) counted += c;
  EXPECT_EQ(counted, rows_ - merged_);
  // The fitted held-out log-likelihood beats add-one counts, as printed.
  EXPECT_GT(std::stod(table.provenance().at("fit.heldout_loglik")),
            std::stod(table.provenance().at("fit.heldout_loglik_add_one")));

  // Every row has a fitted look concentration in [0, 1000], shown by
  // `tables show` (JSON: per row; text: per type) and the fit's output.
  EXPECT_NE(r.out.find("look concentration a pooled per true type (across views): pink_blue "),
            std::string::npos)
      << r.out;
  EXPECT_NE(table.provenance().at("fit.concentration_pooled").find("pink_blue="),
            std::string::npos);
  int positive = 0;
  for (float x : table.concentrations()) {
    EXPECT_TRUE(x >= 0.0f && x <= 1000.0f) << x;
    positive += x > 0.0f ? 1 : 0;
  }
  EXPECT_GT(positive, 0);
  const Result shown = RunActsee("tables show --json " + a);
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  const nlohmann::json j = nlohmann::json::parse(shown.out);
  for (int t = 0; t < table.num_types(); ++t) {
    for (int h = 0; h < table.theta_levels(); ++h) {
      for (int c = 0; c < table.cells(t); ++c) {
        ASSERT_EQ(j["concentrations"][t][h][c].get<double>(), table.Concentration(t, h, c));
      }
    }
  }
  const Result text = RunActsee("tables show " + a);
  EXPECT_NE(text.out.find("a median"), std::string::npos) << text.out;

  // A 3.2 table: the two-tone boxes (one shape class) are one confusion
  // group, their weights fitted, and the reader's SetConfusion checks pass.
  actsee::planner::TableFileVersion version;
  const actsee::planner::ObservationTable read = actsee::planner::ReadObservationTable(a, &version);
  EXPECT_EQ(version.minor, 2);
  EXPECT_EQ(read.confusion_groups(), (std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0}));
  for (int t = 2; t < read.num_types(); ++t) {
    for (int h = 0; h < read.theta_levels(); ++h) EXPECT_EQ(read.ConfusableWeight(t, h), 0.0f);
  }
  EXPECT_EQ(table.provenance().at("fit.confusable_method"), "fit");
  EXPECT_EQ(table.provenance().at("fit.confusable_pooled").rfind("pink_blue=", 0), 0u);
  EXPECT_NE(r.out.find("confusable pose eps pooled per grouped type: pink_blue "),
            std::string::npos)
      << r.out;

  ASSERT_EQ(RunActsee(args + " --out " + b).exit_code, 0);
  EXPECT_EQ(::actsee::testing::ReadFile(a), ::actsee::testing::ReadFile(b));
}

// --confusable off: the same rows with the groups and every eps 0; the
// --confusable-* numbers out of range are usage errors naming the flag.
TEST_F(TablesFitCommandTest, ConfusableOffWritesZeroWeightsAndBadNumbersAreRefused) {
  const std::string fit = (dir_ / "fit.ptab").string(), off = (dir_ / "off.ptab").string();
  const std::string args = "tables fit --no-cross-validation --look-pair-scenes 0 --data " +
                           calib_path_ + " --models " + models_;
  ASSERT_EQ(RunActsee(args + " --out " + fit + " --confusable-prior 0").exit_code, 0);
  const Result r = RunActsee(args + " --out " + off + " --confusable off");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("confusable poses: off"), std::string::npos) << r.out;
  const actsee::planner::ObservationTable a = actsee::planner::ReadObservationTable(fit);
  const actsee::planner::ObservationTable b = actsee::planner::ReadObservationTable(off);
  EXPECT_EQ(b.probabilities(), a.probabilities());
  EXPECT_EQ(b.concentrations(), a.concentrations());
  EXPECT_EQ(b.confusion_groups(), a.confusion_groups());
  EXPECT_FALSE(b.has_confusion());
  EXPECT_EQ(b.provenance().at("fit.confusable_method"), "off");
  EXPECT_EQ(a.provenance().at("fit.confusable_prior"), "0");
  for (const char* bad : {"--confusable-tau 1", "--confusable-tau 0", "--confusable-clear-max 1.5",
                          "--confusable-prior -2", "--confusable maybe"}) {
    const Result refused = RunActsee(args + " --out " + off + " " + bad);
    EXPECT_EQ(refused.exit_code, 2) << bad << ": " << refused.out;
    const std::string flag(bad);
    EXPECT_NE(refused.out.find(flag.substr(0, flag.find(' ')) + ":"), std::string::npos)
        << refused.out;
  }
}

TEST_F(TablesFitCommandTest, TheCommandWritesTheFitDriversBytes) {
  const std::string by_cli = (dir_ / "cli.ptab").string();
  const Result r = RunActsee(
      "tables fit --folds 2 --seed 4 --tie-cylinder-theta "
      "--look-pair-scenes 0 --data " +
      calib_path_ + " --models " + models_ + " --out " + by_cli);
  ASSERT_EQ(r.exit_code, 0) << r.out;

  actsee::tables::FitDriverOptions o;
  o.data_path = calib_path_;
  o.models_dir = models_;
  o.out_path = (dir_ / "driver.ptab").string();
  o.folds = 2;
  o.seed = 4;
  o.tie_round_theta = true;
  o.look_pair_scenes = 0;  // the synthetic set has no datagen run to re-render
  std::vector<actsee::tables::FitPhase> phases;
  int last_fits = 0;
  o.progress = [&](actsee::tables::FitPhase phase, int fits) {
    if (phases.empty() || phases.back() != phase) phases.push_back(phase);
    if (phase == actsee::tables::FitPhase::kCrossValidation) {
      EXPECT_EQ(fits, last_fits + 1);
      last_fits = fits;
    }
  };
  const actsee::tables::FitDriverResult fit =
      actsee::tables::FitTableFromFiles(o, actsee::core::Catalog::Default(), actsee::core::Shelf{});
  EXPECT_EQ(::actsee::testing::ReadFile(o.out_path), ::actsee::testing::ReadFile(by_cli));
  EXPECT_EQ(fit.table.provenance().at("calibration.path"), calib_path_);
  EXPECT_EQ(fit.table.provenance().at("model.directory"), models_);
  EXPECT_EQ(fit.report.merged_left_out, merged_);
  EXPECT_EQ(fit.calibration.clusters.rows(), rows_);
  EXPECT_EQ(phases, (std::vector<actsee::tables::FitPhase>{
                        actsee::tables::FitPhase::kClassifying, actsee::tables::FitPhase::kFitting,
                        actsee::tables::FitPhase::kCrossValidation}));
  EXPECT_EQ(last_fits, fit.report.cv.fits);

  // The pipeline's names for its inputs (relative to its run directory)
  // replace the paths in the provenance; nothing is written without out_path.
  o.out_path.clear();
  o.progress = nullptr;
  o.cross_validate = false;
  o.data_name = "data/calibration/calibration.h5";
  o.models_name = "models";
  const actsee::tables::FitDriverResult named =
      actsee::tables::FitTableFromFiles(o, actsee::core::Catalog::Default(), actsee::core::Shelf{});
  EXPECT_EQ(named.table.provenance().at("calibration.path"), "data/calibration/calibration.h5");
  EXPECT_EQ(named.table.provenance().at("model.directory"), "models");
  for (const char* key : {"calibration.content_hash", "calibration.missed_objects",
                          "model.manifest_hash", "model.training_content_hash"}) {
    EXPECT_EQ(named.table.provenance().at(key), fit.table.provenance().at(key)) << key;
  }
  EXPECT_EQ(named.report.cv.fits, 0);
}

TEST_F(TablesFitCommandTest, TheFitDriverRefusesBadOptionsBeforeReading) {
  actsee::tables::FitDriverOptions o;
  o.data_path = calib_path_;
  o.models_dir = models_;
  o.out_path = (dir_ / "bad.ptab").string();
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.folds = 1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "folds: must be between 2 and 100, got 1");
  try {
    actsee::tables::FitTableFromFiles(o, actsee::core::Catalog::Default(), actsee::core::Shelf{});
    ADD_FAILURE() << "no exception";
  } catch (const actsee::InputError& e) {
    EXPECT_STREQ(e.what(), "folds: must be between 2 and 100, got 1");
  }
  o.folds = 5;
  o.look_pair_scenes = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "look_pair_scenes: must be >= 0, got -1");
  o.look_pair_scenes = 0;
  o.confusable.tau = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "confusable tau: 0, expected in (0, 1)");
  o.confusable.tau = 0.3;
  o.models_dir.clear();
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "models: a model directory is required");
  // A model directory of another catalog's types: refused, nothing written.
  o.models_dir = models_;
  std::vector<actsee::core::ObjectType> types = actsee::core::Catalog::Default().types();
  types.back().name = "lime_block";
  const actsee::core::Catalog other(types);
  EXPECT_THROW(
      {
        try {
          actsee::tables::FitTableFromFiles(o, other, actsee::core::Shelf{});
        } catch (const actsee::InputError& e) {
          EXPECT_NE(std::string(e.what()).find("the model's types are not the catalog's"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      actsee::InputError);
  EXPECT_FALSE(fs::exists(o.out_path));
}

TEST_F(TablesFitCommandTest, RefusesTheSvmsTrainingSet) {
  const std::string out = (dir_ / "x.ptab").string();
  const Result same =
      RunActsee("tables fit --data " + train_path_ + " --models " + models_ + " --out " + out);
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.out.find("the file the SVM was trained on"), std::string::npos) << same.out;
  const std::string copy = (dir_ / "copy.h5").string();
  fs::copy_file(train_path_, copy);
  const Result copied =
      RunActsee("tables fit --data " + copy + " --models " + models_ + " --out " + out);
  EXPECT_EQ(copied.exit_code, 1);
  EXPECT_NE(copied.out.find("equals the SVM's training data"), std::string::npos) << copied.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TablesFitCommandTest, TheCalibrationSvmLoaderRefusesTheTrainingSet) {
  // tables::LoadCalibrationSvm: the one loader of the SVM for a calibration
  // set, which tables fit and bench/tables/bearing_probe call.
  actsee::models::ModelProvenance model;
  const std::string refused = actsee::testing::ErrorOf([&] {
    actsee::tables::LoadCalibrationSvm(models_, actsee::datagen::ReadDataset(train_path_), &model);
  });
  EXPECT_EQ(refused, train_path_ +
                         ": this is the file the SVM was trained on (training_data.path " +
                         train_path_ +
                         "); calibrate on a separate dataset (a calibration split), never the "
                         "training set");
  const auto svm = actsee::tables::LoadCalibrationSvm(
      models_, actsee::datagen::ReadDataset(calib_path_), &model);
  EXPECT_TRUE(svm.has_probability());
  EXPECT_EQ(model.training_data.path, train_path_);
}

TEST_F(TablesFitCommandTest, RefusesToReRenderADatasetWithoutADatagenRun) {
  // The synthetic set records no catalog ("{}"): the default look-pair fit
  // cannot re-render it and says how to fit without.
  const std::string out = (dir_ / "r.ptab").string();
  const Result r = RunActsee("tables fit --no-cross-validation --data " + calib_path_ +
                             " --models " + models_ + " --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(calib_path_ + ": /@"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("`--look-pair-scenes 0`"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TablesFitCommandTest, LearnsNotSeenFromTheMissedObjects) {
  auto calib = actsee::testing::Synthetic(1500, 2, /*noise=*/0.9);
  actsee::datagen::Dataset d = actsee::testing::DatasetOf(calib, 2);
  // 200 orange_blocks (type 2) at theta 4, cell 2 that no cluster showed.
  actsee::datagen::MissedTable& m = d.missed;
  for (int i = 0; i < 200; ++i) {
    m.scene_id.push_back(i % 100);
    m.type.push_back(2);
    m.theta_level.push_back(4);
    m.cell.push_back(2);
    m.occlusion_ratio.push_back(0.25f);
    m.region_ratio.push_back(0.25f);
    m.region_ratio.push_back(0.25f);
    m.visib_fract.push_back(0.0f);
    m.px_count_visib.push_back(0);
  }
  const std::string data = (dir_ / "missed.h5").string(), out = (dir_ / "m.ptab").string();
  actsee::datagen::WriteDataset(data, d);
  const Result r = RunActsee("tables fit --no-cross-validation --look-pair-scenes 0 --data " +
                             data + " --models " + models_ + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("200 missed objects"), std::string::npos) << r.out;
  const actsee::planner::ObservationTable table = actsee::planner::ReadObservationTable(out);
  EXPECT_EQ(table.provenance().at("calibration.missed_objects"), "200");
  // About 6 clusters against 200 misses in that row; none elsewhere.
  EXPECT_GT(table.NotSeenProbability(2, 4, 2), 0.5);
  EXPECT_LT(table.NotSeenProbability(3, 4, 2), 0.05);
  EXPECT_LT(table.NotSeenProbability(2, 9, 0), 0.2);
  // The two-tone boxes get region cells, the others whole-object levels.
  EXPECT_EQ(table.cells(0), 16);
  EXPECT_EQ(table.cells(2), 10);
}

TEST_F(TablesFitCommandTest, RefusesADatasetWithoutThePerRegionLabels) {
  const std::string old = (dir_ / "old.h5").string(), out = (dir_ / "o.ptab").string();
  fs::copy_file(calib_path_, old);
  const hid_t f = H5Fopen(old.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
  const std::int64_t v = 1;
  H5Awrite(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
  H5Fclose(f);
  const Result r = RunActsee("tables fit --data " + old + " --models " + models_ + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(old), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per-region occlusion labels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("regenerate it with `actsee datagen`"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
