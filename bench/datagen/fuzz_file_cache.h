// The files the dataset fuzzers have written, by the dataset they hold, kept
// as bytes: the fuzzers damage and read them in memory (libhdf5's core
// driver), so no file is written or read on disk but by the writer and the
// merge. The writer is deterministic (the same dataset gives the same
// bytes, docs/dataset.md), and many mutations of an input leave the dataset
// it draws as it was, so a dataset drawn again is taken from here instead
// of being written through libhdf5 again: the writer is the costliest step
// of an input, and it is not what these fuzzers test.
#pragma once

#include <hdf5.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bench/fuzz/seed_corpus.h"
#include "datagen/dataset.h"
#include "datagen/dataset_schema.h"
#include "datagen/hdf5_file.h"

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
  // d's file as bytes: its kept bytes when d was written before, else
  // datagen::WriteDataset's, written to `path` (a scratch name), read back
  // and removed (WriteDataset may throw InputError, keeping nothing).
  // Returns the slot; *hit says which. The slot is valid until the next call.
  WrittenFile& Write(const std::string& path, const datagen::Dataset& d, bool* hit) {
    std::string key = DatasetKey(d);
    WrittenFile& slot = slots_[std::hash<std::string>{}(key) % slots_.size()];
    *hit = slot.key == key && !slot.bytes.empty();
    if (*hit) return slot;
    slot = WrittenFile{};
    datagen::WriteDataset(path, d);
    slot.key = std::move(key);
    slot.bytes = FileBytes(path);
    std::remove(path.c_str());
    return slot;
  }

 private:
  std::array<WrittenFile, 256> slots_;
};

// Opens the HDF5 file whose bytes `image` holds, from memory (the core
// driver, no backing store: nothing is written to disk; with H5F_ACC_RDWR
// the changes stay in libhdf5's copy, see ImageOf). Invalid when libhdf5
// cannot open it. The copy grows 8 KiB at a time: the written files are
// about 80 KiB, and a block over 128 KiB is mapped and unmapped afresh by
// ASan's allocator on every input. libhdf5's name for it is one no file
// can have (the core driver refuses an existing file's name); one image is
// open at a time.
inline datagen::internal::Handle OpenImage(const std::string& image, unsigned flags) {
  using datagen::internal::Handle;
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 8 * 1024, 0);
  H5Pset_file_image(fapl.get(), const_cast<char*>(image.data()), image.size());
  return Handle(H5Fopen("/dev/null/actsee-fuzz-image", flags, fapl.get()), H5Fclose);
}

// The bytes of an open file, flushed: what a reader would find on disk.
inline std::string ImageOf(hid_t file) {
  H5Fflush(file, H5F_SCOPE_GLOBAL);
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size > 0) H5Fget_file_image(file, bytes.data(), bytes.size());
  return bytes;
}

}  // namespace actsee::fuzz
