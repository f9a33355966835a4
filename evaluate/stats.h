// Statistics for the evaluation reports (docs/design.md section 8): confusion
// matrices, accuracy with a Wilson interval, macro-F1 with a seeded cluster
// bootstrap interval, and for Table I the mean with its Student-t interval
// and the paired difference of two planners over the same seeds. Plain
// inputs only, so every number is tested without HDF5 or libsvm.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace actsee::evaluate {

// A two-sided interval [lower, upper] for a statistic.
struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

// Square confusion matrix: counts[true][predicted].
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int num_types = 0);

  int num_types() const { return num_types_; }
  void Add(int true_type, int predicted_type, std::int64_t weight = 1);
  std::int64_t Count(int true_type, int predicted_type) const;
  std::int64_t RowTotal(int true_type) const;
  std::int64_t ColumnTotal(int predicted_type) const;
  std::int64_t Total() const;
  std::int64_t Correct() const;

  // counts[t][p] / RowTotal(t); a row with no samples is all zeros.
  std::vector<double> RowNormalised() const;
  // Share of samples on the diagonal; 0 for an empty matrix.
  double Accuracy() const;
  // Mean over the types that occur (as truth or as prediction) of
  // F1 = 2 tp / (2 tp + fp + fn); types absent from both are left out, as
  // scikit-learn does with `labels` limited to those present. 0 when empty.
  double MacroF1() const;
  // Per-type F1 (0 for a type that never occurs).
  std::vector<double> PerTypeF1() const;

  const std::vector<std::int64_t>& counts() const { return counts_; }

 private:
  int num_types_ = 0;
  std::vector<std::int64_t> counts_;
};

// Wilson score interval for a binomial proportion (successes of trials) at
// the normal quantile z (1.96: 95%). [0, 0] for zero trials.
Interval WilsonInterval(std::int64_t successes, std::int64_t trials, double z = 1.96);

// One labelled prediction, with the resampling unit it belongs to.
struct LabelledPrediction {
  int true_type = 0;
  int predicted_type = 0;
  std::int64_t group = 0;  // resampling unit (the scene id)
};

struct BootstrapOptions {
  int replicates = 1000;
  double confidence = 0.95;
  std::uint64_t seed = 1;
};

// Percentile interval of macro-F1 from a cluster bootstrap: each replicate
// draws as many groups as there are, with replacement, and takes all their
// predictions (clusters of one scene are not independent, so scenes are the
// unit). Deterministic for a seed. [0, 0] for no predictions.
Interval BootstrapMacroF1(const std::vector<LabelledPrediction>& predictions, int num_types,
                          const BootstrapOptions& options);

// The 0.975 quantile of Student's t with `df` >= 1 degrees of freedom (the
// half-width factor of a two-sided 95% interval): exact to 3 decimals from
// a table up to 30, the Cornish-Fisher expansion beyond.
double StudentT975(int df);

// A sample's mean, its sample standard deviation (n - 1) and the two-sided
// 95% Student-t interval of the mean. n = 1: the interval is the point
// itself (nothing is known of the spread); n = 0: all zero.
struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;
  Interval ci95;
};
MeanInterval MeanWithInterval(const std::vector<double>& values);

// The paired difference a - b over the same runs (same seeds): its mean
// and 95% interval, and the verdict "better" (interval above 0), "worse"
// (below 0) or "same" (it holds 0); "too few runs" below kMinPairedRuns
// pairs, where the interval says nothing (with two runs whose differences
// agree it has zero width). @throws InputError when the sizes differ.
inline constexpr std::size_t kMinPairedRuns = 3;
struct PairedDifference {
  MeanInterval difference;
  std::string verdict;
};
PairedDifference PairedDifferenceOf(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace actsee::evaluate
