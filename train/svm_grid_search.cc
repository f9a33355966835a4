// The grid search: every (grid point, fold) pair is one independent libsvm
// fit without probabilities, so they run on worker threads and are gathered
// by index, which keeps the result independent of the thread count. The
// folds are the out-of-fold targets' scene-grouped ones (train/out_of_fold.h).
#include "train/svm_grid_search.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "train/out_of_fold.h"
#include "train/workers.h"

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

}  // namespace

bool SvmGridOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (folds < 2 || folds > 100) return fail(fmt::format("folds: must be in [2, 100], got {}", folds));
  if (!(log2_c_step > 0) || !(log2_c_end >= log2_c_begin)) {
    return fail("log2_c range: expected begin <= end and step > 0");
  }
  if (!(log2_gamma_step > 0) || !(log2_gamma_end >= log2_gamma_begin)) {
    return fail("log2_gamma range: expected begin <= end and step > 0");
  }
  if (!(fine_step > 0) || !(fine_radius >= 0)) return fail("fine grid: expected step > 0 and radius >= 0");
  if (threads < 1) return fail(fmt::format("threads: must be >= 1, got {}", threads));
  return true;
}

SvmGridResult SearchSvmGrid(const std::vector<float>& histograms, int width, const std::vector<std::int32_t>& types,
                            const std::vector<std::int64_t>& scene_ids, int num_types,
                            const SvmGridOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("SVM grid search: " + why);
  if (width <= 0 || histograms.size() != types.size() * static_cast<std::size_t>(width)) {
    throw InputError(fmt::format("SVM grid search: histogram: expected {} x {} values, got {}", types.size(), width,
                                 histograms.size()));
  }
  if (scene_ids.size() != types.size()) {
    throw InputError(fmt::format("SVM grid search: scene_id: expected one per row ({}), got {}", types.size(),
                                 scene_ids.size()));
  }
  const std::set<std::int64_t> scenes(scene_ids.begin(), scene_ids.end());
  if (scenes.size() < static_cast<std::size_t>(options.folds)) {
    throw InputError(fmt::format("SVM grid search: {} scenes cannot make {} folds grouped by scene", scenes.size(),
                                 options.folds));
  }
  const std::vector<int> fold = SceneGroupedFolds(scene_ids, options.folds, options.seed);
  Folds f;
  f.train_histograms.resize(options.folds);
  f.train_types.resize(options.folds);
  f.held_out.resize(options.folds);
  for (std::size_t r = 0; r < types.size(); ++r) {
    for (int k = 0; k < options.folds; ++k) {
      if (fold[r] == k) {
        f.held_out[k].push_back(r);
      } else {
        f.train_histograms[k].insert(f.train_histograms[k].end(), histograms.begin() + r * width,
                                     histograms.begin() + (r + 1) * width);
        f.train_types[k].push_back(types[r]);
      }
    }
  }
  const bool linear = options.kernel == models::SvmKernel::kLinear;

  SvmGridResult result;
  result.folds = options.folds;
  result.rows = static_cast<int>(types.size());
  result.fold = fold;
  std::mutex progress_mutex;

  auto evaluate = [&](std::vector<GridPoint> points, const std::string& stage) {
    const int total = static_cast<int>(points.size()) * options.folds;
    std::vector<int> correct(total, 0);
    std::atomic<int> next{0};
    int done = 0;
    auto work = [&] {
      for (int task = next++; task < total; task = next++) {
        const GridPoint& p = points[task / options.folds];
        const int k = task % options.folds;
        models::ColourSvmOptions o;
        o.kernel = options.kernel;
        o.log2_c = p.log2_c;
        o.log2_gamma = linear ? 0.0 : p.log2_gamma;
        o.probability = false;
        o.min_max_scaling = options.min_max_scaling;
        o.class_weights = options.class_weights;
        o.tolerance = options.tolerance;
        int right = 0;
        // A training fold may hold a single class when a class is rarer than
        // the folds: then every held-out row of another class is an error.
        std::set<std::int32_t> present(f.train_types[k].begin(), f.train_types[k].end());
        if (present.size() >= 2) {
          const models::ColourSvm svm = models::ColourSvm::Fit(f.train_histograms[k], width, f.train_types[k],
                                                               num_types, o);
          for (std::size_t r : f.held_out[k]) right += svm.Predict(histograms.data() + r * width) == types[r];
        } else {
          for (std::size_t r : f.held_out[k]) right += present.count(types[r]) > 0;
        }
        correct[task] = right;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          options.progress(++done, total, stage);
        }
      }
    };
    internal::RunOnThreads(options.threads, work);
    for (std::size_t i = 0; i < points.size(); ++i) {
      points[i].stage = stage;
      points[i].rows = result.rows;
      for (int k = 0; k < options.folds; ++k) points[i].correct += correct[i * options.folds + k];
      result.points.push_back(points[i]);
    }
  };

  std::vector<GridPoint> coarse;
  const std::vector<double> gammas =
      linear ? std::vector<double>{0.0} : Axis(options.log2_gamma_begin, options.log2_gamma_end, options.log2_gamma_step);
  for (double c : Axis(options.log2_c_begin, options.log2_c_end, options.log2_c_step)) {
    for (double g : gammas) coarse.push_back(GridPoint{c, g, "", 0, 0});
  }
  evaluate(coarse, "coarse");
  auto pick = [&result] {
    GridPoint best = result.points.front();
    for (const GridPoint& p : result.points) {
      if (Better(p, best)) best = p;
    }
    return best;
  };
  result.best = pick();
  if (options.fine) {
    const GridPoint centre = result.best;
    std::vector<GridPoint> fine;
    const std::vector<double> offsets = Axis(-options.fine_radius, options.fine_radius, options.fine_step);
    for (double dc : offsets) {
      for (double dg : linear ? std::vector<double>{0.0} : offsets) {
        const double c = centre.log2_c + dc;
        const double g = centre.log2_gamma + dg;
        if (c < -30 || c > 30 || g < -30 || g > 30) continue;
        const bool seen = std::any_of(result.points.begin(), result.points.end(), [&](const GridPoint& p) {
          return std::abs(p.log2_c - c) < 1e-9 && std::abs(p.log2_gamma - g) < 1e-9;
        });
        if (!seen) fine.push_back(GridPoint{c, g, "", 0, 0});
      }
    }
    if (!fine.empty()) evaluate(fine, "fine");
    result.best = pick();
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
        {"log2_gamma", {options.log2_gamma_begin, options.log2_gamma_end, options.log2_gamma_step}}}},
      {"fine", options.fine ? nlohmann::ordered_json{{"radius", options.fine_radius}, {"step", options.fine_step}}
                            : nlohmann::ordered_json(nullptr)},
      {"best",
       {{"log2_c", grid.best.log2_c}, {"log2_gamma", grid.best.log2_gamma}, {"cv_accuracy", grid.best.cv_accuracy()}}},
      {"points", points}};
  return out.dump(2) + "\n";
}

}  // namespace actsee::train
