// The fixtures the dataset tests share (dataset_test.cc, dataset_values_test.cc,
// dataset_merge_test.cc): a temporary path, a file's bytes, a random valid
// dataset (built with tests/support/dataset_builder.h), the reader's message
// for a file, and a run cut into shards.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "core/error.h"
#include "datagen/dataset.h"
#include "tests/support/dataset_builder.h"
#include "tests/support/temp_dir.h"

namespace actsee::datagen {

// A file in this test process's own temporary directory (removed at exit).
inline std::string TempPath(const std::string& name) {
  static const ::actsee::testing::TempDir dir;
  return dir.File(name);
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One missed-object row of scene s, its values drawn from rng.
inline void AddMissed(MissedTable* m, std::int64_t s, int salt, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  m->scene_id.push_back(s);
  m->type.push_back(salt % 6);
  m->theta_level.push_back(salt % 10);
  m->cell.push_back(salt % 16);
  m->occlusion_ratio.push_back(u(rng));
  m->region_ratio.push_back(u(rng));
  m->region_ratio.push_back(u(rng));
  m->visib_fract.push_back(u(rng) * 0.1f);
  m->px_count_visib.push_back(salt % 7);
}

inline Dataset RandomDataset(std::size_t rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::uniform_int_distribution<int> t(0, 5), lvl(0, 9);
  Dataset d = ::actsee::testing::EmptyDataset(seed, {"a", "b", "c", "d", "e", "f"});
  d.scene_begin = 5;
  d.scene_end = 9;
  d.total_scenes = 20;
  d.shard_index = 1;
  d.shard_count = 4;
  ClusterTable& c = d.clusters;
  c.spec.hue_bins = 4;
  c.spec.saturation_bins = 2;
  c.spec.value_bins = 3;
  c.spec.occupancy_nx = 2;
  c.spec.occupancy_ny = 3;
  c.spec.occupancy_nz = 4;
  c.spec.geometry_dims = 5;
  for (std::size_t i = 0; i < rows; ++i) {
    c.type.push_back(t(rng));
    c.theta_level.push_back(lvl(rng));
    c.occlusion_level.push_back(lvl(rng));
    c.occlusion_ratio.push_back(u(rng));
    c.cell.push_back(lvl(rng));
    c.region_ratio.push_back(u(rng));
    c.region_ratio.push_back(u(rng));
    c.x_cm.push_back(24 * u(rng));
    c.y_cm.push_back(34 * u(rng));
    c.visib_fract.push_back(u(rng));
    c.px_count_all.push_back(1000 + t(rng));
    c.px_count_visib.push_back(500 + t(rng));
    c.scene_id.push_back(5 + static_cast<std::int64_t>(i % 4));
    c.merged.push_back(static_cast<std::uint8_t>(i % 2));
    std::vector<float> h(static_cast<std::size_t>(c.spec.histogram_size()));
    float sum = 0.0f;
    for (float& v : h) sum += (v = u(rng));
    for (float v : h) c.histogram.push_back(v / sum);  // L1-normalised, as the schema says
    for (int k = 0; k < c.spec.occupancy_size(); ++k) c.occupancy.push_back(u(rng) > 0.5f);
    for (int k = 0; k < c.spec.geometry_dims; ++k) c.geometry.push_back(u(rng));
  }
  for (std::int64_t s = 5; s < 9; ++s) {
    AddMissed(&d.missed, s, static_cast<int>(rows + s), rng);
    ::actsee::testing::AddSceneRow(&d.scenes, s, {3, 2, 1, 0, 1});
  }
  return d;
}

inline std::string ErrorOf(const std::string& path) {
  try {
    ReadDataset(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A run of `scenes` scenes with a few clusters each, and its shards cut at
// the given scene ids: what `datagen --shard` writes, without rendering.
inline Dataset RunRows(std::int64_t scenes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> clusters(0, 4);
  Dataset d = RandomDataset(0, seed);
  d.scenes = SceneTable{};
  d.missed = MissedTable{};
  d.scene_begin = 0;
  d.scene_end = d.total_scenes = scenes;
  d.shard_index = 0;
  d.shard_count = 1;
  for (std::int64_t s = 0; s < scenes; ++s) {
    const int n = clusters(rng);
    const Dataset rows = RandomDataset(static_cast<std::size_t>(n), seed * 1000 + s);
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    ClusterTable& c = d.clusters;
    const ClusterTable& r = rows.clusters;
    append(c.type, r.type);
    append(c.theta_level, r.theta_level);
    append(c.occlusion_level, r.occlusion_level);
    append(c.occlusion_ratio, r.occlusion_ratio);
    append(c.cell, r.cell);
    append(c.region_ratio, r.region_ratio);
    append(c.x_cm, r.x_cm);
    append(c.y_cm, r.y_cm);
    append(c.visib_fract, r.visib_fract);
    append(c.px_count_all, r.px_count_all);
    append(c.px_count_visib, r.px_count_visib);
    for (int i = 0; i < n; ++i) c.scene_id.push_back(s);
    append(c.merged, r.merged);
    append(c.histogram, r.histogram);
    append(c.occupancy, r.occupancy);
    append(c.geometry, r.geometry);
    AddMissed(&d.missed, s, n + static_cast<int>(s), rng);
    ::actsee::testing::AddSceneRow(&d.scenes, s, {n + 1, n, 1, 0, 0});
  }
  return d;
}

inline Dataset Shard(const Dataset& run, std::int64_t begin, std::int64_t end, int index,
                     int count) {
  Dataset d = run;
  d.scene_begin = begin;
  d.scene_end = end;
  d.shard_index = index;
  d.shard_count = count;
  d.clusters = ClusterTable{};
  d.clusters.spec = run.clusters.spec;
  d.scenes = SceneTable{};
  d.missed = MissedTable{};
  const MissedTable& m = run.missed;
  for (std::size_t i = 0; i < m.rows(); ++i) {
    if (m.scene_id[i] < begin || m.scene_id[i] >= end) continue;
    d.missed.scene_id.push_back(m.scene_id[i]);
    d.missed.type.push_back(m.type[i]);
    d.missed.theta_level.push_back(m.theta_level[i]);
    d.missed.cell.push_back(m.cell[i]);
    d.missed.occlusion_ratio.push_back(m.occlusion_ratio[i]);
    d.missed.region_ratio.push_back(m.region_ratio[2 * i]);
    d.missed.region_ratio.push_back(m.region_ratio[2 * i + 1]);
    d.missed.visib_fract.push_back(m.visib_fract[i]);
    d.missed.px_count_visib.push_back(m.px_count_visib[i]);
  }
  const ClusterTable& c = run.clusters;
  const std::size_t hw = c.spec.histogram_size(), ow = c.spec.occupancy_size(),
                    gw = c.spec.geometry_dims;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    if (c.scene_id[i] < begin || c.scene_id[i] >= end) continue;
    ClusterTable& o = d.clusters;
    o.type.push_back(c.type[i]);
    o.theta_level.push_back(c.theta_level[i]);
    o.occlusion_level.push_back(c.occlusion_level[i]);
    o.occlusion_ratio.push_back(c.occlusion_ratio[i]);
    o.cell.push_back(c.cell[i]);
    o.region_ratio.push_back(c.region_ratio[2 * i]);
    o.region_ratio.push_back(c.region_ratio[2 * i + 1]);
    o.x_cm.push_back(c.x_cm[i]);
    o.y_cm.push_back(c.y_cm[i]);
    o.visib_fract.push_back(c.visib_fract[i]);
    o.px_count_all.push_back(c.px_count_all[i]);
    o.px_count_visib.push_back(c.px_count_visib[i]);
    o.scene_id.push_back(c.scene_id[i]);
    o.merged.push_back(c.merged[i]);
    o.histogram.insert(o.histogram.end(), c.histogram.begin() + i * hw,
                       c.histogram.begin() + (i + 1) * hw);
    o.occupancy.insert(o.occupancy.end(), c.occupancy.begin() + i * ow,
                       c.occupancy.begin() + (i + 1) * ow);
    o.geometry.insert(o.geometry.end(), c.geometry.begin() + i * gw,
                      c.geometry.begin() + (i + 1) * gw);
  }
  for (std::int64_t s = begin; s < end; ++s) {
    const auto k = static_cast<std::size_t>(s);
    d.scenes.scene_id.push_back(run.scenes.scene_id[k]);
    d.scenes.object_count.push_back(run.scenes.object_count[k]);
    d.scenes.cluster_count.push_back(run.scenes.cluster_count[k]);
    d.scenes.missed_count.push_back(run.scenes.missed_count[k]);
    d.scenes.merged_count.push_back(run.scenes.merged_count[k]);
    d.scenes.spurious_count.push_back(run.scenes.spurious_count[k]);
  }
  return d;
}

}  // namespace actsee::datagen
