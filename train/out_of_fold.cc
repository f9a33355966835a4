// Scene-grouped folds and the out-of-fold fits: one independent fit per
// fold, run on worker threads and gathered by fold, so the predictions do not
// depend on the thread count.
#include "train/out_of_fold.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "core/error.h"
#include "core/parallel_for.h"

namespace actsee::train {
namespace {

// Runs fit_fold(k) for every fold on up to `threads` workers; a fold's
// exception is rethrown here (core::ParallelFor).
void ForEachFold(int folds, const OutOfFoldOptions& options,
                 const std::function<void(int)>& fit_fold) {
  core::ParallelFor(
      folds, options.threads, [&](int, std::int64_t k) { fit_fold(static_cast<int>(k)); },
      [&](std::int64_t done, std::int64_t all) {
        if (options.progress) options.progress(static_cast<int>(done), static_cast<int>(all));
      });
}

template <typename Prediction>
OutOfFold<Prediction> Assign(const datagen::ClusterTable& table,
                             const std::vector<std::size_t>& rows,
                             const OutOfFoldOptions& options) {
  if (options.threads < 1)
    throw InputError(fmt::format("threads: must be >= 1, got {}", options.threads));
  std::vector<std::int64_t> scenes;
  scenes.reserve(rows.size());
  for (std::size_t r : rows) scenes.push_back(table.scene_id[r]);
  OutOfFold<Prediction> out;
  out.rows = rows;
  out.fold = SceneGroupedFolds(scenes, options.folds, options.seed);
  out.predicted.resize(rows.size());
  out.folds = options.folds;
  return out;
}

}  // namespace

std::vector<int> SceneGroupedFolds(const std::vector<std::int64_t>& scene_ids, int folds,
                                   std::uint64_t seed) {
  if (folds < 2) throw InputError(fmt::format("folds: must be >= 2, got {}", folds));
  std::map<std::int64_t, int> rows_of_scene;
  for (std::int64_t s : scene_ids) ++rows_of_scene[s];
  if (rows_of_scene.size() < static_cast<std::size_t>(folds)) {
    throw InputError(
        fmt::format("folds: {} folds grouped by scene need at least {} scenes, the data has {}",
                    folds, folds, rows_of_scene.size()));
  }
  std::vector<std::int64_t> order;
  for (const auto& [scene, n] : rows_of_scene) order.push_back(scene);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::size_t> size(folds, 0);
  std::map<std::int64_t, int> fold_of_scene;
  for (std::int64_t scene : order) {
    const int k = static_cast<int>(std::min_element(size.begin(), size.end()) - size.begin());
    fold_of_scene[scene] = k;
    size[k] += rows_of_scene[scene];
  }
  std::vector<int> fold;
  fold.reserve(scene_ids.size());
  for (std::int64_t s : scene_ids) fold.push_back(fold_of_scene[s]);
  return fold;
}

OutOfFold<int> PredictColourSvmOutOfFold(const datagen::ClusterTable& table,
                                         const std::vector<std::size_t>& rows, int num_types,
                                         const models::ColourSvmOptions& fit,
                                         const OutOfFoldOptions& options) {
  OutOfFold<int> out = Assign<int>(table, rows, options);
  const std::size_t w = table.spec.histogram_size();
  models::ColourSvmOptions o = fit;
  o.probability = false;
  ForEachFold(out.folds, options, [&](int k) {
    std::vector<float> h;
    std::vector<std::int32_t> y;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (out.fold[i] == k) continue;
      const std::size_t r = rows[i];
      h.insert(h.end(), table.histogram.begin() + r * w, table.histogram.begin() + (r + 1) * w);
      y.push_back(table.type[r]);
    }
    const std::set<std::int32_t> present(y.begin(), y.end());
    if (present.size() < 2) {
      const int only = present.empty() ? 0 : *present.begin();
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (out.fold[i] == k) out.predicted[i] = only;
      }
      return;
    }
    const models::ColourSvm svm = models::ColourSvm::Fit(h, static_cast<int>(w), y, num_types, o);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (out.fold[i] == k) out.predicted[i] = svm.Predict(table.histogram.data() + rows[i] * w);
    }
  });
  return out;
}

OutOfFold<models::PositionCm> PredictPositionOutOfFold(const datagen::ClusterTable& table,
                                                       const std::vector<std::size_t>& rows,
                                                       const models::PositionRegressorOptions& fit,
                                                       const OutOfFoldOptions& options) {
  OutOfFold<models::PositionCm> out = Assign<models::PositionCm>(table, rows, options);
  const std::vector<float> features = models::PositionRegressor::Features(table);
  const std::size_t width = models::PositionRegressor::FeatureWidth(table.spec);
  ForEachFold(out.folds, options, [&](int k) {
    std::vector<std::size_t> train_rows;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (out.fold[i] != k) train_rows.push_back(rows[i]);
    }
    const models::PositionRegressor model = models::PositionRegressor::Fit(table, train_rows, fit);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (out.fold[i] == k) out.predicted[i] = model.Predict(features.data() + rows[i] * width);
    }
  });
  return out;
}

}  // namespace actsee::train
