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

// True when `type` is one of HDF5's standard integers (1, 2, 4 or 8 bytes)
// or IEEE floats (4 or 8 bytes), in either byte order. Anything else in an
// actsee column or number attribute is a damaged header: libhdf5 1.10.8
// converts a type whose size field was corrupted (a 4-byte int32 read as
// 16777220 bytes) by reading past its buffers (docs/dataset.md), so the
// reader refuses it before any read.
bool IsStandardNumber(hid_t type) {
  const hid_t kTypes[] = {H5T_STD_I8LE,   H5T_STD_I8BE,   H5T_STD_U8LE,   H5T_STD_U8BE,
                          H5T_STD_I16LE,  H5T_STD_I16BE,  H5T_STD_U16LE,  H5T_STD_U16BE,
                          H5T_STD_I32LE,  H5T_STD_I32BE,  H5T_STD_U32LE,  H5T_STD_U32BE,
                          H5T_STD_I64LE,  H5T_STD_I64BE,  H5T_STD_U64LE,  H5T_STD_U64BE,
                          H5T_IEEE_F32LE, H5T_IEEE_F32BE, H5T_IEEE_F64LE, H5T_IEEE_F64BE};
  for (const hid_t t : kTypes) {
    if (H5Tequal(type, t) > 0) return true;
  }
  return false;
}

std::string Bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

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

namespace {

// A scalar number attribute, stored as file_type, written from *value of mem_type.
void WriteNumberAttribute(const Writer& w, hid_t object, const std::string& name, hid_t file_type,
                          hid_t mem_type, const void* value) {
  Handle space = ScalarSpace();
  Handle attr(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), mem_type, value) < 0) w.Fail("attribute " + name);
}

}  // namespace

void Writer::IntAttribute(hid_t object, const std::string& name, std::int64_t value) const {
  WriteNumberAttribute(*this, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Writer::UintAttribute(hid_t object, const std::string& name, std::uint64_t value) const {
  WriteNumberAttribute(*this, object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

void Writer::DoubleAttribute(hid_t object, const std::string& name, double value) const {
  WriteNumberAttribute(*this, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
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
  if (H5Sget_simple_extent_type(space.get()) != H5S_SCALAR &&
      H5Sget_simple_extent_npoints(space.get()) != 1) {
    r.Fail(field, "attribute is not a scalar");
  }
  if (expected != H5T_STRING && !IsStandardNumber(type.get())) {
    r.Fail(field, "attribute is not a standard integer or float (damaged header?)");
  }
  if (expected == H5T_STRING && H5Tis_variable_str(type.get()) <= 0) {
    // A fixed-length string holds its size in bytes; a damaged size would
    // have libhdf5 read past the stored value.
    const std::size_t size = H5Tget_size(type.get());
    if (size > kMaxStringAttributeBytes || H5Aget_storage_size(attr.get()) != size) {
      r.Fail(field, "string attribute of " + Bytes(size) + " with " +
                        Bytes(H5Aget_storage_size(attr.get())) +
                        " stored (damaged header, or over the " + Bytes(kMaxStringAttributeBytes) +
                        " limit)");
    }
  }
  return attr;
}

// A scalar number attribute of class `kind`, read as mem_type into a T.
template <typename T>
T ReadNumberAttribute(const Reader& r, hid_t object, const std::string& where,
                      const std::string& name, H5T_class_t kind, hid_t mem_type) {
  const std::string field = where + "@" + name;
  Handle attr = OpenAttribute(r, object, field, name, kind);
  T v = 0;
  if (H5Aread(attr.get(), mem_type, &v) < 0) r.Fail(field, "cannot read attribute");
  return v;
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
  return ReadNumberAttribute<std::int64_t>(*this, object, where, name, H5T_INTEGER,
                                           H5T_NATIVE_INT64);
}

std::uint64_t Reader::UintAttribute(hid_t object, const std::string& where,
                                    const std::string& name) const {
  return ReadNumberAttribute<std::uint64_t>(*this, object, where, name, H5T_INTEGER,
                                            H5T_NATIVE_UINT64);
}

double Reader::DoubleAttribute(hid_t object, const std::string& where,
                               const std::string& name) const {
  return ReadNumberAttribute<double>(*this, object, where, name, H5T_FLOAT, H5T_NATIVE_DOUBLE);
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
  if (!IsStandardNumber(type.get())) {
    Fail(field, "stored as a non-standard " + Bytes(H5Tget_size(type.get())) +
                    " number type (damaged header?)");
  }
  CheckStorage(dataset, field, dims, rank, H5Tget_size(type.get()));
  return static_cast<std::size_t>(dims[0]);
}

void Reader::CheckStorage(hid_t dataset, const std::string& field, const hsize_t* dims, int rank,
                          std::size_t value_bytes) const {
  Handle dcpl(H5Dget_create_plist(dataset), H5Pclose);
  const H5D_layout_t layout = H5Pget_layout(dcpl.get());
  const std::uint64_t values = dims[0] * (rank == 2 ? dims[1] : 1);
  if (layout == H5D_COMPACT || layout == H5D_CONTIGUOUS) {
    // Compact data lives in the object header: its size must be the extent's.
    const std::uint64_t stored = H5Dget_storage_size(dataset);
    if (stored != values * value_bytes && (layout == H5D_COMPACT || stored != 0)) {
      Fail(field, Bytes(stored) + " stored for " + std::to_string(values) + " values of " +
                      Bytes(value_bytes) + " (truncated or corrupt file?)");
    }
    return;
  }
  if (layout != H5D_CHUNKED)
    Fail(field, "not a layout actsee reads (compact, contiguous or chunked)");
  hsize_t chunk[2] = {0, 0};
  if (H5Pget_chunk(dcpl.get(), 2, chunk) != rank || chunk[0] == 0 || (rank == 2 && chunk[1] == 0)) {
    Fail(field, "chunk shape does not match the column (damaged header?)");
  }
  // The filters actsee and h5py write; a chunk stored without its deflate
  // step (the filter mask says so) must hold the whole chunk's bytes, since
  // libhdf5 1.10.8 copies a chunk's nominal size out of what it decoded.
  unsigned deflate_bit = 0, fletcher_bit = 0;
  const int filters = H5Pget_nfilters(dcpl.get());
  for (int k = 0; k < filters; ++k) {
    unsigned flags = 0;
    std::size_t n = 0;
    const H5Z_filter_t id = H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags, &n,
                                           nullptr, 0, nullptr, nullptr);
    if (id == H5Z_FILTER_DEFLATE) {
      deflate_bit |= 1u << k;
    } else if (id == H5Z_FILTER_FLETCHER32) {
      fletcher_bit |= 1u << k;
    } else if (id != H5Z_FILTER_SHUFFLE) {
      Fail(field, "compressed with HDF5 filter " + std::to_string(id) +
                      ", which actsee does not read (deflate, shuffle, fletcher32)");
    }
  }
  const std::uint64_t chunk_bytes = chunk[0] * (rank == 2 ? chunk[1] : 1) * value_bytes;
  const unsigned all = filters >= 32 ? ~0u : (1u << filters) - 1;
  auto check = [&](hsize_t row, unsigned mask, haddr_t address, hsize_t size) {
    if (address == HADDR_UNDEF) return;  // never written: read as the fill value
    const bool inflated = (deflate_bit & ~mask) != 0;
    const std::uint64_t expected = chunk_bytes + ((fletcher_bit & ~mask) != 0 ? 4 : 0);
    if ((mask & ~all) != 0 || (!inflated && size != expected)) {
      Fail(field, "chunk at row " + std::to_string(row) + ": " + Bytes(size) +
                      " stored, expected " + Bytes(expected) + " (corrupt file?)");
    }
  };
  // Each stored chunk once: looked up by its row when the column is dense
  // (as every file actsee writes), else visited by index (the work is
  // bounded by the chunks stored, whatever extent a damaged file claims).
  Handle space(H5Dget_space(dataset), H5Sclose);
  hsize_t stored = 0;
  if (H5Dget_num_chunks(dataset, space.get(), &stored) < 0) {
    Fail(field, "cannot read the chunk index (truncated or corrupt file?)");
  }
  const hsize_t extent_chunks = dims[0] / chunk[0] + (dims[0] % chunk[0] != 0 ? 1 : 0);
  const bool dense = extent_chunks <= 2 * stored + 64;
  for (hsize_t i = 0; i < (dense ? extent_chunks : stored); ++i) {
    hsize_t offset[2] = {dense ? i * chunk[0] : 0, 0};
    unsigned mask = 0;
    haddr_t address = HADDR_UNDEF;
    hsize_t size = 0;
    const herr_t got =
        dense ? H5Dget_chunk_info_by_coord(dataset, offset, &mask, &address, &size)
              : H5Dget_chunk_info(dataset, space.get(), i, offset, &mask, &address, &size);
    if (got < 0) Fail(field, "cannot read the chunk index (truncated or corrupt file?)");
    check(offset[0], mask, address, size);
  }
}

}  // namespace actsee::datagen::internal
