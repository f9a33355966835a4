// Tests of evaluate/table_calibration.h: hand-worked add-one rows,
// log-likelihoods, reliability bins and disagreement scores, and the fact
// that the generating table beats add-one counts on data drawn from it.
#include "evaluate/table_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

planner::ObservationTable TwoTypes(int theta = 1, int occl = 1) {
  return planner::ObservationTable({"a", "b"}, theta, occl);
}

std::vector<CalibrationSample> FourSamples() {
  std::vector<CalibrationSample> s(4);
  for (int i = 0; i < 3; ++i) s[i].probabilities = {1.0, 0.0};
  s[3].probabilities = {0.5, 0.5};
  for (int i = 0; i < 4; ++i) s[i].scene_id = i;
  return s;
}

TEST(TableCalibrationTest, AddOneRowsAreHandWorked) {
  const auto t = AddOneTable(FourSamples(), TwoTypes());
  EXPECT_NEAR(t.Probability(0, 0, 0, 0), 0.75, 1e-7);
  EXPECT_NEAR(t.Probability(0, 0, 0, 1), 0.25, 1e-7);
  EXPECT_EQ(t.Count(0, 0, 0), 4u);
  // Type 1 has no samples: uniform.
  EXPECT_NEAR(t.Probability(1, 0, 0, 0), 0.5, 1e-7);
  EXPECT_EQ(t.Count(1, 0, 0), 0u);
}

TEST(TableCalibrationTest, MeanLogLikelihoodIsTheExpectationUnderQ) {
  auto table = TwoTypes();
  table.SetRow(0, 0, 0, {0.75f, 0.25f, 0.0f});
  const double expected = (3 * std::log(0.75) + 0.5 * std::log(0.75) + 0.5 * std::log(0.25)) / 4;
  EXPECT_NEAR(MeanLogLikelihood(table, FourSamples()), expected, 1e-7);
  // A zero where q has mass is floored, not -inf.
  table.SetRow(0, 0, 0, {0.0f, 1.0f, 0.0f});
  EXPECT_TRUE(std::isfinite(MeanLogLikelihood(table, FourSamples())));
}

TEST(TableCalibrationTest, CrossValidationScoresEachFoldOnTheOthers) {
  // Two folds: scenes 0, 2 (both (1,0)) and 1, 3 ((1,0) and (.5,.5)).
  const auto s = FourSamples();
  // Fold 0 scored by add-one of fold 1: soft (1.5, .5) -> (2.5/4, 1.5/4).
  const double f0 = 2 * std::log(2.5 / 4);
  // Fold 1 scored by add-one of fold 0: soft (2, 0) -> (3/4, 1/4).
  const double f1 = std::log(0.75) + 0.5 * std::log(0.75) + 0.5 * std::log(0.25);
  EXPECT_NEAR(CrossValidatedAddOneLogLikelihood(s, TwoTypes(), 2), (f0 + f1) / 4, 1e-6);
}

TEST(TableCalibrationTest, ReliabilityBinsAndDisagreement) {
  auto table = TwoTypes(1, 2);
  table.SetRow(0, 0, 0, {0.75f, 0.25f, 0.0f});
  table.SetRow(0, 0, 1, {1.0f, 0.0f, 0.0f});
  table.SetCount(0, 0, 1, 17);
  auto s = FourSamples();
  CalibrationSample exact;  // cell (0, 0, 1), q matches the table exactly
  exact.occlusion_level = 1;
  exact.probabilities = {1.0, 0.0};
  s.push_back(exact);
  const ReliabilityDiagram d = MakeReliabilityDiagram(table, s, 10);
  ASSERT_EQ(d.bins.size(), 10u);
  EXPECT_EQ(d.bins[7].pairs, 4);
  EXPECT_NEAR(d.bins[7].mean_predicted, 0.75, 1e-7);
  EXPECT_NEAR(d.bins[7].mean_observed, 0.875, 1e-12);
  EXPECT_EQ(d.bins[2].pairs, 4);
  EXPECT_NEAR(d.bins[2].mean_observed, 0.125, 1e-12);
  EXPECT_EQ(d.bins[9].pairs, 1);  // p = 1.0 in the last bin
  EXPECT_EQ(d.bins[0].pairs, 1);
  EXPECT_NEAR(d.expected_calibration_error, (4 * 0.125 + 4 * 0.125) / 10, 1e-7);

  const auto ranked = RankDisagreement(table, s);
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(ranked[0].occlusion_level, 0);
  const double kl = 0.875 * std::log(0.875 / 0.75) + 0.125 * std::log(0.125 / 0.25);
  EXPECT_NEAR(ranked[0].kl, kl, 1e-6);
  EXPECT_NEAR(ranked[0].score, 4 * kl, 1e-6);
  EXPECT_NEAR(ranked[0].total_variation, 0.125, 1e-7);
  EXPECT_EQ(ranked[1].occlusion_level, 1);
  EXPECT_NEAR(ranked[1].score, 0.0, 1e-9);
  EXPECT_EQ(ranked[1].table_count, 17u);
}

TEST(TableCalibrationTest, GeneratingTableBeatsAddOneOnSparseData) {
  // Three types, 4 x 4 cells; each row concentrates 0.9 on its own type.
  planner::ObservationTable truth({"a", "b", "c"}, 4, 4);
  for (int t = 0; t < 3; ++t) {
    for (int th = 0; th < 4; ++th) {
      for (int o = 0; o < 4; ++o) {
        std::vector<float> row(4, 0.05f);
        row[t] = 0.9f;
        row[3] = 0.0f;  // never "not seen"
        truth.SetRow(t, th, o, row);
      }
    }
  }
  std::mt19937_64 rng(5);
  std::vector<CalibrationSample> s;
  for (int i = 0; i < 300; ++i) {
    CalibrationSample c;
    c.true_type = i % 3;
    c.theta_level = (i / 3) % 4;
    c.occlusion_level = (i / 12) % 4;
    c.scene_id = i;
    std::vector<double> weights(3, 0.05);
    weights[c.true_type] = 0.9;
    const int observed = std::discrete_distribution<int>(weights.begin(), weights.end())(rng);
    c.probabilities.assign(3, 0.0);
    c.probabilities[observed] = 1.0;
    s.push_back(c);
  }
  const auto report = MakeTableCalibrationReport(truth, s);
  EXPECT_GT(report.table_log_likelihood, report.add_one_log_likelihood);
  EXPECT_EQ(report.samples, 300);
  EXPECT_NE(report.add_one_source.find("5-fold"), std::string::npos);
}

TEST(TableCalibrationTest, BadSamplesNameTheClusterAndField) {
  auto s = FourSamples();
  EXPECT_THROW(ValidateSamples({}, TwoTypes()), InputError);
  s[2].probabilities = {0.7, 0.7};
  try {
    ValidateSamples(s, TwoTypes());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster 2"), std::string::npos) << e.what();
  }
  s[2].probabilities = {1.0};
  EXPECT_THROW(ValidateSamples(s, TwoTypes()), InputError);
  s[2].probabilities = {1.0, 0.0};
  s[1].theta_level = 1;
  EXPECT_THROW(ValidateSamples(s, TwoTypes()), InputError);
  // A cell the table does not have: the message names the table's cells of that type.
  s[1].theta_level = 0;
  s[1].true_type = 1;
  s[1].occlusion_level = 12;
  try {
    ValidateSamples(s, TwoTypes(1, 10));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cluster 1: observation cell = 12, outside the table's 10 whole cells of b (the "
              "table's cells are not the dataset's)");
  }
}

}  // namespace
}  // namespace actsee::evaluate
