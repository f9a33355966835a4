// The chain and the run: scenes are processed in chunks claimed by worker
// threads; each chunk's rows go to its own slot, and the slots are joined in
// scene order, so the output does not depend on the thread count.
#include "datagen/generator.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "core/error.h"
#include "core/fnv1a.h"
#include "core/occlusion.h"
#include "core/parallel_for.h"
#include "core/version.h"
#include "datagen/dataset_columns.h"
#include "datagen/sensor_model.h"

namespace actsee::datagen {

SceneGenerator::SceneGenerator(const Renderer& renderer, const DatagenConfig& config)
    : renderer_(renderer),
      config_(config),
      sampler_(renderer.catalog(), renderer.shelf(), config.sampler, renderer.camera()),
      segmenter_(renderer.camera(), renderer.shelf(), config.segmentation, renderer.roi()),
      features_(config.features) {}

SceneGenerator::SceneGenerator(const Renderer& renderer, const DatagenConfig& config,
                               const SceneSampler& sampler)
    : renderer_(renderer),
      config_(config),
      sampler_(sampler),
      segmenter_(renderer.camera(), renderer.shelf(), config.segmentation, renderer.roi()),
      features_(config.features) {}

void SceneGenerator::Generate(std::uint64_t seed, std::int64_t scene_id, SceneSample* out) {
  std::mt19937_64 rng(SceneSeed(seed, scene_id));
  const core::Scene scene = sampler_.Sample(rng, SceneStratum(seed, scene_id));
  Process(scene, rng, out);
}

void SceneGenerator::Process(const core::Scene& scene, std::mt19937_64& rng, SceneSample* out) {
  out->scene = scene;
  out->lighting = SampleLighting(config_.lighting, rng);
  renderer_.Render(scene, out->lighting, &out->frame);
  ApplySensorModel(config_.sensor, renderer_.camera(), renderer_.roi(), rng, &out->frame);
  segmenter_.Segment(out->frame, &out->segmentation);
  out->occlusion_ratios = core::OcclusionRatios(scene, renderer_.catalog(), renderer_.shelf());
  out->region_occlusions =
      core::RegionOcclusions(scene, renderer_.catalog(), renderer_.shelf(), renderer_.camera());

  // Match each cluster to the object holding most of its pixels.
  const int n = static_cast<int>(scene.objects.size());
  std::vector<int> counts(n + 1);
  std::vector<std::uint8_t> matched(n, 0);
  out->cluster_object.clear();
  out->cluster_merged.clear();
  for (const Cluster& c : out->segmentation.clusters) {
    std::fill(counts.begin(), counts.end(), 0);
    for (int p : c.pixels) ++counts[out->frame.instance[p]];
    int best = -1, best_count = 0, second_count = 0;
    for (int k = 0; k < n; ++k) {
      const int cnt = counts[k + 1];
      if (cnt > best_count) {
        second_count = best_count;
        best_count = cnt;
        best = k;
      } else if (cnt > second_count) {
        second_count = cnt;
      }
    }
    // Shelf points only (or mostly): not an object.
    if (best < 0 || best_count < counts[0]) {
      out->cluster_object.push_back(-1);
      out->cluster_merged.push_back(0);
      continue;
    }
    const double share = static_cast<double>(second_count) / c.pixels.size();
    out->cluster_object.push_back(best);
    out->cluster_merged.push_back(share >= config_.segmentation.merge_fraction ? 1 : 0);
    matched[best] = 1;
  }
  out->missed = static_cast<int>(std::count(matched.begin(), matched.end(), 0));
  out->object_matched = std::move(matched);
}

int SceneGenerator::CellOf(const SceneSample& s, int object) const {
  const core::ObjectType& type = renderer_.catalog().type(s.scene.objects[object].type);
  return core::ObservationCell(core::CellSchemeOf(type), s.region_occlusions[object]);
}

void SceneGenerator::AppendRows(const SceneSample& s, std::int64_t scene_id, ClusterTable* t,
                                SceneTable* scenes, MissedTable* missed) const {
  const FeatureSpec& spec = features_.spec();
  t->spec = spec;
  int kept = 0, merged = 0, spurious = 0;
  for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
    const int k = s.cluster_object[c];
    if (k < 0) {
      ++spurious;
      continue;
    }
    ++kept;
    merged += s.cluster_merged[c];
    const core::PlacedObject& o = s.scene.objects[k];
    const ObjectPixels& px = s.frame.objects[k];
    t->type.push_back(o.type);
    t->theta_level.push_back(o.pose.k);
    t->occlusion_ratio.push_back(static_cast<float>(s.occlusion_ratios[k]));
    t->occlusion_level.push_back(core::OcclusionLevel(s.occlusion_ratios[k]));
    t->cell.push_back(CellOf(s, k));
    t->region_ratio.push_back(static_cast<float>(s.region_occlusions[k].region[0]));
    t->region_ratio.push_back(static_cast<float>(s.region_occlusions[k].region[1]));
    t->x_cm.push_back(static_cast<float>(renderer_.shelf().CellCentreXCm(o.pose.i)));
    t->y_cm.push_back(static_cast<float>(renderer_.shelf().CellCentreYCm(o.pose.j)));
    t->visib_fract.push_back(static_cast<float>(px.visib_fract));
    t->px_count_all.push_back(px.px_count_all);
    t->px_count_visib.push_back(px.px_count_visib);
    t->scene_id.push_back(scene_id);
    t->merged.push_back(s.cluster_merged[c]);
    const std::size_t h0 = t->histogram.size(), o0 = t->occupancy.size(), g0 = t->geometry.size();
    t->histogram.resize(h0 + spec.histogram_size());
    t->occupancy.resize(o0 + spec.occupancy_size());
    t->geometry.resize(g0 + spec.geometry_dims);
    features_.Compute(s.frame, s.segmentation, s.segmentation.clusters[c], t->histogram.data() + h0,
                      t->occupancy.data() + o0, t->geometry.data() + g0);
  }
  for (std::size_t k = 0; missed != nullptr && k < s.scene.objects.size(); ++k) {
    if (s.object_matched[k]) continue;
    const core::PlacedObject& o = s.scene.objects[k];
    missed->scene_id.push_back(scene_id);
    missed->type.push_back(o.type);
    missed->theta_level.push_back(o.pose.k);
    missed->cell.push_back(CellOf(s, static_cast<int>(k)));
    missed->occlusion_ratio.push_back(static_cast<float>(s.occlusion_ratios[k]));
    missed->region_ratio.push_back(static_cast<float>(s.region_occlusions[k].region[0]));
    missed->region_ratio.push_back(static_cast<float>(s.region_occlusions[k].region[1]));
    missed->visib_fract.push_back(static_cast<float>(s.frame.objects[k].visib_fract));
    missed->px_count_visib.push_back(s.frame.objects[k].px_count_visib);
  }
  scenes->scene_id.push_back(scene_id);
  scenes->object_count.push_back(static_cast<std::int32_t>(s.scene.objects.size()));
  scenes->cluster_count.push_back(kept);
  scenes->missed_count.push_back(s.missed);
  scenes->merged_count.push_back(merged);
  scenes->spurious_count.push_back(spurious);
}

std::pair<std::int64_t, std::int64_t> ShardRange(std::int64_t total, int index, int count) {
  ACTSEE_DEMAND(count > 0 && index >= 0 && index < count && total >= 0, "bad shard");
  return {total * index / count, total * (index + 1) / count};
}

namespace {

std::string Fnv1aHex(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Fnv1a64(text)));
  return buf;
}

struct Chunk {
  ClusterTable clusters;
  SceneTable scenes;
  MissedTable missed;
};

// Appends a chunk's column to the dataset's: the f of dataset_columns.h's
// walks over the dataset's table and a chunk's.
struct AppendColumn {
  template <typename Column>
  void operator()(const char*, Column& to, std::size_t, const Column& from) const {
    to.insert(to.end(), from.begin(), from.end());
  }
};

}  // namespace

Dataset GenerateDataset(const World& world, const DatagenConfig& config, const RunSpec& run,
                        const std::function<void(std::int64_t, std::int64_t)>& progress) {
  ACTSEE_DEMAND(run.threads >= 1, "threads >= 1");
  // Named variables, not a structured binding: the chunk lambda below
  // captures them, which C++17 does not allow of a binding.
  const std::pair<std::int64_t, std::int64_t> range =
      ShardRange(run.total_scenes, run.shard_index, run.shard_count);
  const std::int64_t begin = range.first, end = range.second;
  Dataset d;
  d.seed = run.seed;
  d.tool_version = kVersion;
  d.type_names = world.catalog.Names();
  d.catalog_json = CatalogJson(world.catalog);
  d.shelf_json = ShelfJson(world.shelf);
  d.camera_json = CameraJson(world.camera);
  d.config_yaml = config.text;
  d.config_hash =
      Fnv1aHex(config.text + "\n" + d.catalog_json + "\n" + d.shelf_json + "\n" + d.camera_json);
  d.scene_begin = begin;
  d.scene_end = end;
  d.total_scenes = run.total_scenes;
  d.shard_index = run.shard_index;
  d.shard_count = run.shard_count;
  d.clusters.spec = config.features;

  const Renderer renderer(world.catalog, world.shelf, world.camera);
  const SceneSampler sampler(world.catalog, world.shelf, config.sampler, world.camera);
  constexpr std::int64_t kChunkScenes = 16;
  const std::int64_t n = end - begin;
  const std::int64_t chunks = (n + kChunkScenes - 1) / kChunkScenes;
  std::vector<Chunk> slots(static_cast<std::size_t>(chunks));
  struct Worker {
    std::unique_ptr<SceneGenerator> gen;  // made on first use, by its thread
    SceneSample sample;
  };
  std::vector<Worker> workers(static_cast<std::size_t>(core::WorkerCount(chunks, run.threads)));
  std::mutex mutex;  // the scene count behind `progress`
  std::int64_t done = 0;
  core::ParallelFor(chunks, run.threads, [&](int worker, std::int64_t c) {
    Worker& w = workers[static_cast<std::size_t>(worker)];
    if (!w.gen) w.gen = std::make_unique<SceneGenerator>(renderer, config, sampler);
    Chunk& chunk = slots[static_cast<std::size_t>(c)];
    chunk.clusters.spec = config.features;
    const std::int64_t s0 = begin + c * kChunkScenes;
    const std::int64_t s1 = std::min(end, s0 + kChunkScenes);
    for (std::int64_t s = s0; s < s1; ++s) {
      w.gen->Generate(run.seed, s, &w.sample);
      w.gen->AppendRows(w.sample, s, &chunk.clusters, &chunk.scenes, &chunk.missed);
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(mutex);
      progress(done += s1 - s0, n);
    }
  });
  workers.clear();
  for (Chunk& chunk : slots) {
    ForEachClusterColumn(d.clusters, AppendColumn{}, chunk.clusters);
    ForEachSceneColumn(d.scenes, AppendColumn{}, chunk.scenes);
    ForEachMissedColumn(d.missed, AppendColumn{}, chunk.missed);
    chunk = Chunk{};  // free as we go: peak memory stays near one copy
  }
  return d;
}

}  // namespace actsee::datagen
