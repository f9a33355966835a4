// DespotPolicy's declarations: valued exactly under the belief, so that a
// find is not called because the K scenarios happen to miss a 1-in-50 (or
// 1-in-500) chance that the object is not the target; and called once a
// further look is worth less than the risk. Out-only's: NONE when the
// likeliest target is absent, as the paper's Out-only.
#include "planner/policies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/yaml/world_files.h"
#include "planner/episode.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

// The pink_blue in the open (graspable), the cylinder aside, after `looks`
// readings of pink_blue, each at its own view (the box one cell nearer the
// camera each time, back where it is in s at the end): P(target) = 0.8^n /
// (0.8^n + 0.1^n).
TypeBelief AfterLooks(const ObjectSearchModel& model, const SearchState& s, int looks) {
  TypeBelief belief(model, s);
  for (int n = 0; n < looks; ++n) {
    SearchState view = s;
    view.objects[0].i = static_cast<std::int8_t>(s.objects[0].i + n);
    belief.Update(view, {model.TableType(kPinkBlue), -1, -1});
  }
  return belief;
}

TEST(DespotPolicy, LooksAgainUntilAFindIsWorthMoreThanANewLook) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState s =
      MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {10, 12, 0}}, {kGreen, {5, 2, 0}}});
  ASSERT_TRUE(model.IsMovable(s, 0));
  DespotPolicy despot(model, SmallBudget(), 1);
  for (int looks : {2, 4}) {
    const TypeBelief belief = AfterLooks(model, s, looks);
    const double p = belief.TargetProbability(0);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      despot.set_seed(seed);
      const SearchAction a = despot.Act(belief, s, 0);
      if (looks == 2) {
        // P = 0.985: a find is worth -144 in expectation; a new look (a
        // move that changes the box's view: the cylinder in front of it,
        // 6 cells, and away again) and then the find about -5.
        EXPECT_EQ(a.kind, ActionKind::kMoveInside) << "P = " << p << ": " << ActionName(a);
      } else {
        // 0.99976: the find is worth +7.6, more than any new look and then the find.
        EXPECT_EQ(a, DeclareFind(0)) << "P = " << p << ": " << ActionName(a);
      }
    }
  }
}

// One look per view in DESPOT's model: the pink_blue in the open after one
// reading (P = 0.89), a green block at the front. Nudging the block one
// cell (5) is the cheapest move, but it changes no view of the box, so it
// reads nothing; a move of the box itself (6 or more) gives a new look. A
// model that read every object after every move took the nudge.
TEST(DespotPolicy, MovesToChangeTheTargetsViewNotTheCheapestMove) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState s = MakeState({{kPinkBlue, {9, 12, 0}}, {kGreen, {10, 2, 0}}});
  ASSERT_TRUE(model.IsMovable(s, 0));
  ASSERT_TRUE(model.IsMovable(s, 1));
  ASSERT_EQ(model.Reward(s, MoveInside(1, 10, 3)), -5.0);
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kPinkBlue), model.TableType(kGreen)});
  ASSERT_NEAR(belief.TargetProbability(0), 0.8 / 0.9, 1e-9);
  double cheapest_informative = 1e9;
  for (const MoveEffect& m : model.UncachedFeasibleMoves(s)) {
    SearchState after = s;
    double reward = 0.0;
    model.Apply(after, m.action, &reward);
    if (model.ViewKeyOf(after, 0) != model.ViewKeyOf(s, 0))
      cheapest_informative = std::min(cheapest_informative, -reward);
  }
  ASSERT_GT(cheapest_informative, 5.0);
  DespotOptions options = SmallBudget();
  options.max_trials = 300;
  DespotPolicy despot(model, options, 1);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    despot.set_seed(seed);
    const SearchAction a = despot.Act(belief, belief.MostLikely(s), 0);
    ASSERT_TRUE(a.kind == ActionKind::kMoveInside || a.kind == ActionKind::kMoveOutside)
        << ActionName(a);
    SearchState after = s;
    double reward = 0.0;
    model.Apply(after, a, &reward);
    EXPECT_NE(model.ViewKeyOf(after, 0), model.ViewKeyOf(s, 0))
        << "seed " << seed << ": " << ActionName(a);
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

// A weak table: a yellow_blue reads right 90% of the time and never as
// pink_blue, a pink_blue as either two-tone box half the time, so no look
// takes P(target) to 0.99 or rules the target in.
ObservationTable WeakBoxTable() {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  // One entry per type and one for 'not seen' (never, here).
  std::vector<float> pink(catalog.size() + 1, 0.0f), yellow(catalog.size() + 1, 0.025f);
  yellow[catalog.size()] = 0.0f;
  pink[kPinkBlue] = 0.5f;
  pink[kYellowBlue] = 0.5f;
  yellow[kPinkBlue] = 0.0f;
  yellow[kYellowBlue] = 0.9f;
  for (int k = 0; k < shelf.theta_levels; ++k) {
    for (int cell = 0; cell < table.cells(kPinkBlue); ++cell)
      table.SetRow(kPinkBlue, k, cell, pink);
    for (int cell = 0; cell < table.cells(kYellowBlue); ++cell)
      table.SetRow(kYellowBlue, k, cell, yellow);
  }
  return table;
}

TEST(OutOnlyPolicy, DeclaresNoneOnCase5WhenTheLikeliestTargetIsAbsent) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const core::Scene scene =
      yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case5.yaml", catalog, shelf);
  const ObjectSearchModel model(catalog, shelf, WeakBoxTable(), scene.target_type);
  const SearchState truth = model.FromScene(scene);
  OutOnlyPolicy out_only(model);
  EpisodeOptions options;
  options.record_trace = true;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const EpisodeResult r = RunEpisode(model, truth, out_only, seed, options);
    ASSERT_FALSE(r.trace.empty());
    const TraceStep& last = r.trace.back();
    EXPECT_EQ(last.action.kind, ActionKind::kDeclareNone)
        << "seed " << seed << ": " << ActionName(last.action);
    EXPECT_TRUE(r.success()) << "seed " << seed;
    // The declaration came while no single look could make a find sure.
    EXPECT_LT(*std::max_element(last.p_target_before.begin(), last.p_target_before.end()), 0.99);
  }
}

TEST(OutOnlyPolicy, StillFindsAVisibleLikelyTarget) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState s = MakeState({{kPinkBlue, {1, 8, 0}}, {kGreen, {5, 2, 0}}});
  TypeBelief belief(model, s);
  // One pink_blue reading of object 0 (right 80% of the time), green for object 1.
  belief.Update(s, {model.TableType(kPinkBlue), model.TableType(kGreen)});
  ASSERT_GT(belief.TargetProbability(0), belief.NoTargetProbability());
  ASSERT_LT(belief.TargetProbability(0), 0.99);
  OutOnlyPolicy out_only(model);
  EXPECT_EQ(out_only.Act(belief, s, 0), DeclareFind(0));
}

}  // namespace
}  // namespace actsee::planner
