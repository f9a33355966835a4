// Dense observation table with checked access: rows of num_types() + 1
// entries (the last P(not seen)), each type with its own number of cells.
#include "planner/observation_table.h"

#include <algorithm>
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
  confusion_groups_.assign(type_names_.size(), 0);
  confusable_weights_.assign(type_names_.size() * static_cast<std::size_t>(theta_levels_), 0.0f);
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

namespace actsee::planner {

namespace {

// Samples an entry of a row of `n` doubles (the last "not seen").
int SampleRow(const double* row, int n, double u) {
  double cumulative = 0.0;
  for (int e = 0; e < n; ++e) {
    cumulative += row[e];
    if (u < cumulative) return e == n - 1 ? kNotSeen : e;
  }
  for (int e = n - 1; e >= 0; --e) {
    if (row[e] > 0.0) return e == n - 1 ? kNotSeen : e;
  }
  return n - 2;
}

}  // namespace

void ObservationTable::GroupMeanRow(const std::vector<std::uint8_t>& groups, int t_true, int theta,
                                    int cell, double* out) const {
  const int n = row_size();
  std::fill(out, out + n, 0.0);
  int members = 0;
  for (int u = 0; u < num_types(); ++u) {
    if (groups.at(t_true) == 0 ? u != t_true : groups.at(u) != groups.at(t_true)) continue;
    ++members;
    const float* other = Row(u, theta, cell);
    for (int e = 0; e < n; ++e) out[e] += other[e];
  }
  for (int e = 0; e < n; ++e) out[e] /= members;
}

double ObservationTable::ConfusedShare(const float* row, const double* group_mean, int n,
                                       double eps) {
  // c(e) = r(e) + eps lambda (r(e) - g(e)) / (1 - eps) >= 0 wherever
  // g(e) > r(e): lambda <= (1 - eps) r / (eps (g - r)).
  if (!(eps > 0.0)) return 1.0;
  double share = 1.0;
  for (int e = 0; e < n; ++e) {
    const double excess = group_mean[e] - row[e];
    if (excess > 0.0) {
      share = std::min(share, (1.0 - eps) * row[e] / (eps * excess));
    }
  }
  return share;
}

void ObservationTable::SetConfusion(std::vector<std::uint8_t> groups, std::vector<float> weights) {
  const std::size_t n_types = type_names_.size();
  if (groups.size() != n_types || weights.size() != n_types * theta_levels_) {
    throw InputError("observation table: confusion needs " + std::to_string(n_types) +
                     " groups and " + std::to_string(n_types * theta_levels_) + " weights, got " +
                     std::to_string(groups.size()) + " and " + std::to_string(weights.size()));
  }
  std::vector<int> members(256, 0);
  for (std::uint8_t g : groups) ++members[g];
  for (int t = 0; t < num_types(); ++t) {
    for (int u = 0; u < num_types(); ++u) {
      if (groups[t] != 0 && groups[u] == groups[t] && schemes_[u] != schemes_[t]) {
        throw InputError("observation table: confusion group " + std::to_string(groups[t]) +
                         " holds " + type_names_[t] + " and " + type_names_[u] +
                         " of different cell schemes");
      }
    }
    for (int k = 0; k < theta_levels_; ++k) {
      const float eps = weights[static_cast<std::size_t>(t) * theta_levels_ + k];
      const std::string where =
          "confusable weight of " + type_names_[t] + " at theta level " + std::to_string(k);
      if (!std::isfinite(eps) || eps < 0.0f || eps >= 1.0f) {
        throw InputError("observation table: " + where + " must be in [0, 1), got " +
                         std::to_string(eps));
      }
      if (eps > 0.0f && (groups[t] == 0 || members[groups[t]] < 2)) {
        throw InputError("observation table: " + where + " is " + std::to_string(eps) +
                         " but the type has no confusion group of two or more types");
      }
    }
  }
  confusion_groups_ = std::move(groups);
  confusable_weights_ = std::move(weights);
  has_confusion_ = false;
  for (float eps : confusable_weights_) has_confusion_ = has_confusion_ || eps > 0.0f;
  confused_rows_.clear();
  clean_rows_.clear();
  if (!has_confusion_) return;
  const int n = row_size();
  confused_rows_.assign(num_rows() * n, 0.0);
  clean_rows_.assign(num_rows() * n, 0.0);
  for (int t = 0; t < num_types(); ++t) {
    for (int k = 0; k < theta_levels_; ++k) {
      const double eps = ConfusableWeight(t, k);
      for (int c = 0; c < cells(t); ++c) {
        const std::size_t r = RowIndex(t, k, c);
        double* q = &confused_rows_[r * n];
        double* clean = &clean_rows_[r * n];
        const float* row = Row(t, k, c);
        GroupMeanRow(confusion_groups_, t, k, c, q);
        // The confused row leans toward the row itself as far as the clean
        // row's floor needs (ConfusedShare), so the mixture stays r.
        const double share = ConfusedShare(row, q, n, eps);
        for (int e = 0; e < n; ++e) {
          q[e] = share * q[e] + (1.0 - share) * row[e];
          clean[e] = eps == 0.0 ? row[e] : std::max(0.0, (row[e] - eps * q[e]) / (1.0 - eps));
        }
      }
    }
  }
}

double ObservationTable::LatentProbability(int t_true, int theta, int cell, int observed,
                                           bool confused) const {
  if (!has_confusion_ || ConfusableWeight(t_true, theta) == 0.0f) {
    return Probability(t_true, theta, cell, observed);
  }
  const std::size_t r = RowIndex(t_true, theta, cell);
  const double* row = (confused ? confused_rows_ : clean_rows_).data() + r * row_size();
  if (observed == kNotSeen) return row[num_types()];
  ACTSEE_DEMAND(observed >= 0 && observed < num_types(),
                "observation table: observed reading out of range");
  return row[observed];
}

int ObservationTable::SampleLatent(int t_true, int theta, int cell, bool confused, double u) const {
  if (!has_confusion_ || ConfusableWeight(t_true, theta) == 0.0f) {
    return Sample(t_true, theta, cell, u);
  }
  const std::size_t r = RowIndex(t_true, theta, cell);
  return SampleRow((confused ? confused_rows_ : clean_rows_).data() + r * row_size(), row_size(),
                   u);
}

}  // namespace actsee::planner
