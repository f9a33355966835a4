// DespotPolicy's declarations: valued exactly under the belief, so that a
// find is not called because the K scenarios happen to miss a 1-in-50 (or
// 1-in-500) chance that the object is not the target; and called once a
// further look is worth less than the risk. Out-only's: NONE when the
// likeliest target is absent, as the paper's Out-only.
#include "planner/policies.h"

#include <string>

#include <gtest/gtest.h>

#include "core/yaml/world_files.h"
#include "planner/episode.h"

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

// A weak table: a yellow_blue reads right 90% of the time and never as
// pink_blue, a pink_blue as either two-tone box half the time, so no look
// takes P(target) to 0.99 or rules the target in.
ObservationTable WeakBoxTable() {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  std::vector<float> pink(catalog.size(), 0.0f), yellow(catalog.size(), 0.025f);
  pink[kPinkBlue] = 0.5f;
  pink[kYellowBlue] = 0.5f;
  yellow[kPinkBlue] = 0.0f;
  yellow[kYellowBlue] = 0.9f;
  for (int k = 0; k < shelf.theta_levels; ++k) {
    for (int occl = 0; occl < core::kOcclusionLevels; ++occl) {
      table.SetRow(kPinkBlue, k, occl, pink);
      table.SetRow(kYellowBlue, k, occl, yellow);
    }
  }
  return table;
}

TEST(OutOnlyPolicy, DeclaresNoneOnCase5WhenTheLikeliestTargetIsAbsent) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const core::Scene scene = yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case5.yaml", catalog, shelf);
  const ObjectSearchModel model(catalog, shelf, WeakBoxTable(), scene.target_type);
  const SearchState truth = model.FromScene(scene);
  OutOnlyPolicy out_only(model);
  EpisodeOptions options;
  options.record_trace = true;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const EpisodeResult r = RunEpisode(model, truth, out_only, seed, options);
    ASSERT_FALSE(r.trace.empty());
    const TraceStep& last = r.trace.back();
    EXPECT_EQ(last.action.kind, ActionKind::kDeclareNone) << "seed " << seed << ": " << ActionName(last.action);
    EXPECT_TRUE(r.success) << "seed " << seed;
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
