// DESPOT on the tiger problem, whose optimal actions are known, and the
// reproducibility of a seeded search with a fixed trial budget.
#include "planner/despot.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/planner/tiger_model.h"

namespace actsee::planner {
namespace {

using testing::TigerModel;
using testing::TigerParticles;

DespotOptions TigerOptions() {
  DespotOptions o;
  o.num_scenarios = 200;
  o.max_depth = 30;
  o.max_trials = 300;
  o.lambda = 0.0;
  return o;
}

TEST(Despot, ListensUnderAUniformBelief) {
  TigerModel model;
  Despot<TigerModel> despot(model, TigerOptions());
  const auto result = despot.Search(TigerParticles(200, 0.5), 7);
  EXPECT_EQ(result.action, TigerModel::kListen);
  EXPECT_GT(result.trials, 0);
  EXPECT_LE(result.root_lower, result.root_upper + 1e-9);
}

TEST(Despot, OpensTheSafeDoorWhenAlmostSure) {
  TigerModel model;
  Despot<TigerModel> despot(model, TigerOptions());
  // 99 % tiger on the left: opening right now (8.9) beats listening (<= 8.5).
  EXPECT_EQ(despot.Search(TigerParticles(200, 0.99), 7).action, TigerModel::kOpenRight);
  EXPECT_EQ(despot.Search(TigerParticles(200, 0.01), 7).action, TigerModel::kOpenLeft);
}

TEST(Despot, ListensAgainAtNinetySevenPercent) {
  // At 0.97 one more listen is worth more than opening (about 7.2 vs 6.7).
  TigerModel model;
  Despot<TigerModel> despot(model, TigerOptions());
  EXPECT_EQ(despot.Search(TigerParticles(200, 0.97), 11).action, TigerModel::kListen);
}

// Plays one tiger episode with an exact belief; returns the action sequence.
std::vector<int> PlayEpisode(std::uint64_t seed) {
  TigerModel model;
  Despot<TigerModel> despot(model, TigerOptions());
  std::mt19937_64 world(seed);
  const int tiger = static_cast<int>(world() % 2);
  double p_left = 0.5;
  std::vector<int> actions;
  for (int step = 0; step < 40; ++step) {
    const int a = despot.Search(TigerParticles(200, p_left), seed * 1000 + step).action;
    actions.push_back(a);
    if (a != TigerModel::kListen) break;
    const bool correct = std::uniform_real_distribution<double>(0.0, 1.0)(world) < 0.85;
    const int heard = correct ? tiger : 1 - tiger;
    const double l = heard == 0 ? 0.85 : 0.15;
    p_left = l * p_left / (l * p_left + (1.0 - l) * (1.0 - p_left));
  }
  return actions;
}

TEST(Despot, SameSeedAndTrialsGiveTheSameActions) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<int> a = PlayEpisode(seed);
    const std::vector<int> b = PlayEpisode(seed);
    EXPECT_EQ(a, b) << "seed " << seed;
    ASSERT_GE(a.size(), 2u);  // never opens before listening
    EXPECT_NE(a.back(), TigerModel::kListen) << "the episode ends by opening a door";
  }
}

TEST(Despot, TimeBudgetRunsTrials) {
  TigerModel model;
  DespotOptions o = TigerOptions();
  o.max_trials.reset();
  o.time_per_step = std::chrono::milliseconds(5);
  Despot<TigerModel> despot(model, o);
  const auto result = despot.Search(TigerParticles(200, 0.5), 3);
  EXPECT_GT(result.trials, 0);
  EXPECT_EQ(result.action, TigerModel::kListen);
}

TEST(Despot, SmallPoolsStopEarlyWithAStatus) {
  TigerModel model;
  DespotOptions o = TigerOptions();
  o.max_value_nodes = 50;
  o.max_action_nodes = 50;
  Despot<TigerModel> despot(model, o);
  const auto result = despot.Search(TigerParticles(200, 0.5), 3);
  EXPECT_EQ(result.status, SearchStatus::kMemoryFull);
  EXPECT_LE(result.value_nodes, 50);
}

TEST(DespotOptions, InvalidFieldsAreNamed) {
  std::string why;
  DespotOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.num_scenarios = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("num_scenarios"), std::string::npos);
  o = DespotOptions{};
  o.discount = 1.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("discount"), std::string::npos);
  o = DespotOptions{};
  o.max_trials = -3;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_trials"), std::string::npos);
}

}  // namespace
}  // namespace actsee::planner
