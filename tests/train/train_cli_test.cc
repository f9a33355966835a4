// `actsee train svm|position` end to end on small synthetic HDF5 datasets:
// the model directory loads and predicts, the same seed rewrites the same
// bytes, and every bad input is one line on stderr with exit 1.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "tests/models/synthetic.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun Actsee(const std::string& args, const fs::path& dir) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const int status = std::system((std::string(ACTSEE_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
  auto read = [](const std::string& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

datagen::Dataset AsDataset(datagen::ClusterTable table, std::uint64_t seed) {
  datagen::Dataset d;
  d.seed = seed;
  d.tool_version = "test";
  d.type_names = {"pink_blue", "yellow_blue", "orange_block", "pink_cylinder", "green_block", "purple_cup"};
  d.config_yaml = "datagen: {}\n";
  d.config_hash = "0123456789abcdef";
  d.catalog_json = d.shelf_json = d.camera_json = "{}";
  d.clusters = std::move(table);
  std::int64_t last = d.clusters.scene_id.empty() ? 0 : d.clusters.scene_id.back() + 1;
  d.scene_begin = 0;
  d.scene_end = last;
  d.total_scenes = last;
  for (std::int64_t s = 0; s < last; ++s) {
    d.scenes.scene_id.push_back(s);
    d.scenes.object_count.push_back(3);
    d.scenes.cluster_count.push_back(3);
    d.scenes.missed_count.push_back(0);
    d.scenes.merged_count.push_back(0);
  }
  return d;
}

class TrainCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("actsee_train_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    datagen::WriteDataset((dir_ / "train.h5").string(), AsDataset(testing::Synthetic(300, 61, 0.5), 61));
    datagen::WriteDataset((dir_ / "test.h5").string(), AsDataset(testing::Synthetic(300, 62, 0.5), 62));
    datagen::WriteDataset((dir_ / "one.h5").string(),
                          AsDataset(testing::Synthetic(60, 63, 0.5, std::vector<int>{4}), 63));
    auto other = testing::Synthetic(60, 64, 0.5);
    other.spec.value_bins = 4;
    other.histogram.resize(other.rows() * other.spec.histogram_size(), 0.01f);
    datagen::WriteDataset((dir_ / "other_spec.h5").string(), AsDataset(other, 64));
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
  EXPECT_NE(run.out.find("target: accuracy >= 0.98 at occlusion level 0, theta level 0"), std::string::npos);
  EXPECT_NE(run.out.find("pink_blue->yellow_blue"), std::string::npos);
  for (const char* f : {"manifest.json", "colour_svm.model", "svm_cv_grid.json", "svm_cv_grid.png",
                        "svm_training.json"}) {
    EXPECT_TRUE(fs::exists(dir_ / "m1" / f)) << f;
  }
  const datagen::Dataset test = datagen::ReadDataset((dir_ / "test.h5").string());
  models::ModelProvenance p;
  const models::ColourSvm svm = models::ColourSvm::Load((dir_ / "m1").string(), test.clusters.spec, &p);
  EXPECT_EQ(p.type_names[0], "pink_blue");
  EXPECT_EQ(p.training_data.rows, 300u);
  EXPECT_EQ(p.training_data.content_hash, datagen::ReadDataset((dir_ / "train.h5").string()).content_hash);
  int correct = 0;
  for (std::size_t r = 0; r < test.clusters.rows(); ++r) {
    correct += svm.Predict(test.clusters.histogram.data() + r * svm.width()) == test.clusters.type[r];
  }
  EXPECT_GE(correct, 285);
  const auto report = nlohmann::json::parse(ReadAll(dir_ / "m1" / "svm_training.json"));
  EXPECT_EQ(report["test"]["rows"].get<int>(), 300);

  ASSERT_EQ(Actsee(Svm("m2"), dir_).code, 0);
  EXPECT_EQ(ReadAll(dir_ / "m1" / "colour_svm.model"), ReadAll(dir_ / "m2" / "colour_svm.model"));
  EXPECT_EQ(ReadAll(dir_ / "m1" / "svm_cv_grid.json"), ReadAll(dir_ / "m2" / "svm_cv_grid.json"));
}

TEST_F(TrainCliTest, PositionJoinsTheSameManifest) {
  ASSERT_EQ(Actsee(Svm("m3"), dir_).code, 0);
  const CliRun run = Actsee("train position --data " + (dir_ / "train.h5").string() + " --out " +
                             (dir_ / "m3").string() + " --test " + (dir_ / "test.h5").string(),
                         dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("target: mean error <= 1.0 cm at occlusion levels 0-2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("below the centroid baseline at every level with >= 50 clusters: met"), std::string::npos)
      << run.out;
  const auto manifest = nlohmann::json::parse(ReadAll(dir_ / "m3" / "manifest.json"));
  EXPECT_TRUE(manifest.contains("colour_svm"));
  EXPECT_TRUE(manifest.contains("position_regressor"));
  EXPECT_NO_THROW(models::ColourSvm::Load((dir_ / "m3").string()));
  EXPECT_NO_THROW(models::PositionRegressor::Load((dir_ / "m3").string()));
}

TEST_F(TrainCliTest, BadInputIsOneLineAndExitOne) {
  auto expect_error = [&](const std::string& args, const std::string& message, int code = 1) {
    const CliRun run = Actsee(args, dir_);
    EXPECT_EQ(run.code, code) << args;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  };
  expect_error("train svm --data " + (dir_ / "missing.h5").string() + " --out " + (dir_ / "x").string(),
               "missing.h5");
  expect_error("train svm --data " + (dir_ / "one.h5").string() + " --out " + (dir_ / "x").string() +
                   " --folds 3 --grid coarse",
               "1 class(es)");
  expect_error(Svm("x", "--test " + (dir_ / "other_spec.h5").string()),
               "feature spec differs from the training data");
  expect_error(Svm("x", "--test " + (dir_ / "other_spec.h5").string()), "feature_spec.value_bins: model has 2, data has 4");
  EXPECT_FALSE(fs::exists(dir_ / "x" / "manifest.json"));  // nothing half-written
  expect_error(Svm("x", "--grid medium"), "--grid", 2);
  std::ofstream(dir_ / "garbage.h5") << "not hdf5";
  expect_error("train position --data " + (dir_ / "garbage.h5").string() + " --out " + (dir_ / "x").string(),
               "garbage.h5");
}

}  // namespace
}  // namespace actsee
