// The look model (object_search_types.h, ViewMemory): repeated looks at one
// view weighed as the Dirichlet-multinomial of the row's concentration, in
// the belief, in DESPOT's Step and in the table-sampled world, against
// hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <random>
#include <vector>

#include "planner/belief.h"
#include "planner/observation_source.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT

// NoisyBoxTable (a two-tone box read right with 0.8, as its partner with
// 0.1, as each other type with 0.025) with every row's concentration a.
ObjectSearchModel NoisyBoxModel(float a) {
  return ObjectSearchModel(core::Catalog::Default(), core::Shelf{},
                           WithConcentration(NoisyBoxTable(), a), kPinkBlue);
}

// The box behind the cylinder (a view), and a green block aside that can
// move without changing it.
SearchState HiddenBox(int green_j = 2) {
  return MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, green_j, 0}}});
}

TEST(LookModel, ARepeatedLookIsWeighedByTheDirichletMultinomial) {
  const ObjectSearchModel model = NoisyBoxModel(4.0f);
  const int pb = model.TableType(kPinkBlue);
  TypeBelief belief(model, HiddenBox());
  std::vector<LookOutcome> outcomes;
  belief.Update(HiddenBox(), {pb, -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kFused);
  EXPECT_NEAR(belief.TargetProbability(0), 0.8 / 0.9, 1e-6);  // odds 8
  // The same view (the green block moved, which hides nothing), pink_blue
  // again: (4 0.8 + 1) / 5 = 0.84 against (4 0.1 + 1) / 5 = 0.28, odds 3.
  const SearchState nudged = HiddenBox(3);
  ASSERT_EQ(model.ViewKeyOf(nudged, 0), model.ViewKeyOf(HiddenBox(), 0));
  belief.Update(nudged, {pb, -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kFusedAgain);
  EXPECT_NEAR(belief.TargetProbability(0), 24.0 / 25.0, 1e-6);
  // A third look reads yellow_blue: (4 0.1 + 0) / 6 against (4 0.8 + 0) / 6.
  belief.Update(HiddenBox(), {model.TableType(kYellowBlue), -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kFusedAgain);
  EXPECT_NEAR(belief.TargetProbability(0), 3.0 / 4.0, 1e-6);  // odds 24 / 8
  const ViewSlot* slot = belief.views().Find(0, model.ViewKeyOf(HiddenBox(), 0));
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(slot->looks, 3);
  EXPECT_EQ(slot->CountOf(pb), 2);
  EXPECT_EQ(belief.views().Count(0), 1);
}

// n identical readings at one view (n = the 15 a view holds): the odds
// are the closed form
// prod_k (a 0.8 + k) / (a 0.1 + k), which grows like n^(0.7 a), where
// fusing every look as independent would give 8^n.
TEST(LookModel, TheEvidenceOfOneViewGrowsPolynomially) {
  const float a = 2.0f;
  const ObjectSearchModel model = NoisyBoxModel(a);
  const int pb = model.TableType(kPinkBlue);
  TypeBelief belief(model, HiddenBox());
  const int n = ViewSlot::kMaxLooks;
  double log_odds = 0.0;
  for (int k = 0; k < n; ++k) {
    belief.Update(HiddenBox(2 + k % 2), {pb, -1, -1});
    log_odds += std::log((a * 0.8 + k) / (a * 0.1 + k));
  }
  // One look more than a view holds is not fused.
  std::vector<LookOutcome> outcomes;
  belief.Update(HiddenBox(), {pb, -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kViewFull);
  const double p = belief.TargetProbability(0);
  EXPECT_NEAR(std::log(p / (1.0 - p)), log_odds, 1e-6);
  EXPECT_NEAR(log_odds,
              std::lgamma(a * 0.8 + n) - std::lgamma(a * 0.8) - std::lgamma(a * 0.1 + n) +
                  std::lgamma(a * 0.1),
              1e-9);
  EXPECT_LT(log_odds, 0.25 * n * std::log(8.0));
}

// The readings at one view are exchangeable: their order does not change
// the posterior.
TEST(LookModel, TheOrderOfTheReadingsAtOneViewDoesNotMatter) {
  const ObjectSearchModel model = NoisyBoxModel(3.0f);
  const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
  const int purple = model.TableType(kPurple);
  const std::vector<int> order_a = {pb, yb, pb, purple, pb};
  const std::vector<int> order_b = {purple, pb, pb, yb, pb};
  TypeBelief a(model, HiddenBox()), b(model, HiddenBox());
  for (std::size_t k = 0; k < order_a.size(); ++k) {
    a.Update(HiddenBox(2 + k % 2), {order_a[k], -1, -1});
    b.Update(HiddenBox(2 + k % 2), {order_b[k], -1, -1});
  }
  EXPECT_NEAR(a.TargetProbability(0), b.TargetProbability(0), 1e-6);
  // The closed form: pink_blue three times, yellow_blue and purple once,
  // alpha = a p = (2.4, 0.3, 0.075) for a pink_blue and (0.3, 2.4, 0.075)
  // for a yellow_blue; the purple terms cancel, and the odds are
  // (2.4 3.4 4.4 0.3) / (0.3 1.3 2.3 2.4).
  const double odds = (3.4 * 4.4) / (1.3 * 2.3);
  EXPECT_NEAR(a.TargetProbability(0), odds / (1.0 + odds), 1e-6);
}

// A -> B -> A -> B: returning to a view resumes its counts, so shuffling
// collects Polya-weighed repeats of two views, not four fresh looks.
TEST(LookModel, ReturningToAViewResumesItsCounts) {
  const float a = 1.0f;
  const ObjectSearchModel model = NoisyBoxModel(a);
  const int pb = model.TableType(kPinkBlue);
  auto with_cylinder_at = [](int j) {
    return MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, j, 0}}, {kGreen, {5, 2, 0}}});
  };
  TypeBelief belief(model, with_cylinder_at(8));
  std::vector<LookOutcome> outcomes;
  int fresh = 0, again = 0;
  for (int step = 0; step < 4; ++step) {
    belief.Update(with_cylinder_at(step % 2 == 0 ? 8 : 12), {pb, -1, -1}, &outcomes);
    fresh += outcomes[0] == LookOutcome::kFused ? 1 : 0;
    again += outcomes[0] == LookOutcome::kFusedAgain ? 1 : 0;
  }
  EXPECT_EQ(fresh, 2);
  EXPECT_EQ(again, 2);
  EXPECT_EQ(belief.views().Count(0), 2);
  // Each view: 0.8 then (0.8 a + 1) / (a + 1), against 0.1 then (0.1 a + 1) / (a + 1).
  const double per_view = 8.0 * (0.8 * a + 1.0) / (0.1 * a + 1.0);
  const double odds = per_view * per_view;
  EXPECT_NEAR(belief.TargetProbability(0), odds / (1.0 + odds), 1e-6);
  // Four looks fused as independent would have given odds 8^4 = 4096.
  EXPECT_LT(odds, 400.0);
}

// Step at a view read twice as pink_blue and once as yellow_blue draws
// from the predictive (a p + c) / (a + 3), and ObservationProbability
// gives the same numbers.
TEST(LookModel, StepDrawsARepeatFromThePredictive) {
  const float a = 4.0f;
  const ObjectSearchModel model = NoisyBoxModel(a);
  const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
  SearchState start = HiddenBox();
  const ViewKey view = model.ViewKeyOf(start, 0);
  for (int reading : {pb, yb, pb}) ASSERT_TRUE(start.views.Record(0, view, reading));
  const SearchAction nudge = MoveInside(2, 5, 3);
  const int n = 40000;
  int read_pb = 0, read_yb = 0;
  std::mt19937_64 rng(5);
  double p_pb = -1.0, p_yb = -1.0;
  for (int r = 0; r < n; ++r) {
    SearchState s = start;
    const StepResult step = model.Step(s, rng(), nudge);
    ASSERT_EQ(s.views.fresh & 1u, 1u);
    const int code = static_cast<int>(step.observation & 0xF);
    if (code == pb) {
      ++read_pb;
      if (p_pb < 0) p_pb = model.ObservationProbability(s, nudge, step.observation);
    }
    if (code == yb) {
      ++read_yb;
      if (p_yb < 0) p_yb = model.ObservationProbability(s, nudge, step.observation);
    }
  }
  const double expect_pb = (a * 0.8 + 2.0) / (a + 3.0), expect_yb = (a * 0.1 + 1.0) / (a + 3.0);
  // Binomial standard errors at n = 40000 are below 0.0025.
  EXPECT_NEAR(static_cast<double>(read_pb) / n, expect_pb, 0.01);
  EXPECT_NEAR(static_cast<double>(read_yb) / n, expect_yb, 0.01);
  // The green block's own reading (certain) is packed as no reading: the
  // observation's other objects do not change these.
  EXPECT_NEAR(p_pb, expect_pb, 1e-6);
  EXPECT_NEAR(p_yb, expect_yb, 1e-6);
}

// At concentration 0 a repeated look is neither drawn nor fused: Step
// packs no reading, the belief skips it.
TEST(LookModel, ConcentrationZeroKeepsTheFirstLook) {
  const ObjectSearchModel model = NoisyBoxModel(0.0f);
  const int pb = model.TableType(kPinkBlue);
  SearchState s = HiddenBox();
  ASSERT_TRUE(s.views.Record(0, model.ViewKeyOf(s, 0), pb));
  const StepResult step = model.Step(s, 11, MoveInside(2, 5, 3));
  EXPECT_EQ(step.observation & 0xF, static_cast<std::uint64_t>(ObjectSearchModel::kNoReadingCode));
  EXPECT_EQ(s.views.fresh & 1u, 0u);
  TypeBelief belief(model, HiddenBox());
  belief.Update(HiddenBox(), {pb, -1, -1});
  std::vector<LookOutcome> outcomes;
  belief.Update(HiddenBox(3), {model.TableType(kYellowBlue), -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kSeenView);
  EXPECT_NEAR(belief.TargetProbability(0), 0.8 / 0.9, 1e-6);
}

// A fourth distinct reading at one view does not fit its slot: not fused.
TEST(LookModel, AFourthDistinctReadingAtOneViewIsNotFused) {
  const ObjectSearchModel model = NoisyBoxModel(1.0f);
  TypeBelief belief(model, HiddenBox());
  std::vector<LookOutcome> outcomes;
  const int readings[] = {model.TableType(kPinkBlue), model.TableType(kYellowBlue),
                          model.TableType(kPurple), model.TableType(kOrange)};
  for (int k = 0; k < 4; ++k) belief.Update(HiddenBox(2 + k % 2), {readings[k], -1, -1}, &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kViewFull);
  const ViewSlot* slot = belief.views().Find(0, model.ViewKeyOf(HiddenBox(), 0));
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(slot->looks, 3);
}

// The belief and DESPOT's Step remember the same looks (one rule,
// ObjectSearchModel::ClassifyLook): a scenario stepped through a walk of
// moves, and the belief given what the world would read (Step's reading
// where Step fused one, the true type's reading elsewhere), end every step
// with the same view memory. A look at an object whose type is not in
// doubt is not remembered: the green block, moved to five views, takes no
// slot (the belief used to take one per view, which Step never did).
TEST(LookModel, TheBeliefRemembersTheLooksStepDoes) {
  const ObjectSearchModel model = NoisyBoxModel(2.0f);
  const SearchState start = HiddenBox();
  TypeBelief belief(model, start);
  std::vector<LookOutcome> outcomes;
  belief.Update(
      start, {model.TableType(kPinkBlue), model.TableType(kPinkCylinder), model.TableType(kGreen)},
      &outcomes);
  EXPECT_EQ(outcomes[0], LookOutcome::kFused);
  EXPECT_EQ(outcomes[1], LookOutcome::kNotInDoubt);
  EXPECT_EQ(outcomes[2], LookOutcome::kNotInDoubt);
  SearchState scenario = belief.MostLikely(start);
  const SearchAction walk[] = {MoveInside(2, 5, 3), MoveInside(1, 9, 13), MoveInside(2, 5, 4),
                               MoveInside(1, 9, 8), MoveInside(2, 6, 3),  MoveInside(2, 5, 2),
                               MoveInside(2, 6, 4)};
  int box_looks = 1;
  std::uint64_t random = 17;
  for (const SearchAction& a : walk) {
    const StepResult step = model.Step(scenario, random++, a);
    ASSERT_LT(step.reward, 0.0) << ActionName(a);
    ASSERT_GT(step.reward, -20.0) << ActionName(a);  // a valid move
    std::vector<int> readings(scenario.num_objects);
    for (int o = 0; o < scenario.num_objects; ++o) {
      const int code = static_cast<int>((step.observation >> (4 * o)) & 0xF);
      readings[o] = code == ObjectSearchModel::kNoReadingCode
                        ? model.TableType(scenario.objects[o].type)
                        : (code == ObjectSearchModel::kNotSeenCode ? kNotSeen : code);
    }
    belief.Update(scenario, readings, &outcomes);
    EXPECT_TRUE(belief.views().slots == scenario.views.slots) << ActionName(a);
    EXPECT_EQ(belief.views().fresh, scenario.views.fresh) << ActionName(a);
    EXPECT_EQ(outcomes[1], LookOutcome::kNotInDoubt) << ActionName(a);
    EXPECT_EQ(outcomes[2], LookOutcome::kNotInDoubt) << ActionName(a);
    box_looks += (scenario.views.fresh & 1u) ? 1 : 0;
  }
  EXPECT_EQ(belief.views().Count(1), 0);
  EXPECT_EQ(belief.views().Count(2), 0);
  EXPECT_GE(belief.views().Count(0), 2);  // the cylinder moved off the box and back
  EXPECT_EQ(box_looks, 1 + static_cast<int>(std::size(walk)));  // a = 2: every repeat fused
}

// The table-sampled world follows the model: at a tiny concentration a
// second look at one view repeats the first reading; at a huge one the
// two looks are nearly independent draws from the row (agreeing with
// probability 0.8^2 + 0.1^2 + 4 0.025^2 = 0.6525).
TEST(LookModel, TheTableSampledWorldRepeatsAsTheModelSays) {
  for (const float a : {0.001f, 10000.0f}) {
    const ObjectSearchModel model = NoisyBoxModel(a);
    TableObservationSource source;
    std::mt19937_64 rng(3);
    const int episodes = 4000;
    int agree = 0;
    for (int e = 0; e < episodes; ++e) {
      source.BeginEpisode();
      const int first = source.Observe(model, HiddenBox(), 0, rng).readings[0];
      const int second = source.Observe(model, HiddenBox(3), 1, rng).readings[0];
      agree += first == second ? 1 : 0;
    }
    const double rate = static_cast<double>(agree) / episodes;
    if (a < 1.0f) {
      EXPECT_GT(rate, 0.995) << a;
    } else {
      EXPECT_NEAR(rate, 0.6525, 0.025) << a;
    }
  }
}

}  // namespace
}  // namespace actsee::planner
