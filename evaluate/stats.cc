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
  ACTSEE_DEMAND(options.confidence > 0.0 && options.confidence < 1.0, "confidence outside (0, 1)");
  if (predictions.empty()) return {};
  // Per group, its own small confusion matrix (sparse: list of cells).
  std::unordered_map<std::int64_t, std::size_t> index_of;
  std::vector<std::vector<std::int64_t>> group_counts;
  const std::size_t cells = static_cast<std::size_t>(num_types) * num_types;
  for (const LabelledPrediction& p : predictions) {
    auto [it, inserted] = index_of.emplace(p.group, group_counts.size());
    if (inserted) group_counts.emplace_back(cells, 0);
    group_counts[it->second]
                [static_cast<std::size_t>(p.true_type) * num_types + p.predicted_type] += 1;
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

double StudentT975(int df) {
  ACTSEE_DEMAND(df >= 1, "StudentT975: df must be >= 1");
  static const double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                    2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                    2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                    2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df <= 30) return kTable[df - 1];
  // Cornish-Fisher expansion of t in powers of 1/df around z = 1.959964.
  const double z = 1.959963984540054, n = df;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanInterval MeanWithInterval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  const double n = static_cast<double>(values.size());
  m.mean = sum / n;
  double var = 0.0;
  for (double v : values) var += (v - m.mean) * (v - m.mean);
  m.sd = values.size() > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;
  const double half = values.size() > 1 ? StudentT975(m.n - 1) * m.sd / std::sqrt(n) : 0.0;
  m.ci95 = {m.mean - half, m.mean + half};
  return m;
}

PairedDifference PairedDifferenceOf(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw InputError("paired difference: " + std::to_string(a.size()) + " runs against " +
                     std::to_string(b.size()) + "; the runs must be paired");
  }
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  PairedDifference p;
  p.difference = MeanWithInterval(d);
  if (d.size() < kMinPairedRuns) {
    // Two runs give a t interval with one degree of freedom, or none at all
    // when the two differences agree: a verdict from them would be noise.
    p.verdict = "too few runs";
  } else if (p.difference.ci95.lower > 0.0) {
    p.verdict = "better";
  } else if (p.difference.ci95.upper < 0.0) {
    p.verdict = "worse";
  } else {
    p.verdict = "same";
  }
  return p;
}

}  // namespace actsee::evaluate
