// The HDF5 form of a dataset (schema in docs/dataset.md): root attributes for
// provenance, /clusters with one dataset per column, /scenes with one row per
// scene. Written deterministically (no timestamps), so the same rows give the
// same bytes; read back with every group, dataset and attribute checked.
// Merging shards streams each column chunk by chunk, so its memory does not
// grow with the dataset, and writes the bytes WriteDataset would.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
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

// The columns of either table, and the words naming its group: what the
// per-group writing, reading and checking below share.
template <typename Table>
constexpr bool kIsClusterTable = std::is_same_v<std::remove_const_t<Table>, ClusterTable>;

template <typename Table, typename F>
void ForEachColumn(Table& t, F&& f) {
  if constexpr (kIsClusterTable<Table>) {
    ForEachClusterColumn(t, f);
  } else {
    ForEachSceneColumn(t, f);
  }
}

template <typename Table>
const char* GroupOf() {  // the HDF5 group
  return kIsClusterTable<Table> ? "/clusters" : "/scenes";
}

template <typename Table>
const char* ColumnKind() {  // in messages: "cluster column x"
  return kIsClusterTable<Table> ? "cluster" : "scene";
}

// The content hash: 64-bit FNV-1a over, for each cluster column in schema
// order, its name, its value count and its values. Fed in pieces, so a merge
// can hash columns it never holds whole.
class ContentHasher {
 public:
  void BeginColumn(const char* name, std::uint64_t values) {
    Add(name, std::strlen(name));
    Add(&values, sizeof values);
  }
  void Add(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  std::string Hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

// Written first and replaced once the columns are hashed: a hash has 16 hex
// digits, so the attribute keeps its size and place in the file.
constexpr const char* kHashPlaceholder = "0000000000000000";

std::size_t Values(std::size_t rows, std::size_t width) { return rows * std::max<std::size_t>(width, 1); }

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
  ContentHasher h;
  ForEachClusterColumn(clusters, [&h](const char* name, const auto& column, std::size_t) {
    h.BeginColumn(name, column.size());
    h.Add(column.data(), column.size() * sizeof(column[0]));
  });
  return h.Hex();
}

namespace {

// Writes each column of the group `group` (shaped as `shape`, whose columns
// are not looked at) with `rows` rows: fill(name, column, width, writer)
// writes them, and must write every row.
template <typename Table, typename Fill>
void WriteColumns(internal::Writer& w, hid_t group, const Table& shape, std::size_t rows,
                  Fill& fill) {
  ForEachColumn(shape, [&](const char* name, const auto& column, std::size_t width) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    internal::ColumnWriter cw(w, group, name, MemType<T>(), FileType<T>(), rows, width);
    fill(name, column, width, cw);
    ACTSEE_DEMAND(cw.written() == rows,
                  std::string(ColumnKind<Table>()) + " column " + name + " not filled");
  });
}

// Writes a dataset file through a temporary name: the attributes of `header`
// (its columns are not looked at), `rows` cluster rows and `scene_rows` scene
// rows. fill_clusters(name, column, width, writer) and fill_scenes(...) write
// each column in schema order (`column` is an empty vector of the column's
// type); content_hash() is asked for after the columns are written. Both
// WriteDataset and the merge come through here, with the same sequence of
// HDF5 calls, so the same rows give the same bytes either way.
template <typename FillClusters, typename FillScenes, typename Hash>
void WriteDatasetFile(const std::string& path, const Dataset& header, std::size_t rows,
                      std::size_t scene_rows, FillClusters&& fill_clusters,
                      FillScenes&& fill_scenes, Hash&& content_hash) {
  const Dataset& d = header;
  const FeatureSpec& spec = header.clusters.spec;
  CheckSpec(spec, path);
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
      w.StringAttribute(r, "content_hash", kHashPlaceholder);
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
      w.StringAttribute(g.get(), "colour_space", spec.colour_space);
      w.IntAttribute(g.get(), "hue_bins", spec.hue_bins);
      w.IntAttribute(g.get(), "saturation_bins", spec.saturation_bins);
      w.IntAttribute(g.get(), "value_bins", spec.value_bins);
      w.IntAttribute(g.get(), "occupancy_nx", spec.occupancy_nx);
      w.IntAttribute(g.get(), "occupancy_ny", spec.occupancy_ny);
      w.IntAttribute(g.get(), "occupancy_nz", spec.occupancy_nz);
      w.DoubleAttribute(g.get(), "occupancy_voxel_cm", spec.occupancy_voxel_cm);
      w.IntAttribute(g.get(), "geometry_dims", spec.geometry_dims);
      w.IntAttribute(g.get(), "rows", static_cast<std::int64_t>(rows));
      ClusterTable cluster_shape;
      cluster_shape.spec = spec;
      WriteColumns(w, g.get(), cluster_shape, rows, fill_clusters);

      internal::Handle s = w.CreateGroup("scenes");
      w.IntAttribute(s.get(), "rows", static_cast<std::int64_t>(scene_rows));
      WriteColumns(w, s.get(), SceneTable{}, scene_rows, fill_scenes);
      w.RewriteStringAttribute(r, "content_hash", content_hash());
      if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) w.Fail("flush");
    } catch (...) {
      file.Reset();
      std::remove(temp.c_str());
      throw;
    }
  }
  CommitTemporary(temp, path);
}

// Writes rows x width values in blocks of whole chunks.
void WriteInChunks(internal::ColumnWriter& cw, const void* data, std::size_t value_size,
                   std::size_t width) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  const std::size_t row_bytes = value_size * std::max<std::size_t>(width, 1);
  for (std::size_t done = 0; done < cw.rows();) {
    const std::size_t n = std::min(internal::kChunkRows, cw.rows() - done);
    cw.Write(bytes + done * row_bytes, n);
    done += n;
  }
}

// Calls f(column) with the column of table t named `name`.
template <typename Table, typename F>
void WithColumn(const Table& t, const char* name, F&& f) {
  auto pick = [&](const char* n, const auto& column, std::size_t) {
    if (std::strcmp(n, name) == 0) f(column);
  };
  ForEachColumn(t, pick);
}

// The per-row checks of the cluster columns that hold ids and levels.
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
  explicit DatasetFile(const std::string& path) {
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

 private:
  internal::Handle file_, clusters_, scenes_;
  std::unique_ptr<internal::Reader> reader_;
  Dataset header_;
  std::string stored_hash_;
  std::size_t rows_ = 0, scene_rows_ = 0;
};

// Why shard b cannot follow the shards merged so far (first, ending at
// scene_end); empty when it can.
std::string MergeMismatch(const Dataset& first, std::int64_t scene_end, const Dataset& b) {
  if (b.config_hash != first.config_hash) return "config_hash differs (another config or world)";
  if (b.seed != first.seed) return "seed differs";
  if (b.total_scenes != first.total_scenes) return "total_scenes differs";
  if (b.clusters.spec != first.clusters.spec) return "feature spec differs";
  if (b.type_names != first.type_names) return "type_names differ";
  if (b.scene_begin != scene_end) {
    return b.scene_begin < scene_end
               ? "scene ranges overlap (the same shard twice?)"
               : "scenes " + std::to_string(scene_end) + ".." + std::to_string(b.scene_begin - 1) +
                     " are missing (a shard is absent)";
  }
  return {};
}

// Demands that every column of t holds `rows` rows.
template <typename Table>
void CheckColumnLengths(const Table& t, std::size_t rows) {
  ForEachColumn(t, [&](const char* name, const auto& column, std::size_t width) {
    ACTSEE_DEMAND(column.size() == Values(rows, width),
                  std::string(ColumnKind<Table>()) + " column " + name + " has the wrong length");
  });
}

// A fill for WriteDatasetFile that writes t's own column of each name.
template <typename Table>
auto WriteColumnOf(const Table& t) {
  return [&t](const char* name, const auto&, std::size_t width, internal::ColumnWriter& cw) {
    WithColumn(t, name, [&](const auto& column) {
      WriteInChunks(cw, column.data(), sizeof(column[0]), width);
    });
  };
}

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

void WriteDataset(const std::string& path, const Dataset& d) {
  const ClusterTable& c = d.clusters;
  CheckSpec(c.spec, path);
  const std::size_t rows = c.rows();
  const std::size_t scene_rows = d.scenes.rows();
  CheckColumnLengths(c, rows);
  CheckColumnLengths(d.scenes, scene_rows);
  WriteDatasetFile(path, d, rows, scene_rows, WriteColumnOf(c), WriteColumnOf(d.scenes),
                   [&] { return ContentHash(c); });
}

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

MergeSummary MergeDatasetFiles(const std::vector<std::string>& inputs,
                               const std::string& out_path) {
  if (inputs.empty()) throw InputError("datagen merge: no input files");
  internal::QuietErrors quiet;
  std::vector<std::unique_ptr<DatasetFile>> files;
  for (const std::string& p : inputs) files.push_back(std::make_unique<DatasetFile>(p));
  std::stable_sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return a->header().scene_begin < b->header().scene_begin;
  });
  const Dataset& first = files.front()->header();
  Dataset out;
  out.seed = first.seed;
  out.tool_version = first.tool_version;
  out.type_names = first.type_names;
  out.catalog_json = first.catalog_json;
  out.shelf_json = first.shelf_json;
  out.camera_json = first.camera_json;
  out.config_yaml = first.config_yaml;
  out.config_hash = first.config_hash;
  out.total_scenes = first.total_scenes;
  out.scene_begin = first.scene_begin;
  out.scene_end = first.scene_begin;
  out.clusters.spec = first.clusters.spec;
  std::size_t rows = 0, scene_rows = 0;
  for (const auto& f : files) {
    const std::string why = MergeMismatch(first, out.scene_end, f->header());
    if (!why.empty()) throw InputError(f->path() + ": cannot merge with " + first.path + ": " + why);
    out.scene_end = f->header().scene_end;
    rows += f->rows();
    scene_rows += f->scene_rows();
  }
  // A merge of every shard is the unsharded run (shard 0 of 1); a partial
  // merge keeps its scene range and is marked by shard_count 0.
  const bool whole = out.scene_begin == 0 && out.scene_end == out.total_scenes;
  out.shard_index = 0;
  out.shard_count = whole ? 1 : 0;

  // Each output column is filled through one buffer of whole chunks, read
  // from the inputs in scene order; every input's own content hash is
  // checked on the way, as ReadDataset would.
  ContentHasher merged_hash;
  std::vector<ContentHasher> input_hashes(files.size());
  auto stream = [&](bool cluster_column, const char* name, const auto& tag, std::size_t width,
                    internal::ColumnWriter& cw) {
    using T = typename std::decay_t<decltype(tag)>::value_type;
    const std::size_t per_row = std::max<std::size_t>(width, 1);
    std::vector<T> buffer(std::min(internal::kChunkRows, std::max<std::size_t>(cw.rows(), 1)) * per_row);
    const std::size_t buffer_rows = buffer.size() / per_row;
    std::size_t filled = 0;
    if (cluster_column) merged_hash.BeginColumn(name, Values(cw.rows(), width));
    for (std::size_t i = 0; i < files.size(); ++i) {
      const DatasetFile& f = *files[i];
      const std::size_t n = cluster_column ? f.rows() : f.scene_rows();
      const internal::Handle ds = f.OpenColumn(cluster_column, name, MemType<T>(), width);
      const std::string field = std::string(cluster_column ? "/clusters/" : "/scenes/") + name;
      if (cluster_column) input_hashes[i].BeginColumn(name, Values(n, width));
      for (std::size_t done = 0; done < n;) {
        const std::size_t k = std::min(n - done, buffer_rows - filled);
        T* block = buffer.data() + filled * per_row;
        f.reader().ReadRows(ds.get(), field, MemType<T>(), width, done, k, block);
        if (cluster_column) {
          CheckClusterValues(f.reader(), name, block, k, done, f.types());
          input_hashes[i].Add(block, k * per_row * sizeof(T));
          merged_hash.Add(block, k * per_row * sizeof(T));
        }
        done += k;
        filled += k;
        if (filled == buffer_rows) {
          cw.Write(buffer.data(), filled);
          filled = 0;
        }
      }
    }
    if (filled > 0) cw.Write(buffer.data(), filled);
  };
  WriteDatasetFile(
      out_path, out, rows, scene_rows,
      [&](const char* name, const auto& tag, std::size_t width, internal::ColumnWriter& cw) {
        stream(true, name, tag, width, cw);
      },
      [&](const char* name, const auto& tag, std::size_t width, internal::ColumnWriter& cw) {
        stream(false, name, tag, width, cw);
      },
      [&] {
        for (std::size_t i = 0; i < files.size(); ++i) {
          if (input_hashes[i].Hex() != files[i]->stored_hash()) {
            files[i]->reader().Fail("/@content_hash", "stored " + files[i]->stored_hash() +
                                                          " but the columns hash to " +
                                                          input_hashes[i].Hex() +
                                                          " (file corrupt or edited)");
          }
        }
        return merged_hash.Hex();
      });
  MergeSummary summary;
  summary.shards = files.size();
  summary.scene_begin = out.scene_begin;
  summary.scene_end = out.scene_end;
  summary.total_scenes = out.total_scenes;
  summary.cluster_rows = rows;
  summary.scene_rows = scene_rows;
  return summary;
}

}  // namespace actsee::datagen
