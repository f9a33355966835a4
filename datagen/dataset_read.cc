// Reading a dataset file: the checked open file (DatasetFile) that both
// ReadDataset and the merge use, and ReadDataset itself, which reads every
// column whole and checks the stored content hash against the columns.
#include <cstdio>
#include <memory>
#include <string>

#include "core/error.h"
#include "datagen/dataset.h"
#include "datagen/dataset_file.h"
#include "datagen/dataset_schema.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen {
namespace internal {

void CheckClusterValues(const internal::Reader& rd, const char* name, const std::int32_t* v,
                        std::size_t n, std::size_t first_row, int types) {
  const std::string cw = "/clusters";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string row = std::to_string(first_row + i);
    if (std::strcmp(name, "type") == 0 && (v[i] < 0 || v[i] >= types)) {
      rd.Fail(cw + "/type", "row " + row + ": type " + std::to_string(v[i]) + " outside 0.." +
                                std::to_string(types - 1));
    }
    if (std::strcmp(name, "occlusion_level") == 0 && (v[i] < 0 || v[i] > 9)) {
      rd.Fail(cw + "/occlusion_level", "row " + row + ": outside 0..9");
    }
    if (std::strcmp(name, "theta_level") == 0 && v[i] < 0) {
      rd.Fail(cw + "/theta_level", "row " + row + " < 0");
    }
  }
}

DatasetFile::DatasetFile(const std::string& path) {
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) throw InputError(path + ": cannot open (no such file or not readable)");
    std::fclose(f);
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(path + ": not an HDF5 file (expected an actsee dataset)");
  }
  file_ = internal::Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) throw InputError(path + ": cannot open as HDF5 (truncated or corrupt?)");
  reader_ = std::make_unique<internal::Reader>(path, file_.get());
  const internal::Reader& rd = *reader_;
  internal::Handle root(H5Gopen2(file_.get(), "/", H5P_DEFAULT), H5Gclose);
  const hid_t r = root.get();
  if (!rd.HasAttribute(r, "format") || rd.StringAttribute(r, "/", "format") != kFormat) {
    rd.Fail("/@format", std::string("missing or not '") + kFormat +
                            "': not an actsee dataset");
  }
  const std::int64_t version = rd.IntAttribute(r, "/", "format_version");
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
  d.shard_index = static_cast<int>(rd.IntAttribute(r, "/", "shard_index"));
  d.shard_count = static_cast<int>(rd.IntAttribute(r, "/", "shard_count"));
  if (d.type_names.empty()) rd.Fail("/@type_names", "no type names");
  if (d.scene_begin < 0 || d.scene_end < d.scene_begin) {
    rd.Fail("/@scene_begin", "scene range is empty or negative");
  }

  clusters_ = rd.OpenGroup("clusters");
  FeatureSpec& spec = d.clusters.spec;
  const std::string cw = "/clusters";
  const hid_t g = clusters_.get();
  auto int_attr = [&](const char* name) {
    return static_cast<int>(rd.IntAttribute(g, cw, name));
  };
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
}

internal::Handle DatasetFile::OpenColumn(bool cluster_column, const char* name, hid_t mem_type,
                                         std::size_t width) const {
  const std::string where = cluster_column ? "/clusters" : "/scenes";
  const std::size_t expected = cluster_column ? rows_ : scene_rows_;
  std::size_t n = 0;
  internal::Handle ds = reader_->OpenColumn(cluster_column ? clusters() : scenes(), where, name,
                                            mem_type, width, &n);
  if (n != expected) {
    reader_->Fail(where + "/" + name, "has " + std::to_string(n) + " rows, expected " +
                                          std::to_string(expected));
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
    const internal::Handle ds = file.OpenColumn(kIsClusterTable<Table>, name, MemType<T>(), width);
    column.resize(Values(rows, width));
    file.reader().ReadRows(ds.get(), std::string(GroupOf<Table>()) + "/" + name, MemType<T>(),
                           width, 0, rows, column.data());
    if constexpr (kIsClusterTable<Table>) {
      CheckClusterValues(file.reader(), name, column.data(), rows, 0, file.types());
    }
  });
}

}  // namespace

Dataset ReadDataset(const std::string& path) {
  internal::QuietErrors quiet;
  const DatasetFile file(path);
  const internal::Reader& rd = file.reader();
  Dataset d = file.header();
  ClusterTable& c = d.clusters;
  ReadColumns(file, c, file.rows());
  d.content_hash = ContentHash(c);
  if (d.content_hash != file.stored_hash()) {
    rd.Fail("/@content_hash", "stored " + file.stored_hash() + " but the columns hash to " +
                                  d.content_hash + " (file corrupt or edited)");
  }
  ReadColumns(file, d.scenes, file.scene_rows());
  return d;
}

}  // namespace actsee::datagen
