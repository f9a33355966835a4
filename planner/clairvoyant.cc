// Depth-first branch and bound over move sequences with the true types
// known (clairvoyant.h).
//
// The bound (ObjectSearchModel::FindValueBound). Let R be the objects that
// must move before a target can be grasped: the target's occluders, and,
// for each of them that is itself hidden, its occluders, and so on (an
// object's occlusion depends only on its own place and on the objects in
// front of it, so each object of R has to move at least once). With
// c_1 <= ... <= c_m the cheapest conceivable costs of R's next moves (the
// cheapest MOVE_INSIDE from its cell to a cell where it fits in the empty
// shelf, or 200), no plan that ends by finding beats
//     U = -(c_1 + gamma c_2 + ... + gamma^(m-1) c_m) + gamma^m 10
// unless it is worth less than M = -c / (1 - gamma) anyway, c the cheapest
// conceivable move of any object on the shelf (3 cells at the front row):
// inserting an extra move of cost e before a remainder worth S pays only
// when S < -e / (1 - gamma), which is how moving forever (two places back
// and forth, never declaring) can beat paying -200 once. So everything
// below a node is worth at most max(U, M); M becomes -200 + gamma M where
// no MOVE_INSIDE is possible (every continuation starts outside). Moving
// forever is itself a plan (the value of a cheapest 2-cycle: a valid move
// and its way back are both valid again), so the search finds it when the
// model prefers it.
//
// Dominance: two move sequences often reach one state (moves of different
// objects commute); a later arrival no better for every possible value of
// the rest (between the 2-cycle or DECLARE_NONE below and the bound above)
// is not searched again.
//
// Under other rewards (ObjectSearchOptions::rewards, valid as
// core::Rewards::IsValid says) the costs above are the rewards' (200 is
// -move_outside, a cell -move_inside_per_cell, 10 find_correct) and the
// argument stands on their signs: moves cost >= 0, find_correct >= 0 is the
// best reward a plan can end with, so declaring a graspable target now
// beats anything later. DECLARE_NONE after moves of total cost
// C >= c (1 - gamma^k) / (1 - gamma) is worth -C + gamma^k none_wrong,
// which is at most max(none_wrong, M) for any none_wrong: none_wrong now is
// offered at every node, M is in the bound.
#include "planner/clairvoyant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace actsee::planner {
namespace {

struct Child {
  double bound;  // upper bound on the node's value through this child
  double reward;
  SearchAction action;
  SearchState state;
};

// A state's geometry (the types are the truth's, fixed): cell and presence
// of every object.
using StateKey = std::array<std::uint64_t, 2>;
struct StateKeyHash {
  std::size_t operator()(const StateKey& k) const {
    return static_cast<std::size_t>(internal::SplitMix64(k[0] ^ internal::SplitMix64(k[1])));
  }
};
StateKey KeyOf(const SearchState& s) {
  StateKey key{};
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    const std::uint64_t code = t.present ? (1u | static_cast<std::uint64_t>(t.i & 15) << 1 |
                                            static_cast<std::uint64_t>(t.j & 31) << 5)
                                         : 0u;
    key[o / 6] |= code << (10 * (o % 6));
  }
  return key;
}

// One arrival at a state: the discounted reward collected before it, the
// discount there, and the depth.
struct Arrival {
  double value;
  double discount;
  int depth;
};

struct Search {
  const ObjectSearchModel& model;
  ClairvoyantOptions options;
  ClairvoyantResult best;
  std::vector<SearchAction> path;
  bool complete = true;                                     // no node limit hit
  double upper = -std::numeric_limits<double>::infinity();  // of branches cut by a limit
  int depth_limit = 0;     // of the current iterative-deepening pass
  bool depth_cut = false;  // a branch of this pass was cut by depth_limit
  // Arrivals of this pass per state, for dominance pruning (Visit).
  std::unordered_map<StateKey, std::vector<Arrival>, StateKeyHash> arrivals;
  std::size_t max_states = 1000000;

  double gamma;  // the model's discount

  Search(const ObjectSearchModel& m, const ClairvoyantOptions& o)
      : model(m), options(o), gamma(m.discount()) {
    best.value = -std::numeric_limits<double>::infinity();
  }

  int GraspableTarget(const SearchState& s) const {
    for (int o = 0; o < s.num_objects; ++o) {
      if (s.objects[o].present && s.objects[o].type == model.target_type() && model.IsMovable(s, o))
        return o;
    }
    return -1;
  }

  bool AlongX() const { return options.moves == ClairvoyantMoves::kUnfiltered; }
  // U of the file comment (plans that end by finding only), and the bound
  // on moving forever.
  double FindBound(const SearchState& s) const { return model.FindValueBound(s, AlongX(), false); }
  double StallBound(const SearchState& s) const { return model.MovingForeverBound(s, AlongX()); }

  void Offer(double value, const std::vector<SearchAction>& plan, bool stalls) {
    if (value > best.value) {
      best.value = value;
      best.plan = plan;
      best.stalls = stalls;
    }
  }

  // Every move of the action space from s with its reward and next state.
  void Moves(const SearchState& s, std::vector<Child>* children) const {
    children->clear();
    auto add = [&](const SearchAction& a) {
      Child c;
      c.action = a;
      c.state = s;
      model.Apply(c.state, a, &c.reward);
      children->push_back(c);
    };
    if (options.moves == ClairvoyantMoves::kFiltered) {
      // Copied out: the model's cache entry may be reused further down.
      std::vector<SearchAction> actions;
      for (const MoveEffect& e : model.FeasibleMoves(s)) actions.push_back(e.action);
      for (const SearchAction& a : actions) add(a);
      return;
    }
    const core::Shelf& shelf = model.shelf();
    for (int o = 0; o < s.num_objects; ++o) {
      const TrackedObject& m = s.objects[o];
      if (!m.present || !model.IsMovable(s, o)) continue;
      for (int i = 0; i < shelf.cells_x; ++i) {
        for (int j = 0; j < shelf.cells_y; ++j) {
          if ((i == m.i && j == m.j) || model.Collides(s, o, i, j)) continue;
          add(MoveInside(o, i, j));
        }
      }
      add(MoveOutside(o));
    }
  }

  void Visit(const SearchState& s, int depth, double value, double discount) {
    ++best.nodes;
    if (best.nodes > options.max_nodes) {
      complete = false;
      return;
    }
    const int target = GraspableTarget(s);
    if (target >= 0) {  // find_correct now beats anything later (at most gamma find_correct)
      path.push_back(DeclareFind(target));
      Offer(value + discount * model.rewards().find_correct, path, false);
      path.pop_back();
      return;
    }
    path.push_back(DeclareNone());
    Offer(value + discount * model.rewards().none_wrong, path, false);
    path.pop_back();
    const double find = FindBound(s);
    const double stall_bound = StallBound(s);
    if (value + discount * std::max(find, stall_bound) <= best.value) return;
    if (depth >= depth_limit) {
      depth_cut = true;
      upper = std::max(upper, value + discount * std::max(find, stall_bound));
      return;
    }
    std::vector<Child> children;
    Moves(s, &children);
    // The cheapest move after which the moved object can come straight
    // back: a 2-cycle, the cheapest way of moving forever from here.
    const Child* cycle = nullptr;
    for (const Child& c : children) {
      const SearchAction& a = c.action;
      if (a.kind != ActionKind::kMoveInside || !model.IsMovable(c.state, a.object)) continue;
      if (!cycle || c.reward > cycle->reward) cycle = &c;
    }
    if (cycle) {
      const TrackedObject& from = s.objects[cycle->action.object];
      path.push_back(cycle->action);
      path.push_back(MoveInside(cycle->action.object, from.i, from.j));
      Offer(value + discount * cycle->reward / (1.0 - gamma), path, true);
      path.resize(path.size() - 2);
    }
    bool any_inside = false;
    for (const Child& c : children)
      any_inside = any_inside || c.action.kind == ActionKind::kMoveInside;
    // Bounds on the optimal value F of the rest from s.
    const double f_high = std::max(
        find, any_inside ? stall_bound : model.rewards().move_outside + gamma * stall_bound);
    const double f_low =
        std::max(model.rewards().none_wrong, cycle ? cycle->reward / (1.0 - gamma) : -1e300);
    if (value + discount * f_high <= best.value) return;
    // Dominance: an earlier arrival at s in this pass, no deeper, whose
    // value + discount * F is at least ours for every F in [f_low, f_high]
    // (linear in F: both ends suffice), has searched everything we would.
    std::vector<Arrival>& seen = arrivals[KeyOf(s)];
    for (const Arrival& a : seen) {
      if (a.depth <= depth && a.value + a.discount * f_low >= value + discount * f_low - 1e-12 &&
          a.value + a.discount * f_high >= value + discount * f_high - 1e-12) {
        return;
      }
    }
    if (seen.size() < 8 && arrivals.size() < max_states) seen.push_back({value, discount, depth});
    for (Child& c : children) {
      const double below = GraspableTarget(c.state) >= 0
                               ? model.rewards().find_correct
                               : std::max(FindBound(c.state), StallBound(c.state));
      c.bound = value + discount * (c.reward + gamma * below);
    }
    std::stable_sort(children.begin(), children.end(),
                     [](const Child& a, const Child& b) { return a.bound > b.bound; });
    for (const Child& c : children) {
      if (c.bound <= best.value) break;
      path.push_back(c.action);
      Visit(c.state, depth + 1, value + discount * c.reward, discount * gamma);
      path.pop_back();
      if (!complete) {  // this child and the rest (sorted: no higher bound) are unsearched
        upper = std::max(upper, c.bound);
        return;
      }
    }
  }
};

}  // namespace

ClairvoyantResult ClairvoyantValue(const ObjectSearchModel& model, const SearchState& truth,
                                   const ClairvoyantOptions& options) {
  if (!model.HasTarget(truth)) {
    ClairvoyantResult r;
    r.value = r.upper = model.rewards().none_correct;
    r.plan = {DeclareNone()};
    r.nodes = 1;
    return r;
  }
  // Iterative deepening: a depth-first pass would dive down the cheapest
  // irrelevant moves before finding any plan to cut with; passes of growing
  // depth find the short plans first. Done when a pass is cut by bounds
  // alone (exact) or a limit is reached (not exact).
  Search search(model, options);
  for (int limit = 1; limit <= options.max_moves; ++limit) {
    search.depth_limit = limit;
    search.depth_cut = false;
    search.upper = -std::numeric_limits<double>::infinity();
    search.arrivals.clear();
    search.Visit(truth, 0, 0.0, 1.0);
    if (!search.complete || !search.depth_cut) break;
  }
  search.best.exact = search.complete && !search.depth_cut;
  search.best.upper =
      search.best.exact ? search.best.value : std::max(search.best.value, search.upper);
  return search.best;
}

}  // namespace actsee::planner
