// The HDF5 form of a dataset (schema in docs/dataset.md, in code in
// dataset_schema.h): root attributes for provenance, /clusters with one
// dataset per column, /scenes with one row per scene. Written
// deterministically (no timestamps), so the same rows give the same bytes.
// Merging shards streams each column chunk by chunk from the inputs
// (dataset_file.h), so its memory does not grow with the dataset, and writes
// the bytes WriteDataset would. Reading is in dataset_read.cc.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "datagen/dataset_file.h"
#include "datagen/dataset_schema.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen {

bool operator==(const FeatureSpec& a, const FeatureSpec& b) {
  return a.colour_space == b.colour_space && a.hue_bins == b.hue_bins &&
         a.saturation_bins == b.saturation_bins && a.value_bins == b.value_bins &&
         a.occupancy_nx == b.occupancy_nx && a.occupancy_ny == b.occupancy_ny &&
         a.occupancy_nz == b.occupancy_nz && a.occupancy_voxel_cm == b.occupancy_voxel_cm &&
         a.geometry_dims == b.geometry_dims;
}

using namespace internal;  // NOLINT: the schema's and the HDF5 layer's names

std::string ContentHash(const ClusterTable& clusters, const MissedTable& missed) {
  ContentHasher h;
  auto add = [&h](const char* name, const auto& column, std::size_t) {
    h.BeginColumn(name, column.size());
    h.Add(column.data(), column.size() * sizeof(column[0]));
  };
  ForEachClusterColumn(clusters, add);
  ForEachMissedColumn(missed, add);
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
// rows (and `missed_rows` rows of /missed). fill_clusters(name, column,
// width, writer), fill_scenes(...) and fill_missed(...) write
// each column in schema order (`column` is an empty vector of the column's
// type); content_hash() is asked for after the columns are written. Both
// WriteDataset and the merge come through here, with the same sequence of
// HDF5 calls, so the same rows give the same bytes either way.
template <typename FillClusters, typename FillScenes, typename FillMissed, typename Hash>
void WriteDatasetFile(const std::string& path, const Dataset& header, std::size_t rows,
                      std::size_t scene_rows, std::size_t missed_rows, FillClusters&& fill_clusters,
                      FillScenes&& fill_scenes, FillMissed&& fill_missed, Hash&& content_hash) {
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

      internal::Handle m = w.CreateGroup("missed");
      w.IntAttribute(m.get(), "rows", static_cast<std::int64_t>(missed_rows));
      WriteColumns(w, m.get(), MissedTable{}, missed_rows, fill_missed);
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

}  // namespace

void WriteDataset(const std::string& path, const Dataset& d) {
  const ClusterTable& c = d.clusters;
  CheckSpec(c.spec, path);
  const std::size_t rows = c.rows();
  const std::size_t scene_rows = d.scenes.rows();
  const std::size_t missed_rows = d.missed.rows();
  CheckColumnLengths(c, rows);
  CheckColumnLengths(d.scenes, scene_rows);
  CheckColumnLengths(d.missed, missed_rows);
  WriteDatasetFile(path, d, rows, scene_rows, missed_rows, WriteColumnOf(c),
                   WriteColumnOf(d.scenes), WriteColumnOf(d.missed),
                   [&] { return ContentHash(c, d.missed); });
}

namespace {

using Files = std::vector<std::unique_ptr<DatasetFile>>;

// The merged file's attributes (its columns empty) from the inputs sorted by
// scene_begin, each checked to follow the ones before it; the rows of each
// group counted into *summary.
Dataset MergedHeader(const Files& files, MergeSummary* summary) {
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
  for (const auto& f : files) {
    const std::string why = MergeMismatch(first, out.scene_end, f->header());
    if (!why.empty())
      throw InputError(f->path() + ": cannot merge with " + first.path + ": " + why);
    out.scene_end = f->header().scene_end;
    summary->cluster_rows += f->rows();
    summary->scene_rows += f->scene_rows();
    summary->missed_rows += f->missed_rows();
  }
  // A merge of every shard is the unsharded run (shard 0 of 1); a partial
  // merge keeps its scene range and is marked by shard_count 0.
  const bool whole = out.scene_begin == 0 && out.scene_end == out.total_scenes;
  out.shard_index = 0;
  out.shard_count = whole ? 1 : 0;
  summary->shards = files.size();
  summary->scene_begin = out.scene_begin;
  summary->scene_end = out.scene_end;
  summary->total_scenes = out.total_scenes;
  return out;
}

// Fills each output column through one buffer of whole chunks, read from the
// inputs in scene order; every input's own content hash is computed on the
// way, as ReadDataset would check it. The cluster and missed-object columns
// are hashed (in that order, the order they are written in); the scene
// columns are not.
class ColumnMerger {
 public:
  explicit ColumnMerger(const Files& files) : files_(files), input_hashes_(files.size()) {}

  template <typename T>
  void Stream(Group group, const char* name, std::size_t width, internal::ColumnWriter& cw) {
    const bool hashed = group != Group::kScenes;
    const std::size_t per_row = std::max<std::size_t>(width, 1);
    std::vector<T> buffer(std::min(internal::kChunkRows, std::max<std::size_t>(cw.rows(), 1)) *
                          per_row);
    const std::size_t buffer_rows = buffer.size() / per_row;
    std::size_t filled = 0;
    if (hashed) merged_hash_.BeginColumn(name, Values(cw.rows(), width));
    for (std::size_t i = 0; i < files_.size(); ++i) {
      const DatasetFile& f = *files_[i];
      const std::size_t n = f.RowsOf(group);
      const internal::Handle ds = f.OpenColumn(group, name, MemType<T>(), width);
      const std::string field = std::string(GroupName(group)) + "/" + name;
      if (hashed) input_hashes_[i].BeginColumn(name, Values(n, width));
      for (std::size_t done = 0; done < n;) {
        const std::size_t k = std::min(n - done, buffer_rows - filled);
        T* block = buffer.data() + filled * per_row;
        f.reader().ReadRows(ds.get(), field, MemType<T>(), width, done, k, block);
        CheckColumnValues(f, group, name, block, k, width, done);
        if (hashed) {
          input_hashes_[i].Add(block, k * per_row * sizeof(T));
          merged_hash_.Add(block, k * per_row * sizeof(T));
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
  }

  // A fill for WriteDatasetFile streaming the group's columns.
  auto FillOf(Group group) {
    return [this, group](const char* name, const auto& tag, std::size_t width,
                         internal::ColumnWriter& cw) {
      Stream<typename std::decay_t<decltype(tag)>::value_type>(group, name, width, cw);
    };
  }

  // The merged hash, once every input's stored hash is checked against its
  // columns.
  std::string CheckedHash() const {
    for (std::size_t i = 0; i < files_.size(); ++i) {
      if (input_hashes_[i].Hex() != files_[i]->stored_hash()) {
        files_[i]->reader().Fail(
            "/@content_hash", "stored " + files_[i]->stored_hash() + " but the columns hash to " +
                                  input_hashes_[i].Hex() + " (file corrupt or edited)");
      }
    }
    return merged_hash_.Hex();
  }

 private:
  const Files& files_;
  ContentHasher merged_hash_;
  std::vector<ContentHasher> input_hashes_;
};

}  // namespace

MergeSummary MergeDatasetFiles(const std::vector<std::string>& inputs,
                               const std::string& out_path) {
  if (inputs.empty()) throw InputError("datagen merge: no input files");
  internal::QuietErrors quiet;
  Files files;
  for (const std::string& p : inputs) files.push_back(std::make_unique<DatasetFile>(p));
  std::stable_sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return a->header().scene_begin < b->header().scene_begin;
  });
  MergeSummary summary;
  const Dataset out = MergedHeader(files, &summary);
  ColumnMerger merger(files);
  WriteDatasetFile(out_path, out, summary.cluster_rows, summary.scene_rows, summary.missed_rows,
                   merger.FillOf(Group::kClusters), merger.FillOf(Group::kScenes),
                   merger.FillOf(Group::kMissed), [&merger] { return merger.CheckedHash(); });
  return summary;
}

}  // namespace actsee::datagen
