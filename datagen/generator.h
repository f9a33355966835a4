// The whole datagen chain (docs/design.md section 4): sample a scene, render it,
// apply the sensor model, segment, match clusters to objects, compute the
// features and labels, and collect the rows of many scenes (threads, shards)
// into a dataset. A scene's rows depend only on (seed, scene id).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/region_occlusion.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "datagen/config.h"
#include "datagen/dataset.h"
#include "datagen/features.h"
#include "datagen/renderer.h"
#include "datagen/scene_sampler.h"
#include "datagen/segmentation.h"
#include "datagen/world_json.h"  // the world as the dataset stores it

namespace actsee::datagen {

struct World {
  core::Catalog catalog = core::Catalog::Default();
  core::Shelf shelf;
  core::Camera camera;
};

// Everything the chain made of one scene.
struct SceneSample {
  core::Scene scene;
  Lighting lighting;
  Frame frame;  // after the sensor model (instance image: ground truth)
  Segmentation segmentation;
  std::vector<int> cluster_object;  // object index per cluster, -1: shelf only
  std::vector<std::uint8_t> cluster_merged;
  std::vector<double> occlusion_ratios;  // core's eq. 2, per object
  // core's occlusion per colour region through the renderer's camera
  // (core::RegionOcclusions), per object.
  std::vector<core::RegionOcclusion> region_occlusions;
  std::vector<std::uint8_t> object_matched;  // 1: some cluster is matched to it
  int missed = 0;                            // objects no cluster is matched to
};

// One per thread; shares the (read-only) renderer.
class SceneGenerator {
 public:
  SceneGenerator(const Renderer& renderer, const DatagenConfig& config);
  // With a copy of `sampler` (copies share its occluder templates, so the
  // threads of a run build them once).
  SceneGenerator(const Renderer& renderer, const DatagenConfig& config,
                 const SceneSampler& sampler);

  // Scene `scene_id` of the run seeded `seed`: sampled and processed.
  void Generate(std::uint64_t seed, std::int64_t scene_id, SceneSample* out);
  // The chain for a given scene (lighting and noise drawn from rng).
  void Process(const core::Scene& scene, std::mt19937_64& rng, SceneSample* out);
  // Appends the sample's cluster rows, its scene row and (when `missed` is
  // given) a missed-object row for each object no cluster was matched to.
  void AppendRows(const SceneSample& sample, std::int64_t scene_id, ClusterTable* clusters,
                  SceneTable* scenes, MissedTable* missed = nullptr) const;

  // The observation cell of object `object` of the sample (its type's scheme).
  int CellOf(const SceneSample& sample, int object) const;

  // The stages alone (the benchmark times them).
  const Renderer& renderer() const { return renderer_; }

 private:
  const Renderer& renderer_;
  const DatagenConfig& config_;
  SceneSampler sampler_;
  Segmenter segmenter_;
  FeatureExtractor features_;
};

// Scene ids [begin, end) of shard `index` of `count` over `total` scenes:
// contiguous, in order, covering [0, total) exactly once.
std::pair<std::int64_t, std::int64_t> ShardRange(std::int64_t total, int index, int count);

struct RunSpec {
  std::uint64_t seed = 1;
  std::int64_t total_scenes = 0;
  int shard_index = 0;
  int shard_count = 1;
  int threads = 1;
};

// Generates the shard's scenes on run.threads threads (core::ParallelFor);
// progress(done, total) is called from the worker threads, never two calls at
// once. Rows are in scene-id order whatever the thread count.
Dataset GenerateDataset(const World& world, const DatagenConfig& config, const RunSpec& run,
                        const std::function<void(std::int64_t, std::int64_t)>& progress = {});

}  // namespace actsee::datagen
