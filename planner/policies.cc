// Greedy, Out-only and the DESPOT policy.
#include "planner/policies.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace actsee::planner {

SearchAction GreedyPolicy::Act(const TypeBelief& belief, const SearchState& geometry, int) {
  const auto p = belief.TargetProbabilities();
  return model_.GreedyAction(geometry, p.data(), belief.NoTargetProbability());
}

namespace {
double OverlapArea(const core::BackPlaneRect& front, const core::BackPlaneRect& back) {
  if (!(front.x_cm > back.x_cm)) return 0.0;
  const double w =
      std::min(front.y_max_cm, back.y_max_cm) - std::max(front.y_min_cm, back.y_min_cm);
  const double h = std::min(front.height_cm, back.height_cm);
  return w > core::kGeometryTolerance && h > 0.0 ? w * h : 0.0;
}
}  // namespace

SearchAction OutOnlyPolicy::Act(const TypeBelief& belief, const SearchState& s, int) {
  const auto p = belief.TargetProbabilities();
  const double p_none = belief.NoTargetProbability();
  const double threshold = model_.options().declare_probability;
  if (p_none >= threshold) return DeclareNone();
  int best = -1;
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && p[o] > 0.0 && (best < 0 || p[o] > p[best])) best = o;
  }
  if (best < 0) return DeclareNone();
  // The graspable object hiding most of `victim`, or -1.
  auto worst_occluder = [&](int victim, double* area) {
    int chosen = -1;
    *area = 0.0;
    const core::BackPlaneRect back = model_.RectOf(s, victim);
    for (int o = 0; o < s.num_objects; ++o) {
      if (o == victim || !model_.IsMovable(s, o)) continue;
      const double a = OverlapArea(model_.RectOf(s, o), back);
      if (a > *area) {
        *area = a;
        chosen = o;
      }
    }
    return chosen;
  };
  bool any_hidden = false;
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && p[o] > 0.0 && !model_.IsMovable(s, o)) any_hidden = true;
  }
  const bool none_likeliest = p_none >= p[best];
  if (model_.IsMovable(s, best) && p[best] >= threshold) return DeclareFind(best);
  if (!any_hidden) return none_likeliest ? DeclareNone() : DeclareFind(best);
  double area = 0.0;
  int chosen = worst_occluder(best, &area);
  if (chosen < 0) {
    double best_score = 0.0;
    for (int v = 0; v < s.num_objects; ++v) {
      if (!s.objects[v].present || p[v] <= 0.0) continue;
      const int o = worst_occluder(v, &area);
      if (o >= 0 && p[v] * area > best_score) {
        best_score = p[v] * area;
        chosen = o;
      }
    }
  }
  if (chosen >= 0) return MoveOutside(chosen);
  if (model_.IsMovable(s, best) && !none_likeliest) return DeclareFind(best);
  return DeclareNone();
}

int ObjectSearchNodePool(const DespotOptions& o) {
  constexpr long kPerTrial = 8000, kPerMs = 3000, kLeast = 100000, kMost = 20000000;
  const long wanted =
      o.max_trials
          ? kPerTrial * *o.max_trials
          : kPerMs * std::chrono::duration_cast<std::chrono::milliseconds>(o.time_per_step).count();
  return static_cast<int>(std::clamp(wanted, kLeast, kMost));
}

namespace {
DespotOptions WithModelDiscount(DespotOptions options, const ObjectSearchModel& model) {
  options.discount = model.discount();
  return options;
}
}  // namespace

DespotPolicy::DespotPolicy(const ObjectSearchModel& model, const DespotOptions& options,
                           std::uint64_t seed)
    : model_(model), despot_(model, WithModelDiscount(options, model)), seed_(seed) {}

namespace {
bool IsDeclaration(const SearchAction& a) {
  return a.kind == ActionKind::kDeclareFind || a.kind == ActionKind::kDeclareNone;
}
}  // namespace

SearchAction DespotPolicy::Act(const TypeBelief& belief, const SearchState& geometry, int step) {
  const std::uint64_t step_seed = internal::SplitMix64(seed_ ^ internal::SplitMix64(step + 1));
  std::mt19937_64 rng(step_seed);
  std::vector<SearchState> particles =
      belief.Sample(geometry, despot_.options().num_scenarios, rng);
  last_ = despot_.Search(particles, internal::SplitMix64(step_seed));
  // The root's declarations end the episode, so their value under the
  // belief is known exactly; the K scenarios only estimate it, and with a
  // wrong find at -10000 the estimate hinges on whether a 1-in-50 type
  // shows up among 100 scenarios at all (a sample without it calls a find
  // at P = 0.98, worth -190, worth +10). So the root's action is chosen
  // with each declaration valued exactly (less lambda, as DESPOT's values
  // are) and every move by DESPOT's lower bound (docs/planner.md).
  auto roots = despot_.RootActions();
  if (roots.empty() && IsDeclaration(last_.action) && !particles.empty()) {
    // DESPOT stops before its first trial when the root's bounds meet, as
    // they do when all K scenarios agree on the declaration. If the exact
    // belief does not, the likeliest disagreeing state stands in for one
    // scenario and DESPOT plans again, so that its moves get values.
    const SearchAction& a = last_.action;
    const double sure = a.kind == ActionKind::kDeclareFind ? model_.rewards().find_correct
                                                           : model_.rewards().none_correct;
    if (belief.DeclarationValue(geometry, a) < sure - 1e-12) {
      SearchState other = particles.back();
      const int target = model_.target_type();
      if (a.kind == ActionKind::kDeclareFind) {
        int best_type = -1;
        for (int t = 0; t < model_.catalog().size(); ++t) {
          if (t != target && (best_type < 0 || belief.Probability(a.object, t) >
                                                   belief.Probability(a.object, best_type))) {
            best_type = t;
          }
        }
        if (best_type >= 0 && belief.Probability(a.object, best_type) > 0.0) {
          other.objects[a.object].type = static_cast<std::int8_t>(best_type);
          other.objects[a.object].confused = belief.LikelierConfused(a.object, best_type);
        }
      } else {
        int best_object = -1;
        for (int o = 0; o < other.num_objects; ++o) {
          if (other.objects[o].present &&
              (best_object < 0 ||
               belief.TargetProbability(o) > belief.TargetProbability(best_object))) {
            best_object = o;
          }
        }
        if (best_object >= 0 && belief.TargetProbability(best_object) > 0.0) {
          other.objects[best_object].type = static_cast<std::int8_t>(target);
          other.objects[best_object].confused = belief.LikelierConfused(best_object, target);
        }
      }
      particles.back() = other;
      last_ = despot_.Search(particles, internal::SplitMix64(step_seed + 1));
      roots = despot_.RootActions();
    }
  }
  if (!roots.empty()) {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& q : roots) {
      const double value = IsDeclaration(q.action) ? belief.DeclarationValue(geometry, q.action) -
                                                         despot_.options().lambda
                                                   : q.lower;
      if (value > best) {
        best = value;
        last_.action = q.action;
      }
    }
  }
  last_status_ = last_.status;
  return last_.action;
}

}  // namespace actsee::planner
