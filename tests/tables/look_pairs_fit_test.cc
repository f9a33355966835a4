// `actsee tables fit` with the look concentration from repeated looks at the
// calibration run's views (tables/look_pairs.h), on a small calibration set
// made by `actsee datagen` here: the same bytes on 1 and 2 threads, the
// table's a is EstimateConcentrationFromPairs' of the re-rendered looks,
// `--look-pair-scenes 0` is the across-view fit (FitConcentrations) with the
// same probabilities and counts, and bad values and data that cannot be
// re-rendered, a bad camera_json among them, are refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>

#include "core/catalog.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "planner/table_reader.h"
#include "tables/calibration_input.h"
#include "tables/concentration.h"
#include "tables/look_pairs.h"
#include "tests/support/bad_world_json.h"
#include "tests/support/error_of.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using Result = ::actsee::testing::CommandResult;
Result RunActsee(const std::string& args) { return ::actsee::testing::RunActseeMerged(args); }

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class LookPairsFitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(::actsee::testing::MakeTempDirectory("actsee_look_pairs_fit_test"));
    const std::string config = std::string(ACTSEE_SOURCE_DIR) + "/configs/datagen.yaml";
    const std::string train = (*dir_ / "train.h5").string();
    calib_ = new std::string((*dir_ / "calib.h5").string());
    models_ = new std::string((*dir_ / "models").string());
    for (const auto& [path, scenes, seed] :
         {std::tuple<std::string, int, int>{train, 40, 11}, {*calib_, 48, 12}}) {
      const Result r =
          RunActsee("datagen --config " + config + " --scenes " + std::to_string(scenes) +
                    " --seed " + std::to_string(seed) + " --threads 2 --out " + path);
      ASSERT_EQ(r.exit_code, 0) << r.out;
    }
    const actsee::datagen::Dataset t = actsee::datagen::ReadDataset(train);
    const actsee::models::ColourSvm svm = actsee::models::ColourSvm::Fit(
        t.clusters.histogram, t.clusters.spec.histogram_size(), t.clusters.type, 6, {});
    actsee::models::ModelProvenance p;
    p.feature_spec = t.clusters.spec;
    p.type_names = actsee::core::Catalog::Default().Names();
    p.training_data = {train, t.clusters.rows(), t.content_hash};
    svm.Save(*models_, p);
  }
  static void TearDownTestSuite() {
    if (std::getenv("ACTSEE_KEEP_TEST_FILES") == nullptr) fs::remove_all(*dir_);
    delete dir_;
    delete calib_;
    delete models_;
  }
  std::string Fit(const std::string& extra, const std::string& name) {
    const std::string out = (*dir_ / name).string();
    const Result r = RunActsee("tables fit --no-cross-validation --data " + *calib_ + " --models " +
                               *models_ + " --out " + out + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return out;
  }
  // `tables fit` of `d` written to NAME.h5, with and without the look-pair
  // re-render: exit 1, the one line "actsee: NAME.h5: " + `message`, no table.
  static void ExpectFitRefuses(const actsee::datagen::Dataset& d, const std::string& name,
                               const std::string& message) {
    const std::string path = (*dir_ / (name + ".h5")).string();
    const std::string out = (*dir_ / (name + ".ptab")).string();
    actsee::datagen::WriteDataset(path, d);
    for (const char* extra : {"", " --look-pair-scenes 0"}) {
      const Result r = RunActsee("tables fit --no-cross-validation --data " + path + " --models " +
                                 *models_ + " --out " + out + extra);
      EXPECT_EQ(r.exit_code, 1) << r.out;
      EXPECT_EQ(r.out, "actsee: " + path + ": " + message + "\n") << r.out;
      EXPECT_FALSE(fs::exists(out));
    }
  }
  static fs::path* dir_;
  static std::string* calib_;
  static std::string* models_;
};

fs::path* LookPairsFitTest::dir_ = nullptr;
std::string* LookPairsFitTest::calib_ = nullptr;
std::string* LookPairsFitTest::models_ = nullptr;

TEST_F(LookPairsFitTest, FitsTheLookConcentrationFromRepeatedLooks) {
  // The default re-renders min(10000, 48) scenes; the table does not depend
  // on the thread count.
  const std::string one = Fit("--threads 1", "one.ptab");
  const std::string two = Fit("--threads 2", "two.ptab");
  ASSERT_FALSE(::actsee::testing::ReadFile(one).empty());
  EXPECT_EQ(::actsee::testing::ReadFile(one), ::actsee::testing::ReadFile(two));
  const actsee::planner::ObservationTable pairs = actsee::planner::ReadObservationTable(one);
  EXPECT_EQ(pairs.provenance().at("fit.concentration_method"), "look_pairs");
  EXPECT_EQ(pairs.provenance().at("fit.concentration_look_pair_scenes"), "48");

  // The table's a is the library's pair estimate of the re-rendered looks.
  const actsee::datagen::Dataset data = actsee::datagen::ReadDataset(*calib_);
  const actsee::models::ColourSvm svm =
      actsee::models::ColourSvm::Load(*models_, data.clusters.spec);
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const actsee::tables::TableShape shape = actsee::tables::ShapeForCatalog(catalog, 10);
  actsee::tables::LookPairOptions o;
  o.scenes = 48;
  const actsee::tables::LookPairs looks =
      actsee::tables::RenderCalibrationLookPairs(data, svm, shape, o);
  EXPECT_GT(looks.views.size(), 150u);
  const actsee::tables::ConcentrationFit by_pairs =
      actsee::tables::EstimateConcentrationFromPairs(looks.views, shape, {});
  const std::vector<actsee::tables::CalibrationCluster> clusters =
      actsee::tables::ClustersFromDataset(data.clusters, svm.PredictProba(data.clusters),
                                          svm.num_types(), data.missed);
  const actsee::tables::ConcentrationFit across =
      actsee::tables::FitConcentrations(clusters, shape, {});
  // Look 1 of each scene is the calibration set's scene.
  ASSERT_EQ(looks.look1.size(), clusters.size());
  for (std::size_t r = 0; r < shape.rows(); ++r) {
    ASSERT_EQ(pairs.concentrations()[r], static_cast<float>(by_pairs.concentrations[r])) << r;
  }

  // --look-pair-scenes 0: the across-view fit; the same probabilities and
  // counts, other concentrations, and the pooled a of the two-tone boxes
  // (type 0, pink_blue; 1, yellow_blue) differs.
  const actsee::planner::ObservationTable views =
      actsee::planner::ReadObservationTable(Fit("--look-pair-scenes 0", "across.ptab"));
  EXPECT_EQ(views.provenance().at("fit.concentration_method"), "across_views");
  EXPECT_EQ(views.provenance().at("fit.concentration_look_pair_scenes"), "0");
  EXPECT_EQ(views.probabilities(), pairs.probabilities());
  EXPECT_EQ(views.counts(), pairs.counts());
  for (std::size_t r = 0; r < shape.rows(); ++r) {
    ASSERT_EQ(views.concentrations()[r], static_cast<float>(across.concentrations[r])) << r;
  }
  EXPECT_NE(views.concentrations(), pairs.concentrations());
  for (int t : {0, 1}) {
    ASSERT_TRUE(by_pairs.informed[t] && across.informed[t]) << t;
    EXPECT_NE(by_pairs.pooled[t], across.pooled[t]) << t;
  }
  EXPECT_NE(views.provenance().at("fit.concentration_pooled"),
            pairs.provenance().at("fit.concentration_pooled"));
  // Every other provenance key is the same, but for the confusable
  // weights' outcomes, which the concentrations' Beta tails decide.
  auto rest = [](std::map<std::string, std::string> p) {
    for (const char* key :
         {"fit.concentration_method", "fit.concentration_look_pair_scenes",
          "fit.concentration_pooled", "fit.confusable_pooled", "fit.confusable_uncapped",
          "fit.confusable_capped", "fit.confusable_p", "fit.confusable_significant"}) {
      p.erase(key);
    }
    return p;
  };
  EXPECT_EQ(rest(views.provenance()), rest(pairs.provenance()));
}

TEST_F(LookPairsFitTest, BadValuesAreUsageErrors) {
  for (const char* value : {"-1", "1.5", "ten", ""}) {
    const std::string out = (*dir_ / "bad.ptab").string();
    const Result r = RunActsee("tables fit --data " + *calib_ + " --models " + *models_ +
                               " --out " + out + " --look-pair-scenes '" + value + "'");
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.out;
    EXPECT_NE(r.out.find("--look-pair-scenes"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(LookPairsFitTest, DataThatCannotBeReRenderedIsRefusedInOneLine) {
  const actsee::datagen::Dataset data = actsee::datagen::ReadDataset(*calib_);
  struct Case {
    std::string name, needle;
    void (*damage)(actsee::datagen::Dataset*);
  };
  const Case cases[] = {
      {"config.h5", "/@config_yaml",
       [](actsee::datagen::Dataset* d) { d->config_yaml = "sampler: {objects: [1\n"; }},
      {"empty_config.h5", "/@config_yaml: empty",
       [](actsee::datagen::Dataset* d) { d->config_yaml = "\n"; }},
      {"catalog.h5", "/@catalog_json",
       [](actsee::datagen::Dataset* d) { d->catalog_json = "{\"types\": 3}"; }},
      // Another seed's scenes are not the file's: re-rendered, they differ.
      {"seed.h5", "scene 0: re-rendered from the file's attributes",
       [](actsee::datagen::Dataset* d) { d->seed = 99; }},
  };
  for (const Case& c : cases) {
    actsee::datagen::Dataset d = data;
    c.damage(&d);
    const std::string path = (*dir_ / c.name).string(), out = (*dir_ / "refused.ptab").string();
    actsee::datagen::WriteDataset(path, d);
    const Result r = RunActsee("tables fit --no-cross-validation --data " + path + " --models " +
                               *models_ + " --out " + out);
    EXPECT_EQ(r.exit_code, 1) << c.name << ": " << r.out;
    EXPECT_EQ(Lines(r.out), 1) << r.out;
    EXPECT_EQ(r.out.find("actsee: " + path + ": "), 0u) << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("`--look-pair-scenes 0`"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
    // Without re-rendering, the same file fits.
    EXPECT_EQ(RunActsee("tables fit --no-cross-validation --look-pair-scenes 0 --data " + path +
                        " --models " + *models_ + " --out " + out)
                  .exit_code,
              0)
        << c.name;
    fs::remove(out);
  }
}

// Both readers' callers of a dataset's camera_json go through the one
// reader (datagen::CameraFromJson) on a real calibration set: the look-pair
// re-render and the fit's region-cell check refuse each kind of bad value in
// one line naming the file, /@camera_json and the key; the command line
// refuses it even without re-rendering (the check reads the camera first).
TEST_F(LookPairsFitTest, EveryKindOfBadCameraJsonIsRefusedInOneLineByBothCallers) {
  const actsee::datagen::Dataset data = actsee::datagen::ReadDataset(*calib_);
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  EXPECT_NO_THROW(actsee::tables::CheckRegionCellsCamera(data, catalog));  // datagen's own
  const actsee::models::ColourSvm svm =
      actsee::models::ColourSvm::Load(*models_, data.clusters.spec);
  const actsee::tables::TableShape shape = actsee::tables::ShapeForCatalog(catalog, 10);
  actsee::tables::LookPairOptions o;
  o.scenes = 1;
  for (const actsee::testing::BadCameraJson& c : actsee::testing::BadCameraJsons()) {
    actsee::datagen::Dataset d = data;
    d.camera_json = c.text;
    const std::string named = *calib_ + ": /@camera_json: " + c.message;
    const std::string by_look_pairs = actsee::testing::ErrorOf(
        [&] { actsee::tables::RenderCalibrationLookPairs(d, svm, shape, o); });
    EXPECT_EQ(by_look_pairs.rfind(named + "; ", 0), 0u) << by_look_pairs;
    EXPECT_NE(by_look_pairs.find("`--look-pair-scenes 0`"), std::string::npos) << by_look_pairs;
    EXPECT_EQ(Lines(by_look_pairs), 0) << by_look_pairs;
    EXPECT_EQ(actsee::testing::ErrorOf([&] { actsee::tables::CheckRegionCellsCamera(d, catalog); }),
              named);
  }
  actsee::datagen::Dataset d = data;
  d.camera_json = actsee::testing::CameraJsonWith([](nlohmann::json& j) { j.erase("fy"); });
  ExpectFitRefuses(d, "camera", "/@camera_json: missing 'fy'");
  // A value out of range is refused as one line too, with or without the
  // re-render.
  d.camera_json = actsee::testing::CameraJsonWith([](nlohmann::json& j) { j["width_px"] = 0; });
  ExpectFitRefuses(d, "camera_range", "/@camera_json: width_px: must be in 1..16384, got 0");
}

// The same for the shelf: the look-pair re-render reads shelf_json through
// its one reader (datagen::ShelfFromJson), which refuses each kind of bad
// value, out of range included, in one line naming the file, /@shelf_json
// and the key; so does the command line, whose dataset reader reads it
// there before anything else (so without the re-render's hint).
TEST_F(LookPairsFitTest, EveryKindOfBadShelfJsonIsRefusedInOneLine) {
  const actsee::datagen::Dataset data = actsee::datagen::ReadDataset(*calib_);
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const actsee::models::ColourSvm svm =
      actsee::models::ColourSvm::Load(*models_, data.clusters.spec);
  const actsee::tables::TableShape shape = actsee::tables::ShapeForCatalog(catalog, 10);
  actsee::tables::LookPairOptions o;
  o.scenes = 1;
  for (const actsee::testing::BadWorldJson& c : actsee::testing::BadShelfJsons()) {
    actsee::datagen::Dataset d = data;
    d.shelf_json = c.text;
    const std::string by_look_pairs = actsee::testing::ErrorOf(
        [&] { actsee::tables::RenderCalibrationLookPairs(d, svm, shape, o); });
    const std::string named = *calib_ + ": /@shelf_json: " + c.message;
    EXPECT_EQ(by_look_pairs.rfind(named + "; ", 0), 0u) << by_look_pairs;
    EXPECT_EQ(Lines(by_look_pairs), 0) << by_look_pairs;
  }
  actsee::datagen::Dataset d = data;
  d.shelf_json = actsee::testing::ShelfJsonWith([](nlohmann::json& j) { j["cells_x"] = 0; });
  ExpectFitRefuses(d, "shelf", "/@shelf_json: cells_x: must be in 1..1000, got 0");
}

}  // namespace
