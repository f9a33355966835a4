// The HDF5 form of a dataset (schema in docs/dataset.md): root attributes for
// provenance, /clusters with one dataset per column, /scenes with one row per
// scene. Written deterministically (no timestamps), so the same rows give the
// same bytes; read back with every group, dataset and attribute checked.
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen {

bool operator==(const FeatureSpec& a, const FeatureSpec& b) {
  return a.colour_space == b.colour_space && a.hue_bins == b.hue_bins &&
         a.saturation_bins == b.saturation_bins && a.value_bins == b.value_bins &&
         a.occupancy_nx == b.occupancy_nx && a.occupancy_ny == b.occupancy_ny &&
         a.occupancy_nz == b.occupancy_nz && a.occupancy_voxel_cm == b.occupancy_voxel_cm &&
         a.geometry_dims == b.geometry_dims;
}

namespace {

constexpr const char* kFormat = "actsee-dataset";
constexpr std::int64_t kFormatVersion = 1;

template <typename T>
hid_t MemType() {
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

template <typename T>
hid_t FileType() {
  if constexpr (std::is_same_v<T, float>) return H5T_IEEE_F32LE;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_STD_I32LE;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
}

// Every cluster column in schema order: f(name, column, width); width 0 for a
// 1-D column. Table may be const or not.
template <typename Table, typename F>
void ForEachClusterColumn(Table& t, F&& f) {
  f("type", t.type, 0);
  f("theta_level", t.theta_level, 0);
  f("occlusion_level", t.occlusion_level, 0);
  f("occlusion_ratio", t.occlusion_ratio, 0);
  f("x_cm", t.x_cm, 0);
  f("y_cm", t.y_cm, 0);
  f("visib_fract", t.visib_fract, 0);
  f("px_count_all", t.px_count_all, 0);
  f("px_count_visib", t.px_count_visib, 0);
  f("scene_id", t.scene_id, 0);
  f("merged", t.merged, 0);
  f("histogram", t.histogram, static_cast<std::size_t>(t.spec.histogram_size()));
  f("occupancy", t.occupancy, static_cast<std::size_t>(t.spec.occupancy_size()));
  f("geometry", t.geometry, static_cast<std::size_t>(t.spec.geometry_dims));
}

template <typename Table, typename F>
void ForEachSceneColumn(Table& t, F&& f) {
  f("scene_id", t.scene_id, 0);
  f("object_count", t.object_count, 0);
  f("cluster_count", t.cluster_count, 0);
  f("missed_count", t.missed_count, 0);
  f("merged_count", t.merged_count, 0);
  f("spurious_count", t.spurious_count, 0);
}

void Fnv1a(const void* data, std::size_t size, std::uint64_t* h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    *h ^= p[i];
    *h *= 0x100000001b3ULL;
  }
}

std::string Hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void CheckSpec(const FeatureSpec& s, const std::string& where) {
  auto bad = [&](const char* field) {
    throw InputError(where + ": feature spec field " + field + " must be > 0");
  };
  if (s.hue_bins <= 0) bad("hue_bins");
  if (s.saturation_bins <= 0) bad("saturation_bins");
  if (s.value_bins <= 0) bad("value_bins");
  if (s.occupancy_nx <= 0) bad("occupancy_nx");
  if (s.occupancy_ny <= 0) bad("occupancy_ny");
  if (s.occupancy_nz <= 0) bad("occupancy_nz");
  if (!(s.occupancy_voxel_cm > 0.0)) bad("occupancy_voxel_cm");
  if (s.geometry_dims <= 0) bad("geometry_dims");
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += '\n';
    out += names[i];
  }
  return out;
}

std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string ContentHash(const ClusterTable& clusters) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  ForEachClusterColumn(clusters, [&h](const char* name, const auto& column, std::size_t) {
    Fnv1a(name, std::strlen(name), &h);
    const std::uint64_t n = column.size();
    Fnv1a(&n, sizeof n, &h);
    Fnv1a(column.data(), column.size() * sizeof(column[0]), &h);
  });
  return Hex(h);
}

void WriteDataset(const std::string& path, const Dataset& d) {
  const ClusterTable& c = d.clusters;
  CheckSpec(c.spec, path);
  const std::size_t rows = c.rows();
  ForEachClusterColumn(c, [&](const char* name, const auto& column, std::size_t width) {
    ACTSEE_DEMAND(column.size() == rows * (width == 0 ? 1 : width),
                  std::string("cluster column ") + name + " has the wrong length");
  });
  const std::size_t scene_rows = d.scenes.rows();
  ForEachSceneColumn(d.scenes, [&](const char* name, const auto& column, std::size_t) {
    ACTSEE_DEMAND(column.size() == scene_rows,
                  std::string("scene column ") + name + " has the wrong length");
  });

  internal::QuietErrors quiet;
  const std::string temp = TemporaryPathFor(path);
  {
    internal::Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    internal::Handle file(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT),
                          H5Fclose);
    if (!file.valid()) throw InputError(path + ": cannot create the output file");
    try {
      internal::Writer w(path, file.get());
      internal::Handle root(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose);
      const hid_t r = root.get();
      w.StringAttribute(r, "format", kFormat);
      w.IntAttribute(r, "format_version", kFormatVersion);
      w.StringAttribute(r, "tool_version", d.tool_version);
      w.UintAttribute(r, "seed", d.seed);
      w.StringAttribute(r, "content_hash", ContentHash(c));
      w.StringAttribute(r, "config_hash", d.config_hash);
      w.StringAttribute(r, "config_yaml", d.config_yaml);
      w.StringAttribute(r, "catalog_json", d.catalog_json);
      w.StringAttribute(r, "shelf_json", d.shelf_json);
      w.StringAttribute(r, "camera_json", d.camera_json);
      w.StringAttribute(r, "type_names", JoinNames(d.type_names));
      w.IntAttribute(r, "scene_begin", d.scene_begin);
      w.IntAttribute(r, "scene_end", d.scene_end);
      w.IntAttribute(r, "total_scenes", d.total_scenes);
      w.IntAttribute(r, "shard_index", d.shard_index);
      w.IntAttribute(r, "shard_count", d.shard_count);

      internal::Handle g = w.CreateGroup("clusters");
      w.StringAttribute(g.get(), "colour_space", c.spec.colour_space);
      w.IntAttribute(g.get(), "hue_bins", c.spec.hue_bins);
      w.IntAttribute(g.get(), "saturation_bins", c.spec.saturation_bins);
      w.IntAttribute(g.get(), "value_bins", c.spec.value_bins);
      w.IntAttribute(g.get(), "occupancy_nx", c.spec.occupancy_nx);
      w.IntAttribute(g.get(), "occupancy_ny", c.spec.occupancy_ny);
      w.IntAttribute(g.get(), "occupancy_nz", c.spec.occupancy_nz);
      w.DoubleAttribute(g.get(), "occupancy_voxel_cm", c.spec.occupancy_voxel_cm);
      w.IntAttribute(g.get(), "geometry_dims", c.spec.geometry_dims);
      w.IntAttribute(g.get(), "rows", static_cast<std::int64_t>(rows));
      ForEachClusterColumn(c, [&](const char* name, const auto& column, std::size_t width) {
        using T = typename std::decay_t<decltype(column)>::value_type;
        w.Column(g.get(), name, MemType<T>(), FileType<T>(), column.data(), rows, width);
      });

      internal::Handle s = w.CreateGroup("scenes");
      w.IntAttribute(s.get(), "rows", static_cast<std::int64_t>(scene_rows));
      ForEachSceneColumn(d.scenes, [&](const char* name, const auto& column, std::size_t) {
        using T = typename std::decay_t<decltype(column)>::value_type;
        w.Column(s.get(), name, MemType<T>(), FileType<T>(), column.data(), scene_rows, 0);
      });
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) w.Fail("flush");
    } catch (...) {
      file.Reset();
      std::remove(temp.c_str());
      throw;
    }
  }
  CommitTemporary(temp, path);
}

Dataset ReadDataset(const std::string& path) {
  internal::QuietErrors quiet;
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) throw InputError(path + ": cannot open (no such file or not readable)");
    std::fclose(f);
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(path + ": not an HDF5 file (expected an actsee dataset)");
  }
  internal::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(path + ": cannot open as HDF5 (truncated or corrupt?)");
  internal::Reader rd(path, file.get());
  internal::Handle root(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose);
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
  Dataset d;
  d.path = path;
  d.tool_version = rd.StringAttribute(r, "/", "tool_version");
  d.seed = rd.UintAttribute(r, "/", "seed");
  const std::string stored_hash = rd.StringAttribute(r, "/", "content_hash");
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

  internal::Handle g = rd.OpenGroup("clusters");
  ClusterTable& c = d.clusters;
  const std::string cw = "/clusters";
  auto int_attr = [&](const char* name) {
    return static_cast<int>(rd.IntAttribute(g.get(), cw, name));
  };
  c.spec.colour_space = rd.StringAttribute(g.get(), cw, "colour_space");
  c.spec.hue_bins = int_attr("hue_bins");
  c.spec.saturation_bins = int_attr("saturation_bins");
  c.spec.value_bins = int_attr("value_bins");
  c.spec.occupancy_nx = int_attr("occupancy_nx");
  c.spec.occupancy_ny = int_attr("occupancy_ny");
  c.spec.occupancy_nz = int_attr("occupancy_nz");
  c.spec.occupancy_voxel_cm = rd.DoubleAttribute(g.get(), cw, "occupancy_voxel_cm");
  c.spec.geometry_dims = int_attr("geometry_dims");
  CheckSpec(c.spec, path + ": /clusters");
  const auto rows = static_cast<std::size_t>(rd.IntAttribute(g.get(), cw, "rows"));
  ForEachClusterColumn(c, [&](const char* name, auto& column, std::size_t width) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    const std::size_t n = rd.Column(g.get(), cw, name, MemType<T>(), width, &column);
    if (n != rows) {
      rd.Fail(cw + "/" + name, "has " + std::to_string(n) + " rows, expected " +
                                   std::to_string(rows));
    }
  });
  const int types = static_cast<int>(d.type_names.size());
  for (std::size_t i = 0; i < rows; ++i) {
    if (c.type[i] < 0 || c.type[i] >= types) {
      rd.Fail(cw + "/type", "row " + std::to_string(i) + ": type " + std::to_string(c.type[i]) +
                                " outside 0.." + std::to_string(types - 1));
    }
    if (c.occlusion_level[i] < 0 || c.occlusion_level[i] > 9) {
      rd.Fail(cw + "/occlusion_level", "row " + std::to_string(i) + ": outside 0..9");
    }
    if (c.theta_level[i] < 0) rd.Fail(cw + "/theta_level", "row " + std::to_string(i) + " < 0");
  }
  d.content_hash = ContentHash(c);
  if (d.content_hash != stored_hash) {
    rd.Fail("/@content_hash", "stored " + stored_hash + " but the columns hash to " +
                                  d.content_hash + " (file corrupt or edited)");
  }

  internal::Handle s = rd.OpenGroup("scenes");
  const std::string sw = "/scenes";
  const auto scene_rows = static_cast<std::size_t>(rd.IntAttribute(s.get(), sw, "rows"));
  ForEachSceneColumn(d.scenes, [&](const char* name, auto& column, std::size_t) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    const std::size_t n = rd.Column(s.get(), sw, name, MemType<T>(), 0, &column);
    if (n != scene_rows) {
      rd.Fail(sw + "/" + name, "has " + std::to_string(n) + " rows, expected " +
                                   std::to_string(scene_rows));
    }
  });
  return d;
}

}  // namespace actsee::datagen
