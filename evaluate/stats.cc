// Confusion matrices, Wilson intervals and the cluster bootstrap.
#include "evaluate/stats.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "core/error.h"

namespace actsee::evaluate {

ConfusionMatrix::ConfusionMatrix(int num_types)
    : num_types_(num_types),
      counts_(static_cast<std::size_t>(num_types) * static_cast<std::size_t>(num_types), 0) {
  ACTSEE_DEMAND(num_types >= 0, "negative number of types");
}

void ConfusionMatrix::Add(int true_type, int predicted_type, std::int64_t weight) {
  ACTSEE_DEMAND(true_type >= 0 && true_type < num_types_ && predicted_type >= 0 &&
                    predicted_type < num_types_,
                "type out of range");
  counts_[static_cast<std::size_t>(true_type) * num_types_ + predicted_type] += weight;
}

std::int64_t ConfusionMatrix::Count(int true_type, int predicted_type) const {
  return counts_[static_cast<std::size_t>(true_type) * num_types_ + predicted_type];
}

std::int64_t ConfusionMatrix::RowTotal(int true_type) const {
  std::int64_t total = 0;
  for (int p = 0; p < num_types_; ++p) total += Count(true_type, p);
  return total;
}

std::int64_t ConfusionMatrix::ColumnTotal(int predicted_type) const {
  std::int64_t total = 0;
  for (int t = 0; t < num_types_; ++t) total += Count(t, predicted_type);
  return total;
}

std::int64_t ConfusionMatrix::Total() const {
  std::int64_t total = 0;
  for (std::int64_t c : counts_) total += c;
  return total;
}

std::int64_t ConfusionMatrix::Correct() const {
  std::int64_t total = 0;
  for (int t = 0; t < num_types_; ++t) total += Count(t, t);
  return total;
}

std::vector<double> ConfusionMatrix::RowNormalised() const {
  std::vector<double> out(counts_.size(), 0.0);
  for (int t = 0; t < num_types_; ++t) {
    const std::int64_t row = RowTotal(t);
    if (row == 0) continue;
    for (int p = 0; p < num_types_; ++p) {
      out[static_cast<std::size_t>(t) * num_types_ + p] =
          static_cast<double>(Count(t, p)) / static_cast<double>(row);
    }
  }
  return out;
}

double ConfusionMatrix::Accuracy() const {
  const std::int64_t total = Total();
  return total == 0 ? 0.0 : static_cast<double>(Correct()) / static_cast<double>(total);
}

std::vector<double> ConfusionMatrix::PerTypeF1() const {
  std::vector<double> f1(static_cast<std::size_t>(num_types_), 0.0);
  for (int t = 0; t < num_types_; ++t) {
    const double tp = static_cast<double>(Count(t, t));
    const double fn = static_cast<double>(RowTotal(t)) - tp;
    const double fp = static_cast<double>(ColumnTotal(t)) - tp;
    const double denominator = 2.0 * tp + fp + fn;
    f1[t] = denominator > 0.0 ? 2.0 * tp / denominator : 0.0;
  }
  return f1;
}

double ConfusionMatrix::MacroF1() const {
  const std::vector<double> f1 = PerTypeF1();
  double sum = 0.0;
  int present = 0;
  for (int t = 0; t < num_types_; ++t) {
    if (RowTotal(t) == 0 && ColumnTotal(t) == 0) continue;
    sum += f1[t];
    ++present;
  }
  return present == 0 ? 0.0 : sum / present;
}

Interval WilsonInterval(std::int64_t successes, std::int64_t trials, double z) {
  ACTSEE_DEMAND(successes >= 0 && successes <= trials, "successes outside [0, trials]");
  if (trials == 0) return {};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  // The bounds are exactly 0 and 1 at the ends (rounding would miss them).
  const double lower = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double upper = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return {lower, upper};
}

Interval BootstrapMacroF1(const std::vector<LabelledPrediction>& predictions, int num_types,
                          const BootstrapOptions& options) {
  ACTSEE_DEMAND(options.replicates > 0, "bootstrap needs at least one replicate");
  ACTSEE_DEMAND(options.confidence > 0.0 && options.confidence < 1.0,
                "confidence outside (0, 1)");
  if (predictions.empty()) return {};
  // Per group, its own small confusion matrix (sparse: list of cells).
  std::unordered_map<std::int64_t, std::size_t> index_of;
  std::vector<std::vector<std::int64_t>> group_counts;
  const std::size_t cells = static_cast<std::size_t>(num_types) * num_types;
  for (const LabelledPrediction& p : predictions) {
    auto [it, inserted] = index_of.emplace(p.group, group_counts.size());
    if (inserted) group_counts.emplace_back(cells, 0);
    group_counts[it->second][static_cast<std::size_t>(p.true_type) * num_types +
                             p.predicted_type] += 1;
  }
  // Sparse form of each group: (cell, count) pairs, in order of first sight.
  std::vector<std::vector<std::pair<std::size_t, std::int64_t>>> sparse(group_counts.size());
  for (std::size_t g = 0; g < group_counts.size(); ++g) {
    for (std::size_t c = 0; c < cells; ++c) {
      if (group_counts[g][c] != 0) sparse[g].emplace_back(c, group_counts[g][c]);
    }
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, sparse.size() - 1);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(options.replicates));
  for (int r = 0; r < options.replicates; ++r) {
    ConfusionMatrix m(num_types);
    for (std::size_t k = 0; k < sparse.size(); ++k) {
      for (const auto& [cell, count] : sparse[pick(rng)]) {
        m.Add(static_cast<int>(cell / num_types), static_cast<int>(cell % num_types), count);
      }
    }
    values.push_back(m.MacroF1());
  }
  std::sort(values.begin(), values.end());
  const double alpha = 1.0 - options.confidence;
  const auto quantile = [&values](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(position));
    const std::size_t hi = std::min(values.size() - 1, lo + 1);
    const double frac = position - static_cast<double>(lo);
    return values[lo] * (1.0 - frac) + values[hi] * frac;
  };
  return {quantile(alpha / 2.0), quantile(1.0 - alpha / 2.0)};
}

}  // namespace actsee::evaluate
