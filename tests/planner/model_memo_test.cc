// The object-search model's memos and shortcuts change only the time, never
// a result: on random scenes and random walks from them, the memoised
// feasible moves (with the view keys they lead to) equal the ones computed afresh and the action
// filter's verdicts cell by cell; the utility equals the plain sum over every object; the memoised
// bounds equal their values computed afresh; and Step, whose last move is memoised, agrees with a
// model that never hits its memo, in a copy of a model too once the original is gone.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "core/occlusion.h"
#include "core/random_scene.h"
#include "planner/object_search.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

// States reached from random scenes by a few random feasible moves, with
// the types of ambiguous objects redrawn within their class (as DESPOT's
// particles differ).
std::vector<SearchState> RandomStates(const ObjectSearchModel& model, int scenes, int walk,
                                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<SearchState> out;
  for (int n = 0; n < scenes; ++n) {
    const core::Scene scene = core::RandomScene(model.catalog(), model.shelf(), seed, n);
    SearchState s = model.FromScene(scene);
    for (int step = 0; step <= walk; ++step) {
      SearchState t = s;
      for (int o = 0; o < t.num_objects; ++o) {
        const std::vector<int>& types = model.ClassTypes(model.ShapeClass(t.objects[o].type));
        t.objects[o].type = static_cast<std::int8_t>(types[rng() % types.size()]);
      }
      out.push_back(t);
      const std::vector<MoveEffect> moves = model.UncachedFeasibleMoves(s);
      if (moves.empty()) break;
      double reward = 0.0;
      model.Apply(s, moves[rng() % moves.size()].action, &reward);
    }
  }
  return out;
}

bool SameState(const SearchState& a, const SearchState& b) {
  return std::memcmp(a.objects.data(), b.objects.data(), sizeof a.objects) == 0 &&
         a.num_objects == b.num_objects && a.views.slots == b.views.slots &&
         a.views.fresh == b.views.fresh;
}

bool SameEffect(const MoveEffect& a, const MoveEffect& b) {
  return a.action == b.action && a.action.kind == b.action.kind && a.reward == b.reward &&
         std::memcmp(a.reduction.data(), b.reduction.data(), sizeof a.reduction) == 0 &&
         a.occludes == b.occludes && a.changes == b.changes && a.views == b.views &&
         a.next_views == b.next_views;
}

std::vector<double> CoreRatios(const ObjectSearchModel& model, const SearchState& s) {
  core::Scene scene;
  std::vector<int> index(s.num_objects, -1);
  for (int o = 0; o < s.num_objects; ++o) {
    if (!s.objects[o].present) continue;
    index[o] = static_cast<int>(scene.objects.size());
    scene.objects.push_back({s.objects[o].type, {s.objects[o].i, s.objects[o].j, s.objects[o].k}});
  }
  const std::vector<double> present = core::OcclusionRatios(scene, model.catalog(), model.shelf());
  std::vector<double> ratios(core::kMaxObjects, 0.0);
  for (int o = 0; o < s.num_objects; ++o) {
    if (index[o] >= 0) ratios[o] = present[index[o]];
  }
  return ratios;
}

TEST(ModelMemo, FeasibleMovesEqualTheFilterAndCoresRatiosOnRandomScenes) {
  const ObjectSearchModel model = MakeModel();
  const std::vector<SearchState> states = RandomStates(model, 12, 3, 21);
  ASSERT_GT(states.size(), 30u);
  std::mt19937_64 rng(5);
  int checked_moves = 0;
  for (const SearchState& s : states) {
    const std::vector<MoveEffect> fresh = model.UncachedFeasibleMoves(s);
    const MoveList memo = model.FeasibleMoves(s);
    ASSERT_EQ(memo.size(), fresh.size());
    for (std::size_t m = 0; m < fresh.size(); ++m) EXPECT_TRUE(SameEffect(memo[m], fresh[m])) << m;
    // The list, in order, is every MOVE_INSIDE the filter calls valid
    // (objects, then cells by i and j), each object's MOVE_OUTSIDE after.
    std::vector<SearchAction> expected;
    for (int o = 0; o < s.num_objects; ++o) {
      if (!model.IsMovable(s, o)) continue;
      for (int i = 0; i < model.shelf().cells_x; ++i) {
        for (int j = 0; j < model.shelf().cells_y; ++j) {
          if (model.ClassifyMove(s, o, i, j) == MoveVerdict::kValid)
            expected.push_back(MoveInside(o, i, j));
        }
      }
      expected.push_back(MoveOutside(o));
    }
    ASSERT_EQ(fresh.size(), expected.size());
    const std::vector<double> before = CoreRatios(model, s);
    double p[core::kMaxObjects];
    for (double& x : p) x = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    for (std::size_t m = 0; m < fresh.size(); ++m) {
      const MoveEffect& e = fresh[m];
      ASSERT_EQ(e.action, expected[m]) << ActionName(e.action);
      ASSERT_EQ(e.action.kind, expected[m].kind);
      SearchState after = s;
      double reward = 0.0;
      model.Apply(after, e.action, &reward);
      EXPECT_EQ(e.reward, reward);
      // The view keys the move records are those of the geometry it leads
      // to (0 for an object it takes off the shelf), and every view the move
      // changes is among them.
      for (int q = 0; q < s.num_objects; ++q) {
        const bool listed = (e.views >> q) & 1u;
        if (listed) {
          EXPECT_EQ(e.next_views[q],
                    after.objects[q].present ? model.ViewKeyOf(after, q) : ViewKey{0})
              << ActionName(e.action) << " object " << q;
        } else {
          EXPECT_EQ(e.next_views[q], ViewKey{0});
          if (s.objects[q].present) {
            EXPECT_EQ(model.ViewKeyOf(after, q), model.ViewKeyOf(s, q)) << q;
          }
        }
      }
      const std::vector<double> ratios = CoreRatios(model, after);
      for (int q = 0; q < core::kMaxObjects; ++q) {
        const double expected_reduction = q == e.action.object ? 0.0 : before[q] - ratios[q];
        EXPECT_NEAR(e.reduction[q], expected_reduction, 1e-6)
            << ActionName(e.action) << " object " << q;
        EXPECT_EQ((e.changes >> q) & 1u, e.reduction[q] != 0.0f ? 1u : 0u);
      }
      // The utility summed over every object, as eq. 5 reads.
      double ort = 0.0, oro = 0.0, ob = 0.0;
      for (int q = 0; q < core::kMaxObjects; ++q) {
        ort += p[q] * e.reduction[q];
        oro += (1.0 - p[q]) * e.reduction[q];
        if (e.occludes & (1u << q)) ob += p[q];
      }
      const UtilityWeights& w = model.options().weights;
      EXPECT_EQ(model.Utility(e, p), w.w1_target_reduction * ort + w.w2_other_reduction * oro +
                                         w.w3_occluder_bonus * ob + w.w4_move_cost * e.reward);
      ++checked_moves;
    }
  }
  EXPECT_GT(checked_moves, 1000);
}

TEST(ModelMemo, BoundsEqualTheirValuesComputedAfresh) {
  for (UpperBoundKind kind : {UpperBoundKind::kAdmissible, UpperBoundKind::kPaper}) {
    ObjectSearchOptions options;
    options.upper_bound = kind;
    const ObjectSearchModel model = MakeModel(options);
    const std::vector<SearchState> states = RandomStates(model, 40, 4, 33);
    // Twice over, so that the second pass reads the memo (or what is left
    // of it after the other states have taken its slots).
    for (int pass = 0; pass < 2; ++pass) {
      for (const SearchState& s : states) {
        EXPECT_EQ(model.ParticleLowerBound(s), model.UncachedParticleLowerBound(s));
        EXPECT_EQ(model.ParticleUpperBound(s), model.UncachedParticleUpperBound(s));
      }
    }
  }
}

// With concentration 0 (a repeat is not fused) and 2 (a repeat is drawn
// from the look model's predictive).
class StepMemo : public ::testing::TestWithParam<float> {};

TEST_P(StepMemo, StepAgreesWithAModelThatNeverHitsItsMemo) {
  const core::Catalog catalog = core::Catalog::Default();
  const ObservationTable table =
      WithConcentration(MakeSyntheticTable(catalog, core::Shelf{}.theta_levels), GetParam());
  const ObjectSearchModel warm(catalog, core::Shelf{}, table, kPinkBlue);
  const ObjectSearchModel cold(catalog, core::Shelf{}, table, kPinkBlue);
  const std::vector<SearchState> states = RandomStates(warm, 10, 3, 44);
  // A move of another geometry, so that cold's one-slot memo never holds
  // the move that follows.
  const SearchState other = MakeState({{kGreen, {2, 2, 0}}});
  std::mt19937_64 rng(9);
  int moves = 0;
  for (const SearchState& s : states) {
    std::vector<SearchAction> actions;
    for (const MoveEffect& e : warm.UncachedFeasibleMoves(s)) actions.push_back(e.action);
    // Invalid ones too: a hidden object, a collision, the same place.
    for (int o = 0; o < s.num_objects; ++o) {
      actions.push_back(MoveOutside(o));
      actions.push_back(MoveInside(o, s.objects[o].i, s.objects[o].j));
      actions.push_back(MoveInside(o, s.objects[(o + 1) % s.num_objects].i,
                                   s.objects[(o + 1) % s.num_objects].j));
      actions.push_back(DeclareFind(o));
    }
    actions.push_back(DeclareNone());
    for (std::size_t a = 0; a < actions.size(); a += 1 + rng() % 4) {
      // Several particles in a row: the same geometry with other types and
      // random numbers, as DESPOT steps a node's particles.
      for (int particle = 0; particle < 3; ++particle) {
        SearchState x = s;
        for (int o = 0; o < x.num_objects; ++o) {
          const std::vector<int>& types = warm.ClassTypes(warm.ShapeClass(x.objects[o].type));
          x.objects[o].type = static_cast<std::int8_t>(types[rng() % types.size()]);
        }
        // A view memory as a belief leaves it: some objects' current
        // views already looked at (read as some type), so that Step reads
        // some afresh and some again (or skips them, at concentration 0).
        for (int o = 0; o < x.num_objects; ++o) {
          if (rng() % 2) {
            x.views.Record(o, warm.ViewKeyOf(x, o), static_cast<int>(rng() % 3));
          }
        }
        SearchState y = x, z = other;
        const std::uint64_t random = rng();
        cold.Step(z, 1, MoveOutside(0));
        const StepResult rw = warm.Step(x, random, actions[a]);
        const StepResult rc = cold.Step(y, random, actions[a]);
        EXPECT_EQ(rw.reward, rc.reward) << ActionName(actions[a]);
        EXPECT_EQ(rw.observation, rc.observation) << ActionName(actions[a]);
        EXPECT_EQ(rw.terminal, rc.terminal) << ActionName(actions[a]);
        EXPECT_TRUE(SameState(x, y)) << ActionName(actions[a]);
        ++moves;
      }
    }
  }
  EXPECT_GT(moves, 300);
}

INSTANTIATE_TEST_SUITE_P(Concentration, StepMemo, ::testing::Values(0.0f, 2.0f));

// A copy of a model carries a copy of its memo that refers to nothing of the
// original: after the original is gone, the copy's Step hits its own
// last-move memo (the move just made, from the same geometry) and agrees
// with a model that never saw the move.
TEST(ModelMemo, ACopyOutlivesTheOriginal) {
  auto original = std::make_unique<ObjectSearchModel>(MakeModel());
  const ObjectSearchModel cold = MakeModel();
  const std::vector<SearchState> states = RandomStates(*original, 4, 1, 55);
  int moves = 0;
  for (const SearchState& s : states) {
    const std::vector<MoveEffect> feasible = original->UncachedFeasibleMoves(s);
    for (std::size_t m = 0; m < feasible.size() && m < 3; ++m) {
      const SearchAction a = feasible[m].action;
      SearchState first = s;
      original->Step(first, 7, a);  // fills the last-move memo
      auto copy = std::make_unique<ObjectSearchModel>(*original);
      original = std::move(copy);  // the old model freed, its copy kept
      SearchState x = s, y = s;
      const StepResult rc = original->Step(x, 11, a);
      const StepResult rf = cold.Step(y, 11, a);
      EXPECT_EQ(rc.reward, rf.reward) << ActionName(a);
      EXPECT_EQ(rc.observation, rf.observation) << ActionName(a);
      EXPECT_TRUE(SameState(x, y)) << ActionName(a);
      ++moves;
    }
  }
  EXPECT_GT(moves, 6);
}

}  // namespace
}  // namespace actsee::planner
