// Perception in the loop (docs/design.md section 7, "Episodes"): the
// observation of a step made by the real perception pipeline instead of the
// table. The true scene is rendered with sensor noise (datagen), segmented
// into clusters, each cluster classified by the colour SVM with its observed
// type t' sampled from the SVM's distribution (as the paper does), placed by
// the position regressor and snapped to the grid, and the clusters are
// associated with the tracked objects by the Hungarian algorithm on
// distance. Segmentation failures (a merge, a split, a missed object) are
// detected from what the robot sees, and counted against the ground truth.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "datagen/config.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "planner/object_search.h"

namespace actsee::perception {

// What to do when the robot sees that segmentation failed (a cluster too
// large for any one object: two objects merged into one cluster).
enum class FailurePolicy {
  // The paper's behaviour: the episode ends, unsuccessful.
  kFail,
  // The suggested remedy: the suspect cluster's type observation is thrown
  // away (its object keeps its posterior this step), the others are used.
  kRecover,
};
const char* FailurePolicyName(FailurePolicy policy);  // "fail", "recover"

struct PerceptionOptions {
  // A cluster farther than this from every tracked object stays unmatched.
  double association_gate_cm = 6.0;
  // A cluster whose extent along y exceeds the widest catalog footprint by
  // this much holds more than one object.
  double merge_extent_margin_cm = 1.5;
  // An object counts as missed (ground truth) when at least this fraction
  // of it is visible and no cluster belongs to it.
  double missed_visible_fraction = 0.2;
  FailurePolicy on_failure = FailurePolicy::kRecover;
  bool keep_frame = false;  // keep the camera image (for pictures)
  bool IsValid(std::string* why) const;
};

struct PerceivedCluster {
  std::vector<int> pixels;     // image indices
  std::vector<double> p_type;  // the SVM's distribution over catalog types
  int observed_type = -1;      // catalog type t' sampled from p_type
  double x_cm = 0, y_cm = 0;   // regressed centre
  int i = 0, j = 0;            // snapped to the grid
  double extent_y_cm = 0;
  int tracked = -1;              // associated tracked object, -1: none
  bool suspected_merge = false;  // robot-side: too large for one object
  int true_object = -1;          // ground truth: tracked index of its majority object
  bool true_merged = false;      // ground truth: spans two objects
};

// Counts of one observation. Ground truth (merges, splits, misses,
// association errors) is for the benchmark only: the planner never sees it.
struct PerceptionCounts {
  int merges = 0;              // clusters spanning two objects
  int splits = 0;              // extra clusters of one object
  int misses = 0;              // visible objects with no cluster
  int association_errors = 0;  // clusters given to another tracked object
  int detected_merges = 0;     // robot-side
  int unmatched_clusters = 0;  // robot-side
  bool any_failure() const { return merges + splits + misses > 0; }
};

struct Perception {
  // Per tracked object: the table type t' of its cluster; planner::kNotSeen
  // when it is on the shelf and no cluster was matched to it;
  // planner::kNoReading when it is off the shelf, or its cluster is a
  // suspected merge (whose reading is thrown away).
  std::vector<int> observed_table_types;
  std::vector<PerceivedCluster> clusters;
  PerceptionCounts counts;
  datagen::Frame frame;  // filled when options.keep_frame
};

class PerceptionObserver {
 public:
  // `config` gives the lighting, sensor, segmentation and feature settings
  // (datagen's); the models' feature spec must match it.
  // @throws InputError when the models do not fit the config or catalog.
  PerceptionObserver(const planner::ObjectSearchModel& model, const core::Camera& camera,
                     datagen::DatagenConfig config, models::ColourSvm svm,
                     models::PositionRegressor position, PerceptionOptions options = {});
  // Loads the SVM and regressor of a model directory (`actsee train`).
  // @throws InputError naming the file of a missing or unfit model.
  static PerceptionObserver Load(const planner::ObjectSearchModel& model,
                                 const core::Camera& camera, datagen::DatagenConfig config,
                                 const std::string& model_dir, PerceptionOptions options = {});
  ~PerceptionObserver();
  PerceptionObserver(PerceptionObserver&&) noexcept;
  PerceptionObserver& operator=(PerceptionObserver&&) = delete;

  // Observes the true world state. Deterministic for the rng's state.
  Perception Observe(const planner::SearchState& world, std::mt19937_64& rng);

  const PerceptionOptions& options() const { return options_; }
  const core::Camera& camera() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PerceptionOptions options_;
};

// The scene of a state (objects still on the shelf) and, per scene object,
// its tracked index.
core::Scene SceneOfState(const planner::ObjectSearchModel& model, const planner::SearchState& state,
                         std::vector<int>* tracked_of_object);

}  // namespace actsee::perception
