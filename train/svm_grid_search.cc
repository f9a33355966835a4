// The grid search: every (grid point, fold) pair is one independent libsvm
// fit without probabilities, so they run on worker threads and are gathered
// by index, which keeps the result independent of the thread count. The
// folds are the out-of-fold targets' scene-grouped ones (train/out_of_fold.h).
#include "train/svm_grid_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/error.h"
#include "core/parallel_for.h"
#include "train/out_of_fold.h"

namespace actsee::train {
namespace {

std::vector<double> Axis(double begin, double end, double step) {
  std::vector<double> out;
  for (int i = 0;; ++i) {
    const double v = begin + i * step;
    if (v > end + 1e-9) break;
    out.push_back(v);
  }
  return out;
}

// True when a beats b: more correct, then smaller C, then smaller gamma.
bool Better(const GridPoint& a, const GridPoint& b) {
  if (a.correct != b.correct) return a.correct > b.correct;
  if (a.log2_c != b.log2_c) return a.log2_c < b.log2_c;
  return a.log2_gamma < b.log2_gamma;
}

struct Folds {
  std::vector<std::vector<float>> train_histograms;
  std::vector<std::vector<std::int32_t>> train_types;
  std::vector<std::vector<std::size_t>> held_out;
};

// What every fit of the search reads.
struct GridData {
  const std::vector<float>& histograms;
  int width;
  const std::vector<std::int32_t>& types;
  int num_types;
  const SvmGridOptions& options;
  Folds folds;
};

void CheckGridInput(const std::vector<float>& histograms, int width,
                    const std::vector<std::int32_t>& types,
                    const std::vector<std::int64_t>& scene_ids, const SvmGridOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("SVM grid search: " + why);
  if (width <= 0 || histograms.size() != types.size() * static_cast<std::size_t>(width)) {
    throw InputError(fmt::format("SVM grid search: histogram: expected {} x {} values, got {}",
                                 types.size(), width, histograms.size()));
  }
  if (scene_ids.size() != types.size()) {
    throw InputError(fmt::format("SVM grid search: scene_id: expected one per row ({}), got {}",
                                 types.size(), scene_ids.size()));
  }
  const std::set<std::int64_t> scenes(scene_ids.begin(), scene_ids.end());
  if (scenes.size() < static_cast<std::size_t>(options.folds)) {
    throw InputError(fmt::format("SVM grid search: {} scenes cannot make {} folds grouped by scene",
                                 scenes.size(), options.folds));
  }
}

// Fold k's training rows (every row not in fold k) and its held-out rows.
Folds SplitFolds(const std::vector<float>& histograms, int width,
                 const std::vector<std::int32_t>& types, const std::vector<int>& fold, int folds) {
  Folds f;
  f.train_histograms.resize(folds);
  f.train_types.resize(folds);
  f.held_out.resize(folds);
  for (std::size_t r = 0; r < types.size(); ++r) {
    for (int k = 0; k < folds; ++k) {
      if (fold[r] == k) {
        f.held_out[k].push_back(r);
      } else {
        f.train_histograms[k].insert(f.train_histograms[k].end(), histograms.begin() + r * width,
                                     histograms.begin() + (r + 1) * width);
        f.train_types[k].push_back(types[r]);
      }
    }
  }
  return f;
}

// Held-out rows of fold k that an SVM at grid point p, fitted on the other
// folds, classifies right.
int CorrectOnFold(const GridData& d, const GridPoint& p, int k) {
  const bool linear = d.options.kernel == models::SvmKernel::kLinear;
  models::ColourSvmOptions o;
  o.kernel = d.options.kernel;
  o.log2_c = p.log2_c;
  o.log2_gamma = linear ? 0.0 : p.log2_gamma;
  o.probability = false;
  o.min_max_scaling = d.options.min_max_scaling;
  o.class_weights = d.options.class_weights;
  o.tolerance = d.options.tolerance;
  const Folds& f = d.folds;
  int right = 0;
  // A training fold may hold a single class when a class is rarer than the
  // folds: then every held-out row of another class is an error.
  const std::set<std::int32_t> present(f.train_types[k].begin(), f.train_types[k].end());
  if (present.size() >= 2) {
    const models::ColourSvm svm =
        models::ColourSvm::Fit(f.train_histograms[k], d.width, f.train_types[k], d.num_types, o);
    for (std::size_t r : f.held_out[k])
      right += svm.Predict(d.histograms.data() + r * d.width) == d.types[r];
  } else {
    for (std::size_t r : f.held_out[k]) right += present.count(d.types[r]) > 0;
  }
  return right;
}

// Scores every point over every fold (one fit per (point, fold), on the
// threads, gathered by index) and appends them to result->points.
void EvaluatePoints(const GridData& d, std::vector<GridPoint> points, const std::string& stage,
                    SvmGridResult* result) {
  const int folds = d.options.folds;
  const std::int64_t total = static_cast<std::int64_t>(points.size()) * folds;
  std::vector<int> correct(static_cast<std::size_t>(total), 0);
  core::ParallelFor(
      total, d.options.threads,
      [&](int, std::int64_t task) {
        correct[static_cast<std::size_t>(task)] = CorrectOnFold(
            d, points[static_cast<std::size_t>(task / folds)], static_cast<int>(task % folds));
      },
      [&](std::int64_t done, std::int64_t all) {
        if (d.options.progress)
          d.options.progress(static_cast<int>(done), static_cast<int>(all), stage);
      });
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].stage = stage;
    points[i].rows = result->rows;
    for (int k = 0; k < folds; ++k) points[i].correct += correct[i * folds + k];
    result->points.push_back(points[i]);
  }
}

GridPoint BestOf(const std::vector<GridPoint>& points) {
  GridPoint best = points.front();
  for (const GridPoint& p : points) {
    if (Better(p, best)) best = p;
  }
  return best;
}

std::vector<GridPoint> CoarseGrid(const SvmGridOptions& options) {
  const bool linear = options.kernel == models::SvmKernel::kLinear;
  std::vector<GridPoint> coarse;
  const std::vector<double> gammas =
      linear ? std::vector<double>{0.0}
             : Axis(options.log2_gamma_begin, options.log2_gamma_end, options.log2_gamma_step);
  for (double c : Axis(options.log2_c_begin, options.log2_c_end, options.log2_c_step)) {
    for (double g : gammas) coarse.push_back(GridPoint{c, g, "", 0, 0});
  }
  return coarse;
}

// The fine grid around `centre`, less the points already scored and those
// outside [-30, 30].
std::vector<GridPoint> FineGrid(const GridPoint& centre, const std::vector<GridPoint>& scored,
                                const SvmGridOptions& options) {
  const bool linear = options.kernel == models::SvmKernel::kLinear;
  std::vector<GridPoint> fine;
  const std::vector<double> offsets =
      Axis(-options.fine_radius, options.fine_radius, options.fine_step);
  for (double dc : offsets) {
    for (double dg : linear ? std::vector<double>{0.0} : offsets) {
      const double c = centre.log2_c + dc;
      const double g = centre.log2_gamma + dg;
      if (c < -30 || c > 30 || g < -30 || g > 30) continue;
      const bool seen = std::any_of(scored.begin(), scored.end(), [&](const GridPoint& p) {
        return std::abs(p.log2_c - c) < 1e-9 && std::abs(p.log2_gamma - g) < 1e-9;
      });
      if (!seen) fine.push_back(GridPoint{c, g, "", 0, 0});
    }
  }
  return fine;
}

}  // namespace

bool SvmGridOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (folds < 2 || folds > 100)
    return fail(fmt::format("folds: must be in [2, 100], got {}", folds));
  if (!(log2_c_step > 0) || !(log2_c_end >= log2_c_begin)) {
    return fail("log2_c range: expected begin <= end and step > 0");
  }
  if (!(log2_gamma_step > 0) || !(log2_gamma_end >= log2_gamma_begin)) {
    return fail("log2_gamma range: expected begin <= end and step > 0");
  }
  if (!(fine_step > 0) || !(fine_radius >= 0))
    return fail("fine grid: expected step > 0 and radius >= 0");
  if (threads < 1) return fail(fmt::format("threads: must be >= 1, got {}", threads));
  return true;
}

SvmGridResult SearchSvmGrid(const std::vector<float>& histograms, int width,
                            const std::vector<std::int32_t>& types,
                            const std::vector<std::int64_t>& scene_ids, int num_types,
                            const SvmGridOptions& options) {
  CheckGridInput(histograms, width, types, scene_ids, options);
  SvmGridResult result;
  result.folds = options.folds;
  result.rows = static_cast<int>(types.size());
  result.fold = SceneGroupedFolds(scene_ids, options.folds, options.seed);
  const GridData d{histograms, width,
                   types,      num_types,
                   options,    SplitFolds(histograms, width, types, result.fold, options.folds)};
  EvaluatePoints(d, CoarseGrid(options), "coarse", &result);
  result.best = BestOf(result.points);
  if (options.fine) {
    std::vector<GridPoint> fine = FineGrid(result.best, result.points, options);
    if (!fine.empty()) EvaluatePoints(d, std::move(fine), "fine", &result);
    result.best = BestOf(result.points);
  }
  return result;
}

std::string GridToJson(const SvmGridResult& grid, const SvmGridOptions& options) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const GridPoint& p : grid.points) {
    points.push_back({{"stage", p.stage},
                      {"log2_c", p.log2_c},
                      {"log2_gamma", p.log2_gamma},
                      {"cv_accuracy", p.cv_accuracy()},
                      {"correct", p.correct}});
  }
  nlohmann::ordered_json out = {
      {"kernel", models::SvmKernelName(options.kernel)},
      {"min_max_scaling", options.min_max_scaling},
      {"folds", grid.folds},
      {"folds_grouped_by", "scene_id"},
      {"rows", grid.rows},
      {"seed", options.seed},
      {"coarse",
       {{"log2_c", {options.log2_c_begin, options.log2_c_end, options.log2_c_step}},
        {"log2_gamma",
         {options.log2_gamma_begin, options.log2_gamma_end, options.log2_gamma_step}}}},
      {"fine", options.fine ? nlohmann::ordered_json{{"radius", options.fine_radius},
                                                     {"step", options.fine_step}}
                            : nlohmann::ordered_json(nullptr)},
      {"best",
       {{"log2_c", grid.best.log2_c},
        {"log2_gamma", grid.best.log2_gamma},
        {"cv_accuracy", grid.best.cv_accuracy()}}},
      {"points", points}};
  return out.dump(2) + "\n";
}

}  // namespace actsee::train
