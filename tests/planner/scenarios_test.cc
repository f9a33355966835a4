// The paper's eight scene files: they load, and on them the planners show
// what the cases are built for (case 4: DESPOT's first move opens the
// chain; case 5: it declares none; case 6: every planner takes the orange
// block outside; 7 and 8: greedy hits the step cap; 8: DESPOT finds the
// two-move plan), and no planner beats the clairvoyant bound.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "planner/belief.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/policies.h"
#include "tests/planner/sanitized.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT

core::Scene LoadCase(int n) {
  return yaml::LoadScene(
      std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case" + std::to_string(n) + ".yaml",
      core::Catalog::Default(), core::Shelf{});
}

// The cases the clairvoyant-bound tests search: all eight, or under the
// sanitizers (where the clairvoyant search runs ~200 times slower) one of
// each kind: two hidden objects, one move, a chain of two, no target.
std::vector<int> BoundCases() {
  if (testing::kSanitized) return {1, 2, 4, 5};
  return {1, 2, 3, 4, 5, 6, 7, 8};
}

TEST(Scenarios, AllEightLoad) {
  for (int n = 1; n <= 8; ++n) {
    const core::Scene scene = LoadCase(n);
    EXPECT_GE(scene.objects.size(), 3u) << "case " << n;
    EXPECT_EQ(scene.target_type, kPinkBlue);
  }
}

TEST(Scenarios, Case4DespotFirstMoveOpensTheChain) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(4));
  ASSERT_FALSE(model.IsMovable(s, 1));  // the yellow_blue is blocked
  TypeBelief belief(model, s);
  DespotPolicy despot(model, SmallBudget(), 4);
  const SearchAction a = despot.Act(belief, belief.MostLikely(s), 0);
  EXPECT_EQ(a.kind, ActionKind::kMoveInside) << ActionName(a);
  EXPECT_EQ(a.object, 2) << ActionName(a);  // the cylinder
  SearchState after = s;
  double reward = 0.0;
  model.Apply(after, a, &reward);
  EXPECT_TRUE(model.IsMovable(after, 1)) << ActionName(a);
}

TEST(Scenarios, Case5DespotDeclaresNone) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(5));
  DespotPolicy despot(model, SmallBudget(), 5);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    despot.set_seed(seed);
    EpisodeOptions options;
    options.record_trace = true;
    const EpisodeResult r = RunEpisode(model, s, despot, seed, options);
    ASSERT_FALSE(r.trace.empty());
    EXPECT_EQ(r.trace.back().action, DeclareNone()) << ActionName(r.trace.back().action);
    EXPECT_TRUE(r.success());
    EXPECT_EQ(r.end, EpisodeEnd::kNoneRight);
  }
}

TEST(Scenarios, GreedyHitsTheStepCapOnCase7AndTakesTheBlockOutOnCase8) {
  const ObjectSearchModel model = MakeModel();
  GreedyPolicy greedy(model);
  // Case 7: moves of the green block that each reduce one object's
  // occlusion and add to another's, to and fro until the step cap.
  const EpisodeResult seven = RunEpisode(model, model.FromScene(LoadCase(7)), greedy, 1);
  EXPECT_TRUE(seven.step_cap_hit());
  EXPECT_EQ(seven.end, EpisodeEnd::kStepCap);
  EXPECT_FALSE(seven.success());
  // Case 8: once its partial reveals are made, the moves left that buy
  // anything (ObjectSearchModel::WorthMaking) are MOVE_OUTSIDE ones; the
  // paper's greedy, which took a nudge for a look, shuffled until the cap.
  EpisodeOptions options;
  options.record_trace = true;
  const SearchState eight = model.FromScene(LoadCase(8));
  const EpisodeResult r = RunEpisode(model, eight, greedy, 1, options);
  EXPECT_FALSE(r.step_cap_hit());
  EXPECT_TRUE(r.success());
  EXPECT_EQ(r.end, EpisodeEnd::kFound);
  ASSERT_GE(r.trace.size(), 2u);
  EXPECT_EQ(r.trace[r.trace.size() - 2].action, MoveOutside(1))
      << ActionName(r.trace[r.trace.size() - 2].action);
  EXPECT_LT(r.discounted_reward, ClairvoyantValue(model, eight).value - 100.0);
}

TEST(Scenarios, Case6EveryPlannerTakesTheOrangeBlockOutside) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(6));
  GreedyPolicy greedy(model);
  OutOnlyPolicy out_only(model);
  DespotPolicy despot(model, SmallBudget(), 6);
  for (SearchPolicy* p : {static_cast<SearchPolicy*>(&despot), static_cast<SearchPolicy*>(&greedy),
                          static_cast<SearchPolicy*>(&out_only)}) {
    EpisodeOptions options;
    options.record_trace = true;
    const EpisodeResult r = RunEpisode(model, s, *p, 1, options);
    EXPECT_TRUE(r.success()) << p->name();
    EXPECT_NEAR(r.discounted_reward, -200.0 + 0.95 * 10.0, 1e-9) << p->name();
    ASSERT_FALSE(r.trace.empty());
    EXPECT_EQ(r.trace[0].action, MoveOutside(1)) << p->name();
  }
}

// DESPOT's first action on case 6's full shelf under `rewards`, with the
// box's P(target) set to q by the prior, before any look: DECLARE_NONE
// (worth none_correct - (none_correct - none_wrong) q) below `threshold`,
// the P where it equals the outside route's value, and MOVE_OUTSIDE above.
void ExpectCase6Choice(const core::Rewards& rewards, double q, double threshold) {
  ObjectSearchOptions options;
  options.target_prior = q;
  options.rewards = rewards;
  const ObjectSearchModel model = MakeModel(options);
  const SearchState s = model.FromScene(LoadCase(6));
  const TypeBelief belief(model, s);
  ASSERT_NEAR(belief.TargetProbability(0), q, 1e-12);
  const SearchState geometry = belief.MostLikely(s);
  EXPECT_NEAR(belief.DeclarationValue(geometry, DeclareNone()),
              rewards.none_correct - (rewards.none_correct - rewards.none_wrong) * q, 1e-9);
  DespotOptions budget = SmallBudget();
  budget.num_scenarios = 200;  // the benchmark's K
  DespotPolicy despot(model, budget, 6);
  const SearchAction a = despot.Act(belief, geometry, 0);
  if (q < threshold) {
    EXPECT_EQ(a, DeclareNone()) << "P(target) " << q << ": " << ActionName(a);
  } else {
    EXPECT_EQ(a, MoveOutside(1)) << "P(target) " << q << ": " << ActionName(a);
  }
}

TEST(Scenarios, Case6DeclaresNoneBelowPTargetOf077AndGoesOutsideAbove) {
  // On case 6's full shelf the only further look is a MOVE_OUTSIDE (-200,
  // then a find or a right "none", 0.95 x 10 either way: -190.5), so
  // DECLARE_NONE (10 - 260 P) is the model's optimum below P(target) =
  // 200.5 / 260 = 0.771: the threshold behind case 6's rare failures with
  // perception in the loop (docs/decisions-planner.md, "Case 6 at 500
  // runs"). 0.76 is where the purple_cup reading of that entry left the
  // box under q = 0.8.
  for (const double q : {0.76, 0.78}) ExpectCase6Choice(core::Rewards::Paper(), q, 0.771);
}

TEST(Scenarios, Case6ThresholdMovesWithTheRewards) {
  // With none_wrong -1000 a wrong "none" costs four times the paper's:
  // DECLARE_NONE is worth 10 - 1010 P, the outside route still -190.5, so
  // the threshold falls to P = 200.5 / 1010 = 0.199. DESPOT goes outside
  // at 0.44 (where the paper's rewards declare none) and still declares
  // none at 0.1.
  core::Rewards rewards;
  rewards.none_wrong = -1000.0;
  for (const double q : {0.1, 0.44}) ExpectCase6Choice(rewards, q, 0.199);
}

TEST(Scenarios, Case8DespotMakesRoomInsteadOfTakingTheBlockOutside) {
  // The cylinder's move that makes room has little utility; expanding every
  // feasible move, DESPOT finds it. The box may be a yellow_blue (P = 1/6
  // after the first look): knowing the types, the clairvoyant plan makes
  // room and uncovers (-11.375); DESPOT first moves the orange block to a
  // partial reveal, a fresh look that could settle "none" at once (the
  // cylinder's move shows nothing new of the box), then makes room and
  // uncovers (-15.29). It never pays 200 for MOVE_OUTSIDE.
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(8));
  DespotPolicy despot(model, SmallBudget(), 8);
  EpisodeOptions options;
  options.record_trace = true;
  const EpisodeResult r = RunEpisode(model, s, despot, 1, options);
  EXPECT_TRUE(r.success());
  const double bound = ClairvoyantValue(model, s).value;
  EXPECT_LE(r.discounted_reward, bound + 1e-9);
  EXPECT_GT(r.discounted_reward, bound - 5.0);
  for (const TraceStep& t : r.trace)
    EXPECT_NE(t.action.kind, ActionKind::kMoveOutside) << ActionName(t.action);
}

TEST(Scenarios, NoPlannerBeatsTheClairvoyantBound) {
  const ObjectSearchModel model = MakeModel();
  GreedyPolicy greedy(model);
  OutOnlyPolicy out_only(model);
  for (int n : BoundCases()) {
    const SearchState s = model.FromScene(LoadCase(n));
    const double bound = ClairvoyantValue(model, s).value;
    for (SearchPolicy* p :
         {static_cast<SearchPolicy*>(&greedy), static_cast<SearchPolicy*>(&out_only)}) {
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        EXPECT_LE(RunEpisode(model, s, *p, seed).discounted_reward, bound + 1e-9)
            << p->name() << " on case " << n;
      }
    }
  }
}

TEST(Clairvoyant, OneMoveCaseByBruteForce) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(2));
  // Best single move that makes the target graspable, found cell by cell.
  double best = -1e9;
  for (int o = 0; o < s.num_objects; ++o) {
    if (!model.IsMovable(s, o)) continue;
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 17; ++j) {
        SearchState t = s;
        double reward = 0.0;
        model.Apply(t, MoveInside(o, i, j), &reward);
        if (reward > -20.0 && model.IsMovable(t, 0)) best = std::max(best, reward + 0.95 * 10.0);
      }
    }
  }
  const ClairvoyantResult r = ClairvoyantValue(model, s);
  EXPECT_NEAR(r.value, best, 1e-9);
  EXPECT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(r.plan.back(), DeclareFind(0));
  EXPECT_DOUBLE_EQ(ClairvoyantValue(model, model.FromScene(LoadCase(5))).value, 10.0);
}

TEST(DespotObjectSearch, SameSeedSameAction) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(8));
  TypeBelief belief(model, s);
  DespotOptions o = SmallBudget();
  o.max_trials = testing::kSanitized ? 5 : 30;
  DespotPolicy a(model, o, 9), b(model, o, 9);
  EXPECT_EQ(a.Act(belief, belief.MostLikely(s), 0), b.Act(belief, belief.MostLikely(s), 0));
  EXPECT_EQ(a.last_result().value_nodes, b.last_result().value_nodes);
}

}  // namespace
}  // namespace actsee::planner

namespace actsee::planner {
namespace {

TEST(Bounds, BracketTheClairvoyantValueOnEveryCase) {
  // At the paper's discount and at a second one, the bounds and the
  // clairvoyant search all reading the model's. (At 0.5 the optimum on
  // cases 7 and 8 is to move forever, and the search stops at its node
  // limit there, inexact: a bound, not a value.)
  for (const double gamma : {core::kDiscount, 0.8, 0.99}) {
    ObjectSearchOptions options;
    options.discount = gamma;
    const ObjectSearchModel model = testing::MakeModel(options);
    for (int n : BoundCases()) {
      const SearchState s = model.FromScene(LoadCase(n));
      const ClairvoyantResult r = ClairvoyantValue(model, s);
      EXPECT_TRUE(r.exact) << "case " << n << " at " << gamma;
      EXPECT_LE(model.ParticleLowerBound(s), r.value + 1e-9) << "case " << n << " at " << gamma;
      EXPECT_GE(model.ParticleUpperBound(s), r.value - 1e-9) << "case " << n << " at " << gamma;
    }
  }
}

TEST(Bounds, BracketTheClairvoyantValueUnderOtherRewards) {
  // Valid rewards other than the paper's: a wrong "none" and a wrong find
  // at -1000, MOVE_OUTSIDE at -100; and a dearer cell with a dearer find.
  core::Rewards a;
  a.none_wrong = -1000.0;
  a.move_outside = -100.0;
  a.find_wrong = -1000.0;
  core::Rewards b;
  b.move_inside_per_cell = -5.0;
  b.same_place = -50.0;
  b.find_correct = 100.0;
  b.none_correct = 0.0;
  b.none_wrong = -20.0;
  for (const core::Rewards& rewards : {a, b}) {
    ASSERT_TRUE(rewards.IsValid()) << rewards.Describe();
    for (UpperBoundKind kind : {UpperBoundKind::kAdmissible}) {
      ObjectSearchOptions options;
      options.rewards = rewards;
      options.upper_bound = kind;
      const ObjectSearchModel model = testing::MakeModel(options);
      for (int n : BoundCases()) {
        const SearchState s = model.FromScene(LoadCase(n));
        const ClairvoyantResult r = ClairvoyantValue(model, s);
        EXPECT_TRUE(r.exact) << "case " << n << ", " << rewards.Describe();
        EXPECT_LE(model.ParticleLowerBound(s), r.value + 1e-9)
            << "case " << n << ", " << rewards.Describe();
        EXPECT_GE(model.ParticleUpperBound(s), r.value - 1e-9)
            << "case " << n << ", " << rewards.Describe();
      }
    }
  }
}

TEST(Bounds, FollowTheModelsRewards) {
  // The hidden target's bounds of FollowTheModelsDiscount, at 2 a cell and
  // find_correct 50: each term is the model's.
  ObjectSearchOptions options;
  options.rewards.move_inside_per_cell = -2.0;
  options.rewards.find_correct = 50.0;
  const ObjectSearchModel model = testing::MakeModel(options);
  const SearchState s = testing::HiddenTarget();
  EXPECT_DOUBLE_EQ(model.FindValueBound(s, false, false), -12.0 + 0.95 * 50.0);
  EXPECT_DOUBLE_EQ(model.ParticleLowerBound(s), -16.0 + 0.95 * 50.0);
  EXPECT_DOUBLE_EQ(ClairvoyantValue(model, s).value, -16.0 + 0.95 * 50.0);
  // No target on the particle: none_correct.
  ObjectSearchOptions none;
  none.rewards.none_correct = 3.0;
  const ObjectSearchModel three = testing::MakeModel(none);
  const SearchState absent = MakeState({{kYellowBlue, {1, 8, 0}}, {kGreen, {5, 2, 0}}});
  EXPECT_EQ(three.ParticleUpperBound(absent), 3.0);
  EXPECT_EQ(three.ParticleLowerBound(absent), 3.0);
  EXPECT_EQ(ClairvoyantValue(three, absent).value, 3.0);
}

TEST(Bounds, TheModelRefusesInvalidRewards) {
  ObjectSearchOptions options;
  options.rewards.none_wrong = 20.0;  // above none_correct
  try {
    testing::MakeModel(options);
    ADD_FAILURE() << "none_wrong 20 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rewards: none_wrong must be < none_correct"),
              std::string::npos)
        << e.what();
  }
}

TEST(Bounds, FollowTheModelsDiscount) {
  ObjectSearchOptions half;
  half.discount = 0.5;
  const ObjectSearchModel paper = testing::MakeModel();
  const ObjectSearchModel model = testing::MakeModel(half);
  EXPECT_EQ(paper.discount(), 0.95);
  EXPECT_EQ(model.discount(), 0.5);
  const SearchState s = testing::HiddenTarget();
  // The cylinder's cheapest conceivable move (6 cells) before the find.
  EXPECT_DOUBLE_EQ(paper.FindValueBound(s, false, false), -6.0 + 0.95 * 10.0);
  EXPECT_DOUBLE_EQ(model.FindValueBound(s, false, false), -6.0 + 0.5 * 10.0);
  // Moving forever at the cheapest move c: -c / (1 - gamma), 20 c at 0.95
  // and 2 c at 0.5.
  const double c = -paper.MovingForeverBound(s) * 0.05;
  EXPECT_GT(c, 0.0);
  EXPECT_NEAR(model.MovingForeverBound(s), -2.0 * c, 1e-9);
  // Greedy knowing the target: its revealing move (8 cells), then the find.
  EXPECT_DOUBLE_EQ(paper.ParticleLowerBound(s), -8.0 + 0.95 * 10.0);
  EXPECT_DOUBLE_EQ(model.ParticleLowerBound(s), -8.0 + 0.5 * 10.0);
  // Case 2's optimum is that move then the find: -8 + gamma 10.
  const ClairvoyantResult at_paper = ClairvoyantValue(paper, s);
  const ClairvoyantResult at_half = ClairvoyantValue(model, s);
  ASSERT_EQ(at_paper.plan.size(), 2u);
  ASSERT_EQ(at_half.plan.size(), 2u);
  EXPECT_DOUBLE_EQ(at_paper.value, 1.5);
  EXPECT_DOUBLE_EQ(at_half.value, -3.0);
}

TEST(Bounds, TheModelRefusesADiscountOutsideZeroToOne) {
  for (const double bad : {0.0, 1.0, 1.5, -0.5, std::nan("")}) {
    ObjectSearchOptions options;
    options.discount = bad;
    try {
      testing::MakeModel(options);
      ADD_FAILURE() << "discount " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("discount must be in (0, 1)"), std::string::npos)
          << e.what();
    }
  }
}

TEST(Bounds, PaperUpperBoundChargesOnePerMove) {
  ObjectSearchOptions options;
  options.upper_bound = UpperBoundKind::kPaper;
  const ObjectSearchModel paper = testing::MakeModel(options);
  const ObjectSearchModel admissible = testing::MakeModel();
  const SearchState s = testing::HiddenTarget();
  // Greedy knowing the target: one revealing move (cost 1), then the find.
  EXPECT_DOUBLE_EQ(paper.ParticleUpperBound(s), -1.0 + 0.95 * 10.0);
  // The cylinder (cell x 9) must move before the find, at no less than
  // |2 * 12 - 9 - 10| + 1 = 6 cells: to x cell 10 (the front one, 11, leaves
  // no room for its 5 cm), one cell aside.
  EXPECT_DOUBLE_EQ(admissible.ParticleUpperBound(s), -6.0 + 0.95 * 10.0);
  // At a second discount the same moves, discounted by it.
  options.discount = 0.5;
  EXPECT_DOUBLE_EQ(testing::MakeModel(options).ParticleUpperBound(s), -1.0 + 0.5 * 10.0);
  ObjectSearchOptions half;
  half.discount = 0.5;
  EXPECT_DOUBLE_EQ(testing::MakeModel(half).ParticleUpperBound(s), -6.0 + 0.5 * 10.0);
}

}  // namespace
}  // namespace actsee::planner
