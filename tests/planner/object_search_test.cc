// The object-search model: the action filter's five kinds of invalid move
// on hand-built scenes, the rewards of every action kind, the utility, and
// the observation model.
#include "planner/object_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "core/error.h"
#include "core/occlusion.h"
#include "core/random_scene.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

TEST(ActionFilter, EachInvalidKindIsRecognised) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  EXPECT_EQ(model.ClassifyMove(s, 0, 1, 13), MoveVerdict::kNotMovable);  // 1: occluded target
  EXPECT_EQ(model.ClassifyMove(s, 1, 5, 2), MoveVerdict::kCollision);    // 2: onto the green block
  EXPECT_EQ(model.ClassifyMove(s, 1, 0, 0), MoveVerdict::kCollision);  // 2: through the wall corner
  EXPECT_EQ(model.ClassifyMove(s, 2, 5, 10), MoveVerdict::kSelfOccluded);  // 3: behind the cylinder
  EXPECT_EQ(model.ClassifyMove(s, 1, 9, 8), MoveVerdict::kSamePlace);      // 4
  EXPECT_EQ(model.ClassifyMove(s, 1, 5, 8), MoveVerdict::kAlongXOnly);     // 5
  EXPECT_EQ(model.ClassifyMove(s, 1, 9, 12), MoveVerdict::kValid);
  EXPECT_EQ(model.ClassifyMove(s, 2, 5, 14), MoveVerdict::kValid);
  EXPECT_EQ(model.ClassifyMove(s, 6, 5, 14), MoveVerdict::kNoSuchObject);
}

TEST(ActionFilter, FeasibleMovesAreExactlyTheValidOnes) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  const MoveList moves = model.FeasibleMoves(s);
  int inside = 0, outside = 0;
  for (const MoveEffect& m : moves) {
    if (m.action.kind == ActionKind::kMoveInside) {
      ++inside;
      EXPECT_EQ(model.ClassifyMove(s, m.action.object, m.action.i, m.action.j), MoveVerdict::kValid)
          << ActionName(m.action);
    } else {
      ASSERT_EQ(m.action.kind, ActionKind::kMoveOutside);
      ++outside;
      EXPECT_TRUE(model.IsMovable(s, m.action.object));
    }
  }
  int valid = 0;
  for (int o = 0; o < s.num_objects; ++o) {
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 17; ++j)
        valid += model.ClassifyMove(s, o, i, j) == MoveVerdict::kValid ? 1 : 0;
    }
  }
  EXPECT_EQ(inside, valid);
  EXPECT_GT(valid, 20);       // valid moves are kept ...
  EXPECT_LT(valid, 2 * 204);  // ... and most of the 3 x 204 are not
  EXPECT_EQ(outside, 2);      // the cylinder and the green block
}

TEST(Rewards, EveryActionKind) {
  const ObjectSearchModel model = MakeModel();
  SearchState s = HiddenTarget();
  EXPECT_EQ(model.Reward(s, MoveInside(0, 1, 13)), -10000.0);  // not movable
  EXPECT_EQ(model.Reward(s, MoveInside(7, 1, 13)), -10000.0);  // no such object
  EXPECT_EQ(model.Reward(s, MoveInside(1, 5, 2)), -10000.0);   // collision
  EXPECT_EQ(model.Reward(s, MoveInside(1, 9, 8)), -20.0);      // own place
  // |12 - 8| + |2 * 12 - 9 - 9| = 4 + 6 cells.
  EXPECT_EQ(model.Reward(s, MoveInside(1, 9, 12)), -10.0);
  EXPECT_EQ(model.Reward(s, MoveInside(2, 3, 14)), -(12.0 + 16.0));
  EXPECT_EQ(model.Reward(s, MoveOutside(1)), -200.0);
  EXPECT_EQ(model.Reward(s, MoveOutside(0)), -10000.0);
  EXPECT_EQ(model.Reward(s, DeclareFind(2)), -10000.0);  // a green block is no target
  EXPECT_EQ(model.Reward(s, DeclareFind(0)), -10000.0);  // hidden: cannot be grasped
  EXPECT_EQ(model.Reward(s, DeclareNone()), -250.0);
  double reward = 0.0;
  EXPECT_FALSE(model.Apply(s, MoveInside(1, 9, 12), &reward));
  EXPECT_EQ(s.objects[1].j, 12);
  EXPECT_TRUE(model.IsMovable(s, 0));
  EXPECT_EQ(model.Reward(s, DeclareFind(0)), 10.0);
  EXPECT_TRUE(model.Apply(s, DeclareFind(0), &reward));
  const SearchState no_target = MakeState({{kYellowBlue, {1, 8, 0}}, {kGreen, {5, 2, 0}}});
  EXPECT_EQ(model.Reward(no_target, DeclareNone()), 10.0);
  // An invalid move changes nothing.
  SearchState t = HiddenTarget();
  model.Apply(t, MoveInside(1, 5, 2), &reward);
  EXPECT_EQ(t.objects[1].i, 9);
  EXPECT_EQ(t.objects[1].j, 8);
}

TEST(Utility, HandComputedForRevealingMove) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  double ratios[core::kMaxObjects] = {};
  model.OcclusionRatios(s, ratios);
  ASSERT_GT(ratios[0], 0.5);
  double p[core::kMaxObjects] = {1.0, 0.0, 0.0};
  for (const MoveEffect& m : model.FeasibleMoves(s)) {
    if (m.action == MoveInside(1, 9, 12)) {
      EXPECT_NEAR(m.reduction[0], ratios[0], 1e-6);
      // 100 * ORT + 10 * ORO(0) + 10 * OB(occludes the target) + 1 * (-10).
      EXPECT_NEAR(model.Utility(m, p), 100.0 * ratios[0] + 10.0 - 10.0, 1e-4);
      return;
    }
  }
  FAIL() << "MOVE_INSIDE(1, 9, 12) missing from the feasible moves";
}

TEST(Model, RatiosAgreeWithCore) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  core::Scene scene;
  for (int o = 0; o < s.num_objects; ++o) {
    scene.objects.push_back({s.objects[o].type, {s.objects[o].i, s.objects[o].j, s.objects[o].k}});
  }
  const std::vector<double> expected = core::OcclusionRatios(scene, model.catalog(), model.shelf());
  double ratios[core::kMaxObjects] = {};
  model.OcclusionRatios(s, ratios);
  for (int o = 0; o < s.num_objects; ++o) EXPECT_NEAR(ratios[o], expected[o], 1e-12);
}

TEST(Model, ObservationProbabilitiesSumToOne) {
  const ObjectSearchModel model = MakeModel();
  SearchState s = HiddenTarget();
  // A first step looks at the box afresh (the memory is empty; the two
  // other objects' types are not in doubt, so Step does not look at them);
  // the green block's move hides nothing, so the box keeps its level 7.
  SearchState next = s;
  model.Step(next, 1, MoveInside(2, 5, 14));
  ASSERT_EQ(next.views.fresh, 0x1);
  // Only the box is ambiguous: its code is in bits 0-3 (a type, or 0xE for
  // not seen), the others are 0xF.
  double total = 0.0;
  for (std::uint64_t t = 0; t < 0xF; ++t) {
    const std::uint64_t obs = 0xFFFFFFF0ULL | t;
    total += model.ObservationProbability(next, MoveInside(2, 5, 14), obs & 0xFFFULL);
  }
  EXPECT_NEAR(total, 1.0, 1e-6);
  EXPECT_EQ(model.ObservationProbability(next, MoveInside(2, 5, 14), 0xFFF),
            0.0);  // a fresh look reads
  // The same view again: no reading is the one outcome.
  SearchState again = next;
  model.Step(again, 2, MoveInside(2, 5, 12));
  EXPECT_EQ(again.views.fresh, 0x0);  // the box's view is as it was
  EXPECT_EQ(model.ObservationProbability(again, MoveInside(2, 5, 12), 0xFFF), 1.0);
  EXPECT_EQ(model.ObservationProbability(again, MoveInside(2, 5, 12), 0xFF0 | kYellowBlue), 0.0);
  // Step's observations are drawn from the same distribution.
  int read_as_yellow = 0;
  for (std::uint64_t r = 0; r < 2000; ++r) {
    SearchState copy = s;
    const StepResult step = model.Step(copy, r * 7919, MoveInside(2, 5, 14));
    EXPECT_FALSE(step.terminal);
    EXPECT_EQ(step.observation >> 4, 0xFFULL);
    read_as_yellow += (step.observation & 0xF) == kYellowBlue ? 1 : 0;
  }
  // Level 7 (h = 0.7): a pink_blue reads as its partner with h / 2 = 0.35.
  EXPECT_NEAR(read_as_yellow / 2000.0, 0.35, 0.04);
}

TEST(Model, ShapeClassesGroupTheTwoToneBoxes) {
  const ObjectSearchModel model = MakeModel();
  EXPECT_EQ(model.ShapeClass(kPinkBlue), model.ShapeClass(kYellowBlue));
  EXPECT_NE(model.ShapeClass(kPinkBlue), model.ShapeClass(kOrange));
  EXPECT_TRUE(model.IsAmbiguous(kYellowBlue));
  EXPECT_FALSE(model.IsAmbiguous(kPurple));
}

TEST(Model, ExpandsEveryFeasibleMoveByDefault) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = HiddenTarget();
  double p[core::kMaxObjects] = {0.6, 0.0, 0.0};
  std::vector<SearchAction> actions;
  model.ExpandedActions(s, p, 0.4, &actions);
  const MoveList moves = model.FeasibleMoves(s);
  ASSERT_EQ(actions.size(), moves.size() + 1);  // every move + DECLARE_NONE (the target is hidden)
  EXPECT_EQ(actions.back(), DeclareNone());
  for (const MoveEffect& m : moves) {
    EXPECT_NE(std::find(actions.begin(), actions.end(), m.action), actions.end())
        << ActionName(m.action);
  }
  // Best utility first.
  for (std::size_t a = 1; a + 1 < actions.size(); ++a) {
    const auto effect = [&](const SearchAction& x) {
      return *std::find_if(moves.begin(), moves.end(),
                           [&](const MoveEffect& m) { return m.action == x; });
    };
    EXPECT_GE(model.Utility(effect(actions[a - 1]), p), model.Utility(effect(actions[a]), p));
  }
}

TEST(Model, BelowTheRootExpandsTheBestMovesWorthMaking) {
  const ObjectSearchModel model = MakeModel();
  ASSERT_EQ(model.options().max_expanded_moves_below_root, 10);
  const SearchState s = HiddenTarget();
  double p[core::kMaxObjects] = {0.6, 0.0, 0.0};
  const MoveList moves = model.FeasibleMoves(s);
  std::vector<const MoveEffect*> worth;
  for (const MoveEffect& m : moves) {
    if (model.WorthMaking(s, m, p)) worth.push_back(&m);
  }
  ASSERT_GT(moves.size(), worth.size());  // some moves buy nothing here
  ASSERT_GT(worth.size(), 10u);           // and more than ten do
  std::vector<SearchAction> below;
  model.ExpandedActionsBelowRoot(s, p, 0.4, &below);
  ASSERT_EQ(below.size(), 11u);  // the ten best worth making + DECLARE_NONE
  EXPECT_EQ(below.back(), DeclareNone());
  // Exactly the ten of highest utility among the moves worth making.
  std::vector<double> utilities;
  for (const MoveEffect* m : worth) utilities.push_back(model.Utility(*m, p));
  std::sort(utilities.rbegin(), utilities.rend());
  for (std::size_t a = 0; a < 10; ++a) {
    const auto it = std::find_if(moves.begin(), moves.end(),
                                 [&](const MoveEffect& m) { return m.action == below[a]; });
    ASSERT_NE(it, moves.end());
    EXPECT_TRUE(model.WorthMaking(s, *it, p)) << ActionName(below[a]);
    EXPECT_EQ(model.Utility(*it, p), utilities[a]) << a;
  }
  // The root (depth 0) keeps every feasible move; a node below it gets the
  // short list; 0 restores every move at every depth.
  const std::vector<SearchState> one = {s};
  const ParticleView<SearchState> particles(one.data(), nullptr, 1);
  std::vector<SearchAction> root, deep;
  model.Actions(particles, 0, &root);
  model.Actions(particles, 3, &deep);
  const auto count_moves = [](const std::vector<SearchAction>& actions) {
    return std::count_if(actions.begin(), actions.end(), [](const SearchAction& a) {
      return a.kind == ActionKind::kMoveInside || a.kind == ActionKind::kMoveOutside;
    });
  };
  EXPECT_EQ(count_moves(root), static_cast<long>(moves.size()));
  EXPECT_GT(count_moves(deep), 0);
  EXPECT_LE(count_moves(deep), 10);
  ObjectSearchOptions all;
  all.max_expanded_moves_below_root = 0;
  std::vector<SearchAction> every;
  MakeModel(all).Actions(particles, 3, &every);
  EXPECT_EQ(every, root);
}

TEST(Model, ExpandsTopMovesAndDeclarationsWithThePapersLimit) {
  ObjectSearchOptions options;
  options.max_expanded_moves = 10;
  const ObjectSearchModel model = MakeModel(options);
  const SearchState s = HiddenTarget();
  double p[core::kMaxObjects] = {0.6, 0.0, 0.0};
  std::vector<SearchAction> actions;
  model.ExpandedActions(s, p, 0.4, &actions);
  ASSERT_EQ(actions.size(), 11u);  // 10 moves + DECLARE_NONE (the target is hidden)
  EXPECT_EQ(actions.back(), DeclareNone());
  // The first is the move of highest utility; all reveal the target.
  SearchState after = s;
  double reward = 0.0;
  model.Apply(after, actions[0], &reward);
  EXPECT_TRUE(model.IsMovable(after, 0));
}

TEST(Model, RejectsTablesThatDoNotFit) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  EXPECT_THROW(ObjectSearchModel(catalog, shelf, MakeSyntheticTable(catalog, 8), kPinkBlue),
               actsee::InputError);
  ObservationTable small({"green_block"}, 10, 10);
  EXPECT_THROW(ObjectSearchModel(catalog, shelf, small, kPinkBlue), actsee::InputError);
  core::Scene scene;
  scene.objects.push_back({kGreen, {5, 5, 0}});
  ObservationTable two({"pink_blue", "yellow_blue"}, 10, 10);
  const ObjectSearchModel model(catalog, shelf, two, kPinkBlue);
  EXPECT_THROW(model.FromScene(scene), actsee::InputError);
  // 15 types do not fit the 4-bit observation code beside "not seen" and
  // "no reading"; 14 do.
  std::vector<std::string> names = catalog.Names();
  while (names.size() < 14) names.push_back("extra_" + std::to_string(names.size()));
  EXPECT_NO_THROW(ObjectSearchModel(catalog, shelf, ObservationTable(names, 10, 10), kPinkBlue));
  names.push_back("one_too_many");
  try {
    ObjectSearchModel(catalog, shelf, ObservationTable(names, 10, 10), kPinkBlue);
    ADD_FAILURE() << "15 table types accepted";
  } catch (const actsee::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("15 types"), std::string::npos) << e.what();
  }
}

// One look per view in the generative model: Step reads an object only at
// a view it has not looked at, so moving an occluder back and forth
// (A -> B -> A -> B) reads the box twice, and a move that changes no view
// reads nothing.
TEST(Model, StepReadsEachViewOnce) {
  const ObjectSearchModel model = MakeModel();
  SearchState s =
      MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, 2, 0}}});
  ASSERT_NE(model.OccluderMask(s, 0), 0u);
  // The belief's first look (at s) is in the memory, as TypeBelief::Sample puts it there.
  s.views.Record(0, model.ViewKeyOf(s, 0), 0);
  int reads = 0;
  const SearchAction shuffle[] = {MoveInside(1, 9, 13), MoveInside(1, 9, 8), MoveInside(1, 9, 13),
                                  MoveInside(1, 9, 8)};
  for (const SearchAction& a : shuffle) {
    const StepResult r = model.Step(s, 77, a);
    ASSERT_EQ(r.reward, -(5.0 + 6.0));  // a valid move: |dj| 5, 2 * 12 - 9 - 9
    if ((r.observation & 0xF) != ObjectSearchModel::kNoReadingCode) ++reads;
  }
  EXPECT_EQ(reads, 1);  // A was the belief's; B once
  EXPECT_EQ(s.views.Count(0), 2);
  // The green block moves where it hides nothing: no object's view but its own changes.
  const StepResult nudge = model.Step(s, 78, MoveInside(2, 5, 3));
  EXPECT_EQ(nudge.observation & 0xF, static_cast<std::uint64_t>(ObjectSearchModel::kNoReadingCode));
  EXPECT_EQ(s.views.fresh, 0x0);  // the block's own view changed, but it is not in doubt
}

// A move's `views` bits are exactly the objects whose view key it changes.
TEST(Model, MoveViewBitsAgreeWithViewKeys) {
  const ObjectSearchModel model = MakeModel();
  int checked = 0;
  for (int n = 0; n < 40; ++n) {
    const SearchState s = model.FromScene(core::RandomScene(model.catalog(), model.shelf(), 23, n));
    for (const MoveEffect& m : model.UncachedFeasibleMoves(s)) {
      SearchState after = s;
      double reward = 0.0;
      model.Apply(after, m.action, &reward);
      for (int q = 0; q < s.num_objects; ++q) {
        const bool changed = model.ViewKeyOf(after, q) != model.ViewKeyOf(s, q);
        // A 16-bit collision can only hide a change.
        if (changed) {
          EXPECT_TRUE((m.views >> q) & 1u) << ActionName(m.action) << " object " << q;
        }
        if (!((m.views >> q) & 1u)) {
          EXPECT_FALSE(changed);
        }
        checked += changed ? 1 : 0;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// Greedy under one look per view: it does not nudge a block that changes
// no view; it moves the likely target to a view not looked at; with its
// views used up it declares its best guess.
TEST(Greedy, MakesOnlyMovesWorthMaking) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  SearchState s = MakeState({{kPinkBlue, {9, 12, 0}}, {kGreen, {10, 2, 0}}});
  s.views.Record(0, model.ViewKeyOf(s, 0), 0);
  double p[core::kMaxObjects] = {0.889};
  const SearchAction a = model.GreedyAction(s, p, 0.111);
  ASSERT_EQ(a.kind, ActionKind::kMoveInside) << ActionName(a);
  EXPECT_EQ(a.object, 0) << ActionName(a);
  SearchState after = s;
  double reward = 0.0;
  model.Apply(after, a, &reward);
  EXPECT_EQ(s.views.Classify(0, model.ViewKeyOf(after, 0)), LookVerdict::kFresh);
  for (const MoveEffect& m : model.UncachedFeasibleMoves(s)) {
    EXPECT_EQ(model.WorthMaking(s, m, p),
              m.action.object == 0 && m.action.kind == ActionKind::kMoveInside)
        << ActionName(m.action);
  }
  // Its memory full, the box's looks are over: FIND at P = 0.889.
  for (int v = 1; v < kViewSlots; ++v) s.views.Record(0, static_cast<ViewKey>(1000 + v), 0);
  EXPECT_EQ(model.GreedyAction(s, p, 0.111), DeclareFind(0));
}

// The view key is a function of an object's shape, pose and the part of it
// the objects in front hide on the back plane (the hidden profile: here a
// list of (y, height) steps at every edge, in 1e-4 cm): on random scenes and
// walks, two (state, object) pairs with the same shape, pose and profile
// have the same key, and pairs that differ have different keys but for
// rare 16-bit collisions.
TEST(Model, ViewKeysFollowPoseAndHiddenProfile) {
  const ObjectSearchModel model = MakeModel();
  std::mt19937_64 rng(3);
  std::map<std::vector<long long>, ViewKey> key_of_view;
  int collisions = 0, repeats = 0, same_profile_other_occluders = 0;
  std::map<std::vector<long long>, std::vector<int>> occluders_of_view;
  for (int n = 0; n < 60; ++n) {
    SearchState s = model.FromScene(core::RandomScene(model.catalog(), model.shelf(), 17, n));
    for (int step = 0; step < 6; ++step) {
      for (int o = 0; o < s.num_objects; ++o) {
        if (!s.objects[o].present) {
          EXPECT_EQ(model.ViewKeyOf(s, o), 0);
          continue;
        }
        std::vector<long long> view = {model.ShapeClass(s.objects[o].type), s.objects[o].i,
                                       s.objects[o].j, s.objects[o].k};
        const core::BackPlaneRect self = model.RectOf(s, o);
        const std::uint32_t mask = model.OccluderMask(s, o);
        std::vector<int> occluders;
        std::vector<double> ys = {self.y_min_cm, self.y_max_cm};
        for (int q = 0; q < s.num_objects; ++q) {
          if (!((mask >> q) & 1u)) continue;
          const core::BackPlaneRect r = model.RectOf(s, q);
          ys.push_back(std::clamp(r.y_min_cm, self.y_min_cm, self.y_max_cm));
          ys.push_back(std::clamp(r.y_max_cm, self.y_min_cm, self.y_max_cm));
        }
        std::sort(ys.begin(), ys.end());
        double last = -1.0;
        for (std::size_t e = 0; e + 1 < ys.size(); ++e) {
          if (!(ys[e + 1] > ys[e])) continue;
          const double y = 0.5 * (ys[e] + ys[e + 1]);
          double hidden = 0.0;
          for (int q = 0; q < s.num_objects; ++q) {
            const core::BackPlaneRect r = model.RectOf(s, q);
            if (((mask >> q) & 1u) && r.y_min_cm <= y && y <= r.y_max_cm) {
              hidden = std::max(hidden, std::min(r.height_cm, self.height_cm));
            }
          }
          if (hidden != last)
            view.insert(view.end(), {std::llround(ys[e] * 1e4), std::llround(hidden * 1e4)});
          last = hidden;
        }
        for (int q = 0; q < s.num_objects; ++q) {
          if ((mask >> q) & 1u)
            occluders.insert(occluders.end(), {q, s.objects[q].i, s.objects[q].j, s.objects[q].k});
        }
        const ViewKey key = model.ViewKeyOf(s, o);
        EXPECT_NE(key, 0);
        auto [it, inserted] = key_of_view.emplace(view, key);
        auto [seen, first] = occluders_of_view.emplace(view, occluders);
        if (!inserted) {
          ++repeats;
          EXPECT_EQ(it->second, key);
          same_profile_other_occluders += seen->second != occluders ? 1 : 0;
        }
      }
      const std::vector<MoveEffect> moves = model.UncachedFeasibleMoves(s);
      if (moves.empty()) break;
      double reward = 0.0;
      model.Apply(s, moves[rng() % moves.size()].action, &reward);
    }
  }
  std::map<ViewKey, int> views_of_key;
  for (const auto& [view, key] : key_of_view) collisions += views_of_key[key]++ > 0 ? 1 : 0;
  EXPECT_GT(repeats, 100);                     // moves that leave views as they were
  EXPECT_GT(same_profile_other_occluders, 0);  // an occluder moved without changing what it hides
  EXPECT_GT(key_of_view.size(), 500u);
  // A uniform 16-bit hash collides in about n^2 / 2^17 of n views.
  const double n = static_cast<double>(key_of_view.size());
  EXPECT_LE(collisions, 2.0 * n * n / 131072.0 + 3.0) << n << " views";
}

}  // namespace
}  // namespace actsee::planner
