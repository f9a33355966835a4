// The runs of `actsee plan` (planner/plan_runs.h): the summary is the
// aggregate of its episodes, the runs are reproducible and follow their
// seeds, and a table or options that do not fit are refused.
#include "planner/plan_runs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "planner/synthetic_table.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

// scenarios/case2.yaml: the target behind a pink cylinder, a green block aside.
core::Scene Case2() { return testing::HiddenTargetScene(); }

PlanRunsSummary RunCase2(const RobotPlannerOptions& planner, const PlanRunsOptions& runs,
                         const EpisodeRunner& runner = {}) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  return RunPlanRuns(catalog, shelf, Case2(), MakeSyntheticTable(catalog, shelf.theta_levels),
                     planner, runs, "case2", "synthetic", runner);
}

RobotPlannerOptions Despot() {
  RobotPlannerOptions o;
  o.trials = 20;
  return o;
}

TEST(PlanRunsTest, SummaryAggregatesTheEpisodes) {
  PlanRunsOptions runs;
  runs.runs = 4;
  runs.seed = 3;
  const PlanRunsSummary s = RunCase2(Despot(), runs);
  ASSERT_EQ(s.episodes.size(), 4u);
  double mean = 0.0, steps = 0.0, successes = 0.0;
  for (const EpisodeResult& e : s.episodes) {
    mean += e.discounted_reward / 4;
    steps += e.steps / 4.0;
    successes += e.success() ? 0.25 : 0.0;
  }
  EXPECT_DOUBLE_EQ(s.mean_discounted_reward, mean);
  EXPECT_DOUBLE_EQ(s.mean_steps, steps);
  EXPECT_DOUBLE_EQ(s.success_rate, successes);
  double var = 0.0;
  for (const EpisodeResult& e : s.episodes)
    var += (e.discounted_reward - mean) * (e.discounted_reward - mean);
  EXPECT_NEAR(s.std_discounted_reward, std::sqrt(var / 3), 1e-12);
  EXPECT_TRUE(s.is_despot);
  EXPECT_EQ(s.despot.max_value_nodes, ObjectSearchNodePool(ToDespotOptions(Despot())));
  EXPECT_EQ(*s.despot.max_trials, 20);
  // Case 2: one move uncovers the target; the bound is that move and the find.
  EXPECT_EQ(PlanText(s.clairvoyant), "MOVE_INSIDE(1, 10, 5) DECLARE_FIND(0)");
  EXPECT_TRUE(s.clairvoyant.exact);
}

TEST(PlanRunsTest, ReproducibleAndSeededPerRun) {
  PlanRunsOptions runs;
  runs.runs = 3;
  runs.seed = 5;
  std::vector<std::uint64_t> seeds;
  const EpisodeRunner record = [&](const ObjectSearchModel& model, const SearchState& truth,
                                   SearchPolicy& policy, int run, std::uint64_t seed,
                                   const EpisodeOptions& options) {
    EXPECT_EQ(run, static_cast<int>(seeds.size()));
    seeds.push_back(seed);
    return RunEpisode(model, truth, policy, seed, options);
  };
  const PlanRunsSummary a = RunCase2(Despot(), runs, record);
  const PlanRunsSummary b = RunCase2(Despot(), runs);
  ASSERT_EQ(seeds.size(), 3u);
  for (int run = 0; run < 3; ++run) {
    EXPECT_EQ(seeds[run], SeedsOfRun(5, run).episode);
    EXPECT_EQ(a.episodes[run].discounted_reward, b.episodes[run].discounted_reward);
    EXPECT_EQ(a.episodes[run].steps, b.episodes[run].steps);
  }
}

TEST(PlanRunsTest, RefusesWhatDoesNotFit) {
  PlanRunsOptions runs;
  runs.runs = 0;
  EXPECT_THROW(RunCase2(Despot(), runs), InputError);
  ObservationTable five({"pink_blue", "yellow_blue", "orange_block", "pink_cylinder", "purple_cup"},
                        10, core::kOcclusionLevels);
  try {
    CheckSceneFitsTable(Case2(), core::Catalog::Default(), five, "case2.yaml", "five.ptab");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "case2.yaml: objects[2].type green_block is not in the table five.ptab");
  }
}

}  // namespace
}  // namespace actsee::planner
