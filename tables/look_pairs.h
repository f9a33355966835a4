// Repeated looks at the calibration set's views (docs/tables.md, "Look
// concentration"): each datagen scene rendered again with fresh lighting and
// sensor noise, as the perception loop re-renders at every look, and
// classified by the SVM; the views EstimateConcentrationFromPairs takes.
// Look 1 of scene k is the datagen scene (seed, k) itself, so with the
// calibration run's seed it is the calibration set's scene. A scene's
// result depends only on (seed, scene id): the same for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "datagen/config.h"
#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "tables/concentration.h"
#include "tables/soft_counts.h"

namespace actsee::tables {

struct LookPairOptions {
  std::int64_t scenes = 0;  // scenes 0..scenes-1 of the run
  int looks = 2;            // renders per scene, >= 2
  int threads = 1;          // core::ParallelFor's threads (0: all cores)
  // Scenes done so far, from the worker threads (never two calls at once).
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

struct LookPairs {
  // Look 1's samples of every scene (ClustersFromDataset's order within a
  // scene: its cluster rows, then its missed objects), in scene order.
  std::vector<CalibrationCluster> look1;
  // Every object whose every look has a non-merged sample (a cluster matched
  // to it, or none: "not seen"; a look with several clusters of the object
  // takes their mean vector), in scene and object order; view_scene[i] is
  // view i's scene.
  std::vector<RepeatedView> views;
  std::vector<std::int64_t> view_scene;
  std::int64_t objects = 0;
  std::int64_t merged_only = 0;  // objects left out: a look of merged clusters only
  std::int64_t split_looks = 0;  // looks of an object with several clusters
};

// Scenes 0..options.scenes-1 of the datagen run (world, config, seed), each
// rendered options.looks times. @throws InputError for options out of range.
LookPairs RenderLookPairs(const datagen::World& world, const datagen::DatagenConfig& config,
                          std::uint64_t seed, const models::ColourSvm& svm, const TableShape& shape,
                          const LookPairOptions& options);

// The same for the calibration dataset's own run: its world and datagen
// config from its root attributes (catalog_json, shelf_json, camera_json,
// config_yaml, seed), options.scenes capped at its total_scenes. Look 1 of
// every scene the dataset holds among them must reproduce its rows (the
// clusters' and missed objects' type, theta, cell and merged flag, in
// order). @throws InputError naming the file and the attribute that cannot
// be re-rendered, or the first scene whose look 1 differs (another build
// or renderer); each says that `--look-pair-scenes 0` fits without
// re-rendering.
LookPairs RenderCalibrationLookPairs(const datagen::Dataset& calibration,
                                     const models::ColourSvm& svm, const TableShape& shape,
                                     const LookPairOptions& options);

}  // namespace actsee::tables
