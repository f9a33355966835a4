// The factored type belief against hand-computed posteriors.
#include "planner/belief.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/error.h"
#include "planner/synthetic_table.h"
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
  // Seen as yellow_blue at level 7 (h = 0.7): a pink_blue reads as its
  // partner with h / 2 = 0.35, a yellow_blue right with 1 - h / 2 = 0.65
  // (docs/tables.md, "The synthetic table"): posterior 0.35 / (0.35 + 0.65).
  ASSERT_TRUE(belief.Update(s, {yb, model.TableType(kPinkCylinder), model.TableType(kGreen)}));
  EXPECT_NEAR(belief.TargetProbability(0), 0.35, 1e-6);
  EXPECT_NEAR(belief.Probability(0, kYellowBlue), 0.65, 1e-6);
  // The same view again: not fused (one look per view).
  std::vector<LookOutcome> outcomes;
  belief.Update(s, {pb, -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kSeenView);
  EXPECT_NEAR(belief.TargetProbability(0), 0.35, 1e-6);
  // The box one cell nearer the camera: its ratio (its level 7) is the same
  // on the back plane, but it moved, so the view is new. Seen as
  // pink_blue: 0.65 (pink_blue read right) vs 0.35 (yellow_blue read as
  // its partner), against the prior 0.35 / 0.65: the two cancel, 1/2.
  SearchState nearer = s;
  nearer.objects[0].i = 2;
  ASSERT_NE(model.ViewKeyOf(nearer, 0), model.ViewKeyOf(s, 0));
  belief.Update(nearer, {pb, -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kFused);
  const double expected = 0.35 * 0.65 / (0.35 * 0.65 + 0.65 * 0.35);  // 0.5
  EXPECT_NEAR(belief.TargetProbability(0), expected, 1e-6);
  EXPECT_NEAR(belief.NoTargetProbability(), 1.0 - expected, 1e-6);
  EXPECT_DOUBLE_EQ(belief.Probability(1, kPinkCylinder), 1.0);
}

TEST(TypeBelief, TargetPriorWeighsTheTargetTypeOfTheClassesThatHoldIt) {
  ObjectSearchOptions options;
  options.target_prior = 0.8;
  const ObjectSearchModel model = MakeModel(options);
  const SearchState s = HiddenTarget();  // box at level 7, a cylinder, a green block
  TypeBelief belief(model, s);
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.8);
  EXPECT_DOUBLE_EQ(belief.Probability(0, kYellowBlue), 0.2);
  EXPECT_DOUBLE_EQ(belief.Probability(1, kPinkCylinder), 1.0);  // a class of one type
  EXPECT_DOUBLE_EQ(belief.NoTargetProbability(), 0.2);
  // Seen as yellow_blue at level 7: 0.35 for a pink_blue, 0.65 for a
  // yellow_blue (the synthetic table), against the prior 0.8 / 0.2.
  const int yb = model.TableType(kYellowBlue);
  ASSERT_TRUE(belief.Update(s, {yb, model.TableType(kPinkCylinder), model.TableType(kGreen)}));
  EXPECT_NEAR(belief.TargetProbability(0), 0.8 * 0.35 / (0.8 * 0.35 + 0.2 * 0.65), 1e-6);
  // Without the option: uniform over the class.
  EXPECT_DOUBLE_EQ(TypeBelief(MakeModel(), s).TargetProbability(0), 0.5);
  // The prior is on the target type, whichever type that is.
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const ObjectSearchModel yellow(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels),
                                 kYellowBlue, options);
  EXPECT_DOUBLE_EQ(TypeBelief(yellow, s).Probability(0, kYellowBlue), 0.8);
  EXPECT_DOUBLE_EQ(TypeBelief(yellow, s).Probability(0, kPinkBlue), 0.2);
}

TEST(TypeBelief, ATargetPriorOutsideTheOpenUnitIntervalIsRefused) {
  for (double q : {0.0, 1.0, -0.25, 1.5, std::nan("")}) {
    ObjectSearchOptions options;
    options.target_prior = q;
    try {
      (void)MakeModel(options);
      ADD_FAILURE() << q << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("target_prior"), std::string::npos) << e.what();
    }
  }
}

TEST(TypeBelief, UnoccludedReadingIsCertainAndImpossibleOnesAreIgnored) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = MakeState({{kYellowBlue, {5, 8, 0}}});
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kYellowBlue)});
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.0);
  EXPECT_DOUBLE_EQ(belief.NoTargetProbability(), 1.0);
  // A purple reading has probability 0 for both box types at level 0: the
  // posterior is kept and the view is not remembered, so a later reading
  // of it is fused.
  TypeBelief fresh(model, s);
  std::vector<LookOutcome> outcomes;
  EXPECT_FALSE(fresh.Update(s, {model.TableType(kPurple)}, &outcomes));
  EXPECT_EQ(outcomes[0], LookOutcome::kImpossible);
  EXPECT_DOUBLE_EQ(fresh.Probability(0, kYellowBlue), 0.5);
  EXPECT_EQ(fresh.views().Count(0), 0);
  EXPECT_TRUE(fresh.Update(s, {model.TableType(kYellowBlue)}, &outcomes));
  EXPECT_EQ(outcomes[0], LookOutcome::kFused);
  EXPECT_DOUBLE_EQ(fresh.Probability(0, kYellowBlue), 1.0);
  // With a v1 table (no "not seen" column) kNotSeen is impossible too.
  TypeBelief unseen(model, s);
  EXPECT_FALSE(unseen.Update(s, {kNotSeen}, &outcomes));
  EXPECT_EQ(outcomes[0], LookOutcome::kImpossible);
  EXPECT_DOUBLE_EQ(unseen.TargetProbability(0), 0.5);
}

// The box in the open, a cylinder (the occluder) that can stand in front of
// it at one of several cells, and a green block aside.
SearchState BoxWithOccluderAt(int cylinder_j) {
  return MakeState(
      {{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, cylinder_j, 0}}, {kGreen, {5, 2, 0}}});
}

TEST(TypeBelief, TenLooksAtAnUnchangedViewCountAsOne) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const int pb = model.TableType(kPinkBlue);
  const SearchState s = BoxWithOccluderAt(9);
  ASSERT_NE(model.OccluderMask(s, 0), 0u);
  TypeBelief belief(model, s);
  belief.Update(s, {pb, -1, -1});
  const double one_look = belief.TargetProbability(0);
  EXPECT_NEAR(one_look, 0.8 / 0.9, 1e-9);
  // Nine more looks, with moves of the green block between them (it hides
  // nothing, so the box's view is unchanged).
  SearchState walk = s;
  for (int n = 0; n < 9; ++n) {
    walk.objects[2].j = static_cast<std::int8_t>(2 + n % 2);
    ASSERT_EQ(model.ViewKeyOf(walk, 0), model.ViewKeyOf(s, 0));
    std::vector<LookOutcome> outcomes;
    belief.Update(walk, {pb, -1, -1}, &outcomes);
    EXPECT_EQ(outcomes[0], LookOutcome::kSeenView);
  }
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), one_look);
  // The occluder moves: a new view of the box, and its reading counts.
  SearchState moved = walk;
  moved.objects[1].j = 12;
  belief.Update(moved, {pb, -1, -1});
  EXPECT_NEAR(belief.TargetProbability(0), 0.64 / 0.65, 1e-9);
}

TEST(TypeBelief, ShufflingAnOccluderBetweenTwoCellsGivesTwoLooks) {
  // A -> B -> A -> B: the occluder in front of the box, then aside, then
  // back, then aside again. Only the first look at A and at B are fused.
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const int pb = model.TableType(kPinkBlue);
  TypeBelief belief(model, BoxWithOccluderAt(8));
  int fused = 0;
  for (int step = 0; step < 6; ++step) {
    const SearchState s = BoxWithOccluderAt(step % 2 == 0 ? 8 : 12);
    std::vector<LookOutcome> outcomes;
    belief.Update(s, {pb, -1, -1}, &outcomes);
    fused += outcomes[0] == LookOutcome::kFused ? 1 : 0;
  }
  EXPECT_EQ(fused, 2);
  EXPECT_EQ(belief.views().Count(0), 2);
  EXPECT_NEAR(belief.TargetProbability(0), 0.64 / 0.65, 1e-9);
}

TEST(TypeBelief, AFullViewMemoryFusesNoFurtherLook) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const int pb = model.TableType(kPinkBlue);
  // The cylinder at j = 6..10 hides part of the box at every one of them.
  TypeBelief belief(model, BoxWithOccluderAt(6));
  std::vector<LookOutcome> outcomes;
  for (int view = 0; view <= kViewSlots; ++view) {
    ASSERT_NE(model.OccluderMask(BoxWithOccluderAt(6 + view), 0), 0u);
    belief.Update(BoxWithOccluderAt(6 + view), {pb, -1, -1}, &outcomes);
    EXPECT_EQ(outcomes[0], view < kViewSlots ? LookOutcome::kFused : LookOutcome::kMemoryFull)
        << view;
  }
  const double p =
      std::pow(0.8, kViewSlots) / (std::pow(0.8, kViewSlots) + std::pow(0.1, kViewSlots));
  EXPECT_NEAR(belief.TargetProbability(0), p, 1e-9);
  // The samples carry the memory.
  std::mt19937_64 rng(1);
  for (const SearchState& x : belief.Sample(BoxWithOccluderAt(6), 5, rng)) {
    EXPECT_EQ(x.views.Count(0), kViewSlots);
    EXPECT_EQ(x.views.Classify(0, model.ViewKeyOf(BoxWithOccluderAt(6), 0)), LookVerdict::kSeen);
  }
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
  EXPECT_NEAR(pink / 4000.0, 0.35, 0.03);  // the posterior of HandComputedPosterior
}

TEST(TypeBelief, DeclarationValuesAreExact) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  // The pink_blue in the open, the cylinder aside; two pink readings.
  const SearchState s = MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {10, 12, 0}}});
  ASSERT_TRUE(model.IsMovable(s, 0));
  TypeBelief belief(model, s);
  const int pb = model.TableType(kPinkBlue);
  belief.Update(s, {pb, -1});
  SearchState aside = s;  // the pink_blue one cell along: a second view
  aside.objects[0].j = 9;
  belief.Update(aside, {pb, -1});
  const double p = 0.5 * 0.8 * 0.8 / (0.5 * 0.8 * 0.8 + 0.5 * 0.1 * 0.1);  // 0.9846
  EXPECT_NEAR(belief.TargetProbability(0), p, 1e-9);
  EXPECT_NEAR(belief.DeclarationValue(s, DeclareFind(0)), p * 10.0 + (1.0 - p) * -10000.0, 1e-9);
  EXPECT_NEAR(belief.DeclarationValue(s, DeclareNone()), (1.0 - p) * 10.0 + p * -250.0, 1e-9);
  EXPECT_DOUBLE_EQ(belief.DeclarationValue(s, DeclareFind(1)), -10000.0);  // not the target
  // An object that cannot be grasped cannot be declared.
  const SearchState hidden = HiddenTarget();
  EXPECT_DOUBLE_EQ(TypeBelief(model, hidden).DeclarationValue(hidden, DeclareFind(0)), -10000.0);
  EXPECT_TRUE(std::isnan(belief.DeclarationValue(s, MoveOutside(1))));
}

TEST(TypeBelief, SamplesAreStratifiedPerObject) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState s =
      MakeState({{kPinkBlue, {1, 1, 0}}, {kYellowBlue, {1, 8, 0}}, {kPinkBlue, {1, 14, 0}}});
  TypeBelief belief(model, s);
  const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
  belief.Update(s, {pb, yb, pb});
  SearchState along = s;  // each box one cell along: new views
  for (int o = 0; o < 3; ++o) ++along.objects[o].j;
  belief.Update(along, {pb, pb, yb});  // P(target): 0.9846, 0.5, 0.5
  ASSERT_NEAR(belief.TargetProbability(1), 0.5, 1e-12);
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    const int k = 100;
    const std::vector<SearchState> states = belief.Sample(s, k, rng);
    int pink[3] = {0, 0, 0}, both = 0;
    for (const SearchState& x : states) {
      for (int o = 0; o < 3; ++o) pink[o] += x.objects[o].type == kPinkBlue ? 1 : 0;
      both += x.objects[1].type == kPinkBlue && x.objects[2].type == kPinkBlue ? 1 : 0;
    }
    for (int o = 0; o < 3; ++o) {
      // floor or ceil of k P: the 1.5 % tail of object 0 is there once or twice.
      const double expected = k * belief.TargetProbability(o);
      EXPECT_GE(pink[o], std::floor(expected)) << "object " << o << " seed " << seed;
      EXPECT_LE(pink[o], std::ceil(expected)) << "object " << o << " seed " << seed;
    }
    // Objects 1 and 2 are dealt independently: about 25 states hold both
    // as pink_blue (50 or 0 if they were dealt in step).
    EXPECT_GT(both, 12) << seed;
    EXPECT_LT(both, 38) << seed;
  }
}

}  // namespace
}  // namespace actsee::planner
