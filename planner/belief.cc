// Exact factored type posteriors.
#include "planner/belief.h"

namespace actsee::planner {

TypeBelief::TypeBelief(const ObjectSearchModel& model, const SearchState& geometry) : model_(&model) {
  const int n_types = model.catalog().size();
  for (int o = 0; o < geometry.num_objects; ++o) {
    std::vector<double> p(n_types, 0.0);
    const std::vector<int>& members = model.ClassTypes(model.ShapeClass(geometry.objects[o].type));
    for (int t : members) p[t] = 1.0 / static_cast<double>(members.size());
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

bool TypeBelief::Update(const SearchState& geometry, const std::vector<int>& observed) {
  double ratios[core::kMaxObjects] = {};
  model_->OcclusionRatios(geometry, ratios);
  bool all_possible = true;
  for (int o = 0; o < num_objects(); ++o) {
    present_[o] = geometry.objects[o].present;
    if (!present_[o] || o >= static_cast<int>(observed.size()) || observed[o] < 0) continue;
    std::vector<double> posterior = probabilities_[o];
    double total = 0.0;
    for (int t = 0; t < static_cast<int>(posterior.size()); ++t) {
      if (posterior[t] <= 0.0) continue;
      posterior[t] *= model_->TypeLikelihood(geometry, ratios, o, t, observed[o]);
      total += posterior[t];
    }
    if (!(total > 0.0)) {
      all_possible = false;
      continue;
    }
    for (double& p : posterior) p /= total;
    probabilities_[o] = std::move(posterior);
  }
  return all_possible;
}

std::vector<SearchState> TypeBelief::Sample(const SearchState& geometry, int k, std::mt19937_64& rng) const {
  std::vector<SearchState> states(k, geometry);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int s = 0; s < k; ++s) {
    for (int o = 0; o < num_objects(); ++o) {
      const std::vector<double>& p = probabilities_[o];
      const double u = unit(rng);
      double cumulative = 0.0;
      int chosen = -1;
      for (int t = 0; t < static_cast<int>(p.size()); ++t) {
        if (p[t] <= 0.0) continue;
        chosen = t;
        cumulative += p[t];
        if (u < cumulative) break;
      }
      if (chosen >= 0) states[s].objects[o].type = static_cast<std::int8_t>(chosen);
    }
  }
  return states;
}

SearchState TypeBelief::MostLikely(const SearchState& geometry) const {
  SearchState s = geometry;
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
