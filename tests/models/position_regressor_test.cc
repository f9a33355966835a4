// PositionRegressor: beats the centroid baseline on synthetic clusters whose
// centroid is biased the way a camera's view biases it, reloads to identical
// predictions, and rejects malformed tree files and manifests.
#include "models/position_regressor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "tests/models/synthetic.h"
#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee::models {
namespace {

namespace fs = std::filesystem;

double MeanError(const std::vector<PositionCm>& p, const datagen::ClusterTable& t) {
  double sum = 0;
  for (std::size_t r = 0; r < t.rows(); ++r)
    sum += std::hypot(p[r].x - t.x_cm[r], p[r].y - t.y_cm[r]);
  return sum / t.rows();
}

using ::actsee::testing::ErrorOf;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class PositionRegressorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::actsee::testing::MakeTempDirectory("actsee_position_test");
    train_ = testing::Synthetic(800, 21);
    test_ = testing::Synthetic(400, 22);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  datagen::ClusterTable train_, test_;
};

TEST_F(PositionRegressorTest, BeatsTheCentroidBaseline) {
  const PositionRegressor model = PositionRegressor::Fit(train_, {}, {});
  std::vector<PositionCm> baseline;
  for (std::size_t r = 0; r < test_.rows(); ++r)
    baseline.push_back(PositionRegressor::Centroid(test_, r));
  const double baseline_error = MeanError(baseline, test_);
  const double model_error = MeanError(model.Predict(test_), test_);
  EXPECT_GT(baseline_error, 1.0);  // the synthetic bias is real
  EXPECT_LT(model_error, 0.5 * baseline_error);
  EXPECT_LT(model_error, 0.5);
  std::cout << "mean error: centroid " << baseline_error << " cm, trees " << model_error << " cm\n";
}

TEST_F(PositionRegressorTest, ARowSubsetTrainsOnThoseRowsOnly) {
  std::vector<std::size_t> few = {0, 1, 2, 3};
  const PositionRegressor small = PositionRegressor::Fit(train_, few, {});
  const PositionRegressor all = PositionRegressor::Fit(train_, {}, {});
  EXPECT_GT(MeanError(small.Predict(test_), test_), MeanError(all.Predict(test_), test_));
}

TEST_F(PositionRegressorTest, SaveThenLoadPredictsIdentically) {
  PositionRegressorOptions o;
  o.max_depth = 9;
  o.min_sample_count = 3;
  const PositionRegressor model = PositionRegressor::Fit(train_, {}, o);
  ModelProvenance p;
  p.training_data = {"train.h5", train_.rows(), "abc"};
  model.Save(dir_.string(), p);
  ModelProvenance back;
  const PositionRegressor loaded = PositionRegressor::Load(dir_.string(), train_.spec, &back);
  EXPECT_EQ(loaded.options().max_depth, 9);
  EXPECT_EQ(loaded.options().min_sample_count, 3);
  EXPECT_EQ(back.training_data.content_hash, "abc");
  const auto a = model.Predict(test_);
  const auto b = loaded.Predict(test_);
  for (std::size_t r = 0; r < a.size(); ++r) {
    ASSERT_EQ(a[r].x, b[r].x) << r;
    ASSERT_EQ(a[r].y, b[r].y) << r;
  }
  EXPECT_EQ(model.TreesText(), loaded.TreesText());
  // Same data and options: the same bytes.
  EXPECT_EQ(PositionRegressor::Fit(train_, {}, o).TreesText(), model.TreesText());
}

TEST_F(PositionRegressorTest, BadFilesAndMismatchesAreInputErrors) {
  const PositionRegressor model = PositionRegressor::Fit(train_, {}, {});
  const std::string text = model.TreesText();
  auto parse = [&](const std::string& t) {
    return ErrorOf([&] { PositionRegressor::FromTreesText(t, "p.yml", train_.spec, {}); });
  };
  EXPECT_EQ(parse(text), "(no InputError)");
  EXPECT_NE(parse("not: [valid").find("p.yml"), std::string::npos);
  EXPECT_NE(parse("%YAML:1.0\nwidth: 3\n").find("p.yml: width: expected 36"), std::string::npos)
      << parse("%YAML:1.0\nwidth: 3\n");
  for (std::size_t cut : {text.size() / 3, text.size() / 2, text.size() * 9 / 10}) {
    EXPECT_NE(parse(text.substr(0, cut)), "(no InputError)") << cut;
  }
  ModelProvenance p;
  model.Save(dir_.string(), p);
  datagen::FeatureSpec other = train_.spec;
  other.occupancy_nz = 3;
  EXPECT_NE(ErrorOf([&] { PositionRegressor::Load(dir_.string(), other); })
                .find("position_regressor: feature spec does not match the data: "
                      "feature_spec.occupancy_nz: model "
                      "has 2, data has 3"),
            std::string::npos);
  {
    std::ofstream out(dir_ / "position_trees.yml", std::ios::app);
    out << "# edited\n";
  }
  EXPECT_NE(
      ErrorOf([&] { PositionRegressor::Load(dir_.string()); }).find("is corrupt or was replaced"),
      std::string::npos);
  fs::remove(dir_ / "position_trees.yml");
  EXPECT_NE(
      ErrorOf([&] { PositionRegressor::Load(dir_.string()); }).find("position_trees.yml: missing"),
      std::string::npos);
  // The manifest's other sections survive; a missing section is named.
  EXPECT_NE(ReadAll((dir_ / "manifest.json").string()).find("position_regressor"),
            std::string::npos);
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  std::ofstream(dir_ / "manifest.json") << R"({"format": "actsee-models", "format_version": 2})";
  EXPECT_NE(
      ErrorOf([&] { PositionRegressor::Load(dir_.string()); }).find("position_regressor: missing"),
      std::string::npos);
  auto bad = train_;
  bad.geometry.pop_back();
  EXPECT_NE(ErrorOf([&] {
              PositionRegressor::Fit(bad, {}, {});
            }).find("geometry: expected 800 x 4 values"),
            std::string::npos);
  PositionRegressorOptions o;
  o.max_depth = 30;
  EXPECT_NE(ErrorOf([&] {
              PositionRegressor::Fit(train_, {}, o);
            }).find("max_depth: must be in [1, 25], got 30"),
            std::string::npos);
}

}  // namespace
}  // namespace actsee::models
