// The object-search model's bounds (object_search.h): the particle lower
// bound (the better of out-only and greedy knowing the target, on the
// particle's types), the admissible required-moves upper bound and the
// paper's upper bound.
//
// Under other rewards (ObjectSearchOptions::rewards, valid as
// core::Rewards::IsValid says): the lower bounds are the values of policies
// played on the particle with the model's rewards, so they stay lower
// bounds under any rewards. Each upper bound says at its function which
// relation keeps it one.
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/back_plane.h"
#include "planner/object_search.h"

namespace actsee::planner {

using internal::Occludes;
using internal::RatioOf;
using internal::RectArray;

double ObjectSearchModel::OutOnlyValue(const SearchState& start) const {
  // Where a rollout stops: the value, on this particle, of moving outside
  // one graspable object at a time that hides a target (or hides what hides
  // it) and declaring the target once it is graspable; DECLARE_NONE at once
  // when the particle holds no target. Computed on the particle's types, as
  // the paper computes its bounds ("based on a state instance"). Each term
  // is the reward Apply gives the move or declaration (a policy's value:
  // a lower bound under any rewards).
  SearchState s = start;
  if (!HasTarget(s)) return options_.rewards.none_correct;
  double value = 0.0, discount = 1.0;
  for (int step = 0; step <= s.num_objects; ++step) {
    RectArray rects;
    FillRects(s, &rects);
    int target = -1;
    for (int o = 0; o < s.num_objects; ++o) {
      if (s.objects[o].present && s.objects[o].type == target_type_) {
        if (core::IsMovable(RatioOf(rects, s.num_objects, o)))
          return value + discount * options_.rewards.find_correct;
        if (target < 0) target = o;
      }
    }
    // The graspable object in front of the target, else one in front of
    // something in front of it, and so on.
    std::uint32_t hiding = 1u << target, seen = hiding;
    int chosen = -1;
    while (chosen < 0 && hiding != 0) {
      std::uint32_t next = 0;
      for (int o = 0; o < s.num_objects && chosen < 0; ++o) {
        if (!s.objects[o].present || (seen & (1u << o))) continue;
        for (int v = 0; v < s.num_objects; ++v) {
          if ((hiding & (1u << v)) && Occludes(rects[o], rects[v])) {
            if (core::IsMovable(RatioOf(rects, s.num_objects, o))) {
              chosen = o;
            } else {
              next |= 1u << o;
            }
            break;
          }
        }
      }
      seen |= next;
      hiding = next;
    }
    if (chosen < 0) break;
    s.objects[chosen].present = false;
    value += discount * options_.rewards.move_outside;
    discount *= options_.discount;
  }
  return value + discount * options_.rewards.none_wrong;
}

internal::BoundEntry& ObjectSearchModel::BoundEntryOf(const SearchState& s) const {
  std::uint32_t mask = 0;
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && s.objects[o].type == target_type_) mask |= 1u << o;
  }
  return memo_.Bounds(KeyOf(s), mask);
}

double ObjectSearchModel::ParticleLowerBound(const SearchState& s) const {
  if (!HasTarget(s)) return options_.rewards.none_correct;
  internal::BoundEntry& entry = BoundEntryOf(s);
  if (!entry.has_lower) {
    entry.lower = UncachedParticleLowerBound(s);
    entry.has_lower = true;
  }
  return entry.lower;
}

double ObjectSearchModel::UncachedParticleLowerBound(const SearchState& s) const {
  // The better of two policies run on the particle's types: out-only, and
  // greedy knowing the target for up to paper_bound_steps moves with
  // out-only after.
  if (!HasTarget(s)) return options_.rewards.none_correct;
  std::uint32_t mask = 0;
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && s.objects[o].type == target_type_) mask |= 1u << o;
  }
  double best = OutOnlyValue(s);
  SearchState t = s;
  double p[core::kMaxObjects] = {};
  for (int o = 0; o < t.num_objects; ++o) p[o] = (mask >> o) & 1u ? 1.0 : 0.0;
  double value = 0.0, discount = 1.0;
  for (int step = 0; step < options_.paper_bound_steps; ++step) {
    const SearchAction a = GreedyAction(t, p, 0.0);
    double reward = 0.0;
    const bool terminal = Apply(t, a, &reward);
    value += discount * reward;
    discount *= options_.discount;
    if (terminal) {
      best = std::max(best, value);
      break;
    }
    best = std::max(best, value + discount * OutOnlyValue(t));
  }
  return best;
}

// An upper bound under any valid rewards: with no target, every plan
// pays costs <= 0 and ends (if it ends) with none_correct, find_wrong or
// invalid, none_correct the largest and >= 0, so none_correct bounds it.
// With a graspable target find_correct, >= 0 and >= every other ending
// reward, bounds every plan (costs <= 0, gamma^k r <= r for r >= 0). Else
// the sum below takes each required object's cheapest move at its reward
// (Rewards::MoveInside per cell, move_outside), which only the costs'
// signs make a bound; MovingForeverBound covers the plans that move
// forever, and DECLARE_NONE after moves is worth at most the larger of
// none_wrong now and that bound (clairvoyant.cc).
double ObjectSearchModel::FindValueBound(const SearchState& s, bool along_x,
                                         bool moving_forever) const {
  if (!HasTarget(s)) return options_.rewards.none_correct;
  double bound = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < s.num_objects; ++t) {
    if (!s.objects[t].present || s.objects[t].type != target_type_) continue;
    if (IsMovable(s, t)) return options_.rewards.find_correct;
    std::uint32_t must = 0, frontier = OccluderMask(s, t);
    while (frontier != 0) {
      int q = 0;
      while (!(frontier & (1u << q))) ++q;
      frontier &= ~(1u << q);
      must |= 1u << q;
      if (!IsMovable(s, q)) frontier |= OccluderMask(s, q) & ~must;
    }
    double costs[core::kMaxObjects];
    int m = 0;
    for (int q = 0; q < s.num_objects; ++q) {
      if (must & (1u << q)) costs[m++] = CheapestMoveCost(s.objects[q], along_x);
    }
    for (int k = 1; k < m;
         ++k) {  // insertion sort (m <= 8; std::sort trips GCC 12's -Warray-bounds)
      for (int q = k; q > 0 && costs[q - 1] > costs[q]; --q) std::swap(costs[q - 1], costs[q]);
    }
    double value = 0.0, discount = 1.0;
    for (int k = 0; k < m; ++k) {
      value -= discount * costs[k];
      discount *= options_.discount;
    }
    bound = std::max(bound, value + discount * options_.rewards.find_correct);
  }
  return moving_forever ? std::max(bound, MovingForeverBound(s, along_x)) : bound;
}

// Every move of a present object costs at least its shape's cheapest
// conceivable move (move_outside or a MOVE_INSIDE of Rewards::MoveInside
// per cell, both <= 0), so a plan that never declares is worth at most
// -cheapest / (1 - gamma), under any valid rewards.
double ObjectSearchModel::MovingForeverBound(const SearchState& s, bool along_x) const {
  double cheapest = -options_.rewards.move_outside;
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    if (t.present)
      cheapest = std::min(cheapest, cheapest_of_shape_[along_x ? 1 : 0][ShapeIndex(t.type, t.k)]);
  }
  return -cheapest / (1.0 - options_.discount);
}

double ObjectSearchModel::ParticleUpperBound(const SearchState& s) const {
  if (!HasTarget(s)) return UncachedParticleUpperBound(s);  // 10 (either bound), no lookup
  internal::BoundEntry& entry = BoundEntryOf(s);
  if (!entry.has_upper) {
    entry.upper = UncachedParticleUpperBound(s);
    entry.has_upper = true;
  }
  return entry.upper;
}

double ObjectSearchModel::UncachedParticleUpperBound(const SearchState& s) const {
  if (options_.upper_bound == UpperBoundKind::kPaper) return PaperUpperBound(s);
  return FindValueBound(s);
}

// The paper's bound: the greedy policy knowing the types with every
// MOVE_INSIDE worth more than same_place (not to its own place, not
// invalid: invalid <= same_place) relaxed to one cell's reward
// (same_place <= move_inside_per_cell, so no move is made worse), ended by
// find_correct, the best single reward. A heuristic bound, as in the paper.
double ObjectSearchModel::PaperUpperBound(const SearchState& start) const {
  SearchState s = start;
  double p[core::kMaxObjects] = {};
  for (int o = 0; o < s.num_objects; ++o) p[o] = s.objects[o].type == target_type_ ? 1.0 : 0.0;
  const double p_none = HasTarget(s) ? 0.0 : 1.0;
  double value = 0.0, discount = 1.0;
  for (int step = 0; step < options_.paper_bound_steps; ++step) {
    const SearchAction a = GreedyAction(s, p, p_none);
    double reward = 0.0;
    const bool terminal = Apply(s, a, &reward);
    if (a.kind == ActionKind::kMoveInside && reward > options_.rewards.same_place)
      reward = options_.rewards.move_inside_per_cell;
    value += discount * reward;
    if (terminal) return value;
    discount *= options_.discount;
  }
  return value + discount * options_.rewards.find_correct;
}

}  // namespace actsee::planner
