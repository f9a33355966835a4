// Test support: the one builder of test datasets: a cluster table wrapped as
// a whole dataset (attributes, one scene row per scene id 0..max), ready for
// WriteDataset, so that tests of later stages can hand the commands a file
// without running datagen; its parts build the datagen tests' fixtures.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "datagen/world_json.h"

namespace actsee::testing {

// The default catalog's type names, in its order.
inline std::vector<std::string> DefaultTypeNames() { return core::Catalog::Default().Names(); }

// The attributes every test dataset carries (a config and its hash, "{}"
// for the catalog, the reference shelf and camera as datagen writes them:
// the dataset reader reads the shelf with the strict datagen::ShelfFromJson,
// `tables fit` the camera with datagen::CameraFromJson) and no rows.
inline datagen::Dataset EmptyDataset(std::uint64_t seed, std::vector<std::string> type_names,
                                     const std::string& tool_version = "test") {
  datagen::Dataset d;
  d.seed = seed;
  d.tool_version = tool_version;
  d.type_names = std::move(type_names);
  d.config_yaml = "datagen: {}\n";
  d.config_hash = "0123456789abcdef";
  d.catalog_json = "{}";
  d.shelf_json = datagen::ShelfJson(core::Shelf{});
  d.camera_json = datagen::CameraJson(core::Camera{});
  return d;
}

// The counts of one /scenes row.
struct SceneCounts {
  int objects = 3, clusters = 3, missed = 0, merged = 0, spurious = 0;
};

inline void AddSceneRow(datagen::SceneTable* t, std::int64_t scene_id, const SceneCounts& c) {
  t->scene_id.push_back(scene_id);
  t->object_count.push_back(c.objects);
  t->cluster_count.push_back(c.clusters);
  t->missed_count.push_back(c.missed);
  t->merged_count.push_back(c.merged);
  t->spurious_count.push_back(c.spurious);
}

// An unsharded run of scenes 0..max(scene_id) holding `table`: every scene
// row says 3 objects, 3 clusters, nothing missed, merged or spurious.
inline datagen::Dataset DatasetOf(datagen::ClusterTable table, std::uint64_t seed = 1,
                                  std::vector<std::string> type_names = DefaultTypeNames(),
                                  const std::string& tool_version = "test") {
  datagen::Dataset d = EmptyDataset(seed, std::move(type_names), tool_version);
  std::int64_t last = -1;
  for (std::int64_t s : table.scene_id) last = std::max(last, s);
  d.scene_begin = 0;
  d.scene_end = d.total_scenes = last + 1;
  for (std::int64_t s = 0; s <= last; ++s) AddSceneRow(&d.scenes, s, SceneCounts{});
  d.clusters = std::move(table);
  return d;
}

}  // namespace actsee::testing
