// Byte-level libFuzzer target of the dataset reader, where libhdf5 holds: a
// small dataset drawn from the input (bench/datagen/fuzz_dataset.h) is
// written by the project's writer, then the rest of the input overwrites
// bytes of the stored column data (the chunks' compressed payloads, found
// with H5Dget_chunk_info): what a bad disk or a careless edit does to the
// values. The file's structure (superblock, object headers, chunk index) is
// left whole, because libhdf5 1.10.8 itself crashes on some damaged
// structures below anything the reader can check (docs/dataset.md names
// them). ReadDataset must succeed or throw InputError; anything else aborts.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "bench/datagen/fuzz_dataset.h"
#include "bench/datagen/fuzz_file_cache.h"
#include "bench/fuzz/seed_corpus.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "datagen/dataset_file.h"
#include "datagen/dataset_schema.h"

namespace {

using actsee::datagen::internal::Handle;

// [address, address + size) of every stored chunk of every column of the
// file whose bytes `image` holds.
std::vector<std::pair<std::uint64_t, std::uint64_t>> ChunkRanges(
    const std::string& image, const actsee::datagen::Dataset& d) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  Handle file = actsee::fuzz::OpenImage(image, H5F_ACC_RDONLY);
  auto add = [&](const char* group, const char* column) {
    Handle ds(H5Dopen2(file.get(), (std::string(group) + "/" + column).c_str(), H5P_DEFAULT),
              H5Dclose);
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    hsize_t n = 0;
    H5Dget_num_chunks(ds.get(), space.get(), &n);
    for (hsize_t i = 0; i < n; ++i) {
      hsize_t offset[2];
      unsigned mask = 0;
      haddr_t address = HADDR_UNDEF;
      hsize_t size = 0;
      H5Dget_chunk_info(ds.get(), space.get(), i, offset, &mask, &address, &size);
      if (address != HADDR_UNDEF && size > 0) ranges.push_back({address, size});
    }
  };
  using namespace actsee::datagen::internal;  // NOLINT: the schema's column lists
  ForEachClusterColumn(d.clusters,
                       [&](const char* column, auto&, std::size_t) { add("/clusters", column); });
  ForEachMissedColumn(d.missed,
                      [&](const char* column, auto&, std::size_t) { add("/missed", column); });
  ForEachSceneColumn(d.scenes,
                     [&](const char* column, auto&, std::size_t) { add("/scenes", column); });
  return ranges;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  actsee::fuzz::KeepHdf5FreeLists();
  // Recipes: a dataset, then a few byte edits.
  actsee::fuzz::WriteSeedsIfNew(*argc, *argv, actsee::fuzz::RecipeSeeds(4, 600, 41, 13));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The writer takes a path; the damaged file is read from memory.
  static const std::string path = actsee::fuzz::ScratchPath("actsee-dataset-bytes", ".h5");
  static actsee::fuzz::WrittenFiles written;
  FuzzedDataProvider in(data, size);
  const actsee::datagen::Dataset d = actsee::fuzz::FuzzDataset(in);
  actsee::datagen::internal::QuietErrors quiet;
  actsee::fuzz::WrittenFile* file = nullptr;
  try {
    bool hit = false;
    file = &written.Write(path, d, &hit);
    if (!hit) file->chunks = ChunkRanges(file->bytes, d);
  } catch (const actsee::InputError&) {
    return 0;
  }
  const auto& ranges = file->chunks;
  std::string bytes = file->bytes;
  std::uint64_t payload = 0;
  for (const auto& r : ranges) payload += r.second;
  // Each edit: a position among the payload bytes, and the byte put there.
  for (int n = in.ConsumeIntegralInRange(1, 16); n > 0 && payload > 0 && in.remaining_bytes() > 0;
       --n) {
    std::uint64_t at = in.ConsumeIntegralInRange<std::uint64_t>(0, payload - 1);
    const auto value = in.ConsumeIntegral<std::uint8_t>();
    for (const auto& [address, length] : ranges) {
      if (at < length) {
        if (address + at < bytes.size()) bytes[address + at] = static_cast<char>(value);
        break;
      }
      at -= length;
    }
  }
  try {
    actsee::datagen::internal::ReadDatasetImage(path, bytes);
  } catch (const actsee::InputError&) {
  }
  return 0;
}
