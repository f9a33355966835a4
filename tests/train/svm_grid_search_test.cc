// The CV grid search: folds grouped by scene (no scene on both sides of a
// split, so near-copies cannot leak), the search finds the accurate region
// and not the underfitting corner, the fine stage refines around the best,
// and results do not depend on the thread count.
#include "train/svm_grid_search.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>

#include "core/error.h"
#include "tests/models/synthetic.h"
#include "train/out_of_fold.h"

namespace actsee::train {
namespace {

SvmGridOptions SmallGrid() {
  SvmGridOptions o;
  o.folds = 3;
  o.seed = 5;
  return o;
}

TEST(SearchSvmGrid, FoldsAreGroupedByScene) {
  // Scenes of 1 to 5 rows, in no order: every scene's rows share one fold,
  // and the folds are the out-of-fold targets' (SceneGroupedFolds).
  auto t = testing::Synthetic(150, 30, 0.5);
  for (std::size_t r = 0; r < t.rows(); ++r)
    t.scene_id[r] = static_cast<std::int64_t>((r * 7) % 40);
  SvmGridOptions o = SmallGrid();
  o.fine = false;
  o.log2_c_end = 3;
  o.log2_gamma_begin = -3;
  const SvmGridResult grid = SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
  ASSERT_EQ(grid.fold.size(), t.rows());
  std::map<std::int64_t, std::set<int>> folds_of_scene;
  for (std::size_t r = 0; r < t.rows(); ++r) folds_of_scene[t.scene_id[r]].insert(grid.fold[r]);
  for (const auto& [scene, folds] : folds_of_scene)
    EXPECT_EQ(folds.size(), 1u) << "scene " << scene;
  EXPECT_EQ(grid.fold, SceneGroupedFolds(t.scene_id, o.folds, o.seed));
  EXPECT_EQ(std::set<int>(grid.fold.begin(), grid.fold.end()).size(), 3u);
  o.seed = 6;
  EXPECT_NE(SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o).fold, grid.fold);
}

TEST(SearchSvmGrid, TwinRowsOfOneSceneDoNotLeakAcrossFolds) {
  // Each scene holds two copies of one random histogram with a random type:
  // nothing generalises from scene to scene. Split across folds, a scene's
  // twin would be in the training fold and a small-gamma, large-C SVM would
  // score it right nearly every time; held out together, the search can do
  // no better than about chance (1/6).
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> type(0, 5);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<float> histograms;
  std::vector<std::int32_t> types;
  std::vector<std::int64_t> scenes;
  for (std::int64_t s = 0; s < 60; ++s) {
    std::vector<float> h(32);
    for (float& v : h) v = value(rng);
    const int y = type(rng);
    for (int copy = 0; copy < 2; ++copy) {
      histograms.insert(histograms.end(), h.begin(), h.end());
      types.push_back(y);
      scenes.push_back(s);
    }
  }
  SvmGridOptions o = SmallGrid();
  o.fine = false;
  o.threads = 2;
  const SvmGridResult grid = SearchSvmGrid(histograms, 32, types, scenes, 6, o);
  EXPECT_LT(grid.best.cv_accuracy(), 0.45)
      << "log2 C " << grid.best.log2_c << ", log2 gamma " << grid.best.log2_gamma;
  // The control: the same rows, each its own "scene" (folds blind to the
  // scenes, as the stratified folds were): a row's twin is in its training
  // folds two times in three, and the search scores about 2/3 + 1/18.
  std::vector<std::int64_t> own(scenes.size());
  for (std::size_t r = 0; r < own.size(); ++r) own[r] = static_cast<std::int64_t>(r);
  EXPECT_GT(SearchSvmGrid(histograms, 32, types, own, 6, o).best.cv_accuracy(), 0.6);
}

TEST(SearchSvmGrid, FindsTheAccurateRegionAndRefinesAroundIt) {
  const auto t = testing::Synthetic(180, 31, 0.5);
  const SvmGridResult grid =
      SearchSvmGrid(t.histogram, t.spec.histogram_size(), t.type, t.scene_id, 6, SmallGrid());
  int coarse = 0, fine = 0;
  const GridPoint* corner = nullptr;
  double max_accuracy = 0;
  for (const GridPoint& p : grid.points) {
    (p.stage == "coarse" ? coarse : fine) += 1;
    EXPECT_EQ(p.rows, 180);
    if (p.log2_c == -5 && p.log2_gamma == -15) corner = &p;
    max_accuracy = std::max(max_accuracy, p.cv_accuracy());
    if (p.stage == "fine") {
      EXPECT_LE(std::abs(p.log2_c - grid.points[0].log2_c) + 0.0, 100.0);
    }
  }
  EXPECT_EQ(coarse, 11 * 10);  // the libsvm guide's coarse grid
  EXPECT_GT(fine, 0);
  ASSERT_NE(corner, nullptr);
  EXPECT_EQ(grid.best.cv_accuracy(), max_accuracy);
  EXPECT_GE(grid.best.cv_accuracy(), 0.95);
  // Heavy regularisation with a tiny gamma cannot separate six classes.
  EXPECT_LT(corner->cv_accuracy(), 0.5);
  EXPECT_GT(grid.best.log2_c, -5);
  // Fine points lie within the radius of the best coarse point.
  GridPoint best_coarse = grid.points[0];
  for (const GridPoint& p : grid.points) {
    if (p.stage == "coarse" && p.correct > best_coarse.correct) best_coarse = p;
  }
  for (const GridPoint& p : grid.points) {
    if (p.stage != "fine") continue;
    EXPECT_LE(std::abs(p.log2_c - best_coarse.log2_c), 2.0 + 1e-9);
    EXPECT_LE(std::abs(p.log2_gamma - best_coarse.log2_gamma), 2.0 + 1e-9);
  }
}

TEST(SearchSvmGrid, ResultsDoNotDependOnTheThreadCount) {
  const auto t = testing::Synthetic(120, 32, 0.7);
  SvmGridOptions o = SmallGrid();
  o.log2_c_end = 7;
  o.log2_gamma_begin = -7;
  const SvmGridResult one = SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
  o.threads = 3;
  int calls = 0;
  o.progress = [&calls](int, int, const std::string&) { ++calls; };
  const SvmGridResult three = SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
  ASSERT_EQ(one.points.size(), three.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    EXPECT_EQ(one.points[i].correct, three.points[i].correct) << i;
    EXPECT_EQ(one.points[i].log2_c, three.points[i].log2_c);
  }
  EXPECT_EQ(calls, static_cast<int>(three.points.size()) * o.folds);
  EXPECT_EQ(GridToJson(one, o), GridToJson(three, o));
}

TEST(SearchSvmGrid, LinearKernelSearchesCOnly) {
  const auto t = testing::Synthetic(120, 33, 0.5);
  SvmGridOptions o = SmallGrid();
  o.kernel = models::SvmKernel::kLinear;
  const SvmGridResult grid = SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
  std::set<double> cs;
  for (const GridPoint& p : grid.points) {
    EXPECT_EQ(p.log2_gamma, 0.0);
    cs.insert(p.log2_c);
  }
  EXPECT_EQ(cs.size(), grid.points.size());
  EXPECT_GE(grid.best.cv_accuracy(), 0.9);
}

TEST(SearchSvmGrid, JsonAndHeatmapDescribeTheGrid) {
  const auto t = testing::Synthetic(90, 34, 0.5);
  SvmGridOptions o = SmallGrid();
  o.fine = false;
  const SvmGridResult grid = SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
  const auto json = nlohmann::json::parse(GridToJson(grid, o));
  EXPECT_EQ(json["points"].size(), grid.points.size());
  EXPECT_EQ(json["best"]["cv_accuracy"].get<double>(), grid.best.cv_accuracy());
  EXPECT_EQ(json["folds"].get<int>(), 3);
  const std::string png = GridHeatmapPng(grid, o.kernel);
  const cv::Mat image =
      cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(image.cols, 22 * 28);  // 22 log2 units of C at 28 px each
  EXPECT_GT(image.rows, 20 * 28);
}

// A fit that refuses its data on a worker thread reaches the caller as an
// InputError (it used to end the process in std::terminate).
TEST(SearchSvmGrid, AWorkerThreadsRefusalIsAnInputError) {
  datagen::ClusterTable t = testing::Synthetic(90, 12);
  t.histogram[5] = std::numeric_limits<float>::quiet_NaN();
  SvmGridOptions o = SmallGrid();
  o.fine = false;
  o.threads = 2;
  try {
    SearchSvmGrid(t.histogram, t.spec.histogram_size(), t.type, t.scene_id, 6, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
  }
}

TEST(SearchSvmGrid, BadOptionsAndDataAreInputErrors) {
  const auto t = testing::Synthetic(30, 35);
  SvmGridOptions o = SmallGrid();
  o.folds = 1;
  EXPECT_THROW(SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o), InputError);
  o = SmallGrid();
  EXPECT_THROW(SearchSvmGrid(t.histogram, 31, t.type, t.scene_id, 6, o), InputError);
  o.folds = 50;
  EXPECT_THROW(SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o), InputError);
  // 30 rows but 10 scenes (synthetic: three rows a scene): 12 folds cannot
  // be grouped by scene.
  o.folds = 12;
  try {
    SearchSvmGrid(t.histogram, 32, t.type, t.scene_id, 6, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 scenes cannot make 12 folds"), std::string::npos)
        << e.what();
  }
  o = SmallGrid();
  const std::vector<std::int64_t> short_scenes(t.scene_id.begin(), t.scene_id.end() - 1);
  EXPECT_THROW(SearchSvmGrid(t.histogram, 32, t.type, short_scenes, 6, o), InputError);
}

}  // namespace
}  // namespace actsee::train
