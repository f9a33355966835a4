// Tests of evaluate/confusion_report.h on a synthetic test set with a known
// confusion pattern: every matrix and accuracy is worked out by hand.
#include "evaluate/confusion_report.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

const std::vector<std::string> kNames = {"pink_blue",     "yellow_blue", "orange_block",
                                         "pink_cylinder", "green_block", "purple_cup"};

// At occlusion level L (0..9), each type t gets 10 clusters: the first
// 10 - L are classified right, the others as type (t + 1) % 6. visib_fract is
// 1 - 0.1 L - 0.05, so level L lands in visibility bin 9 - L. Theta level is
// the cluster's index within its (type, level) group, mod 10.
std::vector<ClassifiedCluster> KnownPattern() {
  std::vector<ClassifiedCluster> out;
  std::int64_t scene = 0;
  for (int level = 0; level < 10; ++level) {
    for (int t = 0; t < 6; ++t) {
      for (int i = 0; i < 10; ++i) {
        ClassifiedCluster c;
        c.true_type = t;
        c.predicted_type = i < 10 - level ? t : (t + 1) % 6;
        c.theta_level = i;
        c.occlusion_level = level;
        c.visib_fract = 1.0 - 0.1 * level - 0.05;
        c.scene_id = scene++ / 3;
        out.push_back(c);
      }
    }
  }
  return out;
}

TEST(ConfusionReportTest, KnownPatternGivesExactMatricesAndAccuracies) {
  ConfusionOptions options;
  options.bootstrap.replicates = 100;
  const ConfusionReport r = MakeConfusionReport(KnownPattern(), kNames, options);
  ASSERT_EQ(r.by_occlusion.size(), 10u);
  ASSERT_EQ(r.by_visibility.size(), 10u);
  for (int level = 0; level < 10; ++level) {
    const GroupConfusion& g = r.by_occlusion[level];
    EXPECT_EQ(g.matrix.Total(), 60);
    for (int t = 0; t < 6; ++t) {
      for (int p = 0; p < 6; ++p) {
        std::int64_t expected = 0;
        if (p == t) expected += 10 - level;
        if (p == (t + 1) % 6) expected += level;
        EXPECT_EQ(g.matrix.Count(t, p), expected) << "level " << level << " t " << t << " p " << p;
      }
    }
    EXPECT_DOUBLE_EQ(g.accuracy, (10.0 - level) / 10.0);
    EXPECT_DOUBLE_EQ(g.matrix.RowNormalised()[0], (10.0 - level) / 10.0);
    // Symmetric pattern: every type's precision = recall = accuracy.
    EXPECT_NEAR(g.macro_f1, (10.0 - level) / 10.0, 1e-12);
    EXPECT_LE(g.accuracy_ci.lower, g.accuracy);
    EXPECT_GE(g.accuracy_ci.upper, g.accuracy);
    // Visibility bin 9 - L holds exactly occlusion level L.
    const GroupConfusion& v = r.by_visibility[9 - level];
    EXPECT_EQ(v.matrix.counts(), g.matrix.counts());
  }
  EXPECT_EQ(r.overall.matrix.Total(), 600);
  EXPECT_DOUBLE_EQ(r.overall.accuracy, 55.0 / 100.0);
  // Theta level i is right at levels L < 10 - i: 10 - i of the 10 levels.
  for (int t = 0; t < 6; ++t) {
    for (int th = 0; th < 10; ++th) {
      const CellAccuracy& c = r.TypeTheta(t, th);
      EXPECT_EQ(c.samples, 10);
      EXPECT_EQ(c.correct, 10 - th);
    }
    for (int level = 0; level < 10; ++level) {
      EXPECT_EQ(r.TypeOcclusion(t, level).correct, 10 - level);
    }
  }
}

TEST(ConfusionReportTest, SameSeedSameReport) {
  ConfusionOptions options;
  options.bootstrap.replicates = 50;
  const auto a = MakeConfusionReport(KnownPattern(), kNames, options);
  const auto b = MakeConfusionReport(KnownPattern(), kNames, options);
  for (int level = 0; level < 10; ++level) {
    EXPECT_EQ(a.by_occlusion[level].macro_f1_ci.lower, b.by_occlusion[level].macro_f1_ci.lower);
    EXPECT_EQ(a.by_occlusion[level].macro_f1_ci.upper, b.by_occlusion[level].macro_f1_ci.upper);
  }
}

TEST(ConfusionReportTest, VisibilityBinsAreTenthsWithOneInTheLast) {
  EXPECT_EQ(VisibilityBin(0.0, 10), 0);
  EXPECT_EQ(VisibilityBin(0.0999, 10), 0);
  EXPECT_EQ(VisibilityBin(0.1, 10), 1);
  EXPECT_EQ(VisibilityBin(0.95, 10), 9);
  EXPECT_EQ(VisibilityBin(1.0, 10), 9);
}

TEST(ConfusionReportTest, BadInputNamesClusterAndField) {
  EXPECT_THROW(MakeConfusionReport({}, kNames), InputError);
  std::vector<ClassifiedCluster> bad(3);
  bad[2].occlusion_level = 10;
  try {
    MakeConfusionReport(bad, kNames);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster 2: occlusion_level"), std::string::npos)
        << e.what();
  }
  bad[2].occlusion_level = 0;
  bad[1].visib_fract = 1.5;
  EXPECT_THROW(MakeConfusionReport(bad, kNames), InputError);
  bad[1].visib_fract = 0.5;
  bad[0].predicted_type = 6;
  EXPECT_THROW(MakeConfusionReport(bad, kNames), InputError);
}

}  // namespace
}  // namespace actsee::evaluate
