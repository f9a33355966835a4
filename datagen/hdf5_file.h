// Thin RAII layer over the HDF5 C API for the dataset reader and writer.
// Private to datagen (its .cc files only): no other folder sees an HDF5 type.
// Errors from the reader become InputError naming the file and the object.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace actsee::datagen::internal {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = other.id_;
      closer_ = other.closer_;
      other.id_ = -1;
    }
    return *this;
  }
  ~Handle() { Reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void Reset() {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

// Silences HDF5's own error printing for the lifetime of the object (the
// caller turns failures into InputError messages instead).
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
};

// Writing (failures are reported as InputError naming `file`).
class Writer {
 public:
  explicit Writer(std::string file, hid_t location) : file_(std::move(file)), loc_(location) {}
  hid_t location() const { return loc_; }
  Handle CreateGroup(const std::string& name) const;
  void StringAttribute(hid_t object, const std::string& name, const std::string& value) const;
  void IntAttribute(hid_t object, const std::string& name, std::int64_t value) const;
  void UintAttribute(hid_t object, const std::string& name, std::uint64_t value) const;
  void DoubleAttribute(hid_t object, const std::string& name, double value) const;
  // Replaces the value of a string attribute by one of the same length.
  void RewriteStringAttribute(hid_t object, const std::string& name,
                              const std::string& value) const;
  // A chunked, deflate-compressed dataset of rows x width (width 0: 1-D).
  void Column(hid_t group, const std::string& name, hid_t mem_type, hid_t file_type,
              const void* data, std::size_t rows, std::size_t width) const;
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::string file_;
  hid_t loc_;
};

// Rows per chunk of every column (the unit a streaming writer fills).
inline constexpr std::size_t kChunkRows = 4096;

// One column created with its final row count and written in consecutive
// blocks of rows. Blocks of whole chunks (kChunkRows rows, the last one
// shorter) give the same bytes as one write of all rows.
class ColumnWriter {
 public:
  ColumnWriter(const Writer& writer, hid_t group, const std::string& name, hid_t mem_type,
               hid_t file_type, std::size_t rows, std::size_t width);
  // Writes the next `rows` rows (rows x max(width, 1) values of mem_type).
  void Write(const void* data, std::size_t rows);
  std::size_t rows() const { return rows_; }
  std::size_t written() const { return written_; }

 private:
  const Writer& writer_;
  std::string name_;
  hid_t mem_type_;
  std::size_t rows_, width_, written_ = 0;
  Handle dataset_;
};

// The longest string attribute read (config_yaml and the world's JSON are a
// few KiB).
inline constexpr std::size_t kMaxStringAttributeBytes = std::size_t{16} << 20;

// Reading with schema checks (failures are InputError "<file>: <field>: ...").
class Reader {
 public:
  Reader(std::string file, hid_t location) : file_(std::move(file)), loc_(location) {}
  Handle OpenGroup(const std::string& name) const;
  bool HasAttribute(hid_t object, const std::string& name) const;
  std::string StringAttribute(hid_t object, const std::string& where,
                              const std::string& name) const;
  std::int64_t IntAttribute(hid_t object, const std::string& where, const std::string& name) const;
  std::uint64_t UintAttribute(hid_t object, const std::string& where,
                              const std::string& name) const;
  double DoubleAttribute(hid_t object, const std::string& where, const std::string& name) const;
  // Reads group/name, checking its rank (1 when width == 0, else 2), its
  // class (integer or float, as mem_type) and, for 2-D, its width.
  // Returns the number of rows; data is resized to rows * max(width, 1).
  template <typename T>
  std::size_t Column(hid_t group, const std::string& where, const std::string& name, hid_t mem_type,
                     std::size_t width, std::vector<T>* data) const;
  // Opens group/name with the checks of Column, without reading it; *rows
  // gets its row count. Read it in blocks with ReadRows.
  Handle OpenColumn(hid_t group, const std::string& where, const std::string& name, hid_t mem_type,
                    std::size_t width, std::size_t* rows) const;
  // Reads rows [first, first + count) of an opened column into data
  // (count x max(width, 1) values of mem_type).
  void ReadRows(hid_t dataset, const std::string& field, hid_t mem_type, std::size_t width,
                std::size_t first, std::size_t count, void* data) const;
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const;

 private:
  std::size_t ColumnShape(hid_t dataset, const std::string& field, hid_t mem_type,
                          std::size_t width) const;
  // Checks the column's layout and each stored chunk's size against its
  // extent before anything is read (libhdf5 does not, on a damaged file).
  void CheckStorage(hid_t dataset, const std::string& field, const hsize_t* dims, int rank,
                    std::size_t value_bytes) const;
  std::string file_;
  hid_t loc_;
};

template <typename T>
std::size_t Reader::Column(hid_t group, const std::string& where, const std::string& name,
                           hid_t mem_type, std::size_t width, std::vector<T>* data) const {
  std::size_t rows = 0;
  const Handle ds = OpenColumn(group, where, name, mem_type, width, &rows);
  data->assign(rows * (width == 0 ? 1 : width), T{});
  if (!data->empty() &&
      H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data->data()) < 0) {
    Fail(where + "/" + name, "cannot read (truncated or corrupt file?)");
  }
  return rows;
}

}  // namespace actsee::datagen::internal
