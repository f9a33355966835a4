// TrainPositionRegressor: the choice is the candidate with the smallest
// validation error, the validation split is by scene, and the model beats
// the centroid baseline on held-out data.
#include "train/position_training.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "tests/models/synthetic.h"

namespace actsee::train {
namespace {

TEST(TrainPositionRegressor, PicksTheBestCandidateAndBeatsTheCentroid) {
  auto t = testing::Synthetic(900, 51);
  t.merged[7] = 1;
  PositionTrainingOptions o;
  o.depths = {1, 6, 12};
  o.min_sample_counts = {2, 10};
  o.threads = 2;
  int calls = 0;
  o.progress = [&calls](int, int) { ++calls; };
  const PositionTrainingResult r = TrainPositionRegressor(t, o);
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(r.candidates.size(), 6u);
  EXPECT_EQ(r.merged_left_out, 1u);
  EXPECT_EQ(r.train_rows + r.validation_rows, 899u);
  EXPECT_NEAR(static_cast<double>(r.validation_rows) / 899, 0.2, 0.05);
  for (const auto& c : r.candidates) EXPECT_GE(c.validation_error_cm, r.best.validation_error_cm);
  EXPECT_NE(r.best.max_depth, 1);  // two leaves cannot encode four x offsets
  EXPECT_EQ(r.model.options().max_depth, r.best.max_depth);
  EXPECT_LT(r.best.validation_error_cm, r.centroid_validation_error_cm);

  const auto test = testing::Synthetic(400, 52);
  const PositionEvaluation e = EvaluatePositionRegressor(r.model, test);
  int rows = 0;
  for (int l = 0; l < 10; ++l) {
    rows += e.rows[l];
    if (e.rows[l] >= 50) {
      EXPECT_LT(e.model_error_cm[l], e.centroid_error_cm[l]) << l;
    }
  }
  EXPECT_EQ(rows, 400);
  EXPECT_LT(e.model_error_levels_0_2_cm, 1.0);
  const std::string text = FormatPositionTargets(e);
  EXPECT_NE(text.find("at occlusion levels 0-2"), std::string::npos);
  EXPECT_NE(text.find("every level with >= 50 clusters: met"), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(PositionEvaluationToJson(e))["levels_0_2"]["rows"].get<int>(),
            e.rows_levels_0_2);
  // Deterministic for a seed, whatever the thread count.
  o.threads = 1;
  o.progress = nullptr;
  const PositionTrainingResult again = TrainPositionRegressor(t, o);
  EXPECT_EQ(again.model.TreesText(), r.model.TreesText());
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    EXPECT_EQ(again.candidates[i].validation_error_cm, r.candidates[i].validation_error_cm);
  }
}

TEST(TrainPositionRegressor, TooLittleOrBadDataIsAnInputError) {
  auto t = testing::Synthetic(3, 53);
  EXPECT_THROW(TrainPositionRegressor(t, {}), InputError);
  auto u = testing::Synthetic(100, 54);
  u.x_cm.pop_back();
  try {
    TrainPositionRegressor(u, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clusters/x_cm: expected 100 values, got 99"),
              std::string::npos);
  }
  PositionTrainingOptions o;
  o.depths = {0};
  EXPECT_THROW(TrainPositionRegressor(testing::Synthetic(100, 55), o), InputError);
  // Refused by the fits on worker threads: still an InputError, not std::terminate.
  auto v = testing::Synthetic(100, 56);
  for (std::size_t r = 0; r < v.rows(); r += 10)
    v.x_cm[r] = std::numeric_limits<float>::quiet_NaN();
  PositionTrainingOptions two;
  two.depths = {4, 6};
  two.min_sample_counts = {2};
  two.threads = 2;
  try {
    TrainPositionRegressor(v, two);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::train
