// Exact factored type posteriors.
#include "planner/belief.h"

#include <algorithm>
#include <limits>

namespace actsee::planner {

TypeBelief::TypeBelief(const ObjectSearchModel& model, const SearchState& geometry)
    : model_(&model) {
  const int n_types = model.catalog().size();
  for (int o = 0; o < geometry.num_objects; ++o) {
    std::vector<double> p(n_types, 0.0);
    const std::vector<int>& members = model.ClassTypes(model.ShapeClass(geometry.objects[o].type));
    const std::optional<double>& q = model.options().target_prior;
    const bool holds_target =
        std::find(members.begin(), members.end(), model.target_type()) != members.end();
    for (int t : members) {
      if (q && holds_target && members.size() > 1) {
        p[t] = t == model.target_type() ? *q : (1.0 - *q) / static_cast<double>(members.size() - 1);
      } else {
        p[t] = 1.0 / static_cast<double>(members.size());
      }
    }
    probabilities_.push_back(std::move(p));
    present_.push_back(geometry.objects[o].present);
  }
}

double TypeBelief::TargetProbability(int object) const {
  if (!present_.at(object)) return 0.0;
  return probabilities_[object][model_->target_type()];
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
    return none * core::kRewardNoneCorrect + (1.0 - none) * core::kRewardNoneWrong;
  }
  if (action.kind != ActionKind::kDeclareFind) return std::numeric_limits<double>::quiet_NaN();
  if (!model_->IsMovable(geometry, action.object)) return core::kRewardInvalid;
  const double p = TargetProbability(action.object);
  return p * core::kRewardFindCorrect + (1.0 - p) * core::kRewardFindWrong;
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
  std::vector<double> posterior = probabilities_[o];
  double total = 0.0;
  for (int t = 0; t < static_cast<int>(posterior.size()); ++t) {
    if (posterior[t] <= 0.0) continue;
    posterior[t] *= model_->LookLikelihood(geometry, o, t, reading, slot);
    total += posterior[t];
  }
  if (!(total > 0.0)) return LookOutcome::kImpossible;
  for (double& p : posterior) p /= total;
  probabilities_[o] = std::move(posterior);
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
  // u, dealt to the states in a random order. Each type then appears in
  // floor or ceil of k P(type) states (an unlikely type is neither lost nor
  // repeated by chance), the objects stay independent of each other, and
  // every state is still a draw from the posterior.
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
    const std::vector<double>& p = probabilities_[o];
    for (int s = 0; s < k; ++s) {
      double cumulative = 0.0;
      int chosen = -1;
      for (int t = 0; t < static_cast<int>(p.size()); ++t) {
        if (p[t] <= 0.0) continue;
        chosen = t;
        cumulative += p[t];
        if (strata[s] < cumulative) break;
      }
      if (chosen >= 0) states[s].objects[o].type = static_cast<std::int8_t>(chosen);
    }
  }
  return states;
}

SearchState TypeBelief::MostLikely(const SearchState& geometry) const {
  SearchState s = geometry;
  s.views = views_;
  s.views.fresh = 0;
  for (int o = 0; o < num_objects(); ++o) {
    const std::vector<double>& p = probabilities_[o];
    int best = s.objects[o].type;
    for (int t = 0; t < static_cast<int>(p.size()); ++t) {
      if (p[t] > p[best]) best = t;
    }
    s.objects[o].type = static_cast<std::int8_t>(best);
  }
  return s;
}

}  // namespace actsee::planner
