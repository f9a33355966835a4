// The value types of DESPOT's search (planner/despot.h): its options, a step's
// result, the search statuses and result, the particle view and the scenarios'
// random words, and the interface a model provides.
//
// A Model provides (see rock_sample.h for a full example):
//   using State = ...;   copyable value type
//   using Action = ...;  copyable value type
//   StepResult Step(State& s, std::uint64_t random, const Action& a) const;
//       deterministic given (s, random, a); updates s in place.
//   double ObservationProbability(const State& next, const Action& a,
//                                 std::uint64_t observation) const;
//   void Actions(const ParticleView<State>& particles,
//                std::vector<Action>* actions) const;  // actions to expand
//       (or, detected at compile time, the same with the node's depth:
//       Actions(particles, depth, actions), so that a model may expand
//       the root more widely than the nodes below it)
//   Action DefaultAction(const ParticleView<State>& particles) const;
//       the default (rollout) policy; sees only the particle set, which the
//       observations so far have filtered, never a hidden true state.
//   double ParticleLowerBound(const State& s) const;  // value of a fixed
//       blind policy from s, used where a rollout stops
//   double ParticleUpperBound(const State& s) const;  // >= optimal value
// and may provide (detected at compile time; RockSample does):
//   double DefaultPolicyValue(const ParticleView<State>& particles,
//                             const ScenarioWords& words,
//                             Action* first_action) const;
//       the sum over the particles of the discounted value of a default
//       policy that depends on the history only (the particle set and the
//       observations it makes itself), played to the end on the particles'
//       scenarios (words.Word(k, t) is particle k's random word t steps
//       on); used instead of rollouts (the reference implementation's
//       ScenarioLowerBound) where a closed form exists.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/splitmix64.h"

namespace actsee::planner {

// What one simulated step gives.
struct StepResult {
  double reward = 0.0;
  std::uint64_t observation = 0;
  bool terminal = false;
};

struct DespotOptions {
  int num_scenarios = 500;     // K
  int max_depth = 90;          // D, the planning horizon
  double discount = 0.95;      // gamma
  double xi = 0.95;            // target gap ratio of the WEU
  double lambda = 0.01;        // regularisation: cost per policy node
  int max_rollout_steps = 20;  // default-policy simulation length
  // Fixed number of trials per search (reproducible); when absent, the
  // search runs until time_per_step has passed on the steady clock.
  std::optional<int> max_trials;
  std::chrono::microseconds time_per_step{1000000};
  // Capacities reserved up front (a search constructs, and so keeps in
  // memory, only as much as it reaches). A search that fills one stops early and
  // says so in its status.
  int max_value_nodes = 100000;
  int max_action_nodes = 200000;
  int max_particles = 400000;

  // True when every field is in range; otherwise false, naming the field.
  bool IsValid(std::string* why) const;
};

// Why a search stopped. Every status comes with a usable action.
enum class SearchStatus {
  kBudgetSpent,  // the trials or the time ran out
  kConverged,    // the root's gap closed
  kMemoryFull,   // a node or particle pool filled; the tree so far is used
  kNoActions,    // the model offered no action to expand at the root
};
const char* SearchStatusName(SearchStatus status);

template <class Action>
struct SearchResult {
  Action action{};
  SearchStatus status = SearchStatus::kBudgetSpent;
  int trials = 0;
  int value_nodes = 0;
  int particles = 0;
  double root_lower = 0.0;  // bounds on the root's value, lambda included
  double root_upper = 0.0;
  double elapsed_ms = 0.0;
};

// A read-only view of a set of particles: states at base[index[0..n)] (or
// base[0..n) when index is null).
template <class State>
class ParticleView {
 public:
  ParticleView(const State* base, const int* index, int size)
      : base_(base), index_(index), size_(size) {}
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const State& operator[](int k) const { return index_ ? base_[index_[k]] : base_[k]; }
  // The storage, for loops that want the branch on index out of the loop.
  const State* base() const { return base_; }
  const int* index() const { return index_; }

 private:
  const State* base_;
  const int* index_;
  int size_;
};

namespace internal {
// SplitMix64 (core/splitmix64.h) derives further random words from one
// scenario word.
using ::actsee::SplitMix64;
// The random word at `depth` of the scenario stream whose key is `key`.
inline std::uint64_t StreamWord(std::uint64_t key, int depth) {
  return SplitMix64(key + static_cast<std::uint64_t>(depth) * 0xD1B54A32D192ED03ULL);
}
// Uniform double in [0, 1) from the top 53 bits of a word.
inline double UnitDouble(std::uint64_t word) {
  return static_cast<double>(word >> 11) * (1.0 / 9007199254740992.0);
}
}  // namespace internal

// The scenarios' random words for a set of particles at a node of depth
// `depth`: Word(k, t) is what the k-th particle's scenario gives at depth
// + t, the word Step would get there in the tree, so that a closed-form
// default policy that senses draws the same outcomes a rollout would.
// Key(k) and WordOf(key, t) split Word for loops that keep the keys.
class ScenarioWords {
 public:
  ScenarioWords(const std::uint64_t* keys, const int* scenarios, const int* index, int depth)
      : keys_(keys), scenarios_(scenarios), index_(index), depth_(depth) {}
  std::uint64_t Word(int k, int t) const { return WordOf(Key(k), t); }
  std::uint64_t Key(int k) const { return keys_[scenarios_[index_ ? index_[k] : k]]; }
  std::uint64_t WordOf(std::uint64_t key, int t) const {
    return internal::StreamWord(key, depth_ + t);
  }

 private:
  const std::uint64_t* keys_;
  const int* scenarios_;
  const int* index_;
  int depth_;
};

namespace internal {
// Whether Model has the optional DefaultPolicyValue hook.
template <class Model, class = void>
struct HasDefaultPolicyValue : std::false_type {};
template <class Model>
struct HasDefaultPolicyValue<
    Model, std::void_t<decltype(std::declval<const Model&>().DefaultPolicyValue(
               std::declval<const ParticleView<typename Model::State>&>(),
               std::declval<const ScenarioWords&>(), std::declval<typename Model::Action*>()))>>
    : std::true_type {};
// Whether Model has the optional Actions(particles, depth, actions).
template <class Model, class = void>
struct HasDepthActions : std::false_type {};
template <class Model>
struct HasDepthActions<Model, std::void_t<decltype(std::declval<const Model&>().Actions(
                                  std::declval<const ParticleView<typename Model::State>&>(), 0,
                                  std::declval<std::vector<typename Model::Action>*>()))>>
    : std::true_type {};
}  // namespace internal

namespace internal {

// Reorders keys[0, n) so that equal observations are contiguous, in
// increasing order of observation, keeping the keys' order within each
// group (stable): with keys in scenario order this is the order of
// sorting by (observation, scenario), without a sort in the common cases
// of one observation for all or a few distinct ones.
// Returns true when all keys share one observation (nothing moved). tmp is
// scratch of at least n entries.
template <class ObsOf>
bool GroupByObservation(int* keys, int n, ObsOf obs_of, std::vector<int>& tmp) {
  if (n < 2) return true;
  const std::uint64_t first = obs_of(keys[0]);
  int p = 1;
  while (p < n && obs_of(keys[p]) == first) ++p;
  if (p == n) return true;
  // Two observations (a sensing action's answer): a stable partition.
  const std::uint64_t second = obs_of(keys[p]);
  int num_first = p;
  int i = p;
  for (; i < n; ++i) {
    const std::uint64_t o = obs_of(keys[i]);
    if (o == first) {
      ++num_first;
    } else if (o != second) {
      break;
    }
  }
  if (i == n) {
    const bool first_low = first < second;
    int low = 0, high = first_low ? num_first : n - num_first;
    for (int m = 0; m < n; ++m) {
      const int key = keys[m];
      tmp[(obs_of(key) == first) == first_low ? low++ : high++] = key;
    }
    std::copy(tmp.begin(), tmp.begin() + n, keys);
    return false;
  }
  constexpr int kFew = 8;
  std::uint64_t values[kFew];
  int counts[kFew];
  int distinct = 0;
  for (int i = 0; i < n && distinct <= kFew; ++i) {
    const std::uint64_t o = obs_of(keys[i]);
    int j = 0;
    while (j < distinct && values[j] != o) ++j;
    if (j == distinct) {
      if (distinct == kFew) {
        distinct = kFew + 1;
        break;
      }
      values[distinct] = o;
      counts[distinct++] = 0;
    }
    ++counts[j];
  }
  if (distinct > kFew) {
    std::stable_sort(keys, keys + n, [&obs_of](int a, int b) { return obs_of(a) < obs_of(b); });
    return false;
  }
  // Counting sort over the few distinct values, in increasing order.
  int order[kFew];
  for (int j = 0; j < distinct; ++j) {  // insertion sort of <= 8 values
    int i = j;
    while (i > 0 && values[order[i - 1]] > values[j]) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = j;
  }
  int offset[kFew];
  int next = 0;
  for (int j = 0; j < distinct; ++j) {
    offset[order[j]] = next;
    next += counts[order[j]];
  }
  for (int i = 0; i < n; ++i) {
    const std::uint64_t o = obs_of(keys[i]);
    int j = 0;
    while (values[j] != o) ++j;
    tmp[offset[j]++] = keys[i];
  }
  std::copy(tmp.begin(), tmp.begin() + n, keys);
  return false;
}

}  // namespace internal

}  // namespace actsee::planner
