// The MAP fit: its gradient against finite differences, proper rows, the
// recovery of a known table (better than add-one when data is sparse, and
// closer as the sample grows), empty cells filled from their neighbours, the
// theta tie, the cross-validated choice of priors, reproducibility, and a
// Ceres failure reported as an internal error.
#include "tables/table_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/error.h"
#include "core/region_occlusion.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "models/model_provenance.h"
#include "planner/synthetic_table.h"
#include "tables/calibration_input.h"
#include "tables/estimate_table.h"
#include "tables/synthetic_table.h"
#include "tests/support/bad_world_json.h"
#include "tests/support/error_of.h"

namespace actsee::tables {
namespace {

// Mean over rows of KL(truth || estimate).
double MeanKl(const ObservationTable& truth, const std::vector<double>& estimate) {
  const int k = truth.row_size();  // the types, then "not seen"
  double kl = 0.0;
  for (std::size_t r = 0; r < truth.num_rows(); ++r) {
    for (int u = 0; u < k; ++u) {
      const double p = truth.probabilities()[r * k + u];
      if (p > 0.0) kl += p * std::log(p / estimate[r * k + u]);
    }
  }
  return kl / static_cast<double>(truth.num_rows());
}

TableShape ShapeOf(const ObservationTable& t) {
  return TableShape(t.schemes(), t.theta_levels(), t.whole_levels(), t.region_levels());
}

// The demo table mixed with 3% uniform, so every entry can be sampled.
ObservationTable Truth() {
  planner::SyntheticTableOptions options;
  options.floor = 0.03;
  return planner::MakeSyntheticTable(core::Catalog::Default(), core::Shelf{}.theta_levels, options);
}

TEST(TableFitTest, GradientMatchesFiniteDifferences) {
  const TableShape shape{3, 4, 3};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  SoftCounts counts;
  counts.shape = shape;
  counts.soft.resize(shape.rows() * shape.outcomes());
  for (double& v : counts.soft) v = u(rng) < 1.0 ? 0.0 : u(rng);
  counts.clusters.assign(shape.rows(), 1);
  FitOptions options;
  options.priors = {0.7, 1.3, 0.4};
  options.ridge = 0.05;
  options.tie_theta = {false, true, false};
  const TableObjective objective(counts, options);
  ASSERT_EQ(objective.NumParameters(), (4 * 3 + 3 + 4 * 3) * 4);  // 3 types + not seen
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
  const TableShape shape{3, 1, 1};  // three rows, one per true type
  SoftCounts counts;
  counts.shape = shape;
  counts.soft = {60.0, 30.0, 10.0, 0.0, 5.0, 5.0, 80.0, 10.0, 0.0, 0.0, 0.0, 0.0};
  counts.clusters = {100, 100, 0};
  FitOptions options;
  options.priors = {0.0, 0.0, 0.0};
  options.ridge = 1e-9;
  const FitResult fit = FitTable(counts, options);
  EXPECT_TRUE(fit.converged) << fit.termination;
  EXPECT_NEAR(fit.probabilities[0], 0.6, 1e-4);
  EXPECT_NEAR(fit.probabilities[1], 0.3, 1e-4);
  EXPECT_NEAR(fit.probabilities[2], 0.1, 1e-4);
  EXPECT_NEAR(fit.probabilities[3], 0.0, 1e-4);  // never "not seen"
  EXPECT_NEAR(fit.probabilities[6], 0.8, 1e-4);
  EXPECT_NEAR(fit.probabilities[7], 0.1, 1e-4);        // "not seen" 10 of 100
  EXPECT_NEAR(fit.probabilities[8], 1.0 / 4.0, 1e-6);  // no data: uniform
}

// The fit's inputs are checked before it runs (ValidateClusters: every
// probability finite, non-negative, summing to 1), so a Ceres failure is
// not the user's data: it is an internal error (std::runtime_error, exit 3,
// docs/design.md section 9), never an InputError. A NaN count, which no
// checked input gives, makes Ceres fail.
TEST(TableFitTest, ACeresFailureIsAnInternalErrorNotAnInputError) {
  const TableShape shape{3, 1, 1};
  SoftCounts counts;
  counts.shape = shape;
  counts.soft.assign(shape.rows() * shape.outcomes(), 1.0);
  counts.soft[5] = std::nan("");
  counts.clusters = {4, 4, 4};
  try {
    FitTable(counts, FitOptions{});
    ADD_FAILURE() << "a NaN count was fitted";
  } catch (const InputError& e) {
    ADD_FAILURE() << "a Ceres failure was reported as an input error: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Ceres failed"), std::string::npos) << e.what();
  }
  // The check before the fit turns the same NaN, from a sample, into an
  // input error naming the sample and the field.
  std::vector<CalibrationCluster> clusters(1);
  clusters[0].probabilities = {0.5, std::nan(""), 0.5};
  try {
    ValidateClusters(clusters, shape);
    ADD_FAILURE() << "a NaN probability passed the check";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("calibration cluster 0"), std::string::npos) << e.what();
  }
}

TEST(TableFitTest, RecoversAKnownTableCloserAsTheSampleGrowsAndBeatsAddOne) {
  const ObservationTable truth = Truth();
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
  const ObservationTable truth = Truth();
  std::mt19937_64 rng(9);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 1.0, true, 20, rng);
  const SoftCounts counts = AccumulateSoftCounts(clusters, ShapeOf(truth));
  FitOptions options;
  options.tie_theta = {false, false, false, true, false, true};
  const FitResult fit = FitTable(counts, options);
  for (std::size_t r = 0; r < counts.shape.rows(); ++r) {
    double sum = 0.0;
    for (int u = 0; u < 7; ++u) {  // the types and "not seen"
      const double p = fit.probabilities[r * 7 + u];
      EXPECT_TRUE(std::isfinite(p) && p > 0.0);
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // The tied cylinders have one row per occlusion level.
  const TableShape& s = counts.shape;
  for (int h = 1; h < 10; ++h) {
    for (int u = 0; u < 6; ++u) {
      EXPECT_EQ(fit.probabilities[s.RowIndex(3, h, 4) * 7 + u],
                fit.probabilities[s.RowIndex(3, 0, 4) * 7 + u]);
    }
  }
}

TEST(TableFitTest, AnEmptyCellTakesTheValueItsNeighboursImply) {
  const ObservationTable truth = Truth();
  std::mt19937_64 rng(21);
  std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 400, false, 40, rng);
  // Empty three cells: one inside (green_block, theta 3, occlusion 4), one at
  // the edge of the occlusion axis and one across the theta wrap-around.
  auto empty = [](const CalibrationCluster& c) {
    return (c.true_type == 4 && c.theta_level == 3 && c.cell == 4) ||
           (c.true_type == 2 && c.theta_level == 5 && c.cell == 9) ||
           (c.true_type == 1 && c.theta_level == 0 && c.cell == 2);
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
      EXPECT_NEAR(fit.probabilities[r * 7 + u], truth.Row(t, h, o)[u], 0.04)
          << "cell (" << t << ", " << h << ", " << o << "), t' " << u;
    }
  }
}

// A known table with region cells for the two-tone boxes and a "not seen"
// probability that grows with the occlusion (a smooth rule, so that the
// smoothing prior does not bias it): P(not seen) = 0.3 * (mean level of the
// cell's regions, or its whole level, over the largest level).
ObservationTable NotSeenTruth() {
  const core::Catalog catalog = core::Catalog::Default();
  const TableShape shape = ShapeForCatalog(catalog, 10);
  ObservationTable truth(catalog.Names(), shape.schemes, 10);
  for (int t = 0; t < truth.num_types(); ++t) {
    for (int h = 0; h < 10; ++h) {
      for (int c = 0; c < truth.cells(t); ++c) {
        const auto levels = core::CellLevels(truth.scheme(t), c);
        const double depth = truth.scheme(t) == core::CellScheme::kRegions
                                 ? (levels[0] + levels[1]) / 6.0
                                 : levels[0] / 9.0;
        std::vector<float> row(7, 0.0f);
        row[6] = static_cast<float>(0.3 * depth);
        for (int u = 0; u < 6; ++u) row[u] = (1.0f - row[6]) * (u == t ? 0.75f : 0.05f);
        truth.SetRow(t, h, c, row);
      }
    }
  }
  return truth;
}

TEST(TableFitTest, FittedNotSeenProbabilityMatchesTheCountedMisses) {
  const ObservationTable truth = NotSeenTruth();
  std::mt19937_64 rng(31);
  const std::vector<CalibrationCluster> samples = SimulateCalibration(truth, 150, false, 40, rng);
  EstimateOptions options;
  options.cross_validate = false;
  EstimateReport report;
  const ObservationTable fit =
      EstimateTable(samples, truth.type_names(), ShapeOf(truth), options, &report);
  EXPECT_GT(report.missed_used, 0u);
  // Counted misses per row, against the fitted P(not seen) and the truth.
  const TableShape shape = ShapeOf(truth);
  std::vector<int> missed(shape.rows(), 0), total(shape.rows(), 0);
  for (const CalibrationCluster& c : samples) {
    const std::size_t r = shape.RowIndex(c.true_type, c.theta_level, c.cell);
    ++total[r];
    missed[r] += c.missed ? 1 : 0;
  }
  double error_counted = 0.0, error_truth = 0.0;
  for (int t = 0; t < fit.num_types(); ++t) {
    for (int h = 0; h < 10; ++h) {
      for (int c = 0; c < fit.cells(t); ++c) {
        const std::size_t r = shape.RowIndex(t, h, c);
        ASSERT_EQ(total[r], 150);
        const double counted = missed[r] / 150.0;
        const double fitted = fit.NotSeenProbability(t, h, c);
        // One row's count has a standard error of at most 0.04: 4 of them.
        EXPECT_NEAR(fitted, counted, 0.15) << t << " " << h << " " << c;
        error_counted += std::abs(fitted - counted);
        error_truth += std::abs(fitted - truth.NotSeenProbability(t, h, c));
      }
    }
  }
  const double rows = static_cast<double>(shape.rows());
  // With 150 samples a row the default priors leave each row near its own
  // count (measured: mean |fit - count| 0.005, mean |fit - truth| 0.019,
  // the counts' own sampling error).
  EXPECT_LT(error_counted / rows, 0.015);
  EXPECT_LT(error_truth / rows, 0.03);
  EXPECT_EQ(fit.provenance().at("fit.missed_objects_used"), std::to_string(report.missed_used));
}

TEST(TableFitTest, CrossValidationBeatsAddOneOnHeldOutScenes) {
  const ObservationTable truth = Truth();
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
  const ObservationTable truth = Truth();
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
  const ObservationTable truth = Truth();
  std::mt19937_64 rng(2);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 1.0, false, 1, rng);
  EXPECT_THROW(ChoosePriorStrengths(clusters, ShapeOf(truth), FitOptions{}, {}), InputError);
}

TEST(TableFitTest, SameInputsAndSeedGiveTheSameTableBytes) {
  const ObservationTable truth = Truth();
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
  const ObservationTable a =
      EstimateTable(clusters, truth.type_names(), ShapeOf(truth), options, &report);
  const ObservationTable b =
      EstimateTable(clusters, truth.type_names(), ShapeOf(truth), options, nullptr);
  EXPECT_EQ(EncodeTable(a), EncodeTable(b));
  EXPECT_EQ(report.merged_left_out, 1u);
  EXPECT_EQ(report.clusters_used, clusters.size() - 1);
  EXPECT_EQ(a.provenance().at("kind"), "fit");
  EXPECT_EQ(a.provenance().at("fit.cv_folds"), "3");
  EXPECT_EQ(a.provenance().at("fit.merged_left_out"), "1");
  std::uint64_t total = 0;
  for (std::uint32_t c : a.counts()) total += c;
  EXPECT_EQ(total, clusters.size() - 1);
  EXPECT_TRUE(ValidateTable(a).empty()) << ValidateTable(a);
}

TEST(TableFitTest, EstimateWithoutCrossValidationTiesTheCylindersWhenAsked) {
  const core::Catalog catalog = core::Catalog::Default();
  const ObservationTable truth = Truth();
  std::mt19937_64 rng(17);
  const std::vector<CalibrationCluster> clusters = SimulateCalibration(truth, 2.0, true, 1, rng);
  EstimateOptions options;
  options.cross_validate = false;  // one scene: no folds, the default priors
  for (const core::ObjectType& type : catalog.types()) {
    options.fit.tie_theta.push_back(type.shape == core::Shape::kCylinder);
  }
  const ObservationTable table =
      EstimateTable(clusters, truth.type_names(), ShapeOf(truth), options, nullptr);
  EXPECT_EQ(table.provenance().at("fit.theta_tied_types"), "pink_cylinder,purple_cup");
  EXPECT_EQ(table.provenance().count("fit.cv_folds"), 0u);
  const int cup = *catalog.Find("purple_cup");
  const int block = *catalog.Find("orange_block");
  bool block_varies = false;
  for (int h = 1; h < 10; ++h) {
    for (int u = 0; u < 6; ++u) {
      EXPECT_EQ(table.Row(cup, h, 6)[u], table.Row(cup, 0, 6)[u]);
      block_varies = block_varies || table.Row(block, h, 6)[u] != table.Row(block, 0, 6)[u];
    }
  }
  EXPECT_TRUE(block_varies);
}

TEST(CalibrationInput, ARelativeTrainingPathIsJudgedByContentNotByName) {
  // The pipeline records run-relative names: another run's calibration file
  // of the same name is not its training set, while an absolute name and
  // an equal content hash each still are. models::CheckNotTrainingData is
  // the one guard, which tables fit and evaluate both call.
  using actsee::models::CheckNotTrainingData;
  using actsee::models::TrainingDataMatch;
  actsee::datagen::Dataset calibration;
  calibration.path = "data/train/train.h5";
  calibration.content_hash = "fnv1a64:0000000000000001";
  actsee::models::ModelProvenance model;
  model.training_data.path = "data/train/train.h5";
  model.training_data.content_hash = "fnv1a64:0000000000000002";
  EXPECT_NO_THROW(CheckNotTrainingData(calibration, model, "SVM", "do this"));
  EXPECT_EQ(TrainingDataMatch(calibration, model, "SVM"), "");

  const std::string absolute =
      (std::filesystem::temp_directory_path() / "actsee_train.h5").string();
  calibration.path = absolute;
  model.training_data.path = absolute;
  const std::string same = actsee::testing::ErrorOf(
      [&] { CheckNotTrainingData(calibration, model, "position regressor", "do this"); });
  EXPECT_EQ(same, absolute +
                      ": this is the file the position regressor was trained on "
                      "(training_data.path " +
                      absolute + "); do this");

  calibration.path = "data/calibration/calibration.h5";
  model.training_data.path = "data/train/train.h5";
  model.training_data.content_hash = calibration.content_hash;
  const std::string hash =
      actsee::testing::ErrorOf([&] { CheckNotTrainingData(calibration, model, "SVM", "do this"); });
  EXPECT_EQ(hash,
            "data/calibration/calibration.h5: content hash fnv1a64:0000000000000001 equals the "
            "SVM's training data (data/train/train.h5); do this");
  calibration.content_hash.clear();  // a dataset without a hash matches no model's
  model.training_data.content_hash.clear();
  EXPECT_EQ(TrainingDataMatch(calibration, model, "SVM"), "");
}

TEST(CalibrationInput, RefusesRegionCellsOfAnotherCameraNamingTheFileAndField) {
  const core::Catalog catalog = core::Catalog::Default();  // two-tone boxes: region cells
  datagen::Dataset d;
  d.path = "calib.h5";
  d.camera_json = datagen::CameraJson(core::Camera{});  // the reference camera, every key
  EXPECT_NO_THROW(CheckRegionCellsCamera(d, catalog));
  d.camera_json = testing::CameraJsonWith([](nlohmann::json& j) { j["fx"] = 600; });
  EXPECT_NO_THROW(CheckRegionCellsCamera(d, catalog));  // intrinsics change no ratio
  d.camera_json = testing::CameraJsonWith([](nlohmann::json& j) {
    j["position_cm"] = {84, 17, 25};
    j["pitch_deg"] = 12;
  });
  try {
    CheckRegionCellsCamera(d, catalog);
    ADD_FAILURE() << "another camera's region cells were accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("calib.h5: /@camera_json"), std::string::npos) << m;
    EXPECT_NE(m.find("(84, 17, 25) cm, yaw 180, pitch 12"), std::string::npos) << m;
    EXPECT_NE(m.find("regenerate"), std::string::npos) << m;
  }
  // A catalog without two-colour types has no region cells to mismatch, and
  // the check does not read the camera at all.
  std::vector<core::ObjectType> single;
  for (const core::ObjectType& t : catalog.types()) {
    if (core::CellSchemeOf(t) == core::CellScheme::kWhole) single.push_back(t);
  }
  EXPECT_NO_THROW(CheckRegionCellsCamera(d, core::Catalog(single)));
  d.camera_json = "not json";
  EXPECT_NO_THROW(CheckRegionCellsCamera(d, core::Catalog(single)));
}

// The camera is read by the one reader of a dataset's camera_json
// (datagen::CameraFromJson), which requires every key: each kind of bad
// value is refused in one line naming the file, the attribute and the key,
// a camera_json that leaves keys out included (no dataset ever did).
TEST(CalibrationInput, RefusesEveryKindOfBadCameraJsonNamingTheFileAttributeAndField) {
  const core::Catalog catalog = core::Catalog::Default();
  datagen::Dataset d;
  d.path = "calib.h5";
  const std::vector<testing::BadCameraJson> cases = testing::BadCameraJsons();
  ASSERT_EQ(cases.size(), 38u);
  for (const testing::BadCameraJson& c : cases) {
    d.camera_json = c.text;
    try {
      CheckRegionCellsCamera(d, catalog);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "calib.h5: /@camera_json: " + c.message) << c.text;
    }
  }
}

TEST(CalibrationInput, RefusesRegionCellsLabelledWithOtherRegionLevels) {
  const core::Catalog catalog = core::Catalog::Default();  // 0 pink_blue, 2 orange_block
  datagen::Dataset d;
  d.path = "calib.h5";
  d.camera_json = datagen::CameraJson(core::Camera{});
  auto add = [&](int type, int cell, float negative_y, float positive_y) {
    d.clusters.type.push_back(type);
    d.clusters.cell.push_back(cell);
    d.clusters.region_ratio.push_back(negative_y);
    d.clusters.region_ratio.push_back(positive_y);
  };
  add(0, 4 * 2 + 0, 0.8f, 0.1f);   // 80% of the pink half hidden: level 2 (n2p0)
  add(0, 4 * 3 + 1, 0.97f, 0.3f);  // n3p1
  add(0, 4 * 3 + 0, 0.95f, 0.0f);  // at an edge, float32 rounding may go either way
  add(2, 7, 0.7f, 0.7f);           // whole cells: the ratios play no part
  EXPECT_NO_THROW(CheckRegionCellsCamera(d, catalog));
  add(0, 4 * 3 + 0, 0.8f, 0.1f);  // the uniform levels of table format 2 called it n3p0
  try {
    CheckRegionCellsCamera(d, catalog);
    ADD_FAILURE() << "a row labelled with other region levels was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("calib.h5: /clusters/cell: row 4"), std::string::npos) << m;
    EXPECT_NE(m.find("make cell n2p0"), std::string::npos) << m;
    EXPECT_NE(m.find("the file says n3p0"), std::string::npos) << m;
    EXPECT_NE(m.find("regenerate it"), std::string::npos) << m;
  }
  d.clusters = {};
  d.missed.type = {1};
  d.missed.cell = {4 * 0 + 3};
  d.missed.region_ratio = {0.0f, 0.8f};
  EXPECT_THROW(CheckRegionCellsCamera(d, catalog), InputError);
}

}  // namespace
}  // namespace actsee::tables
