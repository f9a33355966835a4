// RockSample(n, k) (Smith and Simmons 2004), the standard validation model of
// the DESPOT literature, on the DESPOT model interface (despot.h). Actions:
// 0 North, 1 East, 2 South, 3 West, 4 Sample, 5 + i Check_i. Moving east off
// the grid pays +10 and ends the episode; any other move off the grid costs
// -100 (the rover stays). Sample: +10 on a good rock (which turns bad), -10 on
// a bad one, -100 where there is no rock. Check_i is right with probability
// (1 + 2^(-d/20)) / 2 at Euclidean distance d. Coordinates (x, y), y north.
//
// Bounds as in the DESPOT article and its reference implementation: the
// upper bound is the optimal value of the fully observable MDP (exact, by a
// dynamic programme over rock subsets). The default policy ("check, then
// sample", DefaultPolicyValue) visits the rocks the particles give a chance
// of being good, nearest first, checks each one whose check could change
// what it does, and samples it when the answer (or, without a check, most
// particles) says good; then it exits east. Its value over the particles'
// scenarios is computed exactly by following each answer's group of
// particles, which DESPOT uses instead of step-by-step rollouts
// (docs/decisions-planner.md says why this policy).
#pragma once

#include <chrono>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "planner/despot.h"

namespace actsee::planner {

struct RockState {
  int x = 0;
  int y = 0;
  std::uint32_t good = 0;  // bit i: rock i is good
};

class RockSample {
 public:
  using State = RockState;
  using Action = int;
  static constexpr int kNorth = 0, kEast = 1, kSouth = 2, kWest = 3, kSample = 4;
  static constexpr std::uint64_t kNone = 0, kGood = 1, kBad = 2;
  static constexpr double kDiscount = 0.95;

  // @throws InputError unless 1 <= size <= 64, at most 32 rocks (the
  // state's bit mask), start and rocks on the grid, rocks on distinct cells.
  RockSample(int size, std::pair<int, int> start, std::vector<std::pair<int, int>> rocks);
  static RockSample Standard78();    // RockSample(7, 8)
  static RockSample Standard1111();  // RockSample(11, 11)

  int size() const { return size_; }
  int num_rocks() const { return static_cast<int>(rocks_.size()); }
  int num_actions() const { return 5 + num_rocks(); }
  std::pair<int, int> rock(int i) const { return rocks_[i]; }
  RockState Start(std::uint32_t good) const { return {start_.first, start_.second, good}; }
  int RockAt(int x, int y) const;  // -1 where there is no rock
  double CheckAccuracy(const RockState& s, int rock) const;

  // DESPOT model interface (despot.h).
  StepResult Step(RockState& s, std::uint64_t random, const Action& a) const;
  double ObservationProbability(const RockState& next, const Action& a, std::uint64_t obs) const;
  void Actions(const ParticleView<RockState>& particles, std::vector<Action>* actions) const;
  // The default policy, "check, then sample", from a particle set: p_r is
  // the fraction of particles in which rock r is good. Rocks with p_r > 0
  // are taken nearest first (Manhattan distance from where the rover is;
  // ties: lowest index). For each, with a the accuracy of checking it from
  // there: if 1 - a < p_r < a (either answer would change the decision) it
  // checks it and, if the answer is good, walks to it (east/west first,
  // then north/south) and samples; otherwise it walks to it and samples if
  // p_r > 1/2, and leaves it if not. With no rock left it walks east and
  // exits. p_r stays the particle set's: the policy depends on the
  // particle set and its own answers only, never on a hidden state.
  // DefaultAction is its first action.
  Action DefaultAction(const ParticleView<RockState>& particles) const;
  // Sum over the particles of that policy's discounted value played to the
  // end on their scenarios (the optional closed-form hook of despot.h): a
  // check's answer in particle k comes from words.Word(k, t), as Step's
  // would. Exact, by splitting the particles at each check by its answer;
  // O(particles x rocks). *first_action gets the first action.
  double DefaultPolicyValue(const ParticleView<RockState>& particles, const ScenarioWords& words,
                            Action* first_action) const;
  double ParticleLowerBound(const RockState& s) const;  // go east from s
  // The MDP value (MdpValue) where the table is built, else the Manhattan
  // bound (each good rock's +10 discounted by its distance, plus the exit).
  double ParticleUpperBound(const RockState& s) const;

  // Each good rock's +10 discounted by its Manhattan distance, plus the exit.
  double ManhattanUpperBound(const RockState& s) const;
  // Optimal discounted value with the rock qualities known: the best order of
  // visiting good rocks (straight-line Manhattan walks, one step to sample)
  // followed by the exit. Tabled for every (cell, good set) when
  // cells * 2^rocks <= 2^21 (both standard maps; 2 MiB for RockSample(11, 11)).
  // @pre has_mdp_table()
  double MdpValue(const RockState& s) const {
    return mdp_[static_cast<std::size_t>(s.good) * static_cast<std::size_t>(size_ * size_) +
                Cell(s.x, s.y)];
  }
  bool has_mdp_table() const { return !mdp_.empty(); }

 private:
  int Cell(int x, int y) const { return y * size_ + x; }
  // The default policy's per-rock good counts over the particles.
  void CountGood(const ParticleView<RockState>& particles, int* good_count) const;
  Action FirstAction(const int* good_count, int n, int x, int y) const;
  // One particle as the default policy's value follows it.
  struct TourParticle {
    std::uint64_t key;   // its scenario's stream key
    std::uint32_t good;  // its good rocks
  };
  // The default policy's value from (x, y) at time t for the particles
  // e[0, n), rocks `todo` still to visit; reorders e, using tmp[0, n).
  double Tour(const ScenarioWords& words, const double* p, TourParticle* e, TourParticle* tmp,
              int n, int x, int y, int t, std::uint32_t todo) const;
  int Distance(int x, int y, int rock) const;
  double Gamma(int t) const;

  int size_;
  std::pair<int, int> start_;
  std::vector<std::pair<int, int>> rocks_;
  std::vector<int> rock_at_;      // per cell: rock index or -1
  std::vector<double> accuracy_;  // per (cell, rock): check accuracy
  std::vector<double> discount_;  // 0.95^t
  std::vector<double> mdp_;       // per (good set, cell): MdpValue
};

// The per-particle calls of the search, inline so that DESPOT's loops
// inline them.
inline double RockSample::CheckAccuracy(const RockState& s, int rock) const {
  return accuracy_[static_cast<std::size_t>(Cell(s.x, s.y)) * rocks_.size() + rock];
}

inline StepResult RockSample::Step(RockState& s, std::uint64_t random, const Action& a) const {
  StepResult r;
  r.observation = kNone;
  switch (a) {
    case kEast:
      if (s.x + 1 >= size_) {
        r.reward = 10.0;
        r.terminal = true;
      } else {
        ++s.x;
      }
      return r;
    case kNorth:
      if (s.y + 1 < size_) {
        ++s.y;
      } else {
        r.reward = -100.0;
      }
      return r;
    case kSouth:
      if (s.y > 0) {
        --s.y;
      } else {
        r.reward = -100.0;
      }
      return r;
    case kWest:
      if (s.x > 0) {
        --s.x;
      } else {
        r.reward = -100.0;
      }
      return r;
    case kSample: {
      const int rock = rock_at_[Cell(s.x, s.y)];
      if (rock < 0) {
        r.reward = -100.0;
      } else if (s.good & (1u << rock)) {
        r.reward = 10.0;
        s.good &= ~(1u << rock);
      } else {
        r.reward = -10.0;
      }
      return r;
    }
    default: {
      const int rock = a - 5;
      const bool good = (s.good >> rock) & 1u;
      const bool right = internal::UnitDouble(random) < CheckAccuracy(s, rock);
      r.observation = (good == right) ? kGood : kBad;
      return r;
    }
  }
}

inline double RockSample::ParticleUpperBound(const RockState& s) const {
  return mdp_.empty() ? ManhattanUpperBound(s) : MdpValue(s);
}

// The exact belief of RockSample: a check informs one rock only and moves
// are deterministic, so the rocks' qualities stay independent and one
// P(good) per rock is the whole belief.
class RockBelief {
 public:
  explicit RockBelief(int num_rocks) : p_good_(num_rocks, 0.5) {}
  double p_good(int rock) const { return p_good_[rock]; }
  // Bayes' rule after action a taken to state `after` (its position) and
  // observation obs.
  void Update(const RockSample& m, const RockState& after, int action, std::uint64_t obs);
  // k particles at the rover's position, rock qualities drawn from the belief.
  void Sample(int x, int y, int k, std::mt19937_64& rng, std::vector<RockState>* out) const;

 private:
  std::vector<double> p_good_;
};

// What one RockSample episode gave.
struct RockEpisode {
  double discounted_return = 0.0;
  int steps = 0;
  bool exited = false;  // ended by the east exit (else by the step cap)
  std::vector<int> actions;
};

// Plays one episode from the standard start with rock qualities drawn
// uniformly from `seed`; the world's check noise comes from the same seed.
// policy(x, y, belief, step) returns the action; it never sees the truth.
// The step cap is 90 (the reference implementation's simulation length).
template <class Policy>
RockEpisode PlayRockSample(const RockSample& m, std::uint64_t seed, Policy&& policy,
                           int step_cap = 90) {
  std::mt19937_64 world(internal::SplitMix64(seed));
  const std::uint32_t mask = m.num_rocks() >= 32 ? ~0u : ((1u << m.num_rocks()) - 1u);
  RockState s = m.Start(static_cast<std::uint32_t>(world()) & mask);
  RockBelief belief(m.num_rocks());
  RockEpisode e;
  double discount = 1.0;
  for (int step = 0; step < step_cap; ++step) {
    const int a = policy(s.x, s.y, static_cast<const RockBelief&>(belief), step);
    e.actions.push_back(a);
    const StepResult r = m.Step(s, world(), a);
    e.discounted_return += discount * r.reward;
    discount *= RockSample::kDiscount;
    ++e.steps;
    if (r.terminal) {
      e.exited = true;
      break;
    }
    belief.Update(m, s, a, r.observation);
  }
  return e;
}

// DESPOT as a RockSample policy: each step draws K particles from the exact
// belief with a generator seeded by (seed, step) and searches with stream
// seed derived from the same. Counts trials and search wall time.
class RockSampleDespot {
 public:
  RockSampleDespot(const RockSample& m, const DespotOptions& options) : despot_(m, options) {}
  void set_seed(std::uint64_t seed) { seed_ = seed; }
  int operator()(int x, int y, const RockBelief& belief, int step);

  const SearchResult<int>& last_result() const { return last_; }
  long total_trials() const { return total_trials_; }
  double total_search_ms() const { return total_ms_; }  // wall, around Search
  double max_search_ms() const { return max_ms_; }
  long searches() const { return searches_; }
  int memory_full_steps() const { return memory_full_; }
  int max_particles_used() const { return max_particles_; }
  int max_value_nodes_used() const { return max_value_nodes_; }
  void ResetCounters();

 private:
  Despot<RockSample> despot_;
  std::uint64_t seed_ = 1;
  std::vector<RockState> particles_;
  SearchResult<int> last_;
  long total_trials_ = 0;
  double total_ms_ = 0.0;
  double max_ms_ = 0.0;
  long searches_ = 0;
  int memory_full_ = 0;
  int max_particles_ = 0;
  int max_value_nodes_ = 0;
};

}  // namespace actsee::planner
