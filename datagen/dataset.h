// The labelled cluster dataset every learning stage reads (docs/design.md
// section 4, docs/dataset.md): one row per segmented cluster, with its
// features and labels, as written to HDF5 by datagen and read back here.
// No HDF5 type appears in this header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace actsee::datagen {

// What the feature columns hold; stored in the file and in model manifests,
// so that a model is never applied to features it was not trained on.
struct FeatureSpec {
  std::string colour_space = "HSV";
  int hue_bins = 16;
  int saturation_bins = 4;
  // 1: an H-S histogram. Value follows the lighting and shading, not the
  // object; with 4 value bins nearest-centroid confuses 7 of 60 lone
  // objects, with 1 none (docs/decisions-datagen.md).
  int value_bins = 1;
  int occupancy_nx = 8;  // voxel grid around the cluster, shelf frame
  int occupancy_ny = 8;
  int occupancy_nz = 8;
  double occupancy_voxel_cm = 1.5;
  int geometry_dims = 10;  // centroid (3), extents (3), ... point count

  // Upper bounds (docs/dataset.md): OpenCV's 8-bit HSV has 180 hues and 256
  // saturations and values; a grid of at most 64 voxels a side; and at most
  // kMaxValuesPerCluster feature values a cluster (256 KiB of float32), so
  // that every width fits an int and a dataset's size is bounded before
  // anything is allocated.
  static constexpr int kMaxHueBins = 180;
  static constexpr int kMaxSaturationBins = 256;
  static constexpr int kMaxValueBins = 256;
  static constexpr int kMaxOccupancyCells = 64;  // per axis
  static constexpr int kMaxGeometryDims = 64;
  static constexpr std::int64_t kMaxValuesPerCluster = 1 << 16;

  // True when every field lies in its range and the widths together stay
  // within kMaxValuesPerCluster; else *why names the first field that does
  // not ("occupancy_nz: 67108872 outside 1..64"). The widths below are
  // meaningful only for a valid spec.
  bool IsValid(std::string* why) const;
  // Products in 64 bits: exact for any field values (no int overflow).
  std::int64_t histogram_values() const;
  std::int64_t occupancy_values() const;
  std::int64_t values_per_cluster() const;  // histogram + occupancy + geometry

  int histogram_size() const { return static_cast<int>(histogram_values()); }
  int occupancy_size() const { return static_cast<int>(occupancy_values()); }
  friend bool operator==(const FeatureSpec& a, const FeatureSpec& b);
  friend bool operator!=(const FeatureSpec& a, const FeatureSpec& b) { return !(a == b); }
};

// Scenes of one datagen run at most (--scenes; a shard holds its clusters in
// memory, so split a run this large into shards).
inline constexpr std::int64_t kMaxScenes = 10'000'000;

// Column-wise table of clusters; feature matrices are row-major
// [rows][width]. Every column has rows() entries.
struct ClusterTable {
  FeatureSpec spec;
  std::vector<std::int32_t> type;             // true type (catalog index)
  std::vector<std::int32_t> theta_level;      // 0..9
  std::vector<std::int32_t> occlusion_level;  // model level of eq. 2, 0..9
  std::vector<float> occlusion_ratio;         // model ratio of eq. 2
  // The observation cell the table is indexed by (core::ObservationCell of
  // the type's scheme: the eq. 2 level for a single-colour type, 4 x 4
  // region levels for a two-colour one), and the eq. 2 ratio of each colour
  // region, [rows][2] = (negative_y, positive_y); both equal to
  // occlusion_ratio for a single-colour type (core/region_occlusion.h).
  std::vector<std::int32_t> cell;
  std::vector<float> region_ratio;
  std::vector<float> x_cm, y_cm;   // true centre in the shelf frame
  std::vector<float> visib_fract;  // BOP: px_count_visib / px_count_all
  std::vector<std::int32_t> px_count_all, px_count_visib;
  std::vector<std::int64_t> scene_id;
  std::vector<std::uint8_t> merged;  // 1: the cluster spans two objects
  std::vector<float> histogram;      // [rows][spec.histogram_size()], L1-normalised
  std::vector<float> occupancy;      // [rows][spec.occupancy_size()]
  std::vector<float> geometry;       // [rows][spec.geometry_dims]

  std::size_t rows() const { return type.size(); }
};

// One row per placed object that no cluster was matched to ("not
// seen"): the labels the table conditions on, so that tables fit can learn
// P(no cluster | type, theta, cell) from these rows and the cluster rows.
struct MissedTable {
  std::vector<std::int64_t> scene_id;
  std::vector<std::int32_t> type;
  std::vector<std::int32_t> theta_level;
  std::vector<std::int32_t> cell;      // as ClusterTable::cell
  std::vector<float> occlusion_ratio;  // model ratio of eq. 2
  std::vector<float> region_ratio;     // [rows][2], as ClusterTable::region_ratio
  std::vector<float> visib_fract;      // rendered px_count_visib / px_count_all
  std::vector<std::int32_t> px_count_visib;

  std::size_t rows() const { return type.size(); }
};

// One row per generated scene: what segmentation made of it.
struct SceneTable {
  std::vector<std::int64_t> scene_id;
  std::vector<std::int32_t> object_count;    // objects placed
  std::vector<std::int32_t> cluster_count;   // clusters kept (= cluster rows)
  std::vector<std::int32_t> missed_count;    // objects that no cluster matched
  std::vector<std::int32_t> merged_count;    // clusters flagged as merges
  std::vector<std::int32_t> spurious_count;  // clusters of shelf points only (dropped)

  std::size_t rows() const { return scene_id.size(); }
};

// A dataset as read from a file: its clusters and its identity.
struct Dataset {
  std::string path;
  std::string content_hash;  // hex digest of the cluster columns (identity)
  std::uint64_t seed = 0;
  std::string tool_version;
  ClusterTable clusters;

  // Provenance (attributes of the file's root group, docs/dataset.md).
  std::vector<std::string> type_names;                // catalog order: type column indexes it
  std::string catalog_json, shelf_json, camera_json;  // the world it was made in
  std::string config_yaml;                            // the datagen config, as given
  std::string config_hash;                            // hex digest of config + world + feature spec
  std::int64_t scene_begin = 0;                       // scene ids [scene_begin, scene_end)
  std::int64_t scene_end = 0;
  std::int64_t total_scenes = 0;  // scenes of the whole (unsharded) run
  int shard_index = 0;
  int shard_count = 1;  // 0: a partial merge of shards
  SceneTable scenes;
  MissedTable missed;
};

// Hex digest (64-bit FNV-1a over every cluster column in schema order, then
// every missed-object column) that identifies a dataset's contents.
std::string ContentHash(const ClusterTable& clusters, const MissedTable& missed = {});

// Reads and checks an actsee dataset. @throws InputError naming the file and
// the missing or malformed group, dataset or attribute.
Dataset ReadDataset(const std::string& path);

// Writes the dataset atomically (temporary name, then rename); the content
// hash is computed here, dataset.path and dataset.content_hash are ignored.
// Same dataset -> same bytes. @throws InputError when path cannot be written.
void WriteDataset(const std::string& path, const Dataset& dataset);

struct MergeSummary {
  std::size_t shards = 0;
  std::int64_t scene_begin = 0, scene_end = 0, total_scenes = 0;
  std::size_t cluster_rows = 0, scene_rows = 0, missed_rows = 0;
};

// Merges the shard files of one run (same config, world, seed, feature spec
// and scene total; any order) into out_path, in scene order. Streams each
// column through a buffer of one chunk (4096 rows), so memory does not grow
// with the dataset. Every input is checked as ReadDataset checks it (schema,
// values, content hash). A merge of all shards is the unsharded run's file
// byte for byte; a partial merge keeps its scene range with shard_count 0.
// @throws InputError naming the input that does not fit or is malformed, or
// the output that cannot be written (nothing is left at out_path then).
MergeSummary MergeDatasetFiles(const std::vector<std::string>& inputs, const std::string& out_path);

}  // namespace actsee::datagen
