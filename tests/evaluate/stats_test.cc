// Tests of evaluate/stats.h: hand-worked matrices, Wilson intervals against
// published values, and coverage of both intervals over seeded repetitions.
#include "evaluate/stats.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

TEST(ConfusionMatrixTest, HandWorkedThreeTypes) {
  // true 0: 3 right, 1 as type 1; true 1: 2 right; true 2: 1 as type 0.
  ConfusionMatrix m(3);
  for (int i = 0; i < 3; ++i) m.Add(0, 0);
  m.Add(0, 1);
  m.Add(1, 1, 2);
  m.Add(2, 0);
  EXPECT_EQ(m.Total(), 7);
  EXPECT_EQ(m.Correct(), 5);
  EXPECT_DOUBLE_EQ(m.Accuracy(), 5.0 / 7.0);
  const std::vector<double> norm = m.RowNormalised();
  EXPECT_DOUBLE_EQ(norm[0], 0.75);
  EXPECT_DOUBLE_EQ(norm[1], 0.25);
  EXPECT_DOUBLE_EQ(norm[2 * 3 + 0], 1.0);
  // F1_0 = 2*3 / (6 + 1 + 1) = 0.75; F1_1 = 4 / (4 + 1 + 0) = 0.8; F1_2 = 0.
  const std::vector<double> f1 = m.PerTypeF1();
  EXPECT_DOUBLE_EQ(f1[0], 0.75);
  EXPECT_DOUBLE_EQ(f1[1], 0.8);
  EXPECT_DOUBLE_EQ(f1[2], 0.0);
  EXPECT_DOUBLE_EQ(m.MacroF1(), (0.75 + 0.8 + 0.0) / 3.0);
}

TEST(ConfusionMatrixTest, MacroF1LeavesOutAbsentTypes) {
  ConfusionMatrix m(4);
  m.Add(0, 0, 5);
  m.Add(1, 1, 5);
  EXPECT_DOUBLE_EQ(m.MacroF1(), 1.0);
  EXPECT_DOUBLE_EQ(ConfusionMatrix(4).MacroF1(), 0.0);
  EXPECT_DOUBLE_EQ(ConfusionMatrix(4).Accuracy(), 0.0);
}

TEST(WilsonIntervalTest, MatchesPublishedValues) {
  // Newcombe (1998), Table I: 81/263 -> 0.2553 to 0.3662 (method 3).
  const Interval a = WilsonInterval(81, 263);
  EXPECT_NEAR(a.lower, 0.2553, 1e-4);
  EXPECT_NEAR(a.upper, 0.3662, 1e-4);
  // 0/10 -> 0 to 0.2775 (Newcombe, Table I, method 3).
  const Interval b = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(b.lower, 0.0);
  EXPECT_NEAR(b.upper, 0.2775, 1e-4);
  const Interval empty = WilsonInterval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 0.0);
}

TEST(WilsonIntervalTest, CoversTheTrueProportionAboutNinetyFivePercent) {
  std::mt19937_64 rng(7);
  const double p = 0.8;
  const int n = 60, reps = 2000;
  std::bernoulli_distribution draw(p);
  int covered = 0;
  for (int r = 0; r < reps; ++r) {
    int k = 0;
    for (int i = 0; i < n; ++i) k += draw(rng) ? 1 : 0;
    const Interval ci = WilsonInterval(k, n);
    covered += (ci.lower <= p && p <= ci.upper) ? 1 : 0;
  }
  const double share = static_cast<double>(covered) / reps;
  EXPECT_GT(share, 0.92);
  EXPECT_LT(share, 0.98);
}

// Scenes of 5 clusters; true type uniform over 6, prediction right with
// probability 0.8, else uniform over the other 5: every type's precision and
// recall are 0.8, so the population macro-F1 is 0.8.
std::vector<LabelledPrediction> SymmetricSample(std::mt19937_64& rng, int scenes) {
  std::uniform_int_distribution<int> type(0, 5), other(1, 5);
  std::bernoulli_distribution right(0.8);
  std::vector<LabelledPrediction> out;
  for (int s = 0; s < scenes; ++s) {
    for (int c = 0; c < 5; ++c) {
      const int t = type(rng);
      out.push_back({t, right(rng) ? t : (t + other(rng)) % 6, s});
    }
  }
  return out;
}

TEST(BootstrapMacroF1Test, SameSeedSameIntervalAndOrderedBounds) {
  std::mt19937_64 rng(3);
  const auto data = SymmetricSample(rng, 40);
  BootstrapOptions options;
  options.replicates = 200;
  options.seed = 11;
  const Interval a = BootstrapMacroF1(data, 6, options);
  const Interval b = BootstrapMacroF1(data, 6, options);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_LT(a.lower, a.upper);
  ConfusionMatrix m(6);
  for (const auto& p : data) m.Add(p.true_type, p.predicted_type);
  EXPECT_LE(a.lower, m.MacroF1());
  EXPECT_GE(a.upper, m.MacroF1());
  options.seed = 12;
  const Interval c = BootstrapMacroF1(data, 6, options);
  EXPECT_FALSE(a.lower == c.lower && a.upper == c.upper);
}

TEST(BootstrapMacroF1Test, OneGroupGivesADegenerateInterval) {
  const std::vector<LabelledPrediction> data = {{0, 0, 5}, {1, 0, 5}, {1, 1, 5}};
  BootstrapOptions options;
  options.replicates = 50;
  const Interval ci = BootstrapMacroF1(data, 2, options);
  ConfusionMatrix m(2);
  for (const auto& p : data) m.Add(p.true_type, p.predicted_type);
  EXPECT_DOUBLE_EQ(ci.lower, m.MacroF1());
  EXPECT_DOUBLE_EQ(ci.upper, m.MacroF1());
}

TEST(BootstrapMacroF1Test, CoversTheTrueMacroF1InMostRepetitions) {
  std::mt19937_64 rng(2024);
  BootstrapOptions options;
  options.replicates = 300;
  const int reps = 100;
  int covered = 0;
  for (int r = 0; r < reps; ++r) {
    options.seed = 1000 + r;
    const Interval ci = BootstrapMacroF1(SymmetricSample(rng, 80), 6, options);
    covered += (ci.lower <= 0.8 && 0.8 <= ci.upper) ? 1 : 0;
  }
  // Coarse: a percentile bootstrap of 400 clusters is close to nominal.
  EXPECT_GE(covered, 85);
  EXPECT_LE(covered, 100);
}

TEST(StudentT975Test, MatchesPublishedQuantiles) {
  EXPECT_NEAR(StudentT975(1), 12.706, 5e-4);
  EXPECT_NEAR(StudentT975(9), 2.262, 5e-4);
  EXPECT_NEAR(StudentT975(30), 2.042, 5e-4);
  EXPECT_NEAR(StudentT975(40), 2.021, 1e-3);
  EXPECT_NEAR(StudentT975(60), 2.000, 1e-3);
  EXPECT_NEAR(StudentT975(120), 1.980, 1e-3);
  EXPECT_NEAR(StudentT975(100000), 1.960, 1e-3);
}

TEST(MeanWithIntervalTest, HandWorked) {
  const MeanInterval m = MeanWithInterval({1, 2, 3, 4});
  EXPECT_EQ(m.n, 4);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.sd, 1.2909944, 1e-6);
  EXPECT_NEAR(m.ci95.lower, 2.5 - 3.182 * 1.2909944 / 2, 1e-3);
  EXPECT_NEAR(m.ci95.upper, 2.5 + 3.182 * 1.2909944 / 2, 1e-3);
  const MeanInterval one = MeanWithInterval({-7});
  EXPECT_EQ(one.ci95.lower, -7);
  EXPECT_EQ(one.ci95.upper, -7);
  EXPECT_EQ(MeanWithInterval({}).n, 0);
}

TEST(PairedDifferenceTest, PairingRemovesTheSharedNoise) {
  // a is b plus 0.5 in every run; b varies a lot between runs (scenes that
  // differ), so only the pairing shows the difference.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> scene(0.0, 100.0);
  std::vector<double> a, b;
  for (int r = 0; r < 10; ++r) {
    b.push_back(scene(rng));
    a.push_back(b.back() + 0.5);
  }
  const PairedDifference p = PairedDifferenceOf(a, b);
  EXPECT_NEAR(p.difference.mean, 0.5, 1e-9);
  EXPECT_NEAR(p.difference.ci95.lower, 0.5, 1e-9);
  EXPECT_EQ(p.verdict, "better");
  EXPECT_EQ(PairedDifferenceOf(b, a).verdict, "worse");
  EXPECT_EQ(PairedDifferenceOf(a, a).verdict, "same");  // zero difference: [0, 0] holds 0
  EXPECT_THROW(PairedDifferenceOf(a, {1.0}), InputError);
  // Two runs that differ by the same amount: a zero-width interval, and no
  // verdict from it; three such runs are enough.
  const PairedDifference two = PairedDifferenceOf({-5.0, -7.0}, {1.0, -1.0});
  EXPECT_EQ(two.difference.ci95.lower, two.difference.ci95.upper);
  EXPECT_EQ(two.verdict, "too few runs");
  EXPECT_EQ(PairedDifferenceOf({-5.0, -7.0, -6.0}, {1.0, -1.0, 0.0}).verdict, "worse");
}

TEST(PairedDifferenceTest, CoversTheKnownDifferenceAboutNinetyFivePercent) {
  // Runs where the answer is known: a - b = delta + N(0, 1) noise per run,
  // on top of a shared per-run N(0, 10) that pairing cancels.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> shared(0.0, 10.0), noise(0.0, 1.0);
  for (double delta : {0.0, 1.5, -1.5}) {
    int covered = 0, same = 0, better = 0, worse = 0;
    const int repetitions = 400;
    for (int k = 0; k < repetitions; ++k) {
      std::vector<double> a, b;
      for (int r = 0; r < 20; ++r) {
        b.push_back(shared(rng));
        a.push_back(b.back() + delta + noise(rng));
      }
      const PairedDifference p = PairedDifferenceOf(a, b);
      covered += p.difference.ci95.lower <= delta && delta <= p.difference.ci95.upper ? 1 : 0;
      same += p.verdict == "same" ? 1 : 0;
      better += p.verdict == "better" ? 1 : 0;
      worse += p.verdict == "worse" ? 1 : 0;
    }
    EXPECT_GE(covered, 0.92 * repetitions) << delta;
    EXPECT_LE(covered, 0.98 * repetitions) << delta;
    // "same" exactly when the interval holds 0; at 1.5 sd over 20 runs a
    // difference is always separated. (Braced: EXPECT_* expands to an if.)
    if (delta == 0.0) {
      EXPECT_EQ(same, covered);
    } else if (delta > 0.0) {
      EXPECT_EQ(better, repetitions);
    } else {
      EXPECT_EQ(worse, repetitions);
    }
  }
}

}  // namespace
}  // namespace actsee::evaluate
