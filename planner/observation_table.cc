// Dense observation table with checked access: rows of num_types() + 1
// entries (the last P(not seen)), each type with its own number of cells.
#include "planner/observation_table.h"

#include <cmath>

#include "core/error.h"

namespace actsee::planner {

ObservationTable::ObservationTable(std::vector<std::string> type_names,
                                   std::vector<core::CellScheme> schemes, int theta_levels,
                                   int whole_levels, int region_levels)
    : type_names_(std::move(type_names)),
      schemes_(std::move(schemes)),
      theta_levels_(theta_levels),
      whole_levels_(whole_levels),
      region_levels_(region_levels) {
  if (type_names_.empty() || theta_levels_ <= 0 || whole_levels_ <= 0 || region_levels_ <= 0) {
    throw InputError("observation table: dimensions must be positive");
  }
  if (schemes_.size() != type_names_.size()) {
    throw InputError("observation table: " + std::to_string(schemes_.size()) +
                     " cell schemes for " + std::to_string(type_names_.size()) + " types");
  }
  std::size_t rows = 0;
  for (int t = 0; t < num_types(); ++t) {
    first_row_.push_back(rows);
    rows += static_cast<std::size_t>(theta_levels_) * cells(t);
  }
  probabilities_.assign(rows * row_size(), 0.0f);
  for (std::size_t r = 0; r < rows; ++r) {
    for (int u = 0; u < num_types(); ++u) {
      probabilities_[r * row_size() + u] = 1.0f / static_cast<float>(num_types());
    }
  }
  counts_.assign(rows, 0);
  concentrations_.assign(rows, 0.0f);
}

int ObservationTable::cells(int t_true) const {
  return core::CellCount(schemes_.at(t_true), whole_levels_, region_levels_);
}

std::size_t ObservationTable::RowIndex(int t_true, int theta, int cell) const {
  ACTSEE_DEMAND(t_true >= 0 && t_true < num_types() && theta >= 0 && theta < theta_levels_ &&
                    cell >= 0 && cell < cells(t_true),
                "observation table: row index out of range");
  return first_row_[t_true] + static_cast<std::size_t>(theta) * cells(t_true) + cell;
}

double ObservationTable::Probability(int t_true, int theta, int cell, int observed) const {
  const float* row = Row(t_true, theta, cell);
  if (observed == kNotSeen) return row[num_types()];
  ACTSEE_DEMAND(observed >= 0 && observed < num_types(),
                "observation table: observed reading out of range");
  return row[observed];
}

const float* ObservationTable::Row(int t_true, int theta, int cell) const {
  return probabilities_.data() + RowIndex(t_true, theta, cell) * row_size();
}

void ObservationTable::SetRow(int t_true, int theta, int cell,
                              const std::vector<float>& probabilities) {
  const std::size_t row = RowIndex(t_true, theta, cell);
  if (static_cast<int>(probabilities.size()) != row_size()) {
    throw InputError(
        "observation table: a row needs one probability per type and one for "
        "'not seen' (" +
        std::to_string(row_size()) + "), got " + std::to_string(probabilities.size()));
  }
  double sum = 0.0;
  for (float p : probabilities) {
    if (!std::isfinite(p) || p < 0.0f) {
      throw InputError("observation table: probabilities must be finite and >= 0");
    }
    sum += p;
  }
  if (std::abs(sum - 1.0) > 1e-4) {
    throw InputError("observation table: a row must sum to 1 with its 'not seen' entry, got " +
                     std::to_string(sum));
  }
  std::copy(probabilities.begin(), probabilities.end(),
            probabilities_.begin() + static_cast<std::ptrdiff_t>(row * row_size()));
}

std::uint32_t ObservationTable::Count(int t_true, int theta, int cell) const {
  return counts_[RowIndex(t_true, theta, cell)];
}

void ObservationTable::SetCount(int t_true, int theta, int cell, std::uint32_t count) {
  counts_[RowIndex(t_true, theta, cell)] = count;
}

void ObservationTable::SetConcentration(int t_true, int theta, int cell, float a) {
  if (!std::isfinite(a) || a < 0.0f) {
    throw InputError("observation table: a look concentration must be finite and >= 0, got " +
                     std::to_string(a));
  }
  concentrations_[RowIndex(t_true, theta, cell)] = a;
}

int ObservationTable::Sample(int t_true, int theta, int cell, double u) const {
  const float* row = Row(t_true, theta, cell);
  double cumulative = 0.0;
  for (int e = 0; e < row_size(); ++e) {
    cumulative += row[e];
    if (u < cumulative) return e == num_types() ? kNotSeen : e;
  }
  // Rounding left the cumulative sum just under 1: the last non-zero entry.
  for (int e = row_size() - 1; e >= 0; --e) {
    if (row[e] > 0.0f) return e == num_types() ? kNotSeen : e;
  }
  return num_types() - 1;
}

}  // namespace actsee::planner
