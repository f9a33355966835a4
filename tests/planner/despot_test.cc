// DESPOT on the tiger problem, whose optimal actions are known; on a
// two-step problem whose exact value needs every observation branch grouped
// right; and the reproducibility of a seeded search with a fixed budget.
#include "planner/despot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "planner/rock_sample.h"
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

TEST(Despot, ACopiedSearcherPlansAsTheOriginal) {
  // The pools are reserved at construction and constructed only as far as a
  // search reaches; a copy holds only what the original had constructed (here
  // the root's pool), so its first search must reserve again rather than run
  // past them.
  const RockSample m = RockSample::Standard78();
  DespotOptions o;
  o.num_scenarios = 100;
  o.max_depth = 30;
  o.max_trials = 400;
  o.max_value_nodes = o.max_action_nodes = 200000;
  o.max_particles = 400000;
  std::mt19937_64 rng(4);
  std::vector<RockState> particles;
  RockBelief(m.num_rocks()).Sample(m.Start(0).x, m.Start(0).y, 100, rng, &particles);
  Despot<RockSample> original(m, o);
  Despot<RockSample> copy(original);
  const auto a = original.Search(particles, 9);
  const auto b = copy.Search(particles, 9);
  ASSERT_GT(a.value_nodes, 4096) << "the search must outgrow what the copy holds";
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.value_nodes, b.value_nodes);
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_EQ(a.root_lower, b.root_lower);
  EXPECT_EQ(a.root_upper, b.root_upper);
}

// Two steps: the first action either shows the particle's group (action 0)
// or nothing (action 1); the second pays R(id, b) and ends. With the
// scenarios' ids known, the optimal value is gamma/K times the sum over
// groups of the best second action's total, reached only if the search
// branches on every group exactly once.
class GroupModel {
 public:
  struct State {
    int id = 0;
    int depth = 0;
  };
  using Action = int;
  explicit GroupModel(int groups) : groups_(groups) {}
  int GroupOf(int id) const { return (id * 7) % groups_; }
  std::uint64_t Group(int id) const { return 1000 + 37 * static_cast<std::uint64_t>(GroupOf(id)); }
  // Which second action pays depends on the group, a little on the id.
  double Reward(int id, int b) const {
    const int g = GroupOf(id);
    return b == 0 ? (g % 2 ? 3.0 : -3.0) + 0.2 * ((id * 5) % 11 - 5)
                  : (g % 3 == 0 ? 2.0 : -1.0) + 0.2 * ((id * 3) % 7 - 3);
  }

  StepResult Step(State& s, std::uint64_t, const Action& a) const {
    StepResult r;
    if (s.depth == 0) {
      r.observation = a == 0 ? Group(s.id) : 0;
      s.depth = 1;
      return r;
    }
    r.reward = Reward(s.id, a);
    r.terminal = true;
    return r;
  }
  double ObservationProbability(const State&, const Action&, std::uint64_t) const { return 1.0; }
  void Actions(const ParticleView<State>&, std::vector<Action>* actions) const {
    actions->assign({0, 1});
  }
  Action DefaultAction(const ParticleView<State>&) const { return 1; }
  double ParticleLowerBound(const State&) const { return -5.0; }  // below every reward
  double ParticleUpperBound(const State& s) const {
    const double best = std::max(Reward(s.id, 0), Reward(s.id, 1));
    return s.depth == 0 ? 0.95 * best : best;
  }

 private:
  int groups_;
};

TEST(Despot, BranchesOnEveryObservationOnce) {
  // 3 groups take the counting path of the grouping, 13 the sorting one.
  for (int groups : {3, 13}) {
    const GroupModel model(groups);
    const int k = 300;
    std::vector<GroupModel::State> start(k);
    for (int i = 0; i < k; ++i) start[i].id = (i * 53) % k;  // not in id order
    std::vector<std::vector<double>> totals(groups + 1, std::vector<double>(2, 0.0));
    double all[2] = {0.0, 0.0};
    for (const auto& s : start) {
      for (int b = 0; b < 2; ++b) {
        totals[model.GroupOf(s.id)][b] += model.Reward(s.id, b);
        all[b] += model.Reward(s.id, b);
      }
    }
    double informed = 0.0;
    for (int g = 0; g < groups; ++g) informed += std::max(totals[g][0], totals[g][1]);
    const double v0 = 0.95 * informed / k, v1 = 0.95 * std::max(all[0], all[1]) / k;
    ASSERT_GT(v0, v1 + 0.1);
    DespotOptions o;
    o.num_scenarios = k;
    o.max_depth = 5;
    o.lambda = 0.0;
    o.max_trials = 500;
    Despot<GroupModel> despot(model, o);
    const auto result = despot.Search(start, 1);
    EXPECT_EQ(result.status, SearchStatus::kConverged) << groups << " groups";
    EXPECT_EQ(result.action, 0);
    EXPECT_NEAR(result.root_lower, v0, 1e-9) << groups << " groups";
    EXPECT_NEAR(result.root_upper, v0, 1e-9) << groups << " groups";
    for (const auto& a : despot.RootActions()) {
      if (a.action == 1) {
        EXPECT_NEAR(a.lower, v1, 1e-9);
      }
    }
    // Root, two action nodes' children (groups + 1), each expanded once.
    EXPECT_EQ(result.value_nodes, 1 + groups + 1);
  }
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

TEST(DespotOptions, TheConstructorRefusesInvalidOptions) {
  TigerModel model;
  DespotOptions o = TigerOptions();
  o.max_particles = o.num_scenarios - 1;  // would write past the particle pool
  try {
    Despot<TigerModel> despot(model, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DESPOT options: "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::planner
