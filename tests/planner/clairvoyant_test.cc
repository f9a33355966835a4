// The clairvoyant bound (planner/clairvoyant.h): on the eight cases it is
// exact and agrees with a plain exhaustive search of the filtered moves, its
// plans replay to their value within the action filter, the unfiltered value
// is never below it, case 6 needs the orange block outside, and a scene
// whose only reveal costs two MOVE_OUTSIDEs is worth moving forever.
#include "planner/clairvoyant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/yaml/world_files.h"
#include "planner/synthetic_table.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

core::Scene LoadCase(int n) {
  return yaml::LoadScene(
      std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case" + std::to_string(n) + ".yaml",
      core::Catalog::Default(), core::Shelf{});
}

// Every sequence of at most `depth` filtered moves, then the find (or
// DECLARE_NONE), pruned only by "even find_correct now could not beat the
// best"; the model's rewards and discount.
void Exhaustive(const ObjectSearchModel& model, const SearchState& s, int depth, double value,
                double discount, double* best) {
  const core::Rewards& rewards = model.rewards();
  const double gamma = model.discount();
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && s.objects[o].type == model.target_type() && model.IsMovable(s, o)) {
      *best = std::max(*best, value + discount * rewards.find_correct);
      return;
    }
  }
  *best = std::max(*best, value + discount * rewards.none_wrong);
  if (depth == 0 || value + discount * gamma * rewards.find_correct <= *best) return;
  const std::vector<MoveEffect> moves =
      model.FeasibleMoves(s).ToVector();  // a copy: the memo is reused below
  for (const MoveEffect& m : moves) {
    SearchState next = s;
    double reward = 0.0;
    model.Apply(next, m.action, &reward);
    Exhaustive(model, next, depth - 1, value + discount * reward, discount * gamma, best);
  }
}

TEST(Clairvoyant, AgreesWithAnExhaustiveSearchOnTheCases) {
  // With the paper's rewards and with others (a cheaper MOVE_OUTSIDE, a
  // dearer wrong "none" and wrong find, a dearer cell): the search's bounds
  // read the model's rewards.
  core::Rewards other;
  other.none_wrong = -1000.0;
  other.move_outside = -100.0;
  other.find_wrong = -1000.0;
  other.move_inside_per_cell = -2.0;
  ASSERT_TRUE(other.IsValid());
  for (const core::Rewards& rewards : {core::Rewards::Paper(), other}) {
    ObjectSearchOptions options;
    options.rewards = rewards;
    const ObjectSearchModel model = MakeModel(options);
    for (int n : {2, 3, 4, 6, 7, 8}) {
      const SearchState s = model.FromScene(LoadCase(n));
      const ClairvoyantResult r = ClairvoyantValue(model, s);
      ASSERT_TRUE(r.exact) << "case " << n << ", " << rewards.Describe();
      ASSERT_LE(r.plan.size(), 4u) << "case " << n << ", " << rewards.Describe();  // <= 3 moves
      double best = -std::numeric_limits<double>::infinity();
      Exhaustive(model, s, 3, 0.0, 1.0, &best);
      EXPECT_NEAR(r.value, best, 1e-9) << "case " << n << ", " << rewards.Describe();
    }
  }
}

TEST(Clairvoyant, PlansReplayWithinTheFilterToTheirValue) {
  const ObjectSearchModel model = MakeModel();
  for (int n = 1; n <= 8; ++n) {
    const SearchState start = model.FromScene(LoadCase(n));
    const ClairvoyantResult r = ClairvoyantValue(model, start);
    ASSERT_TRUE(r.exact) << "case " << n;
    EXPECT_EQ(r.upper, r.value);
    EXPECT_FALSE(r.stalls) << "case " << n;
    SearchState s = start;
    double value = 0.0, discount = 1.0;
    for (std::size_t k = 0; k < r.plan.size(); ++k) {
      const SearchAction& a = r.plan[k];
      if (a.kind == ActionKind::kMoveInside) {
        EXPECT_EQ(model.ClassifyMove(s, a.object, a.i, a.j), MoveVerdict::kValid)
            << "case " << n << " " << ActionName(a);
      }
      double reward = 0.0;
      const bool terminal = model.Apply(s, a, &reward);
      value += discount * reward;
      discount *= 0.95;
      EXPECT_EQ(terminal, k + 1 == r.plan.size()) << "case " << n;
      if (terminal) {
        EXPECT_EQ(reward, 10.0) << "case " << n << ": ends in a correct declaration";
      }
    }
    EXPECT_NEAR(value, r.value, 1e-9) << "case " << n;
  }
}

TEST(Clairvoyant, UnfilteredIsNeverLowerAndExceedsItWhereTheFilterBinds) {
  const ObjectSearchModel model = MakeModel();
  ClairvoyantOptions unfiltered;
  unfiltered.moves = ClairvoyantMoves::kUnfiltered;
  for (int n = 1; n <= 8; ++n) {
    const SearchState s = model.FromScene(LoadCase(n));
    const ClairvoyantResult f = ClairvoyantValue(model, s);
    const ClairvoyantResult u = ClairvoyantValue(model, s, unfiltered);
    ASSERT_TRUE(u.exact) << "case " << n;
    EXPECT_GE(u.value, f.value - 1e-9) << "case " << n;
  }
  // Case 8: the orange block's cheapest reveal leaves it behind the cylinder
  // (filter kind 3), so only the unfiltered search takes it in one move.
  const SearchState s8 = model.FromScene(LoadCase(8));
  EXPECT_NEAR(ClairvoyantValue(model, s8, unfiltered).value, -6.5, 1e-9);
  EXPECT_NEAR(ClairvoyantValue(model, s8).value, -9.0 - 0.95 * 12.0 + 0.95 * 0.95 * 10.0, 1e-9);
}

TEST(Clairvoyant, Case6HasNoRoomInsideAndNeedsTheOrangeBlockOutside) {
  const ObjectSearchModel model = MakeModel();
  const SearchState s = model.FromScene(LoadCase(6));
  double ratios[core::kMaxObjects] = {};
  model.OcclusionRatios(s, ratios);
  EXPECT_GT(ratios[0], 0.0);                      // the target cannot be grasped ...
  EXPECT_EQ(core::OcclusionLevel(ratios[0]), 0);  // ... but is seen at level 0
  EXPECT_EQ(model.OccluderMask(s, 0), 1u << 1);   // only the orange block hides it
  EXPECT_EQ(s.objects[1].type, kOrange);
  int graspable = 0;
  for (int o = 0; o < s.num_objects; ++o) graspable += model.IsMovable(s, o) ? 1 : 0;
  EXPECT_EQ(graspable, 3);
  for (const MoveEffect& m : model.FeasibleMoves(s)) {
    EXPECT_EQ(m.action.kind, ActionKind::kMoveOutside) << ActionName(m.action);  // no room inside
  }
  const ClairvoyantResult r = ClairvoyantValue(model, s);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.value, -200.0 + 0.95 * 10.0);
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(r.plan[0], MoveOutside(1));
  EXPECT_EQ(r.plan[1], DeclareFind(0));
}

// The default catalog plus a board 32 cm wide: on the 34 cm shelf it can
// neither shift aside nor (filter kind 5) move along x alone.
ObjectSearchModel ModelWithABoard() {
  std::vector<core::ObjectType> types = core::Catalog::Default().types();
  core::ObjectType board = types[kGreen];
  board.name = "board";
  board.length_cm = 4.0;
  board.width_cm = 32.0;
  board.height_cm = 12.0;
  types.push_back(board);
  const core::Catalog catalog(types);
  const core::Shelf shelf;
  return ObjectSearchModel(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels),
                           kPinkBlue);
}

TEST(Clairvoyant, MovingForeverBeatsTwoMovesOutside) {
  // The target behind the board, the board behind a cylinder that can go
  // anywhere in front of it and still hide it: finding costs the cylinder
  // and the board outside, -200 - 0.95 * 200 + 0.95^2 * 10 = -380.98, while
  // shifting the cylinder one cell and back forever (5 cells a move) is
  // worth -5 / 0.05 = -100. The model's optimum never declares.
  const ObjectSearchModel model = ModelWithABoard();
  const int board = model.catalog().size() - 1;
  const SearchState s =
      MakeState({{kPinkBlue, {1, 8, 0}}, {board, {5, 8, 0}}, {kPinkCylinder, {10, 8, 0}}});
  ASSERT_FALSE(model.IsMovable(s, 1));
  ASSERT_TRUE(model.IsMovable(s, 2));
  const ClairvoyantResult r = ClairvoyantValue(model, s);
  EXPECT_TRUE(r.stalls);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.value, -100.0, 1e-9);
  ASSERT_EQ(r.plan.size(), 2u);  // one move and its way back
  EXPECT_EQ(r.plan[0].object, 2);
  EXPECT_EQ(r.plan[1].object, 2);
  // Without the cylinder's room the two MOVE_OUTSIDEs are the optimum.
  SearchState tight = s;
  tight.objects[2].present = false;
  const ClairvoyantResult t = ClairvoyantValue(model, tight);
  EXPECT_TRUE(t.exact);
  EXPECT_FALSE(t.stalls);
  EXPECT_NEAR(t.value, -200.0 + 0.95 * 10.0, 1e-9);
}

}  // namespace
}  // namespace actsee::planner
