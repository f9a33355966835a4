// The fixtures the dataset tests share (dataset_test.cc, dataset_values_test.cc,
// dataset_merge_test.cc): a temporary path, a file's bytes, a random valid
// dataset and the reader's message for a file.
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

namespace actsee::datagen {

inline std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "actsee_dataset_test_" + std::to_string(::getpid()) + "_" + name;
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
  Dataset d;
  d.seed = seed;
  d.tool_version = "test";
  d.type_names = {"a", "b", "c", "d", "e", "f"};
  d.config_yaml = "datagen: {}\n";
  d.config_hash = "0123456789abcdef";
  d.catalog_json = "{}";
  d.shelf_json = "{}";
  d.camera_json = "{}";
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
    d.scenes.scene_id.push_back(s);
    d.scenes.object_count.push_back(3);
    d.scenes.cluster_count.push_back(2);
    d.scenes.missed_count.push_back(1);
    d.scenes.merged_count.push_back(0);
    d.scenes.spurious_count.push_back(1);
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

}  // namespace actsee::datagen
