// HDF5 helpers: deterministic writing (no object timestamps, fixed chunking)
// and checked reading.
#include "datagen/hdf5_file.h"

#include <algorithm>

#include "core/error.h"

namespace actsee::datagen::internal {
namespace {

constexpr unsigned kDeflateLevel = 4;

// HDF5 closes, at exit, every file still open. A file whose writes failed (a
// full disk) stays in its list after H5Fclose fails, and that exit-time
// close crashes (SIGSEGV in H5F_term_package, HDF5 1.10) after the command
// has printed its error. Every file here is closed by its Handle on every
// path, so the exit-time pass has nothing else to do: it is turned off
// before the library starts (H5dont_atexit must precede every other call).
const bool kNoExitTimeClose = H5dont_atexit() >= 0;

Handle ScalarSpace() { return Handle(H5Screate(H5S_SCALAR), H5Sclose); }

Handle StringType(std::size_t length) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(length, 1));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

}  // namespace

void Writer::Fail(const std::string& what) const {
  throw InputError(file_ + ": cannot write the dataset (" + what + ")");
}

Handle Writer::CreateGroup(const std::string& name) const {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), false);
  Handle g(H5Gcreate2(loc_, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) Fail("group " + name);
  return g;
}

void Writer::StringAttribute(hid_t object, const std::string& name,
                             const std::string& value) const {
  Handle type = StringType(value.size());
  Handle space = ScalarSpace();
  Handle attr(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid()) Fail("attribute " + name);
  std::string padded = value;
  if (padded.empty()) padded.push_back('\0');
  if (H5Awrite(attr.get(), type.get(), padded.data()) < 0) Fail("attribute " + name);
}

void Writer::RewriteStringAttribute(hid_t object, const std::string& name,
                                    const std::string& value) const {
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) Fail("attribute " + name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  ACTSEE_DEMAND(H5Tget_size(type.get()) == std::max<std::size_t>(value.size(), 1),
                "RewriteStringAttribute: " + name + " changes its length");
  if (H5Awrite(attr.get(), type.get(), value.data()) < 0) Fail("attribute " + name);
}

void Writer::IntAttribute(hid_t object, const std::string& name, std::int64_t value) const {
  Handle space = ScalarSpace();
  Handle attr(
      H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    Fail("attribute " + name);
  }
}

void Writer::UintAttribute(hid_t object, const std::string& name, std::uint64_t value) const {
  Handle space = ScalarSpace();
  Handle attr(
      H5Acreate2(object, name.c_str(), H5T_STD_U64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_UINT64, &value) < 0) {
    Fail("attribute " + name);
  }
}

void Writer::DoubleAttribute(hid_t object, const std::string& name, double value) const {
  Handle space = ScalarSpace();
  Handle attr(
      H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    Fail("attribute " + name);
  }
}

void Writer::Column(hid_t group, const std::string& name, hid_t mem_type, hid_t file_type,
                    const void* data, std::size_t rows, std::size_t width) const {
  ColumnWriter column(*this, group, name, mem_type, file_type, rows, width);
  if (rows > 0) column.Write(data, rows);
}

ColumnWriter::ColumnWriter(const Writer& writer, hid_t group, const std::string& name,
                           hid_t mem_type, hid_t file_type, std::size_t rows, std::size_t width)
    : writer_(writer), name_(name), mem_type_(mem_type), rows_(rows), width_(width) {
  const int rank = width == 0 ? 1 : 2;
  const hsize_t dims[2] = {rows, width};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, width};
  Handle space(H5Screate_simple(rank, dims, max_dims), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), false);
  const hsize_t chunk_rows =
      std::max<hsize_t>(1, std::min<hsize_t>(kChunkRows, std::max<hsize_t>(rows, 1)));
  const hsize_t chunk[2] = {chunk_rows, width};
  H5Pset_chunk(dcpl.get(), rank, chunk);
  H5Pset_shuffle(dcpl.get());
  H5Pset_deflate(dcpl.get(), kDeflateLevel);
  dataset_ = Handle(
      H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
      H5Dclose);
  if (!dataset_.valid()) writer_.Fail("dataset " + name);
}

void ColumnWriter::Write(const void* data, std::size_t rows) {
  ACTSEE_DEMAND(written_ + rows <= rows_, "ColumnWriter::Write past the column's end");
  if (rows == 0) return;
  const int rank = width_ == 0 ? 1 : 2;
  const hsize_t start[2] = {written_, 0};
  const hsize_t count[2] = {rows, width_};
  Handle file_space(H5Dget_space(dataset_.get()), H5Sclose);
  Handle mem_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
      H5Dwrite(dataset_.get(), mem_type_, mem_space.get(), file_space.get(), H5P_DEFAULT, data) <
          0) {
    writer_.Fail("dataset " + name_);
  }
  written_ += rows;
}

void Reader::Fail(const std::string& field, const std::string& what) const {
  throw InputError(file_ + ": " + field + ": " + what);
}

Handle Reader::OpenGroup(const std::string& name) const {
  if (H5Lexists(loc_, name.c_str(), H5P_DEFAULT) <= 0) {
    Fail(name, "missing group (not an actsee dataset?)");
  }
  Handle g(H5Gopen2(loc_, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) Fail(name, "not a group");
  return g;
}

bool Reader::HasAttribute(hid_t object, const std::string& name) const {
  return H5Aexists(object, name.c_str()) > 0;
}

namespace {

Handle OpenAttribute(const Reader& r, hid_t object, const std::string& field,
                     const std::string& name, H5T_class_t expected) {
  if (!r.HasAttribute(object, name)) r.Fail(field, "missing attribute");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) r.Fail(field, "cannot open attribute");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Tget_class(type.get()) != expected) r.Fail(field, "attribute has the wrong type");
  if (H5Sget_simple_extent_npoints(space.get()) != 1) r.Fail(field, "attribute is not a scalar");
  return attr;
}

}  // namespace

std::string Reader::StringAttribute(hid_t object, const std::string& where,
                                    const std::string& name) const {
  const std::string field = where + "@" + name;
  Handle attr = OpenAttribute(*this, object, field, name, H5T_STRING);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  // Read in the file's own character set: ASCII (h5py's numpy.bytes_) is a
  // subset of the UTF-8 that actsee writes. Variable-length strings (h5py's
  // str) are read too.
  const H5T_cset_t cset = H5Tget_cset(type.get());
  const std::string cannot = "cannot read attribute (expected a string, ASCII or UTF-8)";
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    char* text = nullptr;
    if (H5Tset_size(mem.get(), H5T_VARIABLE) < 0 || H5Tset_cset(mem.get(), cset) < 0 ||
        H5Aread(attr.get(), mem.get(), &text) < 0) {
      Fail(field, cannot);
    }
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string value(size, '\0');
  Handle mem = StringType(size);
  H5Tset_cset(mem.get(), cset);
  if (H5Aread(attr.get(), mem.get(), value.data()) < 0) Fail(field, cannot);
  const std::size_t end = value.find('\0');
  if (end != std::string::npos) value.resize(end);
  return value;
}

std::int64_t Reader::IntAttribute(hid_t object, const std::string& where,
                                  const std::string& name) const {
  const std::string field = where + "@" + name;
  Handle attr = OpenAttribute(*this, object, field, name, H5T_INTEGER);
  std::int64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0) Fail(field, "cannot read attribute");
  return v;
}

std::uint64_t Reader::UintAttribute(hid_t object, const std::string& where,
                                    const std::string& name) const {
  const std::string field = where + "@" + name;
  Handle attr = OpenAttribute(*this, object, field, name, H5T_INTEGER);
  std::uint64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_UINT64, &v) < 0) Fail(field, "cannot read attribute");
  return v;
}

double Reader::DoubleAttribute(hid_t object, const std::string& where,
                               const std::string& name) const {
  const std::string field = where + "@" + name;
  Handle attr = OpenAttribute(*this, object, field, name, H5T_FLOAT);
  double v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) Fail(field, "cannot read attribute");
  return v;
}

Handle Reader::OpenColumn(hid_t group, const std::string& where, const std::string& name,
                          hid_t mem_type, std::size_t width, std::size_t* rows) const {
  const std::string field = where + "/" + name;
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) Fail(field, "missing dataset");
  Handle ds(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) Fail(field, "cannot open dataset");
  *rows = ColumnShape(ds.get(), field, mem_type, width);
  return ds;
}

void Reader::ReadRows(hid_t dataset, const std::string& field, hid_t mem_type, std::size_t width,
                      std::size_t first, std::size_t count, void* data) const {
  if (count == 0) return;
  const int rank = width == 0 ? 1 : 2;
  const hsize_t start[2] = {first, 0};
  const hsize_t size[2] = {count, width};
  Handle file_space(H5Dget_space(dataset), H5Sclose);
  Handle mem_space(H5Screate_simple(rank, size, nullptr), H5Sclose);
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, size, nullptr) < 0 ||
      H5Dread(dataset, mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data) < 0) {
    Fail(field, "cannot read (truncated or corrupt file?)");
  }
}

std::size_t Reader::ColumnShape(hid_t dataset, const std::string& field, hid_t mem_type,
                                std::size_t width) const {
  Handle type(H5Dget_type(dataset), H5Tclose);
  if (H5Tget_class(type.get()) != H5Tget_class(mem_type)) {
    Fail(field, H5Tget_class(mem_type) == H5T_FLOAT ? "expected floating-point values"
                                                    : "expected integer values");
  }
  Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  const int expected_rank = width == 0 ? 1 : 2;
  if (rank != expected_rank) {
    Fail(field, "expected rank " + std::to_string(expected_rank) + ", got " + std::to_string(rank));
  }
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (width != 0 && dims[1] != width) {
    Fail(field, "expected width " + std::to_string(width) + " (from the feature spec), got " +
                    std::to_string(dims[1]));
  }
  return static_cast<std::size_t>(dims[0]);
}

}  // namespace actsee::datagen::internal
