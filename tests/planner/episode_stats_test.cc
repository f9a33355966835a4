// The one aggregation of episodes (planner/episode_stats.h) on outcomes
// whose statistics are worked by hand, and OutcomeOf's reading of an episode.
#include "planner/episode_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace actsee::planner {
namespace {

EpisodeOutcome Outcome(double reward, bool success, int steps, double planning_ms) {
  EpisodeOutcome e;
  e.reward = reward;
  e.success = success;
  e.steps = steps;
  e.planning_ms = planning_ms;
  return e;
}

TEST(EpisodeStats, HandWorkedMeansAndCounts) {
  EpisodeStatsBuilder b;
  EpisodeOutcome a = Outcome(-10.0, true, 2, 3.0);
  a.end = EpisodeEnd::kNoneRight;
  a.source_counts = {{"segmentation_failure_steps", 1}, {"misses", 2}};
  a.search_status_steps = {1, 0, 1, 0};
  EpisodeOutcome c = Outcome(2.0, false, 6, 5.0);
  c.step_cap_hit = true;
  c.end = EpisodeEnd::kStepCap;
  c.memory_full_steps = 3;
  c.source_counts = {{"misses", 4}, {"ended_by_source", 1}};
  c.search_status_steps = {0, 2, 0, 0};
  b.Add(a);
  EpisodeOutcome found = Outcome(5.0, true, 4, 4.0);
  found.end = EpisodeEnd::kFound;
  b.Add(found);
  b.Add(c);
  const EpisodeStats s = b.Finish();
  EXPECT_EQ(s.runs, 3);
  EXPECT_DOUBLE_EQ(s.mean_discounted_reward, -1.0);
  // Deviations -9, 6, 3: 126 / (3 - 1) = 63.
  EXPECT_DOUBLE_EQ(s.std_discounted_reward, std::sqrt(63.0));
  EXPECT_DOUBLE_EQ(s.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.mean_steps, 4.0);
  EXPECT_DOUBLE_EQ(s.mean_planning_ms_per_step, 12.0 / 12.0);
  EXPECT_EQ(s.step_cap_hits, 1);
  EXPECT_EQ(s.ends, (EpisodeEndCounts{1, 1, 0, 0, 1, 0}));  // found, none_right, step_cap
  EXPECT_EQ(s.memory_full_steps, 3);
  EXPECT_EQ(s.search_status_steps, (SearchStatusCounts{1, 2, 1, 0}));
  ASSERT_EQ(s.source_counts.size(), 3u);  // in the order first seen
  EXPECT_EQ(s.source_counts[0],
            (std::pair<std::string, long long>{"segmentation_failure_steps", 1}));
  EXPECT_EQ(s.source_counts[1], (std::pair<std::string, long long>{"misses", 6}));
  EXPECT_EQ(s.source_counts[2], (std::pair<std::string, long long>{"ended_by_source", 1}));
  EXPECT_EQ(s.runs_with_failure, 1);
  EXPECT_EQ(s.failed_runs_with_failure, 0);
  EXPECT_EQ(s.runs_ended_by_source, 1);
}

TEST(EpisodeStats, NoEpisodeAndOneEpisode) {
  const EpisodeStats none = EpisodeStatsBuilder().Finish();
  EXPECT_EQ(none.runs, 0);
  EXPECT_EQ(none.mean_discounted_reward, 0.0);
  EpisodeStatsBuilder one;
  one.Add(Outcome(-190.5, true, 2, 0.0));
  const EpisodeStats s = one.Finish();
  EXPECT_EQ(s.mean_discounted_reward, -190.5);
  EXPECT_EQ(s.std_discounted_reward, 0.0);  // no spread from one run
  EXPECT_EQ(s.mean_planning_ms_per_step, 0.0);
}

TEST(EpisodeStats, OutcomeOfAnEpisodeCountsTheSourcesEnd) {
  EpisodeResult e;
  e.discounted_reward = 1.5;
  e.success = true;
  e.steps = 2;
  e.ended_by_source = true;
  e.end = EpisodeEnd::kSourceEnded;
  e.source_counts = {{"misses", 1}};
  const EpisodeOutcome o = OutcomeOf(e);
  EXPECT_EQ(o.reward, 1.5);
  EXPECT_TRUE(o.success);
  EXPECT_EQ(o.steps, 2);
  EXPECT_EQ(o.end, EpisodeEnd::kSourceEnded);
  EXPECT_EQ(CountOf(o, "ended_by_source"), 1);
  EXPECT_EQ(CountOf(o, "misses"), 1);
  EXPECT_EQ(CountOf(o, "merges"), 0);
}

}  // namespace
}  // namespace actsee::planner
