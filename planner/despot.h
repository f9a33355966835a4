// DESPOT, the Determinized Sparse Partially Observable Tree (Ye, Somani, Hsu,
// Lee, "DESPOT: Online POMDP Planning with Regularization", JAIR 58, 2017),
// over a small compile-time model interface, so that one search serves the
// object-search POMDP of the paper (section III-C) and RockSample alike.
//
// The search follows the article's anytime regularised DESPOT (its
// Algorithm 3-5, and the reference implementation's Trial/Expand/Backup):
// K scenarios, each a start state drawn from the belief plus its own stream
// of random numbers; trials that descend by the upper bound of the action
// nodes and the weighted excess uncertainty (WEU) of the observation
// branches; a default-policy lower bound and a model upper bound at each new
// node; lambda subtracted per policy node (the regulariser); the action
// chosen at the end by the lower bound. All node and particle memory
// is reserved when the searcher is built; a search only resets counters, so
// nothing is allocated or freed inside a step's budget. The pools' elements
// are constructed (and so their pages touched) only as far as a search has
// reached, so the memory a searcher holds is what its largest search used,
// not what its pools could hold. A node's particles
// are stored only when it is expanded (re-simulated from its parent's, the
// model being deterministic), so the particle pool grows by one node's
// particles per expansion.
//
//
// The model interface and the search's value types are in despot_types.h.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/error.h"
#include "planner/despot_types.h"

namespace actsee::planner {

template <class Model>
class Despot {
 public:
  using State = typename Model::State;
  using Action = typename Model::Action;

  // Reserves every pool; the model outlives this.
  // @throws InputError naming the field when !options.IsValid() (too few
  // particles for the scenarios would write past the pools).
  Despot(const Model& model, const DespotOptions& options)
      : model_(model), options_(Checked(options)) {
    stream_length_ = options_.max_depth + options_.max_rollout_steps + 2;
    stream_keys_.resize(options_.num_scenarios);
    vnodes_.reserve(options_.max_value_nodes);
    qnodes_.reserve(options_.max_action_nodes);
    states_.reserve(options_.max_particles);
    scenario_.reserve(options_.max_particles);
    Cover(vnodes_, 1,
          options_.max_value_nodes);  // the root, which RootActions reads before any search
    const std::size_t k = options_.num_scenarios;
    scratch_states_.resize(k);
    scratch_scenario_.resize(k);
    scratch_index_.resize(k);
    scratch_obs_.resize(k);
    scratch_keys_.resize(k);
    step_obs_.resize(k);
    step_states_.resize(k);
    group_tmp_.resize(k);
    actions_.reserve(4096);
    discount_.resize(stream_length_ + 2);
    for (std::size_t d = 0; d < discount_.size(); ++d) {
      discount_[d] = std::pow(options_.discount, static_cast<double>(d));
    }
  }

  const DespotOptions& options() const { return options_; }

  // The root's actions after a search with their lower and upper bounds
  // (for diagnostics and tests).
  struct RootAction {
    Action action;
    double lower = 0.0;
    double upper = 0.0;
  };
  std::vector<RootAction> RootActions() const {
    std::vector<RootAction> out;
    const VNode& root = vnodes_[0];
    for (int q = root.first_q; q < root.first_q + root.num_q; ++q) {
      out.push_back({qnodes_[q].action, qnodes_[q].lower, qnodes_[q].upper});
    }
    return out;
  }

  // Plans one action from the K start states (one per scenario, drawn from
  // the belief by the caller); stream_seed seeds the scenarios' random
  // streams. Same states, seed and trial budget -> same result.
  SearchResult<Action> Search(const std::vector<State>& start_states, std::uint64_t stream_seed) {
    const auto started = std::chrono::steady_clock::now();
    const auto deadline = started + options_.time_per_step;
    SearchResult<Action> result;
    Reset(stream_seed);
    const int k = std::min<int>(options_.num_scenarios, static_cast<int>(start_states.size()));
    Cover(states_, k, options_.max_particles);
    Cover(scenario_, k, options_.max_particles);
    for (int s = 0; s < k; ++s) {
      states_[s] = start_states[s];
      scenario_[s] = s;
    }
    num_particles_ = k;
    inv_k_ = k > 0 ? 1.0 / k : 0.0;
    VNode& root = vnodes_[0];
    root = VNode{};
    root.first_particle = 0;
    root.num_particles = k;
    num_vnodes_ = 1;
    InitBounds(root, states_.data(), nullptr, k, scenario_.data());
    bool memory_full = false;
    bool no_actions = false;
    int trials = 0;
    while (true) {
      if (options_.max_trials) {
        if (trials >= *options_.max_trials) break;
      } else if (trials > 0 && std::chrono::steady_clock::now() >= deadline) {
        break;
      }
      if (Gap(0) <= 1e-9) break;
      // A timed trial also stops inside, before an expansion, once the clock
      // has run out, except before the root's: the root is always expanded
      // (its children's bounds choose the action), so a step overruns its
      // budget by at most the root's expansion and one other.
      const TrialEnd end = Trial(options_.max_trials ? nullptr : &deadline);
      ++trials;
      if (end == TrialEnd::kMemoryFull) {
        memory_full = true;
        break;
      }
      if (end == TrialEnd::kNoActions && vnodes_[0].num_q == 0) {
        no_actions = true;
        break;
      }
    }
    result.trials = trials;
    result.value_nodes = num_vnodes_;
    result.particles = num_particles_;
    result.root_lower = vnodes_[0].lower;
    result.root_upper = vnodes_[0].upper;
    result.action = BestAction();
    if (no_actions) {
      result.status = SearchStatus::kNoActions;
    } else if (memory_full) {
      result.status = SearchStatus::kMemoryFull;
    } else if (Gap(0) <= 1e-9) {
      result.status = SearchStatus::kConverged;
    } else {
      result.status = SearchStatus::kBudgetSpent;
    }
    result.elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    return result;
  }

 private:
  // A belief node. Its particles are stored (first_particle >= 0) only once
  // it is expanded: until then its bounds are all the search needs, and its
  // particles are re-simulated from its parent's when it is expanded (the
  // steps are deterministic), so the particle pool grows by one node's
  // particles per expansion rather than by all its children's.
  struct VNode {
    int first_particle = -1;  // -1: not stored yet
    int num_particles = 0;
    int depth = 0;
    int parent_q = -1;
    int first_q = -1;
    int num_q = 0;
    bool expanded = false;
    std::uint64_t observation = 0;  // the edge from the parent action node
    double lower = 0.0;             // bounds on gamma^depth * (1/K) * sum of values
    double upper = 0.0;
    double default_value = 0.0;  // the default policy's (weighted) value
    Action default_action{};
  };
  struct QNode {
    Action action{};
    int parent_v = -1;
    int first_child = 0;
    int num_children = 0;
    double step_reward = 0.0;  // weighted, discounted, minus lambda
    double lower = 0.0;
    double upper = 0.0;
  };
  enum class TrialEnd { kDone, kMemoryFull, kNoActions, kTimeUp };

  void Reset(std::uint64_t stream_seed) {
    num_vnodes_ = 0;
    num_qnodes_ = 0;
    num_particles_ = 0;
    // Scenario s's stream: a key drawn from (seed, s); its word at each
    // depth is computed when asked for (internal::StreamWord), so a search
    // starts without filling K streams, and a rollout or a closed-form
    // default policy may look as deep as it likes.
    for (int s = 0; s < options_.num_scenarios; ++s) {
      stream_keys_[s] = internal::SplitMix64(stream_seed ^ internal::SplitMix64(s + 1));
    }
  }

  std::uint64_t Stream(int scenario, int depth) const {
    return internal::StreamWord(stream_keys_[scenario], depth);
  }

  double Discount(int depth) const {
    return depth < static_cast<int>(discount_.size()) ? discount_[depth]
                                                      : std::pow(options_.discount, depth);
  }
  double Gap(int v) const { return vnodes_[v].upper - vnodes_[v].lower; }
  double Weu(int v) const {
    return Gap(v) - options_.xi * vnodes_[v].num_particles * inv_k_ * Gap(0);
  }

  // Makes pool hold at least n elements, within the capacity reserved at
  // construction (the callers have checked n against it), so no element
  // moves and nothing is allocated. It grows by a quarter at least, so that
  // a search constructs elements in a few long runs rather than one by one.
  // A copied searcher's pools have only the capacity of their size; such a
  // pool is reserved again here, once.
  template <class T>
  static void Cover(std::vector<T>& pool, std::size_t n, std::size_t capacity) {
    if (n <= pool.size()) return;
    if (pool.capacity() < capacity) pool.reserve(capacity);
    const std::size_t grown = std::max<std::size_t>({n, pool.size() + pool.size() / 4, 4096});
    pool.resize(std::min(grown, capacity));
  }

  static const DespotOptions& Checked(const DespotOptions& options) {
    std::string why;
    if (!options.IsValid(&why)) throw InputError("DESPOT options: " + why);
    return options;
  }

  // @pre v's particles are stored.
  ParticleView<State> Particles(int v) const {
    return ParticleView<State>(&states_[vnodes_[v].first_particle], nullptr,
                               vnodes_[v].num_particles);
  }

  // Lower bound by the default policy, upper bound by the model (weighted
  // by 1/K and discounted by gamma^depth, as the article's bounds are), for
  // the n particles base[index[i]] (base[i] without an index), whose
  // scenarios are scenarios[index[i]].
  void InitBounds(VNode& node, const State* base, const int* index, int n, const int* scenarios) {
    const ParticleView<State> particles(base, index, n);
    double rollout = 0.0;
    if constexpr (internal::HasDefaultPolicyValue<Model>::value) {
      const ScenarioWords words(stream_keys_.data(), scenarios, index, node.depth);
      rollout = model_.DefaultPolicyValue(particles, words, &node.default_action);
    } else {
      for (int p = 0; p < n; ++p) {
        scratch_states_[p] = particles[p];
        scratch_scenario_[p] = scenarios[index ? index[p] : p];
        scratch_index_[p] = p;
      }
      node.default_action = model_.DefaultAction(particles);
      rollout = Rollout(0, n, node.depth, 0, &node.default_action);
    }
    double upper = 0.0;
    if (index) {
      for (int p = 0; p < n; ++p) upper += model_.ParticleUpperBound(base[index[p]]);
    } else {
      for (int p = 0; p < n; ++p) upper += model_.ParticleUpperBound(base[p]);
    }
    const double w = Discount(node.depth) * inv_k_;
    node.default_value = w * rollout;
    node.lower = node.default_value;
    node.upper = std::max(w * upper, node.lower);
  }

  // Sum over the particles scratch_index_[begin, end) of the default
  // policy's discounted value from `depth`; the states are in
  // scratch_states_ and are stepped in place.
  double Rollout(int begin, int end, int depth, int steps, const Action* first_action) {
    if (begin >= end) return 0.0;
    if (steps >= options_.max_rollout_steps || depth >= stream_length_ - 1) {
      double total = 0.0;
      for (int p = begin; p < end; ++p) {
        total += model_.ParticleLowerBound(scratch_states_[scratch_index_[p]]);
      }
      return total;
    }
    const Action action = first_action
                              ? *first_action
                              : model_.DefaultAction(ParticleView<State>(
                                    scratch_states_.data(), &scratch_index_[begin], end - begin));
    double total = 0.0;
    int kept = begin;
    for (int p = begin; p < end; ++p) {
      const int slot = scratch_index_[p];
      const StepResult r =
          model_.Step(scratch_states_[slot], Stream(scratch_scenario_[slot], depth), action);
      total += r.reward;
      if (!r.terminal) {
        scratch_obs_[slot] = r.observation;
        scratch_index_[kept++] = slot;
      }
    }
    // Group the survivors by observation; the slots are in scenario order
    // and stay so within a group.
    internal::GroupByObservation(
        &scratch_index_[begin], kept - begin, [this](int slot) { return scratch_obs_[slot]; },
        group_tmp_);
    double future = 0.0;
    int g = begin;
    while (g < kept) {
      int h = g + 1;
      while (h < kept && scratch_obs_[scratch_index_[h]] == scratch_obs_[scratch_index_[g]]) ++h;
      future += Rollout(g, h, depth + 1, steps + 1, nullptr);
      g = h;
    }
    return total + options_.discount * future;
  }

  // Stores v's particles: its parent's, stepped by the parent action, that
  // gave v's observation (in scenario order, as when they were first
  // simulated). False when the particle pool is full.
  static constexpr const char* kNotDeterministic =
      "DESPOT: a node's particles did not re-simulate (is the model's Step deterministic?)";
  bool StoreParticles(int v) {
    VNode& node = vnodes_[v];
    if (node.first_particle >= 0) return true;
    if (num_particles_ + node.num_particles > options_.max_particles) return false;
    Cover(states_, num_particles_ + node.num_particles, options_.max_particles);
    Cover(scenario_, num_particles_ + node.num_particles, options_.max_particles);
    const QNode& q = qnodes_[node.parent_q];
    const VNode& parent = vnodes_[q.parent_v];
    const int first = num_particles_;
    for (int p = parent.first_particle; p < parent.first_particle + parent.num_particles; ++p) {
      State s = states_[p];
      const StepResult r = model_.Step(s, Stream(scenario_[p], parent.depth), q.action);
      if (r.terminal || r.observation != node.observation) continue;
      ACTSEE_DEMAND(num_particles_ - first < node.num_particles, kNotDeterministic);
      states_[num_particles_] = s;
      scenario_[num_particles_] = scenario_[p];
      ++num_particles_;
    }
    ACTSEE_DEMAND(num_particles_ - first == node.num_particles, kNotDeterministic);
    node.first_particle = first;
    return true;
  }

  // Creates the action nodes of v and their observation children.
  TrialEnd Expand(int v) {
    if (!StoreParticles(v)) return TrialEnd::kMemoryFull;
    actions_.clear();
    if constexpr (internal::HasDepthActions<Model>::value) {
      model_.Actions(Particles(v), vnodes_[v].depth, &actions_);
    } else {
      model_.Actions(Particles(v), &actions_);
    }
    if (actions_.empty()) return TrialEnd::kNoActions;
    const int num_actions = static_cast<int>(actions_.size());
    if (num_qnodes_ + num_actions > options_.max_action_nodes) return TrialEnd::kMemoryFull;
    Cover(qnodes_, num_qnodes_ + num_actions, options_.max_action_nodes);
    const int n = vnodes_[v].num_particles;
    const int depth = vnodes_[v].depth;
    const int first_particle = vnodes_[v].first_particle;
    const int first_q = num_qnodes_;
    for (int a = 0; a < num_actions; ++a) {
      if (num_vnodes_ + n > options_.max_value_nodes) {
        return TrialEnd::kMemoryFull;  // v stays a leaf: nothing is linked
      }
      Cover(vnodes_, num_vnodes_ + n, options_.max_value_nodes);
      QNode q;
      q.action = actions_[a];
      q.parent_v = v;
      double reward_sum = 0.0;
      int survivors = 0;
      {
        // Locals, so that the stores into states do not make the compiler
        // reload members in the loop.
        const State* from = &states_[first_particle];
        const int* scenario = &scenario_[first_particle];
        State* to = step_states_.data();
        std::uint64_t* obs = step_obs_.data();
        int* keys = scratch_keys_.data();
        const std::uint64_t* keys_of = stream_keys_.data();
        const Action action = q.action;
        for (int p = 0; p < n; ++p) {
          to[p] = from[p];
          const StepResult r =
              model_.Step(to[p], internal::StreamWord(keys_of[scenario[p]], depth), action);
          reward_sum += r.reward;
          obs[p] = r.observation;
          if (!r.terminal) keys[survivors++] = p;
        }
      }
      // The node's particles are in scenario order; grouping keeps it.
      const bool one_group = internal::GroupByObservation(
          scratch_keys_.data(), survivors, [this](int p) { return step_obs_[p]; }, group_tmp_);
      q.first_child = num_vnodes_;
      int g = 0;
      while (g < survivors) {
        int h = one_group ? survivors : g + 1;
        while (h < survivors && step_obs_[scratch_keys_[h]] == step_obs_[scratch_keys_[g]]) ++h;
        VNode& c = vnodes_[num_vnodes_++];
        c = VNode{};
        c.num_particles = h - g;
        c.depth = depth + 1;
        c.parent_q = first_q + a;
        c.observation = step_obs_[scratch_keys_[g]];
        InitBounds(c, step_states_.data(), &scratch_keys_[g], h - g, &scenario_[first_particle]);
        g = h;
      }
      q.num_children = num_vnodes_ - q.first_child;
      q.step_reward = Discount(depth) * inv_k_ * reward_sum - options_.lambda;
      q.lower = q.step_reward;
      q.upper = q.step_reward;
      for (int c = q.first_child; c < q.first_child + q.num_children; ++c) {
        q.lower += vnodes_[c].lower;
        q.upper += vnodes_[c].upper;
      }
      qnodes_[num_qnodes_++] = q;
    }
    vnodes_[v].first_q = first_q;
    vnodes_[v].num_q = num_actions;
    vnodes_[v].expanded = true;
    return TrialEnd::kDone;
  }

  // One trial from the root; with a deadline, it stops before an expansion
  // other than the root's once the deadline has passed (the path so far is
  // backed up).
  TrialEnd Trial(const std::chrono::steady_clock::time_point* deadline) {
    int v = 0;
    TrialEnd end = TrialEnd::kDone;
    while (true) {
      if (vnodes_[v].depth >= options_.max_depth) break;
      if (Gap(v) <= 0.0) break;
      if (!vnodes_[v].expanded) {
        if (deadline && v != 0 && std::chrono::steady_clock::now() >= *deadline) {
          end = TrialEnd::kTimeUp;
          break;
        }
        end = Expand(v);
        if (end == TrialEnd::kNoActions) {
          // Nothing to try here: the default policy's value is all there is.
          vnodes_[v].upper = vnodes_[v].lower;
        }
        if (end != TrialEnd::kDone) break;
      }
      int best_q = -1;
      double best_upper = -std::numeric_limits<double>::infinity();
      for (int q = vnodes_[v].first_q; q < vnodes_[v].first_q + vnodes_[v].num_q; ++q) {
        if (qnodes_[q].upper > best_upper) {
          best_upper = qnodes_[q].upper;
          best_q = q;
        }
      }
      int next = -1;
      double best_weu = -std::numeric_limits<double>::infinity();
      const QNode& q = qnodes_[best_q];
      for (int c = q.first_child; c < q.first_child + q.num_children; ++c) {
        const double weu = Weu(c);
        if (weu > best_weu) {
          best_weu = weu;
          next = c;
        }
      }
      if (next < 0) break;
      v = next;
      if (Weu(v) <= 0.0) break;
    }
    Backup(v);
    return end;
  }

  void Backup(int v) {
    while (true) {
      UpdateValueNode(v);
      const int q = vnodes_[v].parent_q;
      if (q < 0) return;
      UpdateActionNode(q);
      v = qnodes_[q].parent_v;
    }
  }

  void UpdateActionNode(int q) {
    QNode& node = qnodes_[q];
    double lower = node.step_reward;
    double upper = node.step_reward;
    for (int c = node.first_child; c < node.first_child + node.num_children; ++c) {
      lower += vnodes_[c].lower;
      upper += vnodes_[c].upper;
    }
    node.lower = std::max(node.lower, lower);
    node.upper = std::min(node.upper, upper);
  }

  void UpdateValueNode(int v) {
    VNode& node = vnodes_[v];
    if (!node.expanded) return;
    double lower = node.default_value;
    double upper = -std::numeric_limits<double>::infinity();
    for (int q = node.first_q; q < node.first_q + node.num_q; ++q) {
      lower = std::max(lower, qnodes_[q].lower);
      upper = std::max(upper, qnodes_[q].upper);
    }
    upper = std::max(upper, lower);
    node.lower = std::max(node.lower, lower);
    node.upper = std::min(node.upper, upper);
    if (node.upper < node.lower) node.upper = node.lower;
  }

  // The root's action of best lower bound (the default action when no
  // action node beats the default policy).
  Action BestAction() const {
    const VNode& root = vnodes_[0];
    Action best = root.default_action;
    double best_value = root.default_value;
    for (int q = root.first_q; q < root.first_q + root.num_q; ++q) {
      if (qnodes_[q].lower > best_value) {
        best_value = qnodes_[q].lower;
        best = qnodes_[q].action;
      }
    }
    return best;
  }

  const Model& model_;
  DespotOptions options_;
  int stream_length_ = 0;                   // the deepest a rollout goes, plus two
  std::vector<std::uint64_t> stream_keys_;  // per scenario
  std::vector<VNode> vnodes_;
  std::vector<QNode> qnodes_;
  std::vector<State> states_;  // the stored particles of expanded nodes
  std::vector<int> scenario_;
  int num_vnodes_ = 0;
  int num_qnodes_ = 0;
  int num_particles_ = 0;
  double inv_k_ = 0.0;
  // Scratch space of K entries each, for rollouts and expansion.
  std::vector<State> scratch_states_;
  std::vector<int> scratch_scenario_;
  std::vector<int> scratch_index_;
  std::vector<std::uint64_t> scratch_obs_;
  std::vector<int> scratch_keys_;
  std::vector<std::uint64_t> step_obs_;
  std::vector<State> step_states_;
  std::vector<int> group_tmp_;
  std::vector<double> discount_;  // gamma^depth
  std::vector<Action> actions_;
};

}  // namespace actsee::planner
