// The MAP objective, its Ceres fit, the add-one baseline and the
// cross-validation of the prior strengths.
#include "tables/table_fit.h"

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <tuple>

#include "core/error.h"

namespace actsee::tables {
namespace {

// Ceres logs through glog; a library must not print, so only errors pass.
void SilenceGlog() {
  static std::once_flag once;
  std::call_once(once, [] { FLAGS_minloglevel = google::GLOG_ERROR; });
}

class CeresObjective : public ceres::FirstOrderFunction {
 public:
  explicit CeresObjective(const TableObjective& objective) : objective_(objective) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    *cost = objective_.Evaluate(parameters, gradient);
    return std::isfinite(*cost);
  }
  int NumParameters() const override { return objective_.NumParameters(); }

 private:
  const TableObjective& objective_;
};

// Adds 0.5 * lambda * ||C(a - b)||^2 (C centres a vector) to the cost and its
// gradient to ga (+) and gb (-); a null gradient is skipped.
double CentredDifference(const double* a, const double* b, int n, double lambda, double* ga,
                         double* gb) {
  if (lambda == 0.0) return 0.0;
  double mean = 0.0;
  for (int u = 0; u < n; ++u) mean += a[u] - b[u];
  mean /= n;
  double cost = 0.0;
  for (int u = 0; u < n; ++u) {
    const double d = a[u] - b[u] - mean;
    cost += d * d;
    if (ga != nullptr) ga[u] += lambda * d;
    if (gb != nullptr) gb[u] -= lambda * d;
  }
  return 0.5 * lambda * cost;
}

}  // namespace

bool FitOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& what) {
    if (why != nullptr) *why = what;
    return false;
  };
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"priors.occlusion", priors.occlusion},
        {"priors.theta", priors.theta},
        {"priors.pooling", priors.pooling},
        {"ridge", ridge}}) {
    if (!std::isfinite(value) || value < 0.0) {
      return bad(fmt::format("{}: {}, expected finite and >= 0", name, value));
    }
  }
  if (max_iterations < 1)
    return bad(fmt::format("max_iterations: {}, expected >= 1", max_iterations));
  if (!(function_tolerance > 0.0) || !(gradient_tolerance > 0.0)) {
    return bad("function_tolerance and gradient_tolerance must be > 0");
  }
  return true;
}

TableObjective::TableObjective(const SoftCounts& counts, const FitOptions& options)
    : shape_(counts.shape), counts_(&counts), options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw InputError("table fit: FitOptions: " + why);
  if (!options_.tie_theta.empty() &&
      static_cast<int>(options_.tie_theta.size()) != shape_.num_types) {
    throw InputError(
        fmt::format("table fit: FitOptions: tie_theta has {} flags, expected one per "
                    "type ({})",
                    options_.tie_theta.size(), shape_.num_types));
  }
  ACTSEE_DEMAND(counts.soft.size() == shape_.rows() * shape_.outcomes() &&
                    counts.clusters.size() == shape_.rows(),
                "TableObjective: soft counts of another shape");
  block_of_row_.assign(shape_.rows(), 0);
  int next = 0;
  for (int t = 0; t < shape_.num_types; ++t) {
    const bool tied = !options_.tie_theta.empty() && options_.tie_theta[t];
    for (int h = 0; h < shape_.theta_levels; ++h) {
      for (int o = 0; o < shape_.cells(t); ++o) {
        block_of_row_[shape_.RowIndex(t, h, o)] =
            tied && h > 0 ? block_of_row_[shape_.RowIndex(t, 0, o)] : next++;
      }
    }
  }
  num_blocks_ = next;
}

double TableObjective::Evaluate(const double* z, double* gradient) const {
  const int n = shape_.outcomes();
  const std::size_t rows = shape_.rows();
  if (gradient != nullptr) std::fill(gradient, gradient + NumParameters(), 0.0);
  // Row gradients are accumulated per row, then folded into the blocks.
  std::vector<double> g(gradient != nullptr ? rows * n : 0, 0.0);
  auto row_gradient = [&](std::size_t row) -> double* {
    return gradient != nullptr ? g.data() + row * n : nullptr;
  };
  double cost = 0.0;

  // Likelihood: sum_r N_r logsumexp(z_r) - n_r . z_r; gradient N_r p_r - n_r.
  for (std::size_t r = 0; r < rows; ++r) {
    const double* zr = RowLogits(z, r);
    const double* nr = counts_->soft.data() + r * n;
    const double max = *std::max_element(zr, zr + n);
    double sum_exp = 0.0;
    double total = 0.0;
    double dot = 0.0;
    for (int u = 0; u < n; ++u) {
      sum_exp += std::exp(zr[u] - max);
      total += nr[u];
      dot += nr[u] * zr[u];
    }
    const double log_z = max + std::log(sum_exp);
    cost += total * log_z - dot;
    if (double* gr = row_gradient(r)) {
      for (int u = 0; u < n; ++u) gr[u] += total * std::exp(zr[u] - log_z) - nr[u];
    }
    // Ridge on the centred logits, and a unit prior on the row mean (the
    // softmax ignores it: it only fixes the gauge).
    double mean = 0.0;
    for (int u = 0; u < n; ++u) mean += zr[u];
    mean /= n;
    for (int u = 0; u < n; ++u) {
      const double d = zr[u] - mean;
      cost += 0.5 * options_.ridge * d * d;
      if (double* gr = row_gradient(r)) gr[u] += options_.ridge * d + mean / n;
    }
    cost += 0.5 * mean * mean;
  }

  const PriorStrengths& lambda = options_.priors;
  for (int t = 0; t < shape_.num_types; ++t) {
    const std::vector<std::pair<int, int>> edges = shape_.Neighbours(t);
    for (int h = 0; h < shape_.theta_levels; ++h) {
      for (const auto& [lo, hi] : edges) {
        const std::size_t a = shape_.RowIndex(t, h, hi);
        const std::size_t b = shape_.RowIndex(t, h, lo);
        cost += CentredDifference(RowLogits(z, a), RowLogits(z, b), n, lambda.occlusion,
                                  row_gradient(a), row_gradient(b));
      }
    }
    if (shape_.theta_levels > 1) {
      for (int h = 0; h < shape_.theta_levels; ++h) {
        const int next = (h + 1) % shape_.theta_levels;
        for (int o = 0; o < shape_.cells(t); ++o) {
          const std::size_t a = shape_.RowIndex(t, next, o);
          const std::size_t b = shape_.RowIndex(t, h, o);
          cost += CentredDifference(RowLogits(z, a), RowLogits(z, b), n, lambda.theta,
                                    row_gradient(a), row_gradient(b));
        }
      }
    }
    if (lambda.pooling > 0.0 && shape_.theta_levels > 1) {
      // 0.5 lambda_p sum_h ||C(z_h - zbar)||^2; its gradient in z_h is
      // lambda_p C(z_h - zbar), since the deviations from the mean sum to 0.
      std::vector<double> pooled(n);
      for (int o = 0; o < shape_.cells(t); ++o) {
        std::fill(pooled.begin(), pooled.end(), 0.0);
        for (int h = 0; h < shape_.theta_levels; ++h) {
          const double* zr = RowLogits(z, shape_.RowIndex(t, h, o));
          for (int u = 0; u < n; ++u) pooled[u] += zr[u] / shape_.theta_levels;
        }
        for (int h = 0; h < shape_.theta_levels; ++h) {
          const std::size_t r = shape_.RowIndex(t, h, o);
          cost += CentredDifference(RowLogits(z, r), pooled.data(), n, lambda.pooling,
                                    row_gradient(r), nullptr);
        }
      }
    }
  }
  if (gradient != nullptr) {
    for (std::size_t r = 0; r < rows; ++r) {
      double* gb = gradient + static_cast<std::size_t>(block_of_row_[r]) * n;
      for (int u = 0; u < n; ++u) gb[u] += g[r * n + u];
    }
  }
  return cost;
}

std::vector<double> TableObjective::Probabilities(const double* z) const {
  const int n = shape_.outcomes();
  std::vector<double> p(shape_.rows() * n);
  for (std::size_t r = 0; r < shape_.rows(); ++r) {
    const double* zr = RowLogits(z, r);
    const double max = *std::max_element(zr, zr + n);
    double sum = 0.0;
    for (int u = 0; u < n; ++u) sum += p[r * n + u] = std::exp(zr[u] - max);
    for (int u = 0; u < n; ++u) p[r * n + u] /= sum;
  }
  return p;
}

std::vector<double> TableObjective::InitialLogits() const {
  const int n = shape_.outcomes();
  std::vector<double> z(NumParameters(), 0.0);
  std::vector<double> pooled_counts(NumParameters(), 0.0);
  for (std::size_t r = 0; r < shape_.rows(); ++r) {
    for (int u = 0; u < n; ++u) {
      pooled_counts[static_cast<std::size_t>(block_of_row_[r]) * n + u] += counts_->soft[r * n + u];
    }
  }
  for (int b = 0; b < num_blocks_; ++b) {
    double mean = 0.0;
    for (int u = 0; u < n; ++u) mean += z[b * n + u] = std::log(pooled_counts[b * n + u] + 1.0);
    mean /= n;
    for (int u = 0; u < n; ++u) z[b * n + u] -= mean;
  }
  return z;
}

FitResult FitTable(const SoftCounts& counts, const FitOptions& options,
                   const std::vector<double>* start) {
  SilenceGlog();
  TableObjective objective(counts, options);
  std::vector<double> z = objective.InitialLogits();
  if (start != nullptr) {
    ACTSEE_DEMAND(start->size() == z.size(), "FitTable: start logits of another shape");
    z = *start;
  }
  ceres::GradientProblem problem(new CeresObjective(objective));
  ceres::GradientProblemSolver::Options solver_options;
  solver_options.line_search_direction_type = ceres::LBFGS;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(solver_options, problem, z.data(), &summary);

  FitResult result;
  result.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                       ": " + summary.message;
  if (summary.termination_type == ceres::FAILURE ||
      summary.termination_type == ceres::USER_FAILURE) {
    // Internal, not input: the counts were checked (docs/design.md section 9).
    throw std::runtime_error("table fit: Ceres failed on checked counts: " + result.termination);
  }
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.cost = summary.final_cost;
  result.probabilities = objective.Probabilities(z.data());
  result.logits = std::move(z);
  return result;
}

std::vector<double> AddOneTable(const SoftCounts& counts) {
  const int n = counts.shape.outcomes();
  std::vector<double> p(counts.soft.size());
  for (std::size_t r = 0; r < counts.shape.rows(); ++r) {
    const double total = counts.RowTotal(r);
    for (int u = 0; u < n; ++u) p[r * n + u] = (counts.soft[r * n + u] + 1.0) / (total + n);
  }
  return p;
}

double MeanLogLikelihood(const std::vector<double>& probabilities, const TableShape& shape,
                         const std::vector<CalibrationCluster>& clusters,
                         const std::vector<std::size_t>& indices) {
  double sum = 0.0;
  std::size_t used = 0;
  for (std::size_t i : indices) {
    const CalibrationCluster& c = clusters.at(i);
    if (c.merged) continue;
    const std::size_t row = shape.RowIndex(c.true_type, c.theta_level, c.cell);
    const int k = shape.outcomes();
    if (c.missed) {
      sum += std::log(std::max(probabilities[row * k + shape.not_seen()], 1e-300));
    } else {
      for (int u = 0; u < shape.num_types; ++u) {
        if (c.probabilities[u] > 0.0) {
          sum += c.probabilities[u] * std::log(std::max(probabilities[row * k + u], 1e-300));
        }
      }
    }
    ++used;
  }
  return used > 0 ? sum / static_cast<double>(used) : 0.0;
}

std::vector<int> AssignSceneFolds(const std::vector<CalibrationCluster>& clusters, int folds,
                                  std::uint64_t seed) {
  std::vector<std::int64_t> scenes;
  scenes.reserve(clusters.size());
  for (const CalibrationCluster& c : clusters) scenes.push_back(c.scene_id);
  std::sort(scenes.begin(), scenes.end());
  scenes.erase(std::unique(scenes.begin(), scenes.end()), scenes.end());
  // Fisher-Yates with an explicit unbiased draw, so the folds do not depend
  // on the standard library's shuffle.
  std::mt19937_64 rng(seed);
  for (std::size_t i = scenes.size(); i > 1; --i) {
    const std::uint64_t bound = i;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                std::numeric_limits<std::uint64_t>::max() % bound;
    std::uint64_t x = rng();
    while (x >= limit) x = rng();
    std::swap(scenes[i - 1], scenes[x % bound]);
  }
  std::map<std::int64_t, int> fold_of_scene;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    fold_of_scene[scenes[i]] = static_cast<int>(i % static_cast<std::size_t>(folds));
  }
  std::vector<int> fold(clusters.size());
  for (std::size_t i = 0; i < clusters.size(); ++i) fold[i] = fold_of_scene[clusters[i].scene_id];
  return fold;
}

CrossValidationResult ChoosePriorStrengths(const std::vector<CalibrationCluster>& clusters,
                                           const TableShape& shape, const FitOptions& base,
                                           const CrossValidationOptions& cv) {
  std::int64_t scenes = 0;
  {
    std::vector<std::int64_t> ids;
    for (const CalibrationCluster& c : clusters) {
      if (!c.merged) ids.push_back(c.scene_id);
    }
    if (ids.empty()) throw InputError("table fit: no usable (non-merged) calibration cluster");
    std::sort(ids.begin(), ids.end());
    scenes = std::unique(ids.begin(), ids.end()) - ids.begin();
  }
  if (scenes < 2) {
    throw InputError(
        "table fit: the calibration clusters come from one scene; "
        "cross-validation over scenes needs at least 2");
  }
  if (cv.folds < 2) throw InputError(fmt::format("table fit: folds {}, expected >= 2", cv.folds));
  const int folds = static_cast<int>(std::min<std::int64_t>(cv.folds, scenes));
  const std::vector<int> fold_of = AssignSceneFolds(clusters, folds, cv.seed);
  std::vector<std::vector<std::size_t>> train(folds), test(folds);
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    for (int f = 0; f < folds; ++f) (fold_of[i] == f ? test[f] : train[f]).push_back(i);
  }
  std::vector<SoftCounts> train_counts;
  std::size_t heldout_clusters = 0;
  CrossValidationResult result;
  result.folds = folds;
  double add_one = 0.0;
  for (int f = 0; f < folds; ++f) {
    train_counts.push_back(AccumulateSoftCounts(clusters, shape, &train[f]));
    std::size_t used = 0;
    for (std::size_t i : test[f]) used += clusters[i].merged ? 0 : 1;
    add_one += MeanLogLikelihood(AddOneTable(train_counts.back()), shape, clusters, test[f]) *
               static_cast<double>(used);
    heldout_clusters += used;
  }
  result.add_one_heldout = add_one / static_cast<double>(heldout_clusters);

  std::map<std::tuple<double, double, double>, double> cache;
  std::vector<std::vector<double>> best_logits(folds);  // per fold, at the best priors so far
  std::vector<std::vector<double>> last_logits(folds);  // per fold, of the last fit
  auto score = [&](const PriorStrengths& priors) {
    const auto key = std::make_tuple(priors.occlusion, priors.theta, priors.pooling);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    FitOptions options = base;
    options.priors = priors;
    double total = 0.0;
    for (int f = 0; f < folds; ++f) {
      std::size_t used = 0;
      for (std::size_t i : test[f]) used += clusters[i].merged ? 0 : 1;
      FitResult fit =
          FitTable(train_counts[f], options, best_logits[f].empty() ? nullptr : &best_logits[f]);
      total += MeanLogLikelihood(fit.probabilities, shape, clusters, test[f]) *
               static_cast<double>(used);
      last_logits[f] = std::move(fit.logits);
      ++result.fits;
      if (cv.progress) cv.progress(result.fits);
    }
    const double mean = total / static_cast<double>(heldout_clusters);
    cache.emplace(key, mean);
    result.tried.emplace_back(priors, mean);
    return mean;
  };

  PriorStrengths best = base.priors;
  double best_score = score(best);
  best_logits = last_logits;
  for (int sweep = 0; sweep < cv.sweeps; ++sweep) {
    const PriorStrengths before = best;
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<double>& grid = axis == 0   ? cv.occlusion_grid
                                        : axis == 1 ? cv.theta_grid
                                                    : cv.pooling_grid;
      for (double value : grid) {
        PriorStrengths candidate = best;
        (axis == 0 ? candidate.occlusion : axis == 1 ? candidate.theta : candidate.pooling) = value;
        const bool seen = cache.count(std::make_tuple(candidate.occlusion, candidate.theta,
                                                      candidate.pooling)) > 0;
        const double s = score(candidate);
        if (s > best_score) {
          best_score = s;
          best = candidate;
          if (!seen) best_logits = last_logits;
        }
      }
    }
    if (before.occlusion == best.occlusion && before.theta == best.theta &&
        before.pooling == best.pooling) {
      break;
    }
  }
  result.best = best;
  result.best_heldout = best_score;
  return result;
}

}  // namespace actsee::tables
