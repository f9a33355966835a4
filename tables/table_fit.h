// Maximum a posteriori fit of the observation table's logits with Ceres
// (docs/design.md section 6): the soft-count multinomial
// likelihood of every (t, theta, cell) row over the observed types and "not
// seen", with Gaussian smoothness priors along the occlusion axes (the
// whole-object levels, or each colour region's levels of a region cell) and
// the circular theta axis, a weak prior tying each row to its (t, cell) row
// pooled over theta, and an optional theta tie for rotationally symmetric
// types. Prior strengths are chosen by k-fold
// cross-validation over scenes, and the fit is measured against add-one
// counts by held-out log-likelihood.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tables/soft_counts.h"

namespace actsee::tables {

struct PriorStrengths {
  double occlusion = 1.0;  // lambda_o: neighbouring cells (TableShape::Neighbours)
  double theta = 1.0;      // lambda_h: neighbouring theta levels (circular)
  double pooling = 0.1;    // lambda_p: each row to its (t, occl) mean over theta
};

struct FitOptions {
  PriorStrengths priors;
  // A weak Gaussian prior on each row's centred logits: keeps a logit finite
  // when a type is never observed anywhere along a row's neighbours.
  double ridge = 0.01;
  // Per true type: share one set of logits across all theta levels (for
  // rotationally symmetric types, the cylinders). Empty: no tie.
  std::vector<bool> tie_theta;
  int max_iterations = 1000;
  double function_tolerance = 1e-10;
  double gradient_tolerance = 1e-8;
  bool IsValid(std::string* why) const;
};

// The negative log posterior over the logits and its hand-written gradient
// (N p - n for the softmax likelihood) over TableShape::outcomes() logits
// per parameter block. Exposed for the gradient test.
class TableObjective {
 public:
  // @throws InputError when the options are invalid (FitOptions::IsValid)
  // or tie_theta is neither empty nor one flag per type.
  TableObjective(const SoftCounts& counts, const FitOptions& options);
  int NumParameters() const { return num_blocks_ * shape_.outcomes(); }
  // Cost at logits z (NumParameters() values); the gradient when non-null.
  double Evaluate(const double* z, double* gradient) const;
  // Row-major probabilities [row][outcome] of the softmax of z.
  std::vector<double> Probabilities(const double* z) const;
  // Logits that start the fit: the logs of add-one probabilities.
  std::vector<double> InitialLogits() const;

 private:
  const double* RowLogits(const double* z, std::size_t row) const {
    return z + static_cast<std::size_t>(block_of_row_[row]) * shape_.outcomes();
  }

  TableShape shape_;
  const SoftCounts* counts_;
  FitOptions options_;
  std::vector<int> block_of_row_;
  int num_blocks_ = 0;
};

struct FitResult {
  std::vector<double> probabilities;  // [row][outcome], every row a distribution
  std::vector<double> logits;         // the optimum (TableObjective's parameters)
  bool converged = false;
  std::string termination;  // Ceres' termination type and message
  int iterations = 0;
  double cost = 0.0;
};

// Ceres GradientProblem (L-BFGS) fit, started from `start` (a previous
// fit's logits of the same shape and tie) or, when null, from add-one
// logits. `counts` must come from checked samples (ValidateClusters), so a
// Ceres failure is not the data's fault: @throws std::runtime_error (an
// internal error, exit 3 at the command line: docs/design.md section 9),
// never InputError, if Ceres reports a failure; a fit that stops on its
// iteration cap has converged = false.
FitResult FitTable(const SoftCounts& counts, const FitOptions& options,
                   const std::vector<double>* start = nullptr);

// (n + 1) / (N + T + 1) per row: the baseline the fit must beat.
std::vector<double> AddOneTable(const SoftCounts& counts);

// Mean over the given non-merged samples of sum_t' q(t') log p(t' | row)
// for a cluster (the expected log-likelihood of a type sampled from the
// SVM's output) and log p(not seen | row) for a missed object.
double MeanLogLikelihood(const std::vector<double>& probabilities, const TableShape& shape,
                         const std::vector<CalibrationCluster>& clusters,
                         const std::vector<std::size_t>& indices);

// Fold of each cluster: scenes (sorted ids) are shuffled with the seed and
// dealt round-robin into `folds` folds, so a scene never straddles two.
std::vector<int> AssignSceneFolds(const std::vector<CalibrationCluster>& clusters, int folds,
                                  std::uint64_t seed);

struct CrossValidationOptions {
  int folds = 5;
  std::uint64_t seed = 1;
  std::vector<double> occlusion_grid = {0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};
  std::vector<double> theta_grid = {0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};
  std::vector<double> pooling_grid = {0.0, 0.03, 0.1, 0.3, 1.0, 3.0};
  int sweeps = 2;  // coordinate-wise sweeps over the three grids
  // Called after every fit with the number of fits so far (for a progress
  // line; the library itself never prints). May be empty.
  std::function<void(int fits)> progress;
};

struct CrossValidationResult {
  PriorStrengths best;
  double best_heldout = 0.0;     // mean held-out log-likelihood of the fit
  double add_one_heldout = 0.0;  // the same for add-one counts, same folds
  int folds = 0;
  int fits = 0;
  std::vector<std::pair<PriorStrengths, double>> tried;
};

// Chooses prior strengths by k-fold cross-validation over scenes (the
// strengths in base.priors start the search; a coordinate-wise search over
// the grids, each fit warm-started from the fold's fit at the best priors so
// far). @throws InputError when there
// are fewer than two scenes or no usable cluster.
CrossValidationResult ChoosePriorStrengths(const std::vector<CalibrationCluster>& clusters,
                                           const TableShape& shape, const FitOptions& base,
                                           const CrossValidationOptions& cv);

}  // namespace actsee::tables
