// The one aggregation of episodes (planner/episode_stats.h) on outcomes
// whose statistics are worked by hand, and OutcomeOf's reading of an episode.
#include "planner/episode_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace actsee::planner {
namespace {

EpisodeOutcome Outcome(double reward, EpisodeEnd end, int steps, double planning_ms) {
  EpisodeOutcome e;
  e.reward = reward;
  e.end = end;
  e.steps = steps;
  e.planning_ms = planning_ms;
  return e;
}

TEST(EpisodeStats, HandWorkedMeansAndCounts) {
  EpisodeStatsBuilder b;
  EpisodeOutcome a = Outcome(-10.0, EpisodeEnd::kNoneRight, 2, 3.0);
  a.source_counts = {{"segmentation_failure_steps", 1}, {"misses", 2}};
  a.search_status_steps = {1, 0, 1, 0};
  EpisodeOutcome c = Outcome(2.0, EpisodeEnd::kSourceEnded, 6, 5.0);
  c.memory_full_steps = 3;
  c.source_counts = {{"misses", 4}};
  c.search_status_steps = {0, 2, 0, 0};
  b.Add(a);
  b.Add(Outcome(5.0, EpisodeEnd::kFound, 4, 4.0));
  b.Add(c);
  const EpisodeStats s = b.Finish();
  EXPECT_EQ(s.runs, 3);
  EXPECT_DOUBLE_EQ(s.mean_discounted_reward, -1.0);
  // Deviations -9, 6, 3: 126 / (3 - 1) = 63.
  EXPECT_DOUBLE_EQ(s.std_discounted_reward, std::sqrt(63.0));
  EXPECT_DOUBLE_EQ(s.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.mean_steps, 4.0);
  EXPECT_DOUBLE_EQ(s.mean_planning_ms_per_step, 12.0 / 12.0);
  EXPECT_EQ(s.step_cap_hits, 0);
  EXPECT_EQ(s.ends, (EpisodeEndCounts{1, 1, 0, 0, 0, 1}));  // found, none_right, source_ended
  EXPECT_EQ(s.memory_full_steps, 3);
  EXPECT_EQ(s.search_status_steps, (SearchStatusCounts{1, 2, 1, 0}));
  ASSERT_EQ(s.source_counts.size(), 2u);  // in the order first seen
  EXPECT_EQ(s.source_counts[0],
            (std::pair<std::string, long long>{"segmentation_failure_steps", 1}));
  EXPECT_EQ(s.source_counts[1], (std::pair<std::string, long long>{"misses", 6}));
  EXPECT_EQ(s.runs_with_failure, 1);
  EXPECT_EQ(s.failed_runs_with_failure, 0);
  EXPECT_EQ(s.runs_ended_by_source, 1);
}

TEST(EpisodeStats, NoEpisodeAndOneEpisode) {
  const EpisodeStats none = EpisodeStatsBuilder().Finish();
  EXPECT_EQ(none.runs, 0);
  EXPECT_EQ(none.mean_discounted_reward, 0.0);
  EpisodeStatsBuilder one;
  one.Add(Outcome(-190.5, EpisodeEnd::kFound, 2, 0.0));
  const EpisodeStats s = one.Finish();
  EXPECT_EQ(s.mean_discounted_reward, -190.5);
  EXPECT_EQ(s.std_discounted_reward, 0.0);  // no spread from one run
  EXPECT_EQ(s.mean_planning_ms_per_step, 0.0);
}

TEST(EpisodeStats, OutcomeOfAnEpisodeKeepsTheSourcesCountsAndEnd) {
  EpisodeResult e;
  e.discounted_reward = 1.5;
  e.steps = 2;
  e.end = EpisodeEnd::kSourceEnded;
  e.source_counts = {{"misses", 1}};
  const EpisodeOutcome o = OutcomeOf(e);
  EXPECT_EQ(o.reward, 1.5);
  EXPECT_FALSE(o.success());  // the source's end is no declaration
  EXPECT_EQ(o.steps, 2);
  EXPECT_EQ(o.end, EpisodeEnd::kSourceEnded);
  EXPECT_TRUE(o.ended_by_source());
  // The source's own counts, nothing added: the end is said by `end` alone.
  EXPECT_EQ(o.source_counts, e.source_counts);
  EXPECT_EQ(CountOf(o, "misses"), 1);
  EXPECT_EQ(CountOf(o, "merges"), 0);
}

// success, step_cap_hit and ended_by_source are asked of the end, for both
// the episode and its outcome: this table is the mapping, written by hand.
TEST(EpisodeStats, TheFlagsFollowTheEndForAllSixEnds) {
  struct Row {
    EpisodeEnd end;
    bool success, step_cap_hit, ended_by_source;
  };
  const Row rows[] = {{EpisodeEnd::kFound, true, false, false},
                      {EpisodeEnd::kNoneRight, true, false, false},
                      {EpisodeEnd::kFoundWrong, false, false, false},
                      {EpisodeEnd::kNoneWrong, false, false, false},
                      {EpisodeEnd::kStepCap, false, true, false},
                      {EpisodeEnd::kSourceEnded, false, false, true}};
  static_assert(sizeof rows / sizeof rows[0] == kEpisodeEndCount);
  for (const Row& row : rows) {
    const std::string name = EpisodeEndName(row.end);
    EpisodeResult e;
    e.end = row.end;
    EXPECT_EQ(e.success(), row.success) << name;
    EXPECT_EQ(e.step_cap_hit(), row.step_cap_hit) << name;
    EXPECT_EQ(e.ended_by_source(), row.ended_by_source) << name;
    const EpisodeOutcome o = OutcomeOf(e);
    EXPECT_EQ(o.success(), row.success) << name;
    EXPECT_EQ(o.step_cap_hit(), row.step_cap_hit) << name;
    EXPECT_EQ(o.ended_by_source(), row.ended_by_source) << name;
    EXPECT_TRUE(o.source_counts.empty()) << name;
    // And the statistics count them so: one run of this end.
    EpisodeStatsBuilder b;
    b.Add(o);
    const EpisodeStats s = b.Finish();
    EXPECT_EQ(s.success_rate, row.success ? 1.0 : 0.0) << name;
    EXPECT_EQ(s.step_cap_hits, row.step_cap_hit ? 1 : 0) << name;
    EXPECT_EQ(s.runs_ended_by_source, row.ended_by_source ? 1 : 0) << name;
  }
}

}  // namespace
}  // namespace actsee::planner
