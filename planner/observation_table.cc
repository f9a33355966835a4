// Dense observation table with checked access.
#include "planner/observation_table.h"

#include <cmath>
#include <stdexcept>

namespace actsee::planner {

ObservationTable::ObservationTable(std::vector<std::string> type_names, int theta_levels,
                                   int occlusion_levels)
    : type_names_(std::move(type_names)),
      theta_levels_(theta_levels),
      occlusion_levels_(occlusion_levels) {
  if (type_names_.empty() || theta_levels_ <= 0 || occlusion_levels_ <= 0) {
    throw std::invalid_argument("observation table: dimensions must be positive");
  }
  const std::size_t rows =
      type_names_.size() * static_cast<std::size_t>(theta_levels_) * occlusion_levels_;
  probabilities_.assign(rows * type_names_.size(), 1.0f / static_cast<float>(type_names_.size()));
  counts_.assign(rows, 0);
}

std::size_t ObservationTable::RowIndex(int t_true, int theta, int occl) const {
  if (t_true < 0 || t_true >= num_types() || theta < 0 || theta >= theta_levels_ || occl < 0 ||
      occl >= occlusion_levels_) {
    throw std::out_of_range("observation table: index (" + std::to_string(t_true) + ", " +
                            std::to_string(theta) + ", " + std::to_string(occl) +
                            ") out of range");
  }
  return (static_cast<std::size_t>(t_true) * theta_levels_ + theta) * occlusion_levels_ + occl;
}

double ObservationTable::Probability(int t_true, int theta, int occl, int t_observed) const {
  if (t_observed < 0 || t_observed >= num_types()) {
    throw std::out_of_range("observation table: observed type out of range");
  }
  return Row(t_true, theta, occl)[t_observed];
}

const float* ObservationTable::Row(int t_true, int theta, int occl) const {
  return probabilities_.data() + RowIndex(t_true, theta, occl) * type_names_.size();
}

void ObservationTable::SetRow(int t_true, int theta, int occl,
                              const std::vector<float>& probabilities) {
  const std::size_t row = RowIndex(t_true, theta, occl);
  if (probabilities.size() != type_names_.size()) {
    throw std::invalid_argument("observation table: a row needs one probability per type");
  }
  double sum = 0.0;
  for (float p : probabilities) {
    if (!std::isfinite(p) || p < 0.0f) {
      throw std::invalid_argument("observation table: probabilities must be finite and >= 0");
    }
    sum += p;
  }
  if (std::abs(sum - 1.0) > 1e-4) {
    throw std::invalid_argument("observation table: a row must sum to 1, got " +
                                std::to_string(sum));
  }
  std::copy(probabilities.begin(), probabilities.end(),
            probabilities_.begin() + static_cast<std::ptrdiff_t>(row * type_names_.size()));
}

std::uint32_t ObservationTable::Count(int t_true, int theta, int occl) const {
  return counts_[RowIndex(t_true, theta, occl)];
}

void ObservationTable::SetCount(int t_true, int theta, int occl, std::uint32_t count) {
  counts_[RowIndex(t_true, theta, occl)] = count;
}

int ObservationTable::Sample(int t_true, int theta, int occl, double u) const {
  const float* row = Row(t_true, theta, occl);
  double cumulative = 0.0;
  for (int t = 0; t < num_types(); ++t) {
    cumulative += row[t];
    if (u < cumulative) return t;
  }
  // Rounding left the cumulative sum just under 1: the last non-zero entry.
  for (int t = num_types() - 1; t >= 0; --t) {
    if (row[t] > 0.0f) return t;
  }
  return num_types() - 1;
}

}  // namespace actsee::planner
