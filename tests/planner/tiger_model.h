// The tiger problem (Kaelbling, Littman, Cassandra 1998) on the DESPOT model
// interface: a tiny POMDP whose optimal first actions are known. Listening
// costs 1 and hears the tiger's side right with probability 0.85; opening
// the tiger's door costs 100, the other door pays 10, and opening ends it.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/despot.h"

namespace actsee::planner::testing {

class TigerModel {
 public:
  using State = int;   // 0: tiger behind the left door, 1: right
  using Action = int;  // 0 listen, 1 open left, 2 open right
  static constexpr int kListen = 0, kOpenLeft = 1, kOpenRight = 2;
  static constexpr double kAccuracy = 0.85;

  StepResult Step(State& s, std::uint64_t random, const Action& a) const {
    StepResult r;
    if (a == kListen) {
      r.reward = -1.0;
      const bool correct = internal::UnitDouble(random) < kAccuracy;
      r.observation = static_cast<std::uint64_t>(correct ? s : 1 - s);
      return r;
    }
    const int opened = a == kOpenLeft ? 0 : 1;
    r.reward = opened == s ? -100.0 : 10.0;
    r.terminal = true;
    return r;
  }
  double ObservationProbability(const State& s, const Action& a, std::uint64_t obs) const {
    if (a != kListen) return 1.0;
    return static_cast<int>(obs) == s ? kAccuracy : 1.0 - kAccuracy;
  }
  void Actions(const ParticleView<State>&, std::vector<Action>* actions) const {
    actions->assign({kListen, kOpenLeft, kOpenRight});
  }
  // Opens the door the particles put the tiger behind less often.
  Action DefaultAction(const ParticleView<State>& particles) const {
    int left = 0;
    for (int p = 0; p < particles.size(); ++p) left += particles[p] == 0 ? 1 : 0;
    return 2 * left >= particles.size() ? kOpenRight : kOpenLeft;
  }
  double ParticleLowerBound(const State& s) const { return s == 0 ? -100.0 : 10.0; }
  double ParticleUpperBound(const State&) const { return 10.0; }
};

// K start states with the tiger on the left in a fraction p_left of them.
inline std::vector<int> TigerParticles(int k, double p_left) {
  std::vector<int> states(k);
  for (int i = 0; i < k; ++i) states[i] = i < static_cast<int>(p_left * k + 0.5) ? 0 : 1;
  return states;
}

}  // namespace actsee::planner::testing
