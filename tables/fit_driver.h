// The one table-fit driver behind `actsee tables fit`, the pipeline's
// tables-fit stage and the Python module's fit_table: read the calibration
// dataset and the colour SVM, check they belong together, fit the table
// (docs/tables.md), record its provenance and write it atomically.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/catalog.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "tables/estimate_table.h"

namespace actsee::tables {

// What the driver is doing when it reports progress.
enum class FitPhase {
  kClassifying,      // the SVM over the calibration clusters
  kLookPairs,        // re-rendering the calibration run's scenes (look_pair_progress)
  kFitting,          // cross-validation (if asked) and the final fit begin
  kCrossValidation,  // one more fit of the cross-validation done
};

// `tables fit --look-pair-scenes`'s default.
inline constexpr std::int64_t kDefaultLookPairScenes = 10000;

struct FitDriverOptions {
  std::string data_path;   // calibration dataset (HDF5), never the SVM's training set
  std::string models_dir;  // model directory holding the colour SVM (with probabilities)
  std::string out_path;    // the table (.ptab), written atomically; empty: not written
  // The names the provenance records for the dataset and the model
  // directory (calibration.path, model.directory); empty: the paths above.
  std::string data_name;
  std::string models_name;
  std::uint64_t seed = 1;        // the cross-validation's folds over scenes
  int folds = 5;                 // 2..100
  bool cross_validate = true;    // false: the default prior strengths
  bool tie_round_theta = false;  // one row per occlusion level for round shapes
  // The look concentration from repeated looks at scenes 0..N-1 of the
  // calibration run, re-rendered from the dataset's attributes
  // (tables/look_pairs.h; capped at its total_scenes). 0: from the
  // calibration samples' spread across views, biased low by each render's
  // noise; the fallback for data no renderer can repeat.
  std::int64_t look_pair_scenes = kDefaultLookPairScenes;
  int threads = 1;  // the re-rendering's worker threads (the table does not depend on it)
  // The confusable weights (tables/confusable.h); the groups are the
  // catalog's shape classes of two or more types (core::ShapeClassOf).
  ConfusableOptions confusable;
  // Called from the calling thread; `fits` counts the cross-validation's
  // fits so far (0 in the other phases). Empty: no progress.
  std::function<void(FitPhase phase, int fits)> progress;
  // Scenes re-rendered so far, from the worker threads (never two at once).
  std::function<void(std::int64_t done, std::int64_t total)> look_pair_progress;
  bool IsValid(std::string* why) const;  // names the violated field
};

struct FitDriverResult {
  ObservationTable table;        // with its provenance, as written
  EstimateReport report;         // clusters used, merged left out, cv, the final fit
  datagen::Dataset calibration;  // the dataset read (its clusters and missed objects)
};

// The world is the catalog and shelf the table is for: the model's types
// must be the catalog's and the dataset's. The provenance holds
// EstimateTable's keys and calibration.{path, content_hash, clusters,
// merged_left_out, missed_objects, seed}, model.{directory, manifest_hash,
// training_content_hash} and fit.concentration_look_pair_scenes (the scenes
// re-rendered; 0: across views) (tables/FORMAT.md).
// @throws InputError for invalid options (naming the field), an unreadable
// or malformed dataset or model directory, the SVM's own training data, an
// SVM without probability estimates, type names that differ between the
// dataset, the model and the catalog, a dataset of another camera's region
// cells, a dataset whose run cannot be re-rendered or whose re-rendered
// scenes differ from its rows (with look_pair_scenes > 0), or an output
// that cannot be written. Nothing is written on failure.
FitDriverResult FitTableFromFiles(const FitDriverOptions& options, const core::Catalog& catalog,
                                  const core::Shelf& shelf);

}  // namespace actsee::tables
