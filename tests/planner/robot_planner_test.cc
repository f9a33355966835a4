// The robot-loop API (planner/robot_planner.h): a loop that ends by finding
// the target, reproducibility under a trial budget, the belief's poses
// following the executed actions, readings fused as TypeBelief fuses them,
// and every kind of bad input refused with InputError naming what is wrong.
#include "planner/robot_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "planner/synthetic_table.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

// scenarios/case2.yaml: the target behind a pink cylinder, a green block aside.
core::Scene Case2() { return testing::HiddenTargetScene(); }

// Greedy unless told: DESPOT's default 1 s budget sizes 3 M-node pools.
RobotPlannerOptions Greedy() {
  RobotPlannerOptions o;
  o.planner = "greedy";
  return o;
}

RobotPlanner MakePlanner(RobotPlannerOptions options = Greedy(), core::Scene scene = Case2()) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  return RobotPlanner(MakeSyntheticTable(catalog, shelf.theta_levels), catalog, shelf, scene,
                      options);
}

RobotPlannerOptions Despot(int trials, std::uint64_t seed) {
  RobotPlannerOptions o;
  o.trials = trials;
  o.seed = seed;
  return o;
}

// The true types of case 2 as readings (the synthetic table reads an
// unhidden object right; what a hidden one shows does not matter here).
std::vector<int> Truth(const RobotPlanner& p) {
  return {p.ReadingOf("pink_blue"), p.ReadingOf("pink_cylinder"), p.ReadingOf("green_block")};
}

std::vector<std::string> Loop(RobotPlanner& p) {
  RobotBelief belief = p.NewBelief();
  p.Observe(belief, Truth(p));
  std::vector<std::string> actions;
  while (!belief.ended() && belief.step() < 30) {
    const PlanStep step = p.Act(belief);
    actions.push_back(step.action_name);
    const bool declaration = step.action.kind == ActionKind::kDeclareFind ||
                             step.action.kind == ActionKind::kDeclareNone;
    p.Update(belief, step.action, declaration ? std::vector<int>{} : Truth(p));
  }
  return actions;
}

void ExpectInputError(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one containing: " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(RobotPlannerTest, DespotLoopUncoversAndFindsTheTarget) {
  RobotPlanner p = MakePlanner(Despot(30, 4));
  const std::vector<std::string> actions = Loop(p);
  ASSERT_GE(actions.size(), 2u);  // the target is hidden: a move comes first
  EXPECT_EQ(actions.back(), "DECLARE_FIND(0)");
  EXPECT_EQ(actions.front().rfind("MOVE_", 0), 0u) << actions.front();
}

TEST(RobotPlannerTest, SameSeedAndTrialBudgetGiveTheSameActions) {
  RobotPlanner a = MakePlanner(Despot(20, 9));
  RobotPlanner b = MakePlanner(Despot(20, 9));
  EXPECT_EQ(Loop(a), Loop(b));
}

TEST(RobotPlannerTest, ActReportsTheSearch) {
  RobotPlanner p = MakePlanner(Despot(25, 1));
  const RobotBelief belief = p.NewBelief();
  const PlanStep step = p.Act(belief);
  ASSERT_TRUE(step.status.has_value());
  EXPECT_LE(step.trials, 25);
  EXPECT_LE(step.root_lower, step.root_upper + 1e-9);
  EXPECT_GE(step.planning_ms, 0.0);
  EXPECT_EQ(step.action_name, ActionName(step.action));
  RobotPlanner g = MakePlanner(Greedy());
  EXPECT_FALSE(g.Act(g.NewBelief()).status.has_value());
}

TEST(RobotPlannerTest, ObserveFusesAsTypeBeliefDoes) {
  RobotPlanner p = MakePlanner();
  RobotBelief belief = p.NewBelief();
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.5);  // pink_blue or yellow_blue
  const std::vector<int> readings = {p.ReadingOf("yellow_blue"), kNotSeen, kNoReading};
  p.Observe(belief, readings);
  TypeBelief reference(p.model(), belief.geometry());
  reference.Update(belief.geometry(), readings);
  for (int o = 0; o < belief.num_objects(); ++o) {
    EXPECT_DOUBLE_EQ(belief.TargetProbability(o), reference.TargetProbability(o)) << o;
  }
  EXPECT_NE(belief.TargetProbability(0), 0.5);  // the reading carried information
}

TEST(RobotPlannerTest, UpdateMovesAndRemovesObjects) {
  RobotPlanner p = MakePlanner(Greedy());
  RobotBelief belief = p.NewBelief();
  p.Update(belief, MoveInside(2, 5, 12), {kNoReading, kNoReading, kNoReading});
  EXPECT_EQ(belief.geometry().objects[2].i, 5);
  EXPECT_EQ(belief.geometry().objects[2].j, 12);
  p.Update(belief, MoveOutside(1), {p.ReadingOf("pink_blue"), kNoReading, kNoReading});
  EXPECT_FALSE(belief.geometry().objects[1].present);
  EXPECT_EQ(belief.TargetProbability(1), 0.0);
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 1.0);  // unhidden and read right
  EXPECT_EQ(belief.step(), 2);
  EXPECT_EQ(p.Act(belief).action, DeclareFind(0));
  p.Update(belief, DeclareFind(0), {});
  EXPECT_TRUE(belief.ended());
  ExpectInputError([&] { p.Act(belief); }, "the episode ended");
  ExpectInputError([&] { p.Update(belief, DeclareNone(), {}); }, "the episode ended");
}

TEST(RobotPlannerTest, BadOptionsNameTheField) {
  RobotPlannerOptions o = Greedy();
  o.trials = 0;
  ExpectInputError([&] { MakePlanner(o); }, "trials: must be between 1 and 100000000, got 0");
  o = {};
  o.time_ms = 0;
  ExpectInputError([&] { MakePlanner(o); }, "time_ms: must be between 1 and 100000000, got 0");
  o = {};
  o.planner = "random";
  ExpectInputError([&] { MakePlanner(o); }, "planner: unknown planner 'random'");
  o = {};
  o.scenarios = 0;
  ExpectInputError([&] { MakePlanner(o); }, "scenarios: must be >= 1");
  o = {};
  o.max_nodes = -1;
  ExpectInputError([&] { MakePlanner(o); }, "max_nodes");
  for (const double bad : {0.0, 1.0, 1.5, std::nan("")}) {
    o = Greedy();
    o.discount = bad;
    ExpectInputError([&] { MakePlanner(o); }, "discount: must be in (0, 1)");
  }
}

TEST(RobotPlannerTest, TheModelsDiscountIsTheSearchs) {
  RobotPlannerOptions o = Despot(5, 1);
  o.discount = 0.99;
  const RobotPlanner p = MakePlanner(o);
  EXPECT_EQ(p.model().discount(), 0.99);
  EXPECT_EQ(p.despot_options().discount, 0.99);
  EXPECT_EQ(MakePlanner(Despot(5, 1)).despot_options().discount, 0.95);
}

TEST(RobotPlannerTest, TheRewardsAreTheModels) {
  RobotPlannerOptions o = Despot(5, 1);
  o.rewards.none_wrong = -1000.0;
  const RobotPlanner p = MakePlanner(o);
  EXPECT_EQ(p.model().rewards().none_wrong, -1000.0);
  EXPECT_EQ(p.model().rewards().find_correct, core::kRewardFindCorrect);
  EXPECT_EQ(MakePlanner(Despot(5, 1)).model().rewards(), core::Rewards::Paper());
  o.rewards.none_wrong = 50.0;  // above none_correct
  ExpectInputError([&] { MakePlanner(o); }, "rewards: none_wrong must be < none_correct");
}

TEST(RobotPlannerTest, SceneAndTableMustFit) {
  core::Scene off = Case2();
  off.objects[0].pose.i = 30;
  ExpectInputError([&] { MakePlanner(Greedy(), off); }, "scene: objects[0]");
  core::Scene overlapping = Case2();
  overlapping.objects[2].pose = overlapping.objects[1].pose;
  ExpectInputError([&] { MakePlanner(Greedy(), overlapping); }, "scene: ");
  // A table without green_block.
  const core::Catalog catalog = core::Catalog::Default();
  ObservationTable five({"pink_blue", "yellow_blue", "orange_block", "pink_cylinder", "purple_cup"},
                        10, core::kOcclusionLevels);
  ExpectInputError([&] { RobotPlanner(five, catalog, core::Shelf{}, Case2(), Greedy()); },
                   "scene: objects[2].type green_block is not in the table");
}

TEST(RobotPlannerTest, BadReadingsAndActionsAreRefusedAndChangeNothing) {
  RobotPlanner p = MakePlanner();
  RobotBelief belief = p.NewBelief();
  ExpectInputError([&] { p.Observe(belief, {0, 0, 0, 0}); }, "readings: 4 readings for 3 objects");
  ExpectInputError([&] { p.Observe(belief, {0}); }, "readings: 1 readings for 3 objects");
  ExpectInputError(
      [&] {
        p.Observe(belief, {0, 6, 0});
      },
      "readings[1]: 6 is neither a table type 0..5");
  ExpectInputError([&] { p.Observe(belief, {-3, 0, 0}); }, "readings[0]: -3");
  ExpectInputError([&] { p.ReadingOf("purple"); }, "type 'purple' is not in the table");
  const std::vector<int> none = {kNoReading, kNoReading, kNoReading};
  ExpectInputError([&] { p.Update(belief, MoveOutside(0), none); },
                   "occluded, it cannot be grasped");
  ExpectInputError([&] { p.Update(belief, MoveOutside(5), none); }, "object 5 out of range 0..2");
  ExpectInputError([&] { p.Update(belief, MoveInside(2, 9, 8), none); }, "collides");
  ExpectInputError([&] { p.Update(belief, MoveInside(2, 40, 8), none); }, "cell out of range");
  ExpectInputError(
      [&] {
        p.Update(belief, DeclareFind(2), {0, 0, 0});
      },
      "a declaration ends the episode");
  RobotPlanner other = MakePlanner();
  const RobotBelief foreign = other.NewBelief();
  ExpectInputError([&] { p.Act(foreign); }, "made by another planner");
  ExpectInputError([&] { belief.TargetProbability(3); }, "object 3 out of range");
  EXPECT_EQ(belief.step(), 0);
  EXPECT_FALSE(belief.ended());
  EXPECT_DOUBLE_EQ(belief.TargetProbability(0), 0.5);
  EXPECT_EQ(belief.geometry().objects[2].i, 5);
}

}  // namespace
}  // namespace actsee::planner
