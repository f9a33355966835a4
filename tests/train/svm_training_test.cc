// TrainColourSvm: merged clusters are left out, unbalanced classes are
// weighted, the caps hold, and the held-out evaluation counts by level.
#include "train/svm_training.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "tests/models/synthetic.h"
#include "tests/support/error_of.h"

namespace actsee::train {
namespace {

SvmTrainingOptions Quick() {
  SvmTrainingOptions o;
  o.grid.folds = 3;
  o.grid.fine = false;
  o.grid.log2_c_begin = -1;
  o.grid.log2_c_end = 7;
  o.grid.log2_gamma_begin = -5;
  o.grid.log2_gamma_end = 3;
  return o;
}

using ::actsee::testing::ErrorOf;

TEST(StratifiedSubsample, KeepsEachTypesShare) {
  const auto t = testing::Synthetic(600, 41);
  std::vector<std::size_t> rows(t.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = r;
  const auto sub = StratifiedSubsample(rows, t.type, 120, 3);
  EXPECT_NEAR(static_cast<double>(sub.size()), 120, 3);
  std::vector<int> before(6), after(6);
  for (std::size_t r : rows) ++before[t.type[r]];
  for (std::size_t r : sub) ++after[t.type[r]];
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(after[k], before[k] / 5.0, 1.0);
  EXPECT_TRUE(std::is_sorted(sub.begin(), sub.end()));
  EXPECT_EQ(StratifiedSubsample(rows, t.type, 120, 3), sub);
  EXPECT_EQ(StratifiedSubsample(rows, t.type, 0, 3), rows);
}

TEST(TrainColourSvm, LeavesMergedClustersOutAndPredictsHeldOutData) {
  auto t = testing::Synthetic(240, 42, 0.4);
  for (std::size_t r = 0; r < t.rows(); r += 10) {
    t.merged[r] = 1;
    t.type[r] = 0;  // a merged cluster's label is not trustworthy
  }
  const SvmTrainingResult result = TrainColourSvm(t, 6, Quick());
  EXPECT_EQ(result.merged_left_out, 24u);
  EXPECT_EQ(result.rows_used, 216u);
  EXPECT_TRUE(result.svm.has_probability());
  EXPECT_EQ(result.grid.rows, 216);
  EXPECT_EQ(result.svm.options().log2_c, result.grid.best.log2_c);
  const auto test = testing::Synthetic(300, 43, 0.4);
  const SvmEvaluation e = EvaluateColourSvm(result.svm, test);
  EXPECT_EQ(e.rows, 300);
  int by_level = 0;
  for (int n : e.rows_by_level) by_level += n;
  EXPECT_EQ(by_level, 300);
  EXPECT_GE(e.accuracy(), 0.95);
  int confusion_total = 0;
  for (const auto& level : e.confusion) {
    for (int n : level) confusion_total += n;
  }
  EXPECT_EQ(confusion_total, 300);
  const auto json = nlohmann::json::parse(
      SvmEvaluationToJson(e, {"pink_blue", "yellow_blue", "a", "b", "c", "d"}));
  EXPECT_EQ(json["rows"].get<int>(), 300);
  const std::string text = FormatSvmTargets(e, {"pink_blue", "yellow_blue", "a", "b", "c", "d"},
                                            core::Catalog::Default().TwoTonePairs());
  EXPECT_NE(text.find("pink_blue->yellow_blue"), std::string::npos);
  EXPECT_NE(text.find("yellow_blue->pink_blue"), std::string::npos);
  // The pairs come from the catalog's data, not from the names: other names,
  // the pair elsewhere, and no pair at all.
  const std::string renamed = FormatSvmTargets(e, {"a", "b", "c", "red_green", "cyan_green", "d"},
                                               {core::TwoTonePair{3, 4}});
  EXPECT_NE(renamed.find("red_green->cyan_green"), std::string::npos);
  EXPECT_EQ(renamed.find("pink_blue"), std::string::npos);
  EXPECT_EQ(FormatSvmTargets(e, {"pink_blue", "yellow_blue", "a", "b", "c", "d"}, {}).find("->"),
            std::string::npos);
  EXPECT_NE(text.find("theta level 0"), std::string::npos);
}

TEST(TrainColourSvm, WeighsUnbalancedClassesAndCapsRows) {
  auto t = testing::Synthetic(400, 44, 0.3, std::vector<int>{0, 0, 0, 0, 1, 2});
  SvmTrainingOptions o = Quick();
  o.max_samples = 200;
  const SvmTrainingResult result = TrainColourSvm(t, 6, o);
  EXPECT_NEAR(static_cast<double>(result.rows_used), 200, 2);
  ASSERT_EQ(result.class_weights.size(), 6u);
  const double n = result.rows_used;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(result.class_weights[k], n / (3.0 * result.class_counts[k]), 1e-12);
  }
  EXPECT_LT(result.class_weights[0], 1.0);
  EXPECT_GT(result.class_weights[1], 1.0);
  EXPECT_EQ(result.svm.options().class_weights, result.class_weights);
  const auto balanced = testing::Synthetic(900, 45);
  std::vector<int> counts(6);
  for (int t : balanced.type) ++counts[t];
  ASSERT_LT(*std::max_element(counts.begin(), counts.end()),
            1.5 * *std::min_element(counts.begin(), counts.end()));
  SvmTrainingOptions quick = Quick();
  quick.search_samples = 150;
  EXPECT_TRUE(TrainColourSvm(balanced, 6, quick).class_weights.empty());
}

TEST(TrainColourSvm, BadDataIsAnInputError) {
  auto one = testing::Synthetic(60, 46, 0.3, std::vector<int>{3});
  EXPECT_NE(ErrorOf([&] { TrainColourSvm(one, 6, Quick()); }).find("1 class(es)"),
            std::string::npos);
  auto t = testing::Synthetic(60, 47);
  t.histogram.resize(10);
  EXPECT_NE(
      ErrorOf([&] { TrainColourSvm(t, 6, Quick()); }).find("clusters/histogram: expected 60 x 32"),
      std::string::npos);
  auto wrong = testing::Synthetic(60, 48);
  wrong.type[4] = 9;
  EXPECT_NE(ErrorOf([&] { TrainColourSvm(wrong, 6, Quick()); }).find("clusters/type[4]"),
            std::string::npos);
}

}  // namespace
}  // namespace actsee::train
