// Out-of-fold predictions: folds grouped by scene never split a scene, the
// predictions are those of models that did not see the row's scene (a
// memorising model is at chance on labels that are random per scene), and
// they equal a direct refit per fold.
#include "train/out_of_fold.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "core/error.h"
#include "tests/models/synthetic.h"
#include "train/position_training.h"
#include "train/svm_training.h"

namespace actsee::train {
namespace {

std::vector<std::size_t> AllRows(const datagen::ClusterTable& t) {
  std::vector<std::size_t> rows(t.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = r;
  return rows;
}

TEST(SceneGroupedFolds, NeverSplitsASceneAndKeepsFoldsEven) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> clusters(1, 8);
  std::vector<std::int64_t> scenes;
  for (std::int64_t s = 0; s < 200; ++s) {
    for (int k = clusters(rng); k > 0; --k) scenes.push_back(1000 + 7 * s);
  }
  std::shuffle(scenes.begin(), scenes.end(), rng);  // a scene's rows need not be adjacent
  const std::vector<int> fold = SceneGroupedFolds(scenes, 5, 11);
  ASSERT_EQ(fold.size(), scenes.size());
  std::map<std::int64_t, std::set<int>> folds_of_scene;
  std::vector<int> size(5, 0);
  for (std::size_t i = 0; i < fold.size(); ++i) {
    ASSERT_GE(fold[i], 0);
    ASSERT_LT(fold[i], 5);
    folds_of_scene[scenes[i]].insert(fold[i]);
    ++size[fold[i]];
  }
  for (const auto& [scene, folds] : folds_of_scene)
    EXPECT_EQ(folds.size(), 1u) << "scene " << scene;
  const auto [lo, hi] = std::minmax_element(size.begin(), size.end());
  EXPECT_GT(*lo, 0);
  EXPECT_LE(*hi - *lo, 8);  // at most one scene's rows apart
  EXPECT_EQ(SceneGroupedFolds(scenes, 5, 11), fold);
  EXPECT_NE(SceneGroupedFolds(scenes, 5, 12), fold);
}

TEST(SceneGroupedFolds, RefusesTooFewScenesOrFolds) {
  EXPECT_THROW(SceneGroupedFolds({1, 1, 2, 2}, 3, 1), InputError);
  EXPECT_THROW(SceneGroupedFolds({1, 2, 3}, 1, 1), InputError);
  try {
    SceneGroupedFolds({4, 4, 5}, 3, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("need at least 3 scenes, the data has 2"),
              std::string::npos)
        << e.what();
  }
}

// Labels random per scene, one histogram per scene: only a model that saw
// the scene can be right. Out of fold the SVM is at chance, in sample it is
// not; a fold that leaked scenes would be right nearly always.
TEST(PredictColourSvmOutOfFold, PredictsOnlyScenesTheModelDidNotSee) {
  datagen::ClusterTable t = testing::Synthetic(240, 71);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> type(0, 5);
  const std::size_t w = t.spec.histogram_size();
  for (std::size_t r = 0; r < t.rows(); ++r) t.scene_id[r] = static_cast<std::int64_t>(r / 4);
  for (std::size_t r = 0; r < t.rows(); r += 4) {
    const int label = type(rng);
    for (std::size_t k = r; k < r + 4; ++k) {
      t.type[k] = label;
      std::copy(t.histogram.begin() + r * w, t.histogram.begin() + (r + 1) * w,
                t.histogram.begin() + k * w);
    }
  }
  models::ColourSvmOptions fit;
  fit.log2_c = 12;
  fit.log2_gamma = 4;  // memorises
  fit.probability = false;
  OutOfFoldOptions o;
  o.folds = 4;
  o.seed = 2;
  const OutOfFold<int> oof = PredictColourSvmOutOfFold(t, AllRows(t), 6, fit, o);
  const models::ColourSvm in_sample =
      models::ColourSvm::Fit(t.histogram, static_cast<int>(w), t.type, 6, fit);
  int oof_right = 0, in_sample_right = 0;
  for (std::size_t i = 0; i < oof.rows.size(); ++i) {
    oof_right += oof.predicted[i] == t.type[oof.rows[i]];
    in_sample_right +=
        in_sample.Predict(t.histogram.data() + oof.rows[i] * w) == t.type[oof.rows[i]];
  }
  EXPECT_GT(in_sample_right, 230);
  EXPECT_LT(oof_right, 90);  // chance is 40 of 240
}

TEST(PredictColourSvmOutOfFold, EqualsADirectRefitPerFoldWhateverTheThreads) {
  datagen::ClusterTable t = testing::Synthetic(300, 72, 0.9);
  t.merged[3] = 1;
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.merged[r] == 0) rows.push_back(r);
  }
  models::ColourSvmOptions fit;
  fit.log2_c = 3;
  fit.log2_gamma = -1;
  OutOfFoldOptions o;
  o.folds = 3;
  o.seed = 9;
  o.threads = 2;
  int calls = 0;
  o.progress = [&calls](int, int total) {
    ++calls;
    EXPECT_EQ(total, 3);
  };
  const OutOfFold<int> oof = PredictColourSvmOutOfFold(t, rows, 6, fit, o);
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(oof.rows, rows);
  std::vector<std::int64_t> scenes;
  for (std::size_t r : rows) scenes.push_back(t.scene_id[r]);
  EXPECT_EQ(oof.fold, SceneGroupedFolds(scenes, 3, 9));
  const std::size_t w = t.spec.histogram_size();
  fit.probability = false;
  for (int k = 0; k < 3; ++k) {
    std::vector<float> h;
    std::vector<std::int32_t> y;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (oof.fold[i] == k) continue;
      h.insert(h.end(), t.histogram.begin() + rows[i] * w, t.histogram.begin() + (rows[i] + 1) * w);
      y.push_back(t.type[rows[i]]);
    }
    const models::ColourSvm svm = models::ColourSvm::Fit(h, static_cast<int>(w), y, 6, fit);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (oof.fold[i] == k) {
        EXPECT_EQ(oof.predicted[i], svm.Predict(t.histogram.data() + rows[i] * w)) << i;
      }
    }
  }
  o.threads = 1;
  o.progress = nullptr;
  EXPECT_EQ(PredictColourSvmOutOfFold(t, rows, 6, fit, o).predicted, oof.predicted);

  // The evaluation counts what the predictions say.
  const SvmEvaluation e = EvaluateSvmPredictions(t, oof.rows, oof.predicted, 6);
  int right = 0, level0_theta0 = 0, right0 = 0;
  std::vector<int> by_level(10, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t r = rows[i];
    right += oof.predicted[i] == t.type[r];
    ++by_level[t.occlusion_level[r]];
    if (t.occlusion_level[r] == 0 && t.theta_level[r] == 0) {
      ++level0_theta0;
      right0 += oof.predicted[i] == t.type[r];
    }
  }
  EXPECT_EQ(e.rows, static_cast<int>(rows.size()));
  EXPECT_EQ(e.correct, right);
  EXPECT_LT(e.correct, e.rows);  // noisy enough that the figure is not trivially 1
  EXPECT_EQ(e.rows_by_level, by_level);
  EXPECT_EQ(e.rows_level0_theta0, level0_theta0);
  EXPECT_EQ(e.correct_level0_theta0, right0);
  EXPECT_NE(FormatSvmTargets(e, {"a", "b", "c", "d", "e", "f"}, {}, "out-of-fold")
                .find("out-of-fold accuracy"),
            std::string::npos);
}

TEST(PredictPositionOutOfFold, EqualsADirectRefitPerFold) {
  const datagen::ClusterTable t = testing::Synthetic(400, 73);
  const std::vector<std::size_t> rows = AllRows(t);
  models::PositionRegressorOptions fit;
  fit.max_depth = 8;
  fit.min_sample_count = 5;
  OutOfFoldOptions o;
  o.folds = 4;
  o.seed = 3;
  o.threads = 2;
  const OutOfFold<models::PositionCm> oof = PredictPositionOutOfFold(t, rows, fit, o);
  const std::vector<float> features = models::PositionRegressor::Features(t);
  const std::size_t width = models::PositionRegressor::FeatureWidth(t.spec);
  double sum = 0, centroid_sum = 0;
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    std::vector<std::size_t> train_rows;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (oof.fold[i] != k) train_rows.push_back(rows[i]);
    }
    const models::PositionRegressor model = models::PositionRegressor::Fit(t, train_rows, fit);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (oof.fold[i] != k) continue;
      const models::PositionCm p = model.Predict(features.data() + rows[i] * width);
      EXPECT_EQ(oof.predicted[i].x, p.x);
      EXPECT_EQ(oof.predicted[i].y, p.y);
      if (t.occlusion_level[rows[i]] <= 2) {
        sum += std::hypot(p.x - t.x_cm[rows[i]], p.y - t.y_cm[rows[i]]);
        const models::PositionCm c = models::PositionRegressor::Centroid(t, rows[i]);
        centroid_sum += std::hypot(c.x - t.x_cm[rows[i]], c.y - t.y_cm[rows[i]]);
        ++n;
      }
    }
  }
  const PositionEvaluation e = EvaluatePositionPredictions(t, oof.rows, oof.predicted);
  EXPECT_EQ(e.rows_levels_0_2, n);
  EXPECT_NEAR(e.model_error_levels_0_2_cm, sum / n, 1e-9);
  EXPECT_NEAR(e.centroid_error_levels_0_2_cm, centroid_sum / n, 1e-9);
  EXPECT_LT(e.model_error_levels_0_2_cm, e.centroid_error_levels_0_2_cm);
  EXPECT_NE(FormatPositionTargets(e, "out-of-fold").find("out-of-fold clusters"),
            std::string::npos);
}

}  // namespace
}  // namespace actsee::train
