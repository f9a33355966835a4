// RockSample: dynamics, the MDP upper bound against value iteration, the
// closed-form default-policy value against its step-by-step simulation, the
// exact belief against Bayes' rule by hand, and DESPOT over 20 seeded
// RockSample(7, 8) episodes against a random policy, the east exit and its
// own default policy acting alone.
#include "planner/rock_sample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "tests/planner/sanitized.h"

namespace actsee::planner {
namespace {

using testing::kSanitized;

TEST(RockSample, TheConstructorChecksItsPreconditions) {
  std::vector<std::pair<int, int>> rocks;
  for (int i = 0; i < 33; ++i) rocks.emplace_back(i % 7, i / 7);
  EXPECT_THROW(RockSample(7, {0, 0}, rocks), InputError);  // 33 rocks: over the 32-bit mask
  rocks.resize(32);
  EXPECT_NO_THROW(RockSample(7, {0, 0}, rocks));
  EXPECT_THROW(RockSample(7, {0, 0}, {{1, 1}, {1, 1}}), InputError);  // one cell, two rocks
  EXPECT_THROW(RockSample(7, {0, 0}, {{7, 1}}), InputError);          // off the grid
  EXPECT_THROW(RockSample(0, {0, 0}, {}), InputError);
}

TEST(RockSample, DynamicsAndObservations) {
  const RockSample m = RockSample::Standard78();
  RockState s = m.Start(0b1);
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(s.y, 3);
  EXPECT_EQ(m.Step(s, 0, RockSample::kWest).reward, -100.0);  // off the grid at x = 0
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, -100.0);  // (0, 3): no rock
  s = {0, 6, 0};
  EXPECT_EQ(m.Step(s, 0, RockSample::kNorth).reward, -100.0);
  EXPECT_EQ(s.y, 6);
  s = {3, 0, 0};
  EXPECT_EQ(m.Step(s, 0, RockSample::kSouth).reward, -100.0);
  EXPECT_EQ(s.y, 0);
  EXPECT_EQ(m.Step(s, 0, RockSample::kNorth).reward, 0.0);
  EXPECT_EQ(s.y, 1);
  s = {2, 0, 0b1};
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, 10.0);
  EXPECT_EQ(s.good, 0u);
  EXPECT_EQ(m.Step(s, 0, RockSample::kSample).reward, -10.0);
  s = {5, 3, 0};
  EXPECT_FALSE(m.Step(s, 0, RockSample::kEast).terminal);
  const StepResult exit = m.Step(s, 0, RockSample::kEast);
  EXPECT_TRUE(exit.terminal);
  EXPECT_EQ(exit.reward, 10.0);
  s = {2, 0, 0};
  EXPECT_DOUBLE_EQ(m.CheckAccuracy(s, 0), 1.0);
  s = {0, 3, 0};
  EXPECT_NEAR(m.CheckAccuracy(s, 0), 0.5 * (1.0 + std::pow(2.0, -std::sqrt(13.0) / 20.0)), 1e-12);
  EXPECT_NEAR(m.ObservationProbability(s, 5, RockSample::kBad) +
                  m.ObservationProbability(s, 5, RockSample::kGood),
              1.0, 1e-12);
  // A check: good with the accuracy's probability on a good rock, over many
  // random words.
  s = {0, 3, 0b1};
  int good = 0;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    RockState t = s;
    good += m.Step(t, rng(), 5).observation == RockSample::kGood ? 1 : 0;
    EXPECT_EQ(t.good, s.good);
  }
  EXPECT_NEAR(good / 20000.0, m.CheckAccuracy(s, 0), 0.01);
}

// Plain value iteration over every (cell, good set) of the fully observable
// RockSample with the moves and Sample (checks are useless when the rocks
// are known), until it stops changing.
TEST(RockSample, MdpValueIsTheValueIterationFixedPoint) {
  const RockSample m = RockSample::Standard78();
  ASSERT_TRUE(m.has_mdp_table());
  const int n = m.size(), k = m.num_rocks(), cells = n * n;
  const int sets = 1 << k;
  std::vector<double> v(static_cast<std::size_t>(sets) * cells, 0.0);
  for (int sweep = 0; sweep < 500; ++sweep) {
    double change = 0.0;
    for (int g = 0; g < sets; ++g) {
      for (int c = 0; c < cells; ++c) {
        double best = -1e9;
        for (int a = 0; a <= RockSample::kSample; ++a) {
          RockState s{c % n, c / n, static_cast<std::uint32_t>(g)};
          const StepResult r = m.Step(s, 0, a);
          const double q =
              r.reward + (r.terminal
                              ? 0.0
                              : 0.95 * v[static_cast<std::size_t>(s.good) * cells + s.y * n + s.x]);
          best = std::max(best, q);
        }
        double& old = v[static_cast<std::size_t>(g) * cells + c];
        change = std::max(change, std::abs(best - old));
        old = best;
      }
    }
    if (change < 1e-12) break;
  }
  double worst = 0.0;
  for (int g = 0; g < sets; ++g) {
    for (int c = 0; c < cells; ++c) {
      const RockState s{c % n, c / n, static_cast<std::uint32_t>(g)};
      worst = std::max(worst, std::abs(m.MdpValue(s) - v[static_cast<std::size_t>(g) * cells + c]));
      // The Manhattan bound relaxes the MDP: never below it.
      ASSERT_GE(m.ManhattanUpperBound(s), m.MdpValue(s) - 1e-9) << "cell " << c << " set " << g;
    }
  }
  EXPECT_LT(worst, 1e-9);
  // Known values: nothing good, exit from the start (7 steps east).
  EXPECT_NEAR(m.MdpValue(m.Start(0)), 10.0 * std::pow(0.95, 6), 1e-12);
}

// The default policy played step by step through Step in one particle: the
// reference the closed form (which follows groups of particles) must equal.
double PlayDefaultPolicy(const RockSample& m, RockState s, const double* p, std::uint32_t todo,
                         const ScenarioWords& words, int k, int* first_action) {
  double value = 0.0, discount = 1.0;
  int t = 0;
  const auto act = [&](int a) {
    if (*first_action < 0) *first_action = a;
    const StepResult r = m.Step(s, words.Word(k, t), a);
    EXPECT_NE(r.reward, -100.0) << "the default policy never bumps or samples nothing";
    value += discount * r.reward;
    discount *= RockSample::kDiscount;
    ++t;
    return r;
  };
  const auto walk_and_sample = [&](int rock) {
    const auto [rx, ry] = m.rock(rock);
    while (s.x != rx || s.y != ry) {
      act(rx > s.x   ? RockSample::kEast
          : rx < s.x ? RockSample::kWest
          : ry > s.y ? RockSample::kNorth
                     : RockSample::kSouth);
    }
    act(RockSample::kSample);
  };
  while (todo != 0) {
    int rock = -1, best = 1 << 20;
    for (int r = 0; r < m.num_rocks(); ++r) {
      const int d = std::abs(m.rock(r).first - s.x) + std::abs(m.rock(r).second - s.y);
      if (((todo >> r) & 1u) && d < best) {
        best = d;
        rock = r;
      }
    }
    todo &= ~(1u << rock);
    const double a = m.CheckAccuracy(s, rock);
    if (1.0 - a < p[rock] && p[rock] < a) {
      if (act(5 + rock).observation == RockSample::kGood) walk_and_sample(rock);
    } else if (p[rock] > 0.5) {
      walk_and_sample(rock);
    }
  }
  for (int guard = 0; guard < 2 * m.size(); ++guard) {
    if (act(RockSample::kEast).terminal) return value;
  }
  ADD_FAILURE() << "the default policy did not exit";
  return value;
}

// The closed form against playing the policy step by step in each particle
// with its own scenario words, on random particle sets (skewed so that some
// rocks are sure, some never good, and checks from near and far).
TEST(RockSample, DefaultPolicyValueMatchesItsSimulation) {
  for (const RockSample& m : {RockSample::Standard78(), RockSample::Standard1111()}) {
    std::mt19937_64 rng(17);
    std::vector<std::uint64_t> keys(64);
    for (std::uint64_t& key : keys) key = rng();
    std::vector<int> scenarios(64);
    int checks_seen = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const int n = 1 + static_cast<int>(rng() % 60);
      const int x = static_cast<int>(rng() % m.size()), y = static_cast<int>(rng() % m.size());
      std::vector<double> p_draw(m.num_rocks());
      for (double& q : p_draw) q = std::min(1.0, (rng() % 120) / 100.0);  // some rocks sure
      std::vector<RockState> particles(n);
      for (int i = 0; i < n; ++i) {
        particles[i] = {x, y, 0};
        for (int r = 0; r < m.num_rocks(); ++r) {
          particles[i].good |= (internal::UnitDouble(rng()) < p_draw[r] ? 1u : 0u) << r;
        }
        scenarios[i] = static_cast<int>(rng() % keys.size());
      }
      const int depth = static_cast<int>(rng() % 30);
      const ScenarioWords words(keys.data(), scenarios.data(), nullptr, depth);
      const ParticleView<RockState> view(particles.data(), nullptr, n);
      int first = -1;
      const double closed = m.DefaultPolicyValue(view, words, &first);
      EXPECT_EQ(first, m.DefaultAction(view));
      double p[32];
      std::uint32_t todo = 0;
      for (int r = 0; r < m.num_rocks(); ++r) {
        int good = 0;
        for (const RockState& s : particles) good += (s.good >> r) & 1u;
        p[r] = static_cast<double>(good) / n;
        todo |= (good > 0 ? 1u : 0u) << r;
      }
      double simulated = 0.0;
      for (int i = 0; i < n; ++i) {
        int first_here = -1;
        simulated += PlayDefaultPolicy(m, particles[i], p, todo, words, i, &first_here);
        EXPECT_EQ(first_here, first) << "every particle starts alike";
        checks_seen += first_here >= 5;
      }
      EXPECT_NEAR(closed, simulated, 1e-9) << "trial " << trial;
    }
    EXPECT_GT(checks_seen, 0) << "the sample of particle sets exercised checks";
  }
}

TEST(RockBelief, CheckAndSampleUpdatesAreBayes) {
  const RockSample m = RockSample::Standard78();
  RockBelief b(m.num_rocks());
  const RockState at = m.Start(0);        // (0, 3); rock 0 at (2, 0): d = sqrt(13)
  const double acc = 0.9412665935743222;  // (1 + 2^(-sqrt(13)/20)) / 2
  b.Update(m, at, 5, RockSample::kGood);
  EXPECT_NEAR(b.p_good(0), acc, 1e-12);
  b.Update(m, at, 5, RockSample::kGood);
  EXPECT_NEAR(b.p_good(0), 0.9961215568725268, 1e-12);  // acc^2 / (acc^2 + (1 - acc)^2)
  b.Update(m, at, 5, RockSample::kBad);
  EXPECT_NEAR(b.p_good(0), acc, 1e-12);
  EXPECT_EQ(b.p_good(1), 0.5);
  b.Update(m, RockState{2, 0, 0}, RockSample::kSample, RockSample::kNone);
  EXPECT_EQ(b.p_good(0), 0.0);
  std::mt19937_64 rng(3);
  std::vector<RockState> particles;
  b.Sample(4, 5, 1000, rng, &particles);
  int good1 = 0;
  for (const RockState& s : particles) {
    EXPECT_EQ(s.x, 4);
    EXPECT_EQ(s.y, 5);
    EXPECT_EQ(s.good & 1u, 0u);
    good1 += (s.good >> 1) & 1u;
  }
  EXPECT_NEAR(good1 / 1000.0, 0.5, 0.06);
}

DespotOptions TestOptions() {
  DespotOptions o;
  o.num_scenarios = 100;
  o.max_trials = 10;
  o.lambda = 0.0;
  o.max_particles = 400000;
  return o;
}

TEST(RockSample, DespotBeatsRandomAndEastExit) {
  const RockSample m = RockSample::Standard78();
  RockSampleDespot despot(m, TestOptions());
  // 20 seeded episodes (4 under the sanitizers, where a search is ~30 times
  // slower; the margins below hold there too).
  const int episodes = kSanitized ? 4 : 20;
  double despot_total = 0.0, random_total = 0.0, east_total = 0.0, default_total = 0.0;
  std::vector<RockState> particles;
  for (int e = 1; e <= episodes; ++e) {
    despot.set_seed(1000 + e);
    despot_total += PlayRockSample(m, e, despot).discounted_return;
    // DESPOT's own default policy acting alone on 200 belief particles.
    std::mt19937_64 draw(e);
    default_total +=
        PlayRockSample(m, e, [&](int x, int y, const RockBelief& b, int) {
          b.Sample(x, y, 200, draw, &particles);
          return m.DefaultAction(ParticleView<RockState>(particles.data(), nullptr, 200));
        }).discounted_return;
    std::mt19937_64 pick(e);
    random_total += PlayRockSample(m, e, [&](int, int, const RockBelief&, int) {
                      return static_cast<int>(pick() % m.num_actions());
                    }).discounted_return;
    east_total += PlayRockSample(m, e, [](int, int, const RockBelief&, int) {
                    return RockSample::kEast;
                  }).discounted_return;
  }
  const double despot_mean = despot_total / episodes, random_mean = random_total / episodes;
  EXPECT_NEAR(east_total / episodes, 10.0 * std::pow(0.95, 6), 1e-9);
  RecordProperty("despot_mean", std::to_string(despot_mean));
  RecordProperty("random_mean", std::to_string(random_mean));
  RecordProperty("default_policy_mean", std::to_string(default_total / episodes));
  // The east exit gets 7.35; DESPOT samples good rocks on the way.
  EXPECT_GT(despot_mean, 10.0 * std::pow(0.95, 6) + 6.0);
  EXPECT_GT(despot_mean, random_mean + 20.0);
  // Its default policy alone ("check, then sample", replanned each step)
  // also beats the east exit: it checks before it samples.
  EXPECT_GT(default_total / episodes, 10.0 * std::pow(0.95, 6) + 3.0);
  EXPECT_GT(despot.total_trials(), 0);
}

TEST(RockSample, SameSeedAndTrialsGiveTheSameActions) {
  const RockSample m = RockSample::Standard1111();
  DespotOptions o = TestOptions();
  o.max_trials = 10;
  RockSampleDespot a(m, o), b(m, o);
  const std::vector<std::uint64_t> seeds =
      kSanitized ? std::vector<std::uint64_t>{3} : std::vector<std::uint64_t>{3, 4};
  for (std::uint64_t seed : seeds) {
    a.set_seed(seed);
    b.set_seed(seed);
    const RockEpisode first = PlayRockSample(m, seed, a);
    const RockEpisode second = PlayRockSample(m, seed, b);
    EXPECT_EQ(first.actions, second.actions) << "seed " << seed;
    EXPECT_EQ(first.discounted_return, second.discounted_return);
    ASSERT_GE(first.actions.size(), 2u);
    // The same planner object again (its pools reused) gives it once more.
    a.set_seed(seed);
    EXPECT_EQ(PlayRockSample(m, seed, a).actions, first.actions);
  }
}

}  // namespace
}  // namespace actsee::planner
