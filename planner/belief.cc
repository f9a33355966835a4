// Exact factored type posteriors.
#include "planner/belief.h"

#include <algorithm>
#include <limits>

namespace actsee::planner {

TypeBelief::TypeBelief(const ObjectSearchModel& model, const SearchState& geometry)
    : model_(&model) {
  const int n_types = model.catalog().size();
  for (int o = 0; o < geometry.num_objects; ++o) {
    std::vector<double> p(2 * static_cast<std::size_t>(n_types), 0.0);
    const std::vector<int>& members = model.ClassTypes(model.ShapeClass(geometry.objects[o].type));
    const std::optional<double>& q = model.options().target_prior;
    const bool holds_target =
        std::find(members.begin(), members.end(), model.target_type()) != members.end();
    for (int t : members) {
      double prior = 0.0;
      if (q && holds_target && members.size() > 1) {
        prior =
            t == model.target_type() ? *q : (1.0 - *q) / static_cast<double>(members.size() - 1);
      } else {
        prior = 1.0 / static_cast<double>(members.size());
      }
      // eps 0 (no confusion) leaves exactly prior on z = 0 and 0 on z = 1.
      const double eps = model.ConfusableWeight(geometry, o, t);
      p[2 * t] = prior * (1.0 - eps);
      p[2 * t + 1] = prior * eps;
    }
    joint_.push_back(std::move(p));
    present_.push_back(geometry.objects[o].present);
  }
}

double TypeBelief::TargetProbability(int object) const {
  if (!present_.at(object)) return 0.0;
  return Probability(object, model_->target_type());
}

double TypeBelief::ConfusedProbability(int object) const {
  const std::vector<double>& p = joint_.at(object);
  double confused = 0.0;
  for (std::size_t e = 1; e < p.size(); e += 2) confused += p[e];
  return confused;
}

double TypeBelief::NoTargetProbability() const {
  double p = 1.0;
  for (int o = 0; o < num_objects(); ++o) p *= 1.0 - TargetProbability(o);
  return p;
}

std::array<double, core::kMaxObjects> TypeBelief::TargetProbabilities() const {
  std::array<double, core::kMaxObjects> p{};
  for (int o = 0; o < num_objects(); ++o) p[o] = TargetProbability(o);
  return p;
}

double TypeBelief::DeclarationValue(const SearchState& geometry, const SearchAction& action) const {
  if (action.kind == ActionKind::kDeclareNone) {
    const double none = NoTargetProbability();
    return none * model_->rewards().none_correct + (1.0 - none) * model_->rewards().none_wrong;
  }
  if (action.kind != ActionKind::kDeclareFind) return std::numeric_limits<double>::quiet_NaN();
  if (!model_->IsMovable(geometry, action.object)) return model_->rewards().invalid;
  const double p = TargetProbability(action.object);
  return p * model_->rewards().find_correct + (1.0 - p) * model_->rewards().find_wrong;
}

const char* LookOutcomeName(LookOutcome outcome) {
  switch (outcome) {
    case LookOutcome::kFused:
      return "fused";
    case LookOutcome::kFusedAgain:
      return "fused_again";
    case LookOutcome::kSeenView:
      return "seen_view";
    case LookOutcome::kViewFull:
      return "view_full";
    case LookOutcome::kMemoryFull:
      return "memory_full";
    case LookOutcome::kNotInDoubt:
      return "not_in_doubt";
    case LookOutcome::kNoReading:
      return "no_reading";
    case LookOutcome::kImpossible:
      return "impossible";
    case LookOutcome::kOffShelf:
      return "off_shelf";
  }
  return "?";
}

LookOutcome TypeBelief::Fuse(const SearchState& geometry, int o, int reading) {
  if (!present_[o]) return LookOutcome::kOffShelf;
  if (reading == kNoReading) return LookOutcome::kNoReading;
  const ViewSlot* slot = nullptr;
  const LookVerdict verdict = model_->ClassifyLook(geometry, views_, o, &slot);
  if (verdict == LookVerdict::kNotInDoubt) return LookOutcome::kNotInDoubt;
  if (verdict == LookVerdict::kSeen) return LookOutcome::kSeenView;
  if (verdict == LookVerdict::kFull) return LookOutcome::kMemoryFull;
  if (verdict == LookVerdict::kRepeat && !slot->Fits(reading)) return LookOutcome::kViewFull;
  // Each (type, z) in the order (t, 0), (t, 1): where z = 1 has probability
  // 0 the sum adds the terms of the type posterior alone, in its order.
  std::vector<double> posterior = joint_[o];
  double total = 0.0;
  for (std::size_t e = 0; e < posterior.size(); ++e) {
    if (posterior[e] <= 0.0) continue;
    posterior[e] *=
        model_->LookLikelihood(geometry, o, static_cast<int>(e / 2), reading, slot, (e & 1u) != 0);
    total += posterior[e];
  }
  if (!(total > 0.0)) return LookOutcome::kImpossible;
  for (double& p : posterior) p /= total;
  joint_[o] = std::move(posterior);
  model_->RecordLook(geometry, o, reading, &views_);
  views_.fresh |= static_cast<std::uint8_t>(1u << o);
  return verdict == LookVerdict::kRepeat ? LookOutcome::kFusedAgain : LookOutcome::kFused;
}

bool TypeBelief::Update(const SearchState& geometry, const std::vector<int>& readings,
                        std::vector<LookOutcome>* outcomes) {
  if (outcomes) outcomes->assign(num_objects(), LookOutcome::kNoReading);
  views_.fresh = 0;
  bool all_possible = true;
  for (int o = 0; o < num_objects(); ++o) {
    present_[o] = geometry.objects[o].present;
    const int reading = o < static_cast<int>(readings.size()) ? readings[o] : kNoReading;
    const LookOutcome outcome = Fuse(geometry, o, reading);
    if (outcome == LookOutcome::kImpossible) all_possible = false;
    if (outcomes) (*outcomes)[o] = outcome;
  }
  return all_possible;
}

std::vector<SearchState> TypeBelief::Sample(const SearchState& geometry, int k,
                                            std::mt19937_64& rng) const {
  // Stratified per object: the uniforms (s + u) / k, s = 0..k-1, one random
  // u, dealt to the states in a random order, each read against the joint's
  // cumulative over (t, 0), (t, 1), ... Each (type, z) then appears in
  // floor or ceil of k P(type, z) states (an unlikely one is neither lost
  // nor repeated by chance), the objects stay independent of each other,
  // and every state is still a draw from the posterior. The entries of
  // probability 0 are skipped, so where z = 1 has none the draws are those
  // of the type posterior alone.
  SearchState start = geometry;
  start.views = views_;
  start.views.fresh = 0;
  std::vector<SearchState> states(k, start);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> strata(k);
  for (int o = 0; o < num_objects(); ++o) {
    const double offset = unit(rng);
    for (int s = 0; s < k; ++s) strata[s] = (s + offset) / k;
    std::shuffle(strata.begin(), strata.end(), rng);
    const std::vector<double>& p = joint_[o];
    for (int s = 0; s < k; ++s) {
      double cumulative = 0.0;
      int chosen = -1;
      for (int e = 0; e < static_cast<int>(p.size()); ++e) {
        if (p[e] <= 0.0) continue;
        chosen = e;
        cumulative += p[e];
        if (strata[s] < cumulative) break;
      }
      if (chosen >= 0) {
        states[s].objects[o].type = static_cast<std::int8_t>(chosen / 2);
        states[s].objects[o].confused = static_cast<std::uint8_t>(chosen & 1);
      }
    }
  }
  return states;
}

SearchState TypeBelief::MostLikely(const SearchState& geometry) const {
  SearchState s = geometry;
  s.views = views_;
  s.views.fresh = 0;
  for (int o = 0; o < num_objects(); ++o) {
    int best = s.objects[o].type;
    for (int t = 0; t < model_->catalog().size(); ++t) {
      if (Probability(o, t) > Probability(o, best)) best = t;
    }
    s.objects[o].type = static_cast<std::int8_t>(best);
    s.objects[o].confused = LikelierConfused(o, best);
  }
  return s;
}

}  // namespace actsee::planner
