// An actsee dataset file opened for reading, its attributes and shape read
// and checked (DatasetFile), and the per-row checks of its cluster columns.
// Private to datagen: ReadDataset (dataset_read.cc) reads its columns whole,
// the merge (dataset_io.cc) streams them chunk by chunk.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "datagen/dataset.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen::internal {

// The per-row checks of the cluster columns that hold ids and levels.
void CheckClusterValues(const internal::Reader& rd, const char* name, const std::int32_t* v,
                        std::size_t n, std::size_t first_row, int types);

template <typename T>
void CheckClusterValues(const internal::Reader& rd, const char* name, const T* v, std::size_t n,
                        std::size_t first_row, int types) {
  if constexpr (std::is_same_v<T, std::int32_t>) {
    CheckClusterValues(rd, name, static_cast<const std::int32_t*>(v), n, first_row, types);
  } else {
    (void)rd, (void)name, (void)v, (void)n, (void)first_row, (void)types;
  }
}

// An open dataset file whose attributes and shape have been read and
// checked; its columns are read by the caller (whole or in blocks).
class DatasetFile {
 public:
  explicit DatasetFile(const std::string& path);  // @throws InputError naming the field

  const Dataset& header() const { return header_; }  // no columns
  const std::string& path() const { return header_.path; }
  const std::string& stored_hash() const { return stored_hash_; }
  std::size_t rows() const { return rows_; }
  std::size_t scene_rows() const { return scene_rows_; }
  const internal::Reader& reader() const { return *reader_; }
  hid_t clusters() const { return clusters_.get(); }
  hid_t scenes() const { return scenes_.get(); }
  int types() const { return static_cast<int>(header_.type_names.size()); }

  // Opens column `name` of /clusters (or /scenes) and checks its row count.
  internal::Handle OpenColumn(bool cluster_column, const char* name, hid_t mem_type,
                              std::size_t width) const;

 private:
  internal::Handle file_, clusters_, scenes_;
  std::unique_ptr<internal::Reader> reader_;
  Dataset header_;
  std::string stored_hash_;
  std::size_t rows_ = 0, scene_rows_ = 0;
};

}  // namespace actsee::datagen::internal
