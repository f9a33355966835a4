// The MAP fit: its gradient against finite differences, proper rows, the
// recovery of a known table (better than add-one when data is sparse, and
// closer as the sample grows), empty cells filled from their neighbours, the
// theta tie, the cross-validated choice of priors, and reproducibility.
#include "tables/table_fit.h"

#include <cmath>
#include <algorithm>
#include <iostream>
#include <map>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "tables/estimate_table.h"
#include "tables/synthetic_table.h"

namespace actsee::tables {
namespace {

// Mean over rows of KL(truth || estimate).
double MeanKl(const TableData& truth, const std::vector<double>& estimate) {
  const int n = truth.num_types();
  double kl = 0.0;
  for (std::size_t r = 0; r < truth.num_rows(); ++r) {
    for (int u = 0; u < n; ++u) {
      const double p = truth.probabilities[r * n + u];
      if (p > 0.0) kl += p * std::log(p / estimate[r * n + u]);
    }
  }
  return kl / static_cast<double>(truth.num_rows());
}

TableShape ShapeOf(const TableData& t) { return {t.num_types(), t.theta_levels, t.occlusion_levels}; }

// The demo table mixed with 3% uniform, so every entry can be sampled.
TableData Truth() { return SyntheticTable(core::Catalog::Default(), core::Shelf{}, 10, 0.03); }

TEST(TableFitTest, GradientMatchesFiniteDifferences) {
  const TableShape shape{3, 4, 3};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  SoftCounts counts;
  counts.shape = shape;
  counts.soft.resize(shape.rows() * 3);
  for (double& v : counts.soft) v = u(rng) < 1.0 ? 0.0 : u(rng);
  counts.clusters.assign(shape.rows(), 1);
  FitOptions options;
  options.priors = {0.7, 1.3, 0.4};
  options.ridge = 0.05;
  options.tie_theta = {false, true, false};
  const TableObjective objective(counts, options);
  ASSERT_EQ(objective.NumParameters(), (4 * 3 + 3 + 4 * 3) * 3);
  std::vector<double> z(objective.NumParameters());
  std::normal_distribution<double> normal(0.0, 1.5);
  for (double& v : z) v = normal(rng);
  std::vector<double> gradient(z.size());
  objective.Evaluate(z.data(), gradient.data());
  const double h = 1e-6;
  for (std::size_t i = 0; i < z.size(); ++i) {
    std::vector<double> plus = z, minus = z;
    plus[i] += h;
    minus[i] -= h;
    const double numeric =
        (objective.Evaluate(plus.data(), nullptr) - objective.Evaluate(minus.data(), nullptr)) /
        (2 * h);
    EXPECT_NEAR(gradient[i], numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << "parameter " << i;
  }
}

TEST(TableFitTest, WithoutPriorsTheFitIsTheMaximumLikelihoodRow) {
  const TableShape shape{3, 1, 1};
  SoftCounts counts;
  counts.shape = shape;
  counts.soft = {60.0, 30.0, 10.0};
  counts.clusters = {100};
  FitOptions options;
  options.priors = {0.0, 0.0, 0.0};
  options.ridge = 1e-9;
  const FitResult fit = FitTable(counts, options);
  EXPECT_TRUE(fit.converged) << fit.termination;
  EXPECT_NEAR(fit.probabilities[0], 0.6, 1e-5);
  EXPECT_NEAR(fit.probabilities[1], 0.3, 1e-5);
  EXPECT_NEAR(fit.probabilities[2], 0.1, 1e-5);
}

TEST(TableFitTest, RecoversAKnownTableCloserAsTheSampleGrowsAndBeatsAddOne) {
  const TableData truth = Truth();
  FitOptions options;
  double previous = 1e9;
  for (double per_row : {2.0, 20.0, 200.0}) {
    std::mt19937_64 rng(5);
    const std::vector<CalibrationCluster> clusters =
        SimulateCalibration(truth, per_row, true, 50, rng);
    const SoftCounts counts = AccumulateSoftCounts(clusters, ShapeOf(truth));
    const FitResult fit = FitTable(counts, options);
    EXPECT_TRUE(fit.converged) << fit.termination;
    const double kl_fit = MeanKl(truth, fit.probabilities);
    const double kl_add_one = MeanKl(truth, AddOneTable(counts));
    RecordProperty("kl_fit_" + std::to_string(static_cast<int>(per_row)), std::to_string(kl_fit));
    std::cout << "per_row " << per_row << ": KL fit " << kl_fit << ", add-one " << kl_add_one
              << "\n";
    EXPECT_LT(kl_fit, previous);
    // The tolerance shrinks with the sample: roughly (T - 1) / (2 N) for a
    // row fitted alone, and the priors only help.
    EXPECT_LT(kl_fit, 2.5 / per_row) << "per_row " << per_row;
    if (per_row <= 20.0) {
      EXPECT_LT(kl_fit, 0.5 * kl_add_one) << "per_row " << per_row;
    }
    previous = kl_fit;
  }
}

TEST(TableFitTest, EveryRowIsAProperDistribution) {
  const TableData truth = Truth();
  std::mt19937_64 rng(9);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 1.0, true, 20, rng);
  const SoftCounts counts = AccumulateSoftCounts(clusters, ShapeOf(truth));
  FitOptions options;
  options.tie_theta = {false, false, false, true, false, true};
  const FitResult fit = FitTable(counts, options);
  for (std::size_t r = 0; r < counts.shape.rows(); ++r) {
    double sum = 0.0;
    for (int u = 0; u < 6; ++u) {
      const double p = fit.probabilities[r * 6 + u];
      EXPECT_TRUE(std::isfinite(p) && p > 0.0);
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // The tied cylinders have one row per occlusion level.
  const TableShape& s = counts.shape;
  for (int h = 1; h < 10; ++h) {
    for (int u = 0; u < 6; ++u) {
      EXPECT_EQ(fit.probabilities[s.RowIndex(3, h, 4) * 6 + u],
                fit.probabilities[s.RowIndex(3, 0, 4) * 6 + u]);
    }
  }
}

TEST(TableFitTest, AnEmptyCellTakesTheValueItsNeighboursImply) {
  const TableData truth = Truth();
  std::mt19937_64 rng(21);
  std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 400, false, 40, rng);
  // Empty three cells: one inside (green_block, theta 3, occlusion 4), one at
  // the edge of the occlusion axis and one across the theta wrap-around.
  auto empty = [](const CalibrationCluster& c) {
    return (c.true_type == 4 && c.theta_level == 3 && c.occlusion_level == 4) ||
           (c.true_type == 2 && c.theta_level == 5 && c.occlusion_level == 9) ||
           (c.true_type == 1 && c.theta_level == 0 && c.occlusion_level == 2);
  };
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(), empty), clusters.end());
  const SoftCounts counts = AccumulateSoftCounts(clusters, ShapeOf(truth));
  const FitResult fit = FitTable(counts, FitOptions{});
  for (auto [t, h, o] : {std::tuple{4, 3, 4}, std::tuple{2, 5, 9}, std::tuple{1, 0, 2}}) {
    ASSERT_EQ(counts.clusters[counts.shape.RowIndex(t, h, o)], 0u);
    const std::size_t r = counts.shape.RowIndex(t, h, o);
    for (int u = 0; u < 6; ++u) {
      // The truth is linear in occlusion and constant over theta here, so the
      // neighbours imply the true row.
      EXPECT_NEAR(fit.probabilities[r * 6 + u], truth.Row(t, h, o)[u], 0.04)
          << "cell (" << t << ", " << h << ", " << o << "), t' " << u;
    }
  }
}

TEST(TableFitTest, CrossValidationBeatsAddOneOnHeldOutScenes) {
  const TableData truth = Truth();
  std::mt19937_64 rng(4);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 3.0, true, 60, rng);
  CrossValidationOptions cv;
  cv.folds = 4;
  cv.seed = 8;
  cv.sweeps = 1;
  const CrossValidationResult result =
      ChoosePriorStrengths(clusters, ShapeOf(truth), FitOptions{}, cv);
  EXPECT_EQ(result.folds, 4);
  EXPECT_GT(result.fits, 4);
  EXPECT_GT(result.best_heldout, result.add_one_heldout + 0.05);
  for (const auto& [priors, score] : result.tried) EXPECT_LE(score, result.best_heldout);
  std::cout << "held-out fit " << result.best_heldout << ", add-one " << result.add_one_heldout
            << ", priors " << result.best.occlusion << " " << result.best.theta << " "
            << result.best.pooling << "\n";
}

TEST(TableFitTest, ScenesNeverStraddleFoldsAndFoldsDependOnTheSeed) {
  const TableData truth = Truth();
  std::mt19937_64 rng(2);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 2.0, false, 25, rng);
  const std::vector<int> a = AssignSceneFolds(clusters, 5, 1);
  std::map<std::int64_t, int> fold_of_scene;
  std::vector<int> scenes_per_fold(5, 0);
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    auto [it, inserted] = fold_of_scene.emplace(clusters[i].scene_id, a[i]);
    if (inserted) ++scenes_per_fold[a[i]];
    EXPECT_EQ(it->second, a[i]);
  }
  EXPECT_EQ(scenes_per_fold, std::vector<int>(5, 5));
  EXPECT_EQ(AssignSceneFolds(clusters, 5, 1), a);
  EXPECT_NE(AssignSceneFolds(clusters, 5, 2), a);
}

TEST(TableFitTest, RefusesCrossValidationOnOneScene) {
  const TableData truth = Truth();
  std::mt19937_64 rng(2);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 1.0, false, 1, rng);
  EXPECT_THROW(ChoosePriorStrengths(clusters, ShapeOf(truth), FitOptions{}, {}), InputError);
}

TEST(TableFitTest, SameInputsAndSeedGiveTheSameTableBytes) {
  const TableData truth = Truth();
  std::mt19937_64 rng(13);
  std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 2.0, true, 30, rng);
  clusters[5].merged = true;
  EstimateOptions options;
  options.cv.folds = 3;
  options.cv.sweeps = 1;
  options.cv.occlusion_grid = {0.3, 3.0};
  options.cv.theta_grid = {0.3, 3.0};
  options.cv.pooling_grid = {0.0, 0.3};
  EstimateReport report;
  const TableData a = EstimateTable(clusters, truth.type_names, 10, 10, options, &report);
  const TableData b = EstimateTable(clusters, truth.type_names, 10, 10, options, nullptr);
  EXPECT_EQ(EncodeTable(a), EncodeTable(b));
  EXPECT_EQ(report.merged_left_out, 1u);
  EXPECT_EQ(report.clusters_used, clusters.size() - 1);
  EXPECT_EQ(a.provenance.at("kind"), "fit");
  EXPECT_EQ(a.provenance.at("fit.cv_folds"), "3");
  EXPECT_EQ(a.provenance.at("fit.merged_left_out"), "1");
  std::uint64_t total = 0;
  for (std::uint32_t c : a.counts) total += c;
  EXPECT_EQ(total, clusters.size() - 1);
  EXPECT_TRUE(ValidateTable(a).empty()) << ValidateTable(a);
}

}  // namespace
}  // namespace actsee::tables
