// RockSample(7, 8): DESPOT over 20 seeded episodes scores well above a
// random policy and the east-exit policy.
#include "planner/rock_sample.h"

#include <random>

#include <gtest/gtest.h>

namespace actsee::planner {
namespace {

// Plays one episode; policy(state, belief P(good), rng) picks the action.
template <class Policy>
double Play(const RockSample& m, std::uint64_t seed, Policy policy) {
  std::mt19937_64 world(seed);
  const std::uint32_t good = static_cast<std::uint32_t>(world()) & ((1u << m.num_rocks()) - 1);
  RockState s = m.Start(good);
  std::vector<double> p_good(m.num_rocks(), 0.5);
  double value = 0.0, discount = 1.0;
  for (int step = 0; step < 90; ++step) {
    const int a = policy(s, p_good, step);
    const StepResult r = m.Step(s, world(), a);
    value += discount * r.reward;
    discount *= 0.95;
    if (r.terminal) break;
    if (a == RockSample::kSample) {
      const int rock = m.RockAt(s.x, s.y);
      if (rock >= 0) p_good[rock] = 0.0;
    } else if (a >= 5) {
      const int rock = a - 5;
      const double acc = m.CheckAccuracy(s, rock);
      const double lg = r.observation == RockSample::kGood ? acc : 1.0 - acc;
      p_good[rock] = lg * p_good[rock] / (lg * p_good[rock] + (1.0 - lg) * (1.0 - p_good[rock]));
    }
  }
  return value;
}

TEST(RockSample, DespotBeatsRandomAndEastExit) {
  const RockSample m = RockSample::Standard78();
  DespotOptions o;
  o.num_scenarios = 50;
  o.max_trials = 20;
  o.max_depth = 40;
  o.max_particles = 200000;
  Despot<RockSample> despot(m, o);
  double despot_total = 0.0, random_total = 0.0, east_total = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed * 31);
    despot_total += Play(m, seed, [&](const RockState& s, const std::vector<double>& p, int step) {
      std::vector<RockState> particles(o.num_scenarios, s);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (auto& q : particles) {
        q.good = 0;
        for (int r = 0; r < m.num_rocks(); ++r) q.good |= (u(rng) < p[r] ? 1u : 0u) << r;
      }
      return despot.Search(particles, seed * 1000 + step).action;
    });
    std::mt19937_64 pick(seed);
    random_total += Play(m, seed, [&](const RockState&, const std::vector<double>&, int) {
      return static_cast<int>(pick() % m.num_actions());
    });
    east_total += Play(m, seed, [](const RockState&, const std::vector<double>&, int) { return RockSample::kEast; });
  }
  EXPECT_NEAR(east_total / 20, 10.0 * std::pow(0.95, 6), 1e-9);
  RecordProperty("despot_mean", std::to_string(despot_total / 20));
  EXPECT_GT(despot_total / 20, east_total / 20 + 5.0);
  EXPECT_GT(despot_total / 20, random_total / 20 + 20.0);
}

TEST(RockSample, DynamicsAndObservations) {
  const RockSample m = RockSample::Standard78();
  RockState s = m.Start(0b1);
  EXPECT_EQ(m.Step(s, 0, RockSample::kWest).reward, -100.0);  // off the grid at x = 0
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, -100.0);  // (0, 3): no rock
  s = {2, 0, 0b1};
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, 10.0);
  EXPECT_EQ(s.good, 0u);
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, -10.0);
  s = {6, 3, 0};
  const StepResult exit = m.Step(s, 0, RockSample::kEast);
  EXPECT_TRUE(exit.terminal);
  EXPECT_EQ(exit.reward, 10.0);
  s = {2, 0, 0};
  EXPECT_DOUBLE_EQ(m.CheckAccuracy(s, 0), 1.0);
  EXPECT_NEAR(m.ObservationProbability(s, 5, RockSample::kBad) + m.ObservationProbability(s, 5, RockSample::kGood),
              1.0, 1e-12);
}

}  // namespace
}  // namespace actsee::planner
