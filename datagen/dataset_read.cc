// Reading a dataset file: the checked open file (DatasetFile) that both
// ReadDataset and the merge use, and ReadDataset itself, which reads every
// column whole and checks the stored content hash against the columns.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include "core/error.h"
#include "core/shelf.h"
#include "core/shown_number.h"
#include "datagen/dataset.h"
#include "datagen/dataset_file.h"
#include "datagen/dataset_schema.h"
#include "datagen/hdf5_file.h"
#include "datagen/world_json.h"

namespace actsee::datagen {
namespace internal {

namespace {

std::string Shown(double v) { return ShownNumber(v); }

std::string RowOf(std::size_t row, std::size_t width, std::size_t i) {
  if (width == 0) return "row " + std::to_string(row + i);
  return "row " + std::to_string(row + i / width) + ", value " + std::to_string(i % width);
}

bool Is(const char* name, const char* column) { return std::strcmp(name, column) == 0; }

std::string FieldOf(Group group, const char* name) {
  return std::string(GroupName(group)) + "/" + name;
}

// Fails unless every v[i] lies in [lo, hi] (integers).
template <typename T>
void CheckRange(const DatasetFile& f, const std::string& field, const T* v, std::size_t n,
                std::size_t first_row, std::int64_t lo, std::int64_t hi, const char* what) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t x = static_cast<std::int64_t>(v[i]);
    if (x < lo || x > hi) {
      f.reader().Fail(field, RowOf(first_row, 0, i) + ": " + what + " " + std::to_string(x) +
                                 " outside " + std::to_string(lo) + ".." + std::to_string(hi));
    }
  }
}

// Fails unless every v[i] is finite and in [lo, hi].
void CheckFinite(const DatasetFile& f, const std::string& field, const float* v, std::size_t n,
                 std::size_t width, std::size_t first_row, double lo, double hi) {
  for (std::size_t i = 0; i < n * std::max<std::size_t>(width, 1); ++i) {
    if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi) {
      f.reader().Fail(field, RowOf(first_row, width, i) + ": " + Shown(v[i]) +
                                 ", expected a finite value in [" + Shown(lo) + ", " + Shown(hi) +
                                 "]");
    }
  }
}

constexpr std::int64_t kMaxShards = 1 << 20;

// An integer attribute that must lie in [lo, hi].
int IntInRange(const internal::Reader& rd, hid_t object, const std::string& where, const char* name,
               std::int64_t lo, std::int64_t hi) {
  const std::int64_t v = rd.IntAttribute(object, where, name);
  if (v < lo || v > hi) {
    rd.Fail(where + "@" + name,
            std::to_string(v) + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return static_cast<int>(v);
}

// The root attributes that describe the run and the file's part of it.
void CheckProvenance(const internal::Reader& rd, const Dataset& d) {
  if (d.type_names.empty()) rd.Fail("/@type_names", "no type names");
  if (d.scene_begin < 0 || d.scene_end < d.scene_begin) {
    rd.Fail("/@scene_begin", "scene range [" + std::to_string(d.scene_begin) + ", " +
                                 std::to_string(d.scene_end) + ") is empty or negative");
  }
  if (d.total_scenes < d.scene_end) {
    rd.Fail("/@total_scenes", std::to_string(d.total_scenes) + ", expected at least scene_end " +
                                  std::to_string(d.scene_end));
  }
  if (d.shard_count > 0 && d.shard_index >= d.shard_count) {
    rd.Fail("/@shard_index", std::to_string(d.shard_index) + ", expected below shard_count " +
                                 std::to_string(d.shard_count));
  }
  if (d.shard_count == 0 && d.shard_index != 0) {
    rd.Fail("/@shard_index",
            std::to_string(d.shard_index) + ", expected 0 in a partial merge (shard_count 0)");
  }
}

}  // namespace

void CheckColumnValues(const DatasetFile& f, Group group, const char* name, const std::int32_t* v,
                       std::size_t n, std::size_t, std::size_t first_row) {
  const std::string field = FieldOf(group, name);
  const std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
  if (group == Group::kScenes) {  // every /scenes int32 column is a count
    CheckRange(f, field, v, n, first_row, 0, kMax, "count");
  } else if (Is(name, "type")) {
    CheckRange(f, field, v, n, first_row, 0, f.types() - 1, "type");
  } else if (Is(name, "theta_level")) {
    CheckRange(f, field, v, n, first_row, 0, f.shelf().theta_levels - 1, "theta level");
  } else if (Is(name, "occlusion_level")) {
    CheckRange(f, field, v, n, first_row, 0, 9, "occlusion level");
  } else if (Is(name, "cell")) {
    CheckRange(f, field, v, n, first_row, 0, kMaxObservationCells - 1, "cell");
  } else if (Is(name, "px_count_all") || Is(name, "px_count_visib")) {
    CheckRange(f, field, v, n, first_row, 0, kMax, "pixel count");
  }
}

void CheckColumnValues(const DatasetFile& f, Group group, const char* name, const std::int64_t* v,
                       std::size_t n, std::size_t, std::size_t first_row) {
  const std::string field = FieldOf(group, name);
  if (Is(name, "scene_id")) {
    CheckRange(f, field, v, n, first_row, f.header().scene_begin, f.header().scene_end - 1,
               "scene id");
  }
}

void CheckColumnValues(const DatasetFile& f, Group group, const char* name, const std::uint8_t* v,
                       std::size_t n, std::size_t, std::size_t first_row) {
  const std::string field = FieldOf(group, name);
  if (Is(name, "merged")) CheckRange(f, field, v, n, first_row, 0, 1, "merged flag");
}

void CheckColumnValues(const DatasetFile& f, Group group, const char* name, const float* v,
                       std::size_t n, std::size_t width, std::size_t first_row) {
  const std::string field = FieldOf(group, name);
  const double kHuge = std::numeric_limits<float>::max();
  if (Is(name, "occlusion_ratio") || Is(name, "visib_fract")) {
    CheckFinite(f, field, v, n, 0, first_row, 0.0, 1.0);
  } else if (Is(name, "region_ratio")) {
    CheckFinite(f, field, v, n, width, first_row, 0.0, 1.0);
  } else if (Is(name, "x_cm")) {
    CheckFinite(f, field, v, n, 0, first_row, 0.0, f.shelf().depth_cm);
  } else if (Is(name, "y_cm")) {
    CheckFinite(f, field, v, n, 0, first_row, 0.0, f.shelf().width_cm);
  } else if (Is(name, "occupancy")) {  // datagen writes 0/1; a soft grid is in range
    CheckFinite(f, field, v, n, width, first_row, 0.0, 1.0);
  } else if (Is(name, "histogram")) {
    CheckFinite(f, field, v, n, width, first_row, 0.0, 1.0);
    for (std::size_t r = 0; r < n; ++r) {
      double sum = 0.0;
      for (std::size_t k = 0; k < width; ++k) sum += v[r * width + k];
      if (sum != 0.0 && std::abs(sum - 1.0) > 1e-3) {
        f.reader().Fail(field, "row " + std::to_string(first_row + r) + ": sums to " + Shown(sum) +
                                   ", expected 1 (L1-normalised) or 0 (an empty cluster)");
      }
    }
  } else {  // geometry, and any float column the schema adds: finite
    CheckFinite(f, field, v, n, width, first_row, -kHuge, kHuge);
  }
}

DatasetFile::DatasetFile(const std::string& path, const std::string* image) {
  if (image == nullptr) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) throw InputError(path + ": cannot open (no such file or not readable)");
    std::fclose(f);
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      throw InputError(path + ": not an HDF5 file (expected an actsee dataset)");
    }
    file_ = internal::Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  } else {  // the core driver, no backing store: the image is copied, never written
    // libhdf5 names the image: the core driver refuses a name an existing
    // file has, and takes two open images of one name for the same file. So
    // a name no file can have (/dev/null is no folder), one per open, made
    // by snprintf: under a fuzzer, code that sees the count (std::to_string)
    // would give inputs new coverage for the count, not for their bytes.
    static std::atomic<unsigned long long> opened{0};
    char name[64];
    std::snprintf(name, sizeof name, "/dev/null/actsee-image-%llu", opened++);
    internal::Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.valid() || H5Pset_fapl_core(fapl.get(), 64 * 1024, 0) < 0 ||
        H5Pset_file_image(fapl.get(), const_cast<char*>(image->data()), image->size()) < 0) {
      throw InputError(path + ": cannot open as HDF5 (truncated or corrupt?)");
    }
    file_ = internal::Handle(H5Fopen(name, H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  }
  if (!file_.valid()) throw InputError(path + ": cannot open as HDF5 (truncated or corrupt?)");
  reader_ = std::make_unique<internal::Reader>(path, file_.get());
  const internal::Reader& rd = *reader_;
  internal::Handle root(H5Gopen2(file_.get(), "/", H5P_DEFAULT), H5Gclose);
  const hid_t r = root.get();
  if (!rd.HasAttribute(r, "format") || rd.StringAttribute(r, "/", "format") != kFormat) {
    rd.Fail("/@format", std::string("missing or not '") + kFormat + "': not an actsee dataset");
  }
  const std::int64_t version = rd.IntAttribute(r, "/", "format_version");
  if (version == 1) {
    rd.Fail("/@format_version",
            "version 1 is not supported (expected " + std::to_string(kFormatVersion) +
                "): it has no per-region occlusion labels (/clusters/cell, region_ratio) "
                "nor the missed objects (/missed) that tables fit needs; regenerate it with "
                "`actsee datagen`");
  }
  if (version != kFormatVersion) {
    rd.Fail("/@format_version", "version " + std::to_string(version) +
                                    " is not supported (expected " +
                                    std::to_string(kFormatVersion) + ")");
  }
  Dataset& d = header_;
  d.path = path;
  d.tool_version = rd.StringAttribute(r, "/", "tool_version");
  d.seed = rd.UintAttribute(r, "/", "seed");
  stored_hash_ = rd.StringAttribute(r, "/", "content_hash");
  d.config_hash = rd.StringAttribute(r, "/", "config_hash");
  d.config_yaml = rd.StringAttribute(r, "/", "config_yaml");
  d.catalog_json = rd.StringAttribute(r, "/", "catalog_json");
  d.shelf_json = rd.StringAttribute(r, "/", "shelf_json");
  d.camera_json = rd.StringAttribute(r, "/", "camera_json");
  d.type_names = SplitNames(rd.StringAttribute(r, "/", "type_names"));
  d.scene_begin = rd.IntAttribute(r, "/", "scene_begin");
  d.scene_end = rd.IntAttribute(r, "/", "scene_end");
  d.total_scenes = rd.IntAttribute(r, "/", "total_scenes");
  d.shard_index = IntInRange(rd, r, "/", "shard_index", 0, kMaxShards - 1);
  d.shard_count = IntInRange(rd, r, "/", "shard_count", 0, kMaxShards);
  CheckProvenance(rd, d);
  // The one strict reader of shelf_json: the rows' theta levels and
  // positions are checked against the shelf the file was made in.
  shelf_ = ShelfFromJson(d.shelf_json, path + ": /@shelf_json");

  clusters_ = rd.OpenGroup("clusters");
  FeatureSpec& spec = d.clusters.spec;
  const std::string cw = "/clusters";
  const hid_t g = clusters_.get();
  auto int_attr = [&](const char* name) { return IntInRange(rd, g, cw, name, 1, 1 << 30); };
  spec.colour_space = rd.StringAttribute(g, cw, "colour_space");
  spec.hue_bins = int_attr("hue_bins");
  spec.saturation_bins = int_attr("saturation_bins");
  spec.value_bins = int_attr("value_bins");
  spec.occupancy_nx = int_attr("occupancy_nx");
  spec.occupancy_ny = int_attr("occupancy_ny");
  spec.occupancy_nz = int_attr("occupancy_nz");
  spec.occupancy_voxel_cm = rd.DoubleAttribute(g, cw, "occupancy_voxel_cm");
  spec.geometry_dims = int_attr("geometry_dims");
  CheckSpec(spec, path + ": /clusters");
  const std::int64_t rows = rd.IntAttribute(g, cw, "rows");
  if (rows < 0) rd.Fail(cw + "@rows", "negative");
  rows_ = static_cast<std::size_t>(rows);
  scenes_ = rd.OpenGroup("scenes");
  const std::int64_t scene_rows = rd.IntAttribute(scenes_.get(), "/scenes", "rows");
  if (scene_rows < 0) rd.Fail("/scenes@rows", "negative");
  scene_rows_ = static_cast<std::size_t>(scene_rows);
  missed_ = rd.OpenGroup("missed");
  const std::int64_t missed_rows = rd.IntAttribute(missed_.get(), "/missed", "rows");
  if (missed_rows < 0) rd.Fail("/missed@rows", "negative");
  missed_rows_ = static_cast<std::size_t>(missed_rows);
}

internal::Handle DatasetFile::OpenColumn(Group group, const char* name, hid_t mem_type,
                                         std::size_t width) const {
  const std::string where = GroupName(group);
  const std::size_t expected = RowsOf(group);
  const hid_t g = group == Group::kClusters ? clusters()
                  : group == Group::kScenes ? scenes()
                                            : missed();
  std::size_t n = 0;
  internal::Handle ds = reader_->OpenColumn(g, where, name, mem_type, width, &n);
  if (n != expected) {
    reader_->Fail(where + "/" + name,
                  "has " + std::to_string(n) + " rows, expected " + std::to_string(expected));
  }
  return ds;
}

}  // namespace internal

namespace {

using namespace internal;  // NOLINT: the schema's and the HDF5 layer's names

// Reads every column of t (rows rows) from `file`, with the per-row checks
// of the cluster columns.
template <typename Table>
void ReadColumns(const DatasetFile& file, Table& t, std::size_t rows) {
  ForEachColumn(t, [&](const char* name, auto& column, std::size_t width) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    const internal::Handle ds = file.OpenColumn(GroupKindOf<Table>(), name, MemType<T>(), width);
    try {
      column.resize(Values(rows, width));
    } catch (const std::bad_alloc&) {  // the file's row count, not the machine, is at fault
      file.reader().Fail(std::string(GroupOf<Table>()) + "/" + name,
                         std::to_string(rows) + " rows of " +
                             std::to_string(std::max<std::size_t>(width, 1)) +
                             " values do not fit in memory");
    }
    file.reader().ReadRows(ds.get(), std::string(GroupOf<Table>()) + "/" + name, MemType<T>(),
                           width, 0, rows, column.data());
    CheckColumnValues(file, GroupKindOf<Table>(), name, column.data(), rows, width, 0);
  });
}

// Every column of an open file, read whole and checked (ReadDataset's body).
Dataset ReadWhole(const DatasetFile& file) {
  const internal::Reader& rd = file.reader();
  Dataset d = file.header();
  ClusterTable& c = d.clusters;
  ReadColumns(file, c, file.rows());
  ReadColumns(file, d.missed, file.missed_rows());
  d.content_hash = ContentHash(c, d.missed);
  if (d.content_hash != file.stored_hash()) {
    rd.Fail("/@content_hash", "stored " + file.stored_hash() + " but the columns hash to " +
                                  d.content_hash + " (file corrupt or edited)");
  }
  ReadColumns(file, d.scenes, file.scene_rows());
  return d;
}

}  // namespace

Dataset ReadDataset(const std::string& path) {
  internal::QuietErrors quiet;
  return ReadWhole(DatasetFile(path));
}

namespace internal {

Dataset ReadDatasetImage(const std::string& name, const std::string& image) {
  QuietErrors quiet;
  return ReadWhole(DatasetFile(name, &image));
}

}  // namespace internal

}  // namespace actsee::datagen
