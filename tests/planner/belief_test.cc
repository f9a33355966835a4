// The factored type belief against hand-computed posteriors, and the
// synthetic table's rows.
#include "planner/belief.h"

#include <gtest/gtest.h>

#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT

TEST(TypeBelief, HandComputedPosterior) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();  // the box is at occlusion level 7
  TypeBelief belief(model, s);
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.5);
  EXPECT_DOUBLE_EQ(belief.Probability(1, kPinkCylinder), 1.0);
  const int yb = model.TableType(kYellowBlue), pb = model.TableType(kPinkBlue);
  // Seen as yellow_blue: 0.7 (pink_blue at level 7) vs 0.3 (yellow_blue).
  ASSERT_TRUE(belief.Update(s, {yb, model.TableType(kPinkCylinder), model.TableType(kGreen)}));
  EXPECT_NEAR(belief.TargetProbability(0), 0.7, 1e-6);
  EXPECT_NEAR(belief.Probability(0, kYellowBlue), 0.3, 1e-6);
  // Then seen as pink_blue: 0.3 vs 0.7 / 5 = 0.14.
  belief.Update(s, {pb, -1, -1});
  const double expected = 0.7 * 0.3 / (0.7 * 0.3 + 0.3 * 0.14);
  EXPECT_NEAR(belief.TargetProbability(0), expected, 1e-6);
  EXPECT_NEAR(belief.NoTargetProbability(), 1.0 - expected, 1e-6);
  EXPECT_DOUBLE_EQ(belief.Probability(1, kPinkCylinder), 1.0);
}

TEST(TypeBelief, UnoccludedReadingIsCertainAndImpossibleOnesAreIgnored) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = MakeState({{kYellowBlue, {5, 8, 0}}});
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kYellowBlue)});
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.0);
  EXPECT_DOUBLE_EQ(belief.NoTargetProbability(), 1.0);
  // A purple reading has probability 0 for both box types at level 0.
  EXPECT_FALSE(belief.Update(s, {model.TableType(kPurple)}));
  EXPECT_DOUBLE_EQ(belief.Probability(0, kYellowBlue), 1.0);
}

TEST(TypeBelief, SamplesFollowThePosterior) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kYellowBlue), -1, -1});
  std::mt19937_64 rng(5);
  const auto particles = belief.Sample(s, 4000, rng);
  int pink = 0;
  for (const auto& p : particles) {
    pink += p.objects[0].type == kPinkBlue ? 1 : 0;
    EXPECT_EQ(p.objects[1].type, kPinkCylinder);
  }
  EXPECT_NEAR(pink / 4000.0, 0.7, 0.03);
}

TEST(SyntheticTable, RowsFollowTheDocumentedRule) {
  const core::Catalog catalog = core::Catalog::Default();
  const ObservationTable table = MakeSyntheticTable(catalog, 10);
  for (int t = 0; t < 6; ++t) {
    for (int k = 0; k < 10; ++k) {
      for (int l = 0; l < 10; ++l) {
        double sum = 0.0;
        for (int u = 0; u < 6; ++u) sum += table.Probability(t, k, l, u);
        EXPECT_NEAR(sum, 1.0, 1e-5);
        EXPECT_NEAR(table.Probability(t, k, l, t), 1.0 - l / 10.0, 1e-6);
      }
    }
  }
  EXPECT_NEAR(table.Probability(kPinkBlue, 3, 6, kYellowBlue), 0.6, 1e-6);
  EXPECT_NEAR(table.Probability(kPinkBlue, 3, 4, kYellowBlue), 0.4 / 5, 1e-6);
  EXPECT_NEAR(table.Probability(kGreen, 0, 5, kPurple), 0.1, 1e-6);
}

}  // namespace
}  // namespace actsee::planner
