// The files the dataset fuzzers have written, by the dataset they hold. The
// writer is deterministic (the same dataset gives the same bytes,
// docs/dataset.md), and most mutations of an input leave the dataset it
// draws as it was, so a dataset drawn again is copied from here instead of
// being written through libhdf5 again: the writer is the costliest step of
// an input, and it is not what these fuzzers test.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bench/fuzz/seed_corpus.h"
#include "datagen/dataset.h"
#include "datagen/dataset_schema.h"

namespace actsee::fuzz {

// Everything WriteDataset writes of d, as bytes (each part preceded by its
// length): two datasets with the same key are written as the same file.
inline std::string DatasetKey(const datagen::Dataset& d) {
  std::string key;
  auto add = [&key](const void* p, std::size_t n) {
    key.append(reinterpret_cast<const char*>(&n), sizeof n);
    key.append(static_cast<const char*>(p), n);
  };
  const datagen::FeatureSpec& s = d.clusters.spec;
  for (const std::string* text : {&d.tool_version, &d.config_yaml, &d.config_hash, &d.catalog_json,
                                  &d.shelf_json, &d.camera_json, &s.colour_space}) {
    add(text->data(), text->size());
  }
  const std::int64_t numbers[] = {static_cast<std::int64_t>(d.seed),
                                  d.scene_begin,
                                  d.scene_end,
                                  d.total_scenes,
                                  d.shard_index,
                                  d.shard_count,
                                  s.hue_bins,
                                  s.saturation_bins,
                                  s.value_bins,
                                  s.occupancy_nx,
                                  s.occupancy_ny,
                                  s.occupancy_nz,
                                  s.geometry_dims,
                                  static_cast<std::int64_t>(d.type_names.size())};
  add(numbers, sizeof numbers);
  add(&s.occupancy_voxel_cm, sizeof s.occupancy_voxel_cm);
  for (const std::string& name : d.type_names) add(name.data(), name.size());
  auto column = [&](const char*, const auto& values, std::size_t) {
    add(values.data(), values.size() * sizeof(values[0]));
  };
  datagen::ForEachClusterColumn(d.clusters, column);
  datagen::ForEachMissedColumn(d.missed, column);
  datagen::ForEachSceneColumn(d.scenes, column);
  return key;
}

// One written file: its bytes and whatever a fuzzer found in it (the byte
// fuzzer's chunk ranges).
struct WrittenFile {
  std::string key, bytes;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunks;
};

// Direct-mapped: a slot per key hash, replaced on a miss, so the cache's
// memory is bounded (a few MiB) and a miss frees what it replaces.
class WrittenFiles {
 public:
  // Puts d's file at `path`: its kept bytes when d was written before, else
  // datagen::WriteDataset's (which may throw InputError, keeping nothing).
  // Returns the slot; *hit says which. The slot is valid until the next call.
  WrittenFile& Write(const std::string& path, const datagen::Dataset& d, bool* hit) {
    std::string key = DatasetKey(d);
    WrittenFile& slot = slots_[std::hash<std::string>{}(key) % slots_.size()];
    *hit = slot.key == key && !slot.bytes.empty();
    if (*hit) {
      WriteFileBytes(path, slot.bytes);
      return slot;
    }
    slot = WrittenFile{};
    datagen::WriteDataset(path, d);
    slot.key = std::move(key);
    slot.bytes = FileBytes(path);
    return slot;
  }

 private:
  std::array<WrittenFile, 256> slots_;
};

}  // namespace actsee::fuzz
