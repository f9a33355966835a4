// The perception observer: datagen's render/noise/segment chain, the
// models' SVM and regressor, the planner's Hungarian association.
#include "perception/observer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "datagen/features.h"
#include "datagen/renderer.h"
#include "planner/hungarian.h"

namespace actsee::perception {
namespace {

constexpr double kNoMatch = 1e9;  // cost of a pairing beyond the gate

int Snap(double cm, double cell_cm, int cells) {
  const int c = static_cast<int>(std::floor(cm / cell_cm));
  return std::clamp(c, 0, cells - 1);
}

// Hungarian association of the clusters with the tracked objects on the
// snapped cell centres, with a dummy column per tracked object and a dummy
// row per cluster so that pairs beyond the gate stay unmatched: sets each
// matched cluster's `tracked`.
void AssociateClusters(const planner::SearchState& world, const core::Shelf& shelf, double gate,
                       std::vector<PerceivedCluster>* clusters) {
  std::vector<int> present;
  for (int o = 0; o < world.num_objects; ++o) {
    if (world.objects[o].present) present.push_back(o);
  }
  const int n_t = static_cast<int>(present.size());
  const int n_c = static_cast<int>(clusters->size());
  std::vector<std::vector<double>> cost(n_t + n_c, std::vector<double>(n_t + n_c, kNoMatch));
  for (int r = 0; r < n_t; ++r) {
    const planner::TrackedObject& t = world.objects[present[r]];
    const double tx = shelf.CellCentreXCm(t.i), ty = shelf.CellCentreYCm(t.j);
    for (int c = 0; c < n_c; ++c) {
      const PerceivedCluster& pc = (*clusters)[c];
      const double d = std::hypot(shelf.CellCentreXCm(pc.i) - tx, shelf.CellCentreYCm(pc.j) - ty);
      if (d <= gate) cost[r][c] = d;
    }
    cost[r][n_c + r] = gate;
  }
  for (int c = 0; c < n_c; ++c) {
    cost[n_t + c][c] = gate;
    for (int r = 0; r < n_t; ++r) cost[n_t + c][n_c + r] = 0.0;
  }
  if (n_t + n_c > 0) {
    const planner::Assignment a = planner::SolveAssignment(cost);
    for (int r = 0; r < n_t; ++r) {
      const int c = a.column_of_row[r];
      if (c < n_c && cost[r][c] < kNoMatch) (*clusters)[c].tracked = present[r];
    }
  }
}

}  // namespace

const char* FailurePolicyName(FailurePolicy policy) {
  return policy == FailurePolicy::kFail ? "fail" : "recover";
}

bool PerceptionOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(association_gate_cm > 0) || !std::isfinite(association_gate_cm)) {
    return fail("association_gate_cm: must be > 0");
  }
  if (!(merge_extent_margin_cm >= 0) || !std::isfinite(merge_extent_margin_cm)) {
    return fail("merge_extent_margin_cm: must be >= 0");
  }
  if (!(missed_visible_fraction >= 0 && missed_visible_fraction <= 1)) {
    return fail("missed_visible_fraction: must be in [0, 1]");
  }
  return true;
}

struct PerceptionObserver::Impl {
  const planner::ObjectSearchModel& model;
  datagen::DatagenConfig config;
  datagen::Renderer renderer;
  datagen::SceneGenerator generator;
  datagen::FeatureExtractor features;
  models::ColourSvm svm;
  models::PositionRegressor position;
  double widest_cm = 0;
  datagen::SceneSample sample;  // reused buffers

  Impl(const planner::ObjectSearchModel& m, const core::Camera& camera, datagen::DatagenConfig c,
       models::ColourSvm s, models::PositionRegressor p)
      : model(m),
        config(std::move(c)),
        renderer(m.catalog(), m.shelf(), camera),
        generator(renderer, config),
        features(config.features),
        svm(std::move(s)),
        position(std::move(p)) {}
};

core::Scene SceneOfState(const planner::ObjectSearchModel& model, const planner::SearchState& state,
                         std::vector<int>* tracked_of_object) {
  core::Scene scene;
  scene.target_type = model.target_type();
  tracked_of_object->clear();
  for (int o = 0; o < state.num_objects; ++o) {
    const planner::TrackedObject& t = state.objects[o];
    if (!t.present) continue;
    core::PlacedObject placed;
    placed.type = t.type;
    placed.pose = core::Pose{t.i, t.j, t.k};
    scene.objects.push_back(placed);
    tracked_of_object->push_back(o);
  }
  return scene;
}

PerceptionObserver::PerceptionObserver(const planner::ObjectSearchModel& model,
                                       const core::Camera& camera, datagen::DatagenConfig config,
                                       models::ColourSvm svm, models::PositionRegressor position,
                                       PerceptionOptions options)
    : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("perception options: " + why);
  const int num_types = static_cast<int>(model.catalog().types().size());
  if (!svm.trained() || !svm.has_probability()) {
    throw InputError("perception: the colour SVM is not trained with probability estimates");
  }
  if (svm.num_types() != num_types) {
    throw InputError("perception: the colour SVM knows " + std::to_string(svm.num_types()) +
                     " types, the catalog has " + std::to_string(num_types));
  }
  if (svm.width() != config.features.histogram_size()) {
    throw InputError("perception: the colour SVM expects histograms of " +
                     std::to_string(svm.width()) + " bins, the datagen config makes " +
                     std::to_string(config.features.histogram_size()));
  }
  if (!position.trained()) throw InputError("perception: the position regressor is not trained");
  if (position.spec() != config.features) {
    throw InputError(
        "perception: the position regressor's feature spec differs from the datagen config's");
  }
  impl_ =
      std::make_unique<Impl>(model, camera, std::move(config), std::move(svm), std::move(position));
  for (int t = 0; t < num_types; ++t) {
    for (int k = 0; k < model.shelf().theta_levels; ++k) {
      impl_->widest_cm = std::max(impl_->widest_cm, model.FootprintAt(t, 0, 0, k).ExtentYCm());
    }
  }
}

PerceptionObserver PerceptionObserver::Load(const planner::ObjectSearchModel& model,
                                            const core::Camera& camera,
                                            datagen::DatagenConfig config,
                                            const std::string& model_dir,
                                            PerceptionOptions options) {
  models::ColourSvm svm = models::ColourSvm::Load(model_dir, config.features);
  models::PositionRegressor position = models::PositionRegressor::Load(model_dir, config.features);
  return PerceptionObserver(model, camera, std::move(config), std::move(svm), std::move(position),
                            options);
}

PerceptionObserver::~PerceptionObserver() = default;
PerceptionObserver::PerceptionObserver(PerceptionObserver&&) noexcept = default;

const core::Camera& PerceptionObserver::camera() const { return impl_->renderer.camera(); }

Perception PerceptionObserver::Observe(const planner::SearchState& world, std::mt19937_64& rng) {
  Impl& im = *impl_;
  const planner::ObjectSearchModel& model = im.model;
  const core::Shelf& shelf = model.shelf();
  std::vector<int> tracked_of_object;
  const core::Scene scene = SceneOfState(model, world, &tracked_of_object);
  im.generator.Process(scene, rng, &im.sample);
  const datagen::SceneSample& s = im.sample;

  Perception out;
  // kNotSeen for an object on the shelf until a cluster shows it, kNoReading
  // for one off the shelf.
  out.observed_table_types.assign(world.num_objects, planner::kNoReading);
  for (int o = 0; o < world.num_objects; ++o) {
    if (world.objects[o].present) out.observed_table_types[o] = planner::kNotSeen;
  }
  const datagen::FeatureSpec& spec = im.config.features;
  std::vector<float> histogram(spec.histogram_size());
  std::vector<float> regressor_row(spec.occupancy_size() + spec.geometry_dims);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
    const datagen::Cluster& cluster = s.segmentation.clusters[c];
    PerceivedCluster pc;
    im.features.Compute(s.frame, s.segmentation, cluster, histogram.data(), regressor_row.data(),
                        regressor_row.data() + spec.occupancy_size());
    pc.p_type = im.svm.PredictProba(histogram.data());
    const double u = unit(rng);
    double cumulative = 0.0;
    pc.observed_type = static_cast<int>(pc.p_type.size()) - 1;
    for (std::size_t t = 0; t < pc.p_type.size(); ++t) {
      cumulative += pc.p_type[t];
      if (u < cumulative) {
        pc.observed_type = static_cast<int>(t);
        break;
      }
    }
    const models::PositionCm p = im.position.Predict(regressor_row.data());
    pc.x_cm = p.x;
    pc.y_cm = p.y;
    pc.i = Snap(p.x, shelf.cell_cm, shelf.cells_x);
    pc.j = Snap(p.y, shelf.cell_cm, shelf.cells_y);
    pc.extent_y_cm = regressor_row[spec.occupancy_size() + datagen::kExtentY];
    const int k = s.cluster_object[c];
    pc.true_object = k >= 0 ? tracked_of_object[k] : -1;
    pc.true_merged = s.cluster_merged[c] != 0;
    if (options_.keep_frame) pc.pixels = cluster.pixels;
    out.clusters.push_back(std::move(pc));
  }

  AssociateClusters(world, shelf, options_.association_gate_cm, &out.clusters);

  // Failure detection (robot-side) and the observations.
  std::vector<int> clusters_of_object(world.num_objects, 0);
  for (PerceivedCluster& pc : out.clusters) {
    if (pc.true_object >= 0) ++clusters_of_object[pc.true_object];
    if (pc.true_merged) ++out.counts.merges;
    if (pc.tracked < 0) {
      ++out.counts.unmatched_clusters;
      pc.suspected_merge = pc.extent_y_cm > im.widest_cm + options_.merge_extent_margin_cm;
    } else {
      const planner::TrackedObject& t = world.objects[pc.tracked];
      const double own = model.FootprintAt(t.type, t.i, t.j, t.k).ExtentYCm();
      pc.suspected_merge = pc.extent_y_cm > own + options_.merge_extent_margin_cm;
      if (pc.true_object >= 0 && pc.true_object != pc.tracked) ++out.counts.association_errors;
    }
    if (pc.suspected_merge) ++out.counts.detected_merges;
    if (pc.tracked >= 0 && pc.observed_type >= 0) {
      // A suspected merge's reading is thrown away (the recover rule): no
      // reading, the object keeps its posterior this step.
      out.observed_table_types[pc.tracked] =
          pc.suspected_merge ? planner::kNoReading : model.TableType(pc.observed_type);
    }
  }
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const int o = tracked_of_object[k];
    if (clusters_of_object[o] > 1) out.counts.splits += clusters_of_object[o] - 1;
    if (clusters_of_object[o] == 0 &&
        s.frame.objects[k].visib_fract >= options_.missed_visible_fraction) {
      ++out.counts.misses;
    }
  }
  if (options_.keep_frame) out.frame = s.frame;
  return out;
}

}  // namespace actsee::perception
