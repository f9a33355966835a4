// Cross-validated grid search over log2 C and log2 gamma for the colour SVM,
// as the libsvm guide recommends (Hsu, Chang and Lin, "A practical guide to
// support vector classification", section 3.2): a coarse grid over
// C = 2^-5 .. 2^15 and gamma = 2^-15 .. 2^3 in steps of 2^2, then a fine grid
// around the best point. Searched without probability estimates (they cost
// an inner 5-fold fit each and do not change the decision); deterministic
// for a seed, whatever the thread count. The folds are grouped by scene
// (SceneGroupedFolds, as for the out-of-fold targets): the clusters of one
// scene share lighting, noise and occluders, and split across folds they
// would score a point on near-copies of its training rows.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "models/colour_svm.h"

namespace actsee::train {

struct SvmGridOptions {
  models::SvmKernel kernel = models::SvmKernel::kRbf;
  bool min_max_scaling = true;  // see ColourSvmOptions
  int folds = 5;
  bool fine = true;  // coarse, then fine around the best coarse point
  double log2_c_begin = -5, log2_c_end = 15, log2_c_step = 2;
  double log2_gamma_begin = -15, log2_gamma_end = 3, log2_gamma_step = 2;
  double fine_radius = 2.0;  // the fine grid spans best +- radius (log2 units)
  double fine_step = 0.5;
  std::vector<double> class_weights;  // per type id; empty: all 1
  double tolerance = 1e-3;
  int threads = 1;
  std::uint64_t seed = 1;  // the fold assignment (of scenes)
  // Called after each fit (from worker threads, serialised): fits done, total
  // fits of the current stage, stage name ("coarse" or "fine").
  std::function<void(int done, int total, const std::string& stage)> progress;

  bool IsValid(std::string* why) const;  // names the offending field
};

struct GridPoint {
  double log2_c = 0;
  double log2_gamma = 0;  // 0 and meaningless for the linear kernel
  std::string stage;      // "coarse" or "fine"
  int correct = 0;        // held-out rows classified correctly, over all folds
  int rows = 0;
  double cv_accuracy() const { return rows > 0 ? static_cast<double>(correct) / rows : 0.0; }
};

struct SvmGridResult {
  std::vector<GridPoint> points;  // coarse first, then fine
  GridPoint best;                 // highest accuracy; ties: smaller C, then smaller gamma
  int folds = 0;
  int rows = 0;
  std::vector<int> fold;  // the held-out fold of each row
};

// scene_ids[r] is row r's scene; every scene's rows are held out together.
// @throws InputError on invalid options or data: fewer scenes than folds, a
// scene id per row missing (a class smaller than the number of folds is
// allowed; a single class is not).
SvmGridResult SearchSvmGrid(const std::vector<float>& histograms, int width,
                            const std::vector<std::int32_t>& types,
                            const std::vector<std::int64_t>& scene_ids, int num_types,
                            const SvmGridOptions& options);

// The grid as JSON (every point, the best, the settings) and as a PNG
// heatmap (log2 C across, log2 gamma up, colour = CV accuracy).
std::string GridToJson(const SvmGridResult& grid, const SvmGridOptions& options);
std::string GridHeatmapPng(const SvmGridResult& grid, models::SvmKernel kernel);

}  // namespace actsee::train
