// The CV grid search: stratified folds, the search finds the accurate region
// and not the underfitting corner, the fine stage refines around the best,
// and results do not depend on the thread count.
#include "train/svm_grid_search.h"

#include <limits>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "tests/models/synthetic.h"

namespace actsee::train {
namespace {

SvmGridOptions SmallGrid() {
  SvmGridOptions o;
  o.folds = 3;
  o.seed = 5;
  return o;
}

TEST(StratifiedFolds, EachFoldGetsItsShareOfEveryClass) {
  std::vector<std::int32_t> types;
  for (int i = 0; i < 100; ++i) types.push_back(i % 3 == 0 ? 0 : (i % 3 == 1 ? 1 : 2));
  for (int i = 0; i < 11; ++i) types.push_back(3);
  const std::vector<int> fold = StratifiedFolds(types, 5, 9);
  std::map<std::pair<int, int>, int> count;
  std::map<int, int> per_fold;
  for (std::size_t r = 0; r < types.size(); ++r) {
    ASSERT_GE(fold[r], 0);
    ASSERT_LT(fold[r], 5);
    ++count[{types[r], fold[r]}];
    ++per_fold[fold[r]];
  }
  for (int t = 0; t < 4; ++t) {
    int lo = 1 << 30, hi = 0;
    for (int k = 0; k < 5; ++k) {
      lo = std::min(lo, count[{t, k}]);
      hi = std::max(hi, count[{t, k}]);
    }
    EXPECT_LE(hi - lo, 1) << "type " << t;
  }
  for (const auto& [k, n] : per_fold) EXPECT_NEAR(n, 111 / 5.0, 1.0) << k;
  EXPECT_EQ(StratifiedFolds(types, 5, 9), fold);
  EXPECT_NE(StratifiedFolds(types, 5, 10), fold);
  EXPECT_THROW(StratifiedFolds(types, 1, 9), InputError);
}

TEST(SearchSvmGrid, FindsTheAccurateRegionAndRefinesAroundIt) {
  const auto t = testing::Synthetic(180, 31, 0.5);
  const SvmGridResult grid = SearchSvmGrid(t.histogram, t.spec.histogram_size(), t.type, 6, SmallGrid());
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
  const SvmGridResult one = SearchSvmGrid(t.histogram, 32, t.type, 6, o);
  o.threads = 3;
  int calls = 0;
  o.progress = [&calls](int, int, const std::string&) { ++calls; };
  const SvmGridResult three = SearchSvmGrid(t.histogram, 32, t.type, 6, o);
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
  const SvmGridResult grid = SearchSvmGrid(t.histogram, 32, t.type, 6, o);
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
  const SvmGridResult grid = SearchSvmGrid(t.histogram, 32, t.type, 6, o);
  const auto json = nlohmann::json::parse(GridToJson(grid, o));
  EXPECT_EQ(json["points"].size(), grid.points.size());
  EXPECT_EQ(json["best"]["cv_accuracy"].get<double>(), grid.best.cv_accuracy());
  EXPECT_EQ(json["folds"].get<int>(), 3);
  const std::string png = GridHeatmapPng(grid, o.kernel);
  const cv::Mat image = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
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
    SearchSvmGrid(t.histogram, t.spec.histogram_size(), t.type, 6, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
  }
}

TEST(SearchSvmGrid, BadOptionsAndDataAreInputErrors) {
  const auto t = testing::Synthetic(30, 35);
  SvmGridOptions o = SmallGrid();
  o.folds = 1;
  EXPECT_THROW(SearchSvmGrid(t.histogram, 32, t.type, 6, o), InputError);
  o = SmallGrid();
  EXPECT_THROW(SearchSvmGrid(t.histogram, 31, t.type, 6, o), InputError);
  o.folds = 50;
  EXPECT_THROW(SearchSvmGrid(t.histogram, 32, t.type, 6, o), InputError);
}

}  // namespace
}  // namespace actsee::train
