// Re-rendering the calibration run's scenes for repeated looks at one view.
#include "tables/look_pairs.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <random>
#include <utility>

#include "core/error.h"
#include "core/parallel_for.h"
#include "tables/calibration_input.h"

namespace actsee::tables {
namespace {

namespace dg = datagen;

// One scene's results, in its slot (the merge is in scene order).
struct SceneResult {
  std::vector<CalibrationCluster> look1;
  std::vector<RepeatedView> views;
  std::int64_t objects = 0, merged_only = 0, split_looks = 0;
};

// The outcome vectors of one look's non-merged samples, summed per object.
void LookVectors(const dg::SceneSample& s, const std::vector<CalibrationCluster>& samples,
                 const TableShape& shape, std::vector<std::vector<double>>* sum,
                 std::vector<int>* count) {
  const int n = static_cast<int>(s.scene.objects.size());
  sum->assign(n, std::vector<double>(shape.outcomes(), 0.0));
  count->assign(n, 0);
  // ClustersFromDataset's order: AppendRows' cluster rows (clusters matched
  // to an object, in cluster order), then the missed objects in order.
  std::vector<int> object_of;
  for (int k : s.cluster_object) {
    if (k >= 0) object_of.push_back(k);
  }
  for (int k = 0; k < n; ++k) {
    if (!s.object_matched[k]) object_of.push_back(k);
  }
  ACTSEE_DEMAND(object_of.size() == samples.size(), "samples match the scene's clusters");
  std::vector<double> x;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].merged) continue;
    OutcomeVector(samples[i], shape, &x);
    const int k = object_of[i];
    for (int u = 0; u < shape.outcomes(); ++u) (*sum)[k][u] += x[u];
    ++(*count)[k];
  }
}

// Renders scene `id` `looks` times, classifies, and pairs its objects' looks.
SceneResult RenderScene(dg::SceneGenerator& gen, const models::ColourSvm& svm,
                        const TableShape& shape, std::uint64_t seed, int looks, std::int64_t id) {
  const int k = shape.outcomes();
  SceneResult r;
  dg::SceneSample s;
  std::vector<std::vector<std::vector<double>>> sums(looks);
  std::vector<std::vector<int>> counts(looks);
  std::vector<int> cells;
  for (int l = 0; l < looks; ++l) {
    if (l == 0) {
      gen.Generate(seed, id, &s);  // the datagen scene of (seed, id)
    } else {
      // A fresh render of the same scene: independent lighting and noise.
      std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                        static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(l)};
      std::mt19937_64 rng(seq);
      const core::Scene scene = s.scene;
      gen.Process(scene, rng, &s);
    }
    dg::ClusterTable table;
    dg::SceneTable scenes;
    dg::MissedTable missed;
    gen.AppendRows(s, id, &table, &scenes, &missed);
    std::vector<CalibrationCluster> samples =
        ClustersFromDataset(table, svm.PredictProba(table), svm.num_types(), missed);
    LookVectors(s, samples, shape, &sums[l], &counts[l]);
    if (l == 0) {
      r.look1 = std::move(samples);
      r.objects = static_cast<std::int64_t>(s.scene.objects.size());
      for (int o = 0; o < r.objects; ++o) cells.push_back(gen.CellOf(s, o));
    }
  }
  for (int o = 0; o < r.objects; ++o) {
    RepeatedView v;
    v.true_type = s.scene.objects[o].type;
    v.theta_level = s.scene.objects[o].pose.k;
    v.cell = cells[o];
    bool whole = true;
    for (int l = 0; l < looks; ++l) {
      const int c = counts[l][o];
      if (c == 0) {
        whole = false;
        continue;
      }
      r.split_looks += c > 1;
      for (int u = 0; u < k; ++u) v.looks.push_back(sums[l][o][u] / c);
    }
    if (!whole) {
      ++r.merged_only;
      continue;
    }
    r.views.push_back(std::move(v));
  }
  return r;
}

[[noreturn]] void Refuse(const dg::Dataset& d, const std::string& what) {
  throw InputError(
      fmt::format("{}: {}; the look concentration's repeated looks re-render the calibration run "
                  "(`--look-pair-scenes 0` fits it across views, without re-rendering)",
                  d.path, what));
}

// A look-1 sample's labels against a dataset row's.
struct RowKey {
  int type, theta, cell;
  bool merged, missed;
  bool operator==(const RowKey& o) const {
    return type == o.type && theta == o.theta && cell == o.cell && merged == o.merged &&
           missed == o.missed;
  }
};

// The dataset's rows of scenes [0, n) in ClustersFromDataset's order within a
// scene, per scene (its rows are in scene order).
std::vector<std::vector<RowKey>> DatasetRows(const dg::Dataset& d, std::int64_t n) {
  std::vector<std::vector<RowKey>> rows(static_cast<std::size_t>(n));
  const dg::ClusterTable& c = d.clusters;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    if (c.scene_id[i] < 0 || c.scene_id[i] >= n) continue;
    rows[c.scene_id[i]].push_back(
        {c.type[i], c.theta_level[i], c.cell[i], c.merged[i] != 0, false});
  }
  const dg::MissedTable& m = d.missed;
  for (std::size_t i = 0; i < m.rows(); ++i) {
    if (m.scene_id[i] < 0 || m.scene_id[i] >= n) continue;
    rows[m.scene_id[i]].push_back({m.type[i], m.theta_level[i], m.cell[i], false, true});
  }
  return rows;
}

// Look 1 of each scene the dataset holds among [0, n) against its rows.
void CheckLookOne(const dg::Dataset& d, std::int64_t n, const LookPairs& pairs) {
  const std::vector<std::vector<RowKey>> expected = DatasetRows(d, n);
  std::vector<std::vector<RowKey>> got(static_cast<std::size_t>(n));
  for (const CalibrationCluster& c : pairs.look1) {
    got[c.scene_id].push_back({c.true_type, c.theta_level, c.cell, c.merged, c.missed});
  }
  const std::int64_t begin = std::max<std::int64_t>(d.scene_begin, 0);
  const std::int64_t end = std::min(d.scene_end, n);
  if (begin >= end) {
    Refuse(d, fmt::format("/@scene_begin: the file holds scenes [{}, {}), none of the {} "
                          "re-rendered to check against",
                          d.scene_begin, d.scene_end, n));
  }
  for (std::int64_t k = begin; k < end; ++k) {
    if (expected[k] == got[k]) continue;
    Refuse(d, fmt::format("scene {}: re-rendered from the file's attributes it gives {} rows, "
                          "the file holds {}{}: the dataset was made by another build or "
                          "renderer",
                          k, got[k].size(), expected[k].size(),
                          got[k].size() == expected[k].size() ? " with other labels" : ""));
  }
}

}  // namespace

LookPairs RenderLookPairs(const datagen::World& world, const datagen::DatagenConfig& config,
                          std::uint64_t seed, const models::ColourSvm& svm, const TableShape& shape,
                          const LookPairOptions& options) {
  if (options.scenes < 0) throw InputError("look pairs: scenes must be >= 0");
  if (options.looks < 2) throw InputError("look pairs: looks must be >= 2");
  if (options.threads < 0) throw InputError("look pairs: threads must be >= 0");
  const dg::Renderer renderer(world.catalog, world.shelf, world.camera);
  const dg::SceneSampler sampler(world.catalog, world.shelf, config.sampler, world.camera);
  std::vector<std::unique_ptr<dg::SceneGenerator>> gens;
  for (int w = 0; w < core::WorkerCount(options.scenes, options.threads); ++w) {
    gens.push_back(std::make_unique<dg::SceneGenerator>(renderer, config, sampler));
  }
  std::vector<SceneResult> results(static_cast<std::size_t>(options.scenes));
  std::mutex mutex;
  std::int64_t done = 0;
  core::ParallelFor(options.scenes, options.threads, [&](int worker, std::int64_t id) {
    results[id] = RenderScene(*gens[worker], svm, shape, seed, options.looks, id);
    if (options.progress) {
      const std::lock_guard<std::mutex> lock(mutex);
      options.progress(++done, options.scenes);
    }
  });
  LookPairs all;
  for (std::size_t id = 0; id < results.size(); ++id) {
    SceneResult& r = results[id];
    all.look1.insert(all.look1.end(), r.look1.begin(), r.look1.end());
    all.views.insert(all.views.end(), r.views.begin(), r.views.end());
    all.view_scene.insert(all.view_scene.end(), r.views.size(), static_cast<std::int64_t>(id));
    all.objects += r.objects;
    all.merged_only += r.merged_only;
    all.split_looks += r.split_looks;
    r = SceneResult{};
  }
  return all;
}

LookPairs RenderCalibrationLookPairs(const datagen::Dataset& calibration,
                                     const models::ColourSvm& svm, const TableShape& shape,
                                     const LookPairOptions& options) {
  const dg::Dataset& d = calibration;
  if (d.config_yaml.find_first_not_of(" \t\r\n") == std::string::npos) {
    Refuse(d, "/@config_yaml: empty, not the config of a datagen run");
  }
  dg::DatagenConfig config;
  dg::World world;
  try {
    config = dg::ParseDatagenConfig(d.config_yaml, "/@config_yaml");
  } catch (const InputError& e) {
    Refuse(d, e.what());
  }
  try {
    world.catalog = dg::CatalogFromJson(d.catalog_json);
    world.shelf = dg::ShelfFromJson(d.shelf_json);
    world.camera = dg::CameraFromJson(d.camera_json);
    dg::CheckWorld(world.catalog, world.shelf, "catalog_json");
  } catch (const InputError& e) {
    Refuse(d, std::string("/@") + e.what());
  }
  if (config.features != d.clusters.spec) {
    Refuse(d, "/@config_yaml: its feature spec is not the file's /clusters'");
  }
  if (d.total_scenes < 1) Refuse(d, "/@total_scenes: no scene to re-render");
  LookPairOptions o = options;
  o.scenes = std::min(options.scenes, d.total_scenes);
  LookPairs pairs = RenderLookPairs(world, config, d.seed, svm, shape, o);
  CheckLookOne(d, o.scenes, pairs);
  return pairs;
}

}  // namespace actsee::tables
