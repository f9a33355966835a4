// An actsee dataset file opened for reading, its attributes and shape read
// and checked (DatasetFile), and the per-row checks of its cluster columns.
// Private to datagen: ReadDataset (dataset_read.cc) reads its columns whole,
// the merge (dataset_io.cc) streams them chunk by chunk.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/shelf.h"
#include "datagen/dataset.h"
#include "datagen/dataset_schema.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen::internal {

class DatasetFile;

// ReadDataset of a file held in memory (`image`, its bytes; `name` names it
// in messages): the same checks by the same code, without a file on disk.
// The dataset fuzzers read through it. @throws InputError as ReadDataset.
Dataset ReadDatasetImage(const std::string& name, const std::string& image);

// The largest observation cell a dataset may hold (core's 16 region cells).
inline constexpr int kMaxObservationCells = 16;

// The documented range of every column's values (docs/dataset.md), checked
// on rows [first_row, first_row + n) of column `name` of `group`, `width`
// values a row (0: a 1-D column): ids, levels, cells and flags in their
// range, counts >= 0, scene ids inside the file's scene range, floats finite
// and in range, histogram rows summing to 1 (or 0, an empty cluster). The
// reader and the merge share it.
// @throws InputError naming the file, the column, the row and the range.
void CheckColumnValues(const DatasetFile& file, Group group, const char* name,
                       const std::int32_t* v, std::size_t n, std::size_t width,
                       std::size_t first_row);
void CheckColumnValues(const DatasetFile& file, Group group, const char* name,
                       const std::int64_t* v, std::size_t n, std::size_t width,
                       std::size_t first_row);
void CheckColumnValues(const DatasetFile& file, Group group, const char* name,
                       const std::uint8_t* v, std::size_t n, std::size_t width,
                       std::size_t first_row);
void CheckColumnValues(const DatasetFile& file, Group group, const char* name, const float* v,
                       std::size_t n, std::size_t width, std::size_t first_row);

// An open dataset file whose attributes and shape have been read and
// checked; its columns are read by the caller (whole or in blocks).
class DatasetFile {
 public:
  // Opens the file at `path`; or, when `image` is given, the file whose bytes
  // it holds, read from memory by libhdf5's core driver (`path` then only
  // names it in messages). Everything after the open is the same code.
  // @throws InputError naming the field
  explicit DatasetFile(const std::string& path, const std::string* image = nullptr);

  const Dataset& header() const { return header_; }  // no columns
  const std::string& path() const { return header_.path; }
  const std::string& stored_hash() const { return stored_hash_; }
  std::size_t rows() const { return rows_; }
  std::size_t scene_rows() const { return scene_rows_; }
  std::size_t missed_rows() const { return missed_rows_; }
  std::size_t RowsOf(Group g) const {
    return g == Group::kClusters ? rows_ : g == Group::kScenes ? scene_rows_ : missed_rows_;
  }
  const internal::Reader& reader() const { return *reader_; }
  hid_t clusters() const { return clusters_.get(); }
  hid_t scenes() const { return scenes_.get(); }
  hid_t missed() const { return missed_.get(); }
  int types() const { return static_cast<int>(header_.type_names.size()); }
  // The shelf the file was made in (its shelf_json, read by
  // datagen::ShelfFromJson): theta_level lies in 0..theta_levels - 1, x_cm
  // in [0, depth_cm] and y_cm in [0, width_cm].
  const core::Shelf& shelf() const { return shelf_; }

  // Opens column `name` of the group and checks its row count.
  internal::Handle OpenColumn(Group group, const char* name, hid_t mem_type,
                              std::size_t width) const;

 private:
  internal::Handle file_, clusters_, scenes_, missed_;
  std::unique_ptr<internal::Reader> reader_;
  Dataset header_;
  std::string stored_hash_;
  std::size_t rows_ = 0, scene_rows_ = 0, missed_rows_ = 0;
  core::Shelf shelf_;
};

}  // namespace actsee::datagen::internal
