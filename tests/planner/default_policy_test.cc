// DESPOT on case 8 after a misreading (scenarios/case8.yaml), a replay of
// the table-sampled runs that declare NONE at 100 trials: the first look
// read the hidden box as a yellow_blue, 0.033 of a pink_blue's readings
// there, P(target) 0.033. Any move now buys a repeat look at the box's
// view (the cheap nudges of the cylinder or the green block do not change
// it), worth more than DECLARE_NONE under the belief; the default
// policy's rollouts value those moves low (greedy at P = 0.7 moves the
// orange block to partial reveals, and a target particle's bound is then
// out-only's MOVE_OUTSIDE). The test prints the root's actions' bounds at
// 100, 300 and 1000 trials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rewards.h"
#include "core/yaml/world_files.h"
#include "planner/belief.h"
#include "planner/policies.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

// The synthetic table with the two-tone boxes' rows those of the default
// scale's fitted table in the cell of case 8's first look at the box (read
// right with 0.953 as pink_blue and 0.972 as yellow_blue, a yellow_blue
// reading 0.033 of a pink_blue; look concentrations 36.7 and 12.3), in
// every cell.
ObservationTable MisreadingBoxTable() {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  // pink_blue, yellow_blue, orange_block, pink_cylinder, green_block, purple_cup, not seen
  const std::vector<float> pink_blue = {0.9531f, 0.0333f, 0.0014f, 0.0081f,
                                        0.0015f, 0.0019f, 0.0007f};
  const std::vector<float> yellow_blue = {0.0136f, 0.9716f, 0.0070f, 0.0030f,
                                          0.0018f, 0.0027f, 0.0003f};
  for (int t : {kPinkBlue, kYellowBlue}) {
    for (int k = 0; k < shelf.theta_levels; ++k) {
      for (int c = 0; c < table.cells(t); ++c) {
        table.SetRow(t, k, c, t == kPinkBlue ? pink_blue : yellow_blue);
        table.SetConcentration(t, k, c, t == kPinkBlue ? 36.7f : 12.3f);
      }
    }
  }
  return table;
}

SearchState Case8(const ObjectSearchModel& model) {
  return model.FromScene(yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case8.yaml",
                                         core::Catalog::Default(), core::Shelf{}));
}

DespotOptions Budget(int trials) {
  DespotOptions o = SmallBudget();
  o.num_scenarios = 200;  // the benchmark's K
  o.max_trials = trials;
  return o;
}

// The case-8 belief after the misreading: every object read as its type,
// the box (object 0) as a yellow_blue.
TypeBelief MisreadCase8(const ObjectSearchModel& model, const SearchState& s) {
  TypeBelief belief(model, s);
  std::vector<int> readings;
  for (int o = 0; o < s.num_objects; ++o) readings.push_back(model.TableType(s.objects[o].type));
  readings[0] = model.TableType(kYellowBlue);
  belief.Update(s, readings);
  return belief;
}

TEST(DefaultPolicy, Case8AfterAMisreadingLooksAgainAtTheDefaultBudget) {
  const ObjectSearchModel model(core::Catalog::Default(), core::Shelf{}, MisreadingBoxTable(),
                                kPinkBlue);
  const SearchState s = Case8(model);
  ASSERT_EQ(s.objects[0].type, kPinkBlue);
  const TypeBelief belief = MisreadCase8(model, s);
  const double p = belief.TargetProbability(0);
  EXPECT_NEAR(p, 0.0333 / (0.0333 + 0.9716), 1e-4);  // 0.033
  const SearchState geometry = belief.MostLikely(s);
  const double none = belief.DeclarationValue(geometry, DeclareNone());
  EXPECT_NEAR(none, (1.0 - p) * core::kRewardNoneCorrect + p * core::kRewardNoneWrong, 1e-9);
  std::printf("P(target) %.4f, DECLARE_NONE %.3f\n", p, none);
  // The green block's 6-cell move leaves the box's view as it was: its
  // look is a repeat.
  SearchState moved = geometry;
  double cost = 0.0;
  model.Apply(moved, MoveInside(3, 10, 12), &cost);
  EXPECT_EQ(cost, -6.0);
  EXPECT_EQ(model.ViewKeyOf(moved, 0), model.ViewKeyOf(geometry, 0));
  // 1000 trials (the default budget) find a look; 100 and 300 are printed
  // for comparison (they declare NONE: no move's lower bound reaches
  // DECLARE_NONE's exact value before the budget is spent).
  for (int trials : {100, 300, 1000}) {
    int looks = 0;
    const int seeds = 3;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      DespotPolicy despot(model, Budget(trials), seed);
      const SearchAction a = despot.Act(belief, geometry, 0);
      looks += a.kind == ActionKind::kMoveInside ? 1 : 0;
      auto roots = despot.RootActions();
      std::sort(roots.begin(), roots.end(),
                [](const auto& x, const auto& y) { return x.lower > y.lower; });
      std::printf("trials %4d seed %d: %s (%d trials run, root [%.3f, %.3f])\n", trials,
                  static_cast<int>(seed), ActionName(a).c_str(), despot.last_result().trials,
                  despot.last_result().root_lower, despot.last_result().root_upper);
      for (std::size_t q = 0; q < roots.size() && q < 5; ++q) {
        std::printf("  %-24s [%8.3f, %8.3f]\n", ActionName(roots[q].action).c_str(), roots[q].lower,
                    roots[q].upper);
      }
      std::sort(roots.begin(), roots.end(),
                [](const auto& x, const auto& y) { return x.upper > y.upper; });
      std::printf("  %d actions; by upper bound:\n", static_cast<int>(roots.size()));
      for (std::size_t q = 0; q < roots.size() && q < 3; ++q) {
        std::printf("  %-24s [%8.3f, %8.3f]\n", ActionName(roots[q].action).c_str(), roots[q].lower,
                    roots[q].upper);
      }
    }
    if (trials == 1000) {
      EXPECT_EQ(looks, seeds) << "at " << trials << " trials";
    }
  }
}

}  // namespace
}  // namespace actsee::planner
