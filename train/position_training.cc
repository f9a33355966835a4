// TrainPositionRegressor and the evaluation against the centroid baseline.
#include "train/position_training.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/error.h"
#include "core/parallel_for.h"
#include "train/svm_training.h"

namespace actsee::train {
namespace {

double Error(const models::PositionCm& p, const datagen::ClusterTable& t, std::size_t r) {
  return std::hypot(p.x - t.x_cm[r], p.y - t.y_cm[r]);
}

void CheckColumns(const datagen::ClusterTable& t, const char* role) {
  const std::size_t n = t.rows();
  if (n == 0) throw InputError(fmt::format("{} data: clusters: no rows", role));
  auto need = [&](const char* name, std::size_t size, std::size_t expected) {
    if (size != expected) {
      throw InputError(fmt::format("{} data: clusters/{}: expected {} values, got {}", role, name,
                                   expected, size));
    }
  };
  need("x_cm", t.x_cm.size(), n);
  need("y_cm", t.y_cm.size(), n);
  need("merged", t.merged.size(), n);
  need("scene_id", t.scene_id.size(), n);
  need("occlusion_level", t.occlusion_level.size(), n);
  need("occupancy", t.occupancy.size(), n * t.spec.occupancy_size());
  need("geometry", t.geometry.size(), n * t.spec.geometry_dims);
}

}  // namespace

bool PositionTrainingOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (depths.empty() || min_sample_counts.empty())
    return fail("depths/min_sample_counts: must not be empty");
  for (int d : depths) {
    if (d < 1 || d > 25) return fail(fmt::format("depths: each must be in [1, 25], got {}", d));
  }
  for (int m : min_sample_counts) {
    if (m < 1) return fail(fmt::format("min_sample_counts: each must be >= 1, got {}", m));
  }
  if (!(validation_fraction > 0 && validation_fraction < 1)) {
    return fail(fmt::format("validation_fraction: must be in (0, 1), got {}", validation_fraction));
  }
  if (threads < 1) return fail(fmt::format("threads: must be >= 1, got {}", threads));
  return true;
}

PositionTrainingResult TrainPositionRegressor(const datagen::ClusterTable& table,
                                              const PositionTrainingOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("position training: " + why);
  CheckColumns(table, "training");
  const auto start = std::chrono::steady_clock::now();
  PositionTrainingResult result;
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.merged[r] != 0) {
      ++result.merged_left_out;
    } else {
      rows.push_back(r);
    }
  }
  rows = StratifiedSubsample(rows, table.type, options.max_samples, options.seed);
  std::vector<std::int64_t> scenes;
  for (std::size_t r : rows) scenes.push_back(table.scene_id[r]);
  std::sort(scenes.begin(), scenes.end());
  scenes.erase(std::unique(scenes.begin(), scenes.end()), scenes.end());
  if (scenes.size() < 2 || rows.size() < 4) {
    throw InputError(
        fmt::format("training data: {} unmerged clusters from {} scenes: too few to hold out a "
                    "validation split (need 4 clusters from 2 scenes)",
                    rows.size(), scenes.size()));
  }
  std::mt19937_64 rng(options.seed);
  std::shuffle(scenes.begin(), scenes.end(), rng);
  const std::size_t n_val = std::clamp<std::size_t>(
      std::lround(options.validation_fraction * scenes.size()), 1, scenes.size() - 1);
  const std::set<std::int64_t> validation_scenes(scenes.begin(), scenes.begin() + n_val);
  std::vector<std::size_t> fit_rows, val_rows;
  for (std::size_t r : rows)
    (validation_scenes.count(table.scene_id[r]) ? val_rows : fit_rows).push_back(r);
  if (fit_rows.size() < 2 || val_rows.empty()) {
    throw InputError(
        "training data: the validation split by scene left one side empty; give more scenes");
  }
  result.train_rows = fit_rows.size();
  result.validation_rows = val_rows.size();
  for (std::size_t r : val_rows) {
    result.centroid_validation_error_cm +=
        Error(models::PositionRegressor::Centroid(table, r), table, r);
  }
  result.centroid_validation_error_cm /= val_rows.size();

  for (int d : options.depths) {
    for (int m : options.min_sample_counts)
      result.candidates.push_back(PositionCandidate{d, m, 0.0});
  }
  const std::vector<float> features = models::PositionRegressor::Features(table);
  const int width = models::PositionRegressor::FeatureWidth(table.spec);
  const auto score = [&](int, std::int64_t i) {
    PositionCandidate& c = result.candidates[static_cast<std::size_t>(i)];
    models::PositionRegressorOptions o;
    o.max_depth = c.max_depth;
    o.min_sample_count = c.min_sample_count;
    const models::PositionRegressor model = models::PositionRegressor::Fit(table, fit_rows, o);
    double sum = 0;
    for (std::size_t r : val_rows)
      sum += Error(model.Predict(features.data() + r * width), table, r);
    c.validation_error_cm = sum / val_rows.size();
  };
  core::ParallelFor(static_cast<std::int64_t>(result.candidates.size()), options.threads, score,
                    [&](std::int64_t done, std::int64_t all) {
                      if (options.progress)
                        options.progress(static_cast<int>(done), static_cast<int>(all));
                    });
  result.best = result.candidates.front();
  for (const PositionCandidate& c : result.candidates) {
    const bool better = c.validation_error_cm < result.best.validation_error_cm ||
                        (c.validation_error_cm == result.best.validation_error_cm &&
                         (c.max_depth < result.best.max_depth ||
                          (c.max_depth == result.best.max_depth &&
                           c.min_sample_count > result.best.min_sample_count)));
    if (better) result.best = c;
  }
  models::PositionRegressorOptions o;
  o.max_depth = result.best.max_depth;
  o.min_sample_count = result.best.min_sample_count;
  result.model = models::PositionRegressor::Fit(table, rows, o);
  result.rows = rows;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

PositionEvaluation EvaluatePositionRegressor(const models::PositionRegressor& model,
                                             const datagen::ClusterTable& table) {
  CheckColumns(table, "test");
  std::vector<models::PositionCm> predicted = model.Predict(table);
  std::vector<std::size_t> rows(table.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = r;
  return EvaluatePositionPredictions(table, rows, predicted);
}

PositionEvaluation EvaluatePositionPredictions(const datagen::ClusterTable& table,
                                               const std::vector<std::size_t>& rows,
                                               const std::vector<models::PositionCm>& predicted) {
  ACTSEE_DEMAND(rows.size() == predicted.size(),
                "EvaluatePositionPredictions: one prediction per row");
  PositionEvaluation e;
  e.rows.assign(10, 0);
  e.model_error_cm.assign(10, 0);
  e.centroid_error_cm.assign(10, 0);
  e.model_abs_x_cm.assign(10, 0);
  e.model_abs_y_cm.assign(10, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t r = rows[i];
    if (table.merged[r] != 0) continue;
    const int l = std::clamp(table.occlusion_level[r], 0, 9);
    const double m = Error(predicted[i], table, r);
    const double c = Error(models::PositionRegressor::Centroid(table, r), table, r);
    ++e.rows[l];
    e.model_error_cm[l] += m;
    e.centroid_error_cm[l] += c;
    e.model_abs_x_cm[l] += std::abs(predicted[i].x - table.x_cm[r]);
    e.model_abs_y_cm[l] += std::abs(predicted[i].y - table.y_cm[r]);
    if (l <= 2) {
      ++e.rows_levels_0_2;
      e.model_error_levels_0_2_cm += m;
      e.centroid_error_levels_0_2_cm += c;
    }
  }
  for (int l = 0; l < 10; ++l) {
    if (e.rows[l] == 0) continue;
    e.model_error_cm[l] /= e.rows[l];
    e.centroid_error_cm[l] /= e.rows[l];
    e.model_abs_x_cm[l] /= e.rows[l];
    e.model_abs_y_cm[l] /= e.rows[l];
  }
  if (e.rows_levels_0_2 > 0) {
    e.model_error_levels_0_2_cm /= e.rows_levels_0_2;
    e.centroid_error_levels_0_2_cm /= e.rows_levels_0_2;
  }
  return e;
}

std::string PositionEvaluationToJson(const PositionEvaluation& e) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (int l = 0; l < 10; ++l) {
    if (e.rows[l] == 0) continue;
    levels.push_back({{"occlusion_level", l},
                      {"rows", e.rows[l]},
                      {"model_error_cm", e.model_error_cm[l]},
                      {"centroid_error_cm", e.centroid_error_cm[l]},
                      {"model_abs_x_cm", e.model_abs_x_cm[l]},
                      {"model_abs_y_cm", e.model_abs_y_cm[l]}});
  }
  nlohmann::ordered_json out = {{"error", "mean Euclidean distance in the shelf's x-y plane, cm"},
                                {"levels_0_2",
                                 {{"rows", e.rows_levels_0_2},
                                  {"model_error_cm", e.model_error_levels_0_2_cm},
                                  {"centroid_error_cm", e.centroid_error_levels_0_2_cm},
                                  {"target_cm", 1.0}}},
                                {"by_occlusion_level", levels}};
  return out.dump(2) + "\n";
}

std::string FormatPositionTargets(const PositionEvaluation& e, const std::string& source) {
  std::string s;
  if (e.rows_levels_0_2 > 0) {
    s += fmt::format(
        "target: mean error <= 1.0 cm at occlusion levels 0-2: {:.3f} cm over {} {} clusters "
        "(centroid {:.3f} cm): {}\n",
        e.model_error_levels_0_2_cm, e.rows_levels_0_2, source, e.centroid_error_levels_0_2_cm,
        e.model_error_levels_0_2_cm <= 1.0 ? "met" : "NOT met");
  } else {
    s += "target: mean error <= 1.0 cm at occlusion levels 0-2: no such clusters in the data\n";
  }
  bool beats = true;
  s += "level  rows  trees_cm  centroid_cm\n";
  for (int l = 0; l < 10; ++l) {
    if (e.rows[l] == 0) continue;
    s += fmt::format("{:>5}  {:>4}  {:>8.3f}  {:>11.3f}\n", l, e.rows[l], e.model_error_cm[l],
                     e.centroid_error_cm[l]);
    if (e.rows[l] >= 50 && !(e.model_error_cm[l] < e.centroid_error_cm[l])) beats = false;
  }
  s += fmt::format("target: below the centroid baseline at every level with >= 50 clusters: {}\n",
                   beats ? "met" : "NOT met");
  return s;
}

}  // namespace actsee::train
