// DespotPolicy's declarations: valued exactly under the belief, so that a
// find is not called because the K scenarios happen to miss a 1-in-50 (or
// 1-in-500) chance that the object is not the target; and called once a
// further look is worth less than the risk.
#include "planner/policies.h"

#include <gtest/gtest.h>

#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

// The pink_blue in the open (graspable), the cylinder aside, after `looks`
// readings of pink_blue: P(target) = 0.8^n / (0.8^n + 0.1^n).
TypeBelief AfterLooks(const ObjectSearchModel& model, const SearchState& s, int looks) {
  TypeBelief belief(model, s);
  for (int n = 0; n < looks; ++n) belief.Update(s, {model.TableType(kPinkBlue), -1, -1});
  return belief;
}

TEST(DespotPolicy, LooksAgainUntilAWrongFindIsRiskierThanALook) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState s = MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {10, 12, 0}}, {kGreen, {5, 2, 0}}});
  ASSERT_TRUE(model.IsMovable(s, 0));
  DespotPolicy despot(model, SmallBudget(), 1);
  for (int looks : {2, 3, 4}) {
    const TypeBelief belief = AfterLooks(model, s, looks);
    const double p = belief.TargetProbability(0);
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      despot.set_seed(seed);
      const SearchAction a = despot.Act(belief, s, 0);
      if (looks < 4) {
        // P = 0.985, 0.998: a find is worth -144 or -9.5 in expectation,
        // a 5-cell look and then the find about +4. (Without the exact
        // values, 100 scenarios hold no yellow_blue at 0.998 four times in
        // five, and DESPOT declared.)
        EXPECT_EQ(a.kind, ActionKind::kMoveInside) << "P = " << p << ": " << ActionName(a);
      } else {
        EXPECT_EQ(a, DeclareFind(0)) << "P = " << p << ": " << ActionName(a);  // 0.99976: +7.6
      }
    }
  }
}

TEST(DespotPolicy, DeclaresAtOnceWhenTheBeliefIsCertain) {
  const ObjectSearchModel model = MakeModel();  // the synthetic table reads level 0 without error
  const SearchState s = MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {10, 12, 0}}});
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kPinkBlue), -1});
  ASSERT_DOUBLE_EQ(belief.TargetProbability(0), 1.0);
  DespotPolicy despot(model, SmallBudget(), 3);
  EXPECT_EQ(despot.Act(belief, s, 0), DeclareFind(0));
  EXPECT_EQ(despot.last_result().trials, 0);  // the bounds meet: nothing to search
}

}  // namespace
}  // namespace actsee::planner
