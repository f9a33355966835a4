// A small dataset drawn from fuzzer bytes for the dataset reader's fuzzers:
// every value valid by default (docs/dataset.md's ranges; camera_json the
// reference camera's and shelf_json a whole shelf, as a real dataset's),
// then a few values
// and provenance fields replaced by ones just outside a range, NaN,
// infinite or absurd. Shared by the structure-aware fuzzer (which goes on
// to damage the written file through the HDF5 API) and the byte fuzzer's
// seeds.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "bench/fuzz/seed_corpus.h"
#include "core/camera.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "datagen/dataset_schema.h"
#include "datagen/world_json.h"

namespace actsee::fuzz {

// Called once, before the first input. libhdf5 frees its metadata cache
// (over 512 KiB, calloc'd for every file created or opened) on each close,
// as its free lists keep at most 64 KiB a list by default; under ASan every
// file then maps fresh pages and zeroes them, a third of the dataset
// fuzzers' time. Unbounded lists keep it for the next file. Only libhdf5's
// reuse of its own blocks changes (no actsee allocation goes through them),
// and the reader's code is the production one.
inline void KeepHdf5FreeLists() { H5set_free_list_limits(-1, -1, -1, -1, -1, -1); }

// The dataset fuzzers' seeds: `count` recipes "recipe-<s>" of `length`
// bytes, byte i of recipe s being s * a + i * b (mod 256), so that each
// draws a different dataset and edits from its first bytes on.
inline Seeds RecipeSeeds(int count, int length, int a, int b) {
  Seeds seeds;
  for (int s = 0; s < count; ++s) {
    std::string recipe(static_cast<std::size_t>(length), '\0');
    for (int i = 0; i < length; ++i) recipe[i] = static_cast<char>(s * a + i * b);
    seeds.push_back({"recipe-" + std::to_string(s), recipe});
  }
  return seeds;
}

// Integers near every documented bound, and the extremes of each type.
inline std::int64_t SpecialInt(FuzzedDataProvider& in) {
  static const std::int64_t kValues[] = {0,
                                         1,
                                         -1,
                                         2,
                                         9,
                                         10,
                                         15,
                                         16,
                                         17,
                                         -5,
                                         255,
                                         256,
                                         1 << 20,
                                         1LL << 31,
                                         -(1LL << 31),
                                         std::numeric_limits<std::int64_t>::max(),
                                         std::numeric_limits<std::int64_t>::min()};
  return in.PickValueInArray(kValues);
}

inline float SpecialFloat(FuzzedDataProvider& in) {
  static const float kValues[] = {0.0f,
                                  1.0f,
                                  -0.0f,
                                  -1.0f,
                                  1.0001f,
                                  0.5f,
                                  1e4f,
                                  1.1e4f,
                                  3e38f,
                                  -3e38f,
                                  std::numeric_limits<float>::quiet_NaN(),
                                  std::numeric_limits<float>::infinity(),
                                  -std::numeric_limits<float>::infinity(),
                                  std::numeric_limits<float>::denorm_min()};
  return in.PickValueInArray(kValues);
}

// A small valid feature spec (at most 8 + 8 + 4 values a cluster).
inline datagen::FeatureSpec SmallSpec(FuzzedDataProvider& in) {
  datagen::FeatureSpec s;
  s.hue_bins = in.ConsumeIntegralInRange(1, 4);
  s.saturation_bins = in.ConsumeIntegralInRange(1, 2);
  s.value_bins = 1;
  s.occupancy_nx = in.ConsumeIntegralInRange(1, 2);
  s.occupancy_ny = in.ConsumeIntegralInRange(1, 2);
  s.occupancy_nz = in.ConsumeIntegralInRange(1, 2);
  s.geometry_dims = in.ConsumeIntegralInRange(1, 4);
  return s;
}

// A shelf as large as core::Shelf::IsValid allows (x_cm and y_cm anywhere in
// [0, 1e4]) with `theta_levels` orientation levels, the reference grid
// otherwise. A drawn dataset is made in it or in the reference shelf, whole
// as datagen writes it (the reader requires every key).
inline core::Shelf LargestShelf(int theta_levels) {
  core::Shelf s;
  s.depth_cm = s.width_cm = core::kMaxShelfCm;
  s.theta_levels = theta_levels;
  return s;
}

// Sets value `i` of a column to an out-of-range or special value of its type.
template <typename T>
void Spoil(std::vector<T>& column, std::size_t i, FuzzedDataProvider& in) {
  if (column.empty()) return;
  T& v = column[i % column.size()];
  if constexpr (std::is_floating_point_v<T>) {
    v = SpecialFloat(in);
  } else {
    v = static_cast<T>(SpecialInt(in));  // wraps into the column's type
  }
}

// The steps of FuzzDataset, each drawing one part of the dataset. The order
// of their Consume calls, and of the steps in FuzzDataset, is the fuzzers'
// input format: a corpus input keeps drawing the same dataset only while it
// stays as it is.

// A value in [0, 1] in steps of 1/255.
inline float UnitValue(FuzzedDataProvider& in) {
  return in.ConsumeIntegralInRange(0, 255) / 255.0f;
}

// A scene id in the file's scene range [scene_begin, scene_end).
inline std::int64_t SceneIdOf(const datagen::Dataset& d, FuzzedDataProvider& in) {
  return in.ConsumeIntegralInRange(d.scene_begin, d.scene_end - 1);
}

// The root attributes: the seed, 1 to 6 type names, the world (the
// reference camera, one of three whole shelves) and the scene range, whole
// or a shard's part. Returns the shelf, which bounds the rows' theta levels
// and positions.
inline core::Shelf DrawAttributes(FuzzedDataProvider& in, datagen::Dataset* d) {
  d->seed = in.ConsumeIntegral<std::uint64_t>();
  d->tool_version = "fuzz";
  const int types = in.ConsumeIntegralInRange(1, 6);
  for (int t = 0; t < types; ++t) d->type_names.push_back("type" + std::to_string(t));
  d->config_yaml = "datagen: {}\n";
  d->config_hash = "0123456789abcdef";
  d->catalog_json = "{}";
  d->camera_json = datagen::CameraJson(core::Camera{});  // the reference camera, as datagen's
  static const core::Shelf kShelves[] = {LargestShelf(10), LargestShelf(4), core::Shelf{}};
  const core::Shelf shelf = in.PickValueInArray(kShelves);
  d->shelf_json = datagen::ShelfJson(shelf);
  d->scene_begin = in.ConsumeIntegralInRange(0, 3);
  d->scene_end = d->scene_begin + in.ConsumeIntegralInRange(1, 4);
  d->total_scenes = d->scene_end + in.ConsumeIntegralInRange(0, 2);
  d->shard_index = 0;
  d->shard_count = d->scene_begin == 0 && d->scene_end == d->total_scenes ? 1 : 0;
  return shelf;
}

// 0 to 12 /clusters rows, every value in its range (d's feature spec, type
// names and scene range drawn already): theta levels below the shelf's,
// positions inside it.
inline void DrawClusterRows(FuzzedDataProvider& in, const core::Shelf& shelf, datagen::Dataset* d) {
  datagen::ClusterTable& c = d->clusters;
  const int types = static_cast<int>(d->type_names.size());
  const std::size_t hw = c.spec.histogram_size(), ow = c.spec.occupancy_size();
  const std::size_t gw = c.spec.geometry_dims;
  const int rows = in.ConsumeIntegralInRange(0, 12);
  for (int r = 0; r < rows; ++r) {
    c.type.push_back(in.ConsumeIntegralInRange(0, types - 1));
    c.theta_level.push_back(in.ConsumeIntegralInRange(0, shelf.theta_levels - 1));
    c.occlusion_level.push_back(in.ConsumeIntegralInRange(0, 9));
    c.occlusion_ratio.push_back(UnitValue(in));
    c.cell.push_back(in.ConsumeIntegralInRange(0, 15));
    c.region_ratio.push_back(UnitValue(in));
    c.region_ratio.push_back(UnitValue(in));
    c.x_cm.push_back(static_cast<float>(shelf.depth_cm * UnitValue(in)));
    c.y_cm.push_back(static_cast<float>(shelf.width_cm * UnitValue(in)));
    c.visib_fract.push_back(UnitValue(in));
    c.px_count_all.push_back(in.ConsumeIntegralInRange(0, 5000));
    c.px_count_visib.push_back(in.ConsumeIntegralInRange(0, 5000));
    c.scene_id.push_back(SceneIdOf(*d, in));
    c.merged.push_back(in.ConsumeBool());
    const std::size_t bin = in.ConsumeIntegralInRange<std::size_t>(0, hw);  // hw: empty
    for (std::size_t k = 0; k < hw; ++k) c.histogram.push_back(k == bin ? 1.0f : 0.0f);
    for (std::size_t k = 0; k < ow; ++k) c.occupancy.push_back(in.ConsumeBool());
    for (std::size_t k = 0; k < gw; ++k) c.geometry.push_back(UnitValue(in) * 30.0f - 5.0f);
  }
}

// 0 to 4 /missed rows, every value in its range.
inline void DrawMissedRows(FuzzedDataProvider& in, const core::Shelf& shelf, datagen::Dataset* d) {
  datagen::MissedTable& m = d->missed;
  const int types = static_cast<int>(d->type_names.size());
  const int rows = in.ConsumeIntegralInRange(0, 4);
  for (int r = 0; r < rows; ++r) {
    m.scene_id.push_back(SceneIdOf(*d, in));
    m.type.push_back(in.ConsumeIntegralInRange(0, types - 1));
    m.theta_level.push_back(in.ConsumeIntegralInRange(0, shelf.theta_levels - 1));
    m.cell.push_back(in.ConsumeIntegralInRange(0, 15));
    m.occlusion_ratio.push_back(UnitValue(in));
    m.region_ratio.push_back(UnitValue(in));
    m.region_ratio.push_back(UnitValue(in));
    m.visib_fract.push_back(UnitValue(in));
    m.px_count_visib.push_back(in.ConsumeIntegralInRange(0, 5000));
  }
}

// One /scenes row per scene of the file's range, its counts 0 to 8.
inline void DrawSceneRows(FuzzedDataProvider& in, datagen::Dataset* d) {
  for (std::int64_t s = d->scene_begin; s < d->scene_end; ++s) {
    d->scenes.scene_id.push_back(s);
    for (auto* v : {&d->scenes.object_count, &d->scenes.cluster_count, &d->scenes.missed_count,
                    &d->scenes.merged_count, &d->scenes.spurious_count}) {
      v->push_back(in.ConsumeIntegralInRange(0, 8));
    }
  }
}

// Up to three values out of their range (the column and value picked by the
// input; Spoil).
inline void SpoilColumns(FuzzedDataProvider& in, datagen::Dataset* d) {
  for (int n = in.ConsumeIntegralInRange(0, 3); n > 0; --n) {
    const int column = in.ConsumeIntegralInRange(0, 29);
    const std::size_t i = in.ConsumeIntegral<std::uint16_t>();
    int k = 0;
    auto spoil = [&](const char*, auto& values, std::size_t) {
      if (k++ == column) Spoil(values, i, in);
    };
    datagen::ForEachClusterColumn(d->clusters, spoil);
    datagen::ForEachMissedColumn(d->missed, spoil);
    datagen::ForEachSceneColumn(d->scenes, spoil);
  }
}

// Perhaps one provenance field replaced: a scene bound or the shard by a
// special integer, the type names emptied, shelf_json or config_yaml by any
// bytes.
inline void SpoilProvenance(FuzzedDataProvider& in, datagen::Dataset* d) {
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0:
      d->scene_begin = SpecialInt(in);
      break;
    case 1:
      d->scene_end = SpecialInt(in);
      break;
    case 2:
      d->total_scenes = SpecialInt(in);
      break;
    case 3:
      d->shard_index = static_cast<int>(SpecialInt(in));
      d->shard_count = static_cast<int>(SpecialInt(in));
      break;
    case 4:
      d->type_names = {};
      break;
    case 5:
      d->shelf_json = in.ConsumeRandomLengthString(64);
      break;
    case 6:
      d->config_yaml = in.ConsumeRandomLengthString(64);
      break;
    default:
      break;
  }
}

// A dataset drawn from the input, its steps in the order of the input format:
// the attributes, the feature spec, the rows (each field drawn beside the
// fields its range depends on), then the values spoiled.
inline datagen::Dataset FuzzDataset(FuzzedDataProvider& in) {
  datagen::Dataset d;
  const core::Shelf shelf = DrawAttributes(in, &d);
  d.clusters.spec = SmallSpec(in);
  DrawClusterRows(in, shelf, &d);
  DrawMissedRows(in, shelf, &d);
  DrawSceneRows(in, &d);
  SpoilColumns(in, &d);
  SpoilProvenance(in, &d);
  return d;
}

}  // namespace actsee::fuzz
