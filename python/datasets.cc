// actsee.load_dataset: an actsee dataset (docs/dataset.md) as numpy arrays,
// read and checked by datagen's reader (datagen/dataset.h), so a bad file
// raises actsee.Error with the message the command line prints.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <type_traits>

#include "datagen/dataset.h"
#include "datagen/dataset_columns.h"
#include "python/bindings.h"

namespace actsee::python {
namespace {

// A column as a numpy array of shape [rows] or [rows, width] (a copy: the
// Dataset is gone when the call returns).
template <typename T>
py::array_t<T> Column(const std::vector<T>& values, std::size_t rows, std::size_t width = 0) {
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(rows)};
  if (width > 0) shape.push_back(static_cast<py::ssize_t>(width));
  py::array_t<T> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::dict FeatureSpecDict(const datagen::FeatureSpec& s) {
  py::dict d;
  d["colour_space"] = s.colour_space;
  d["hue_bins"] = s.hue_bins;
  d["saturation_bins"] = s.saturation_bins;
  d["value_bins"] = s.value_bins;
  d["occupancy_nx"] = s.occupancy_nx;
  d["occupancy_ny"] = s.occupancy_ny;
  d["occupancy_nz"] = s.occupancy_nz;
  d["occupancy_voxel_cm"] = s.occupancy_voxel_cm;
  d["geometry_dims"] = s.geometry_dims;
  return d;
}

// A table's columns (/clusters, /missed or /scenes), named and ordered as in
// the file: datagen/dataset_columns.h, the schema's own list.
template <typename Table>
py::dict Columns(const Table& t) {
  const std::size_t n = t.rows();
  py::dict d;
  auto add = [&](const char* name, const auto& column, std::size_t width) {
    d[name] = Column(column, n, width);
  };
  if constexpr (std::is_same_v<Table, datagen::ClusterTable>) {
    datagen::ForEachClusterColumn(t, add);
  } else if constexpr (std::is_same_v<Table, datagen::MissedTable>) {
    datagen::ForEachMissedColumn(t, add);
  } else {
    datagen::ForEachSceneColumn(t, add);
  }
  return d;
}

py::dict LoadDataset(const py::object& path) {
  const std::string name = PathArgument(path, "dataset");
  datagen::Dataset data;
  {
    py::gil_scoped_release release;
    data = datagen::ReadDataset(name);
  }
  py::dict out;
  out["path"] = data.path;
  out["clusters"] = Columns(data.clusters);
  out["scenes"] = Columns(data.scenes);
  out["missed"] = Columns(data.missed);
  out["feature_spec"] = FeatureSpecDict(data.clusters.spec);
  out["type_names"] = data.type_names;
  out["content_hash"] = data.content_hash;
  out["seed"] = data.seed;
  out["tool_version"] = data.tool_version;
  out["config_yaml"] = data.config_yaml;
  out["config_hash"] = data.config_hash;
  out["catalog_json"] = data.catalog_json;
  out["shelf_json"] = data.shelf_json;
  out["camera_json"] = data.camera_json;
  out["scene_begin"] = data.scene_begin;
  out["scene_end"] = data.scene_end;
  out["total_scenes"] = data.total_scenes;
  out["shard_index"] = data.shard_index;
  out["shard_count"] = data.shard_count;
  return out;
}

}  // namespace

void BindDatasets(py::module_& m) {
  m.def("load_dataset", &LoadDataset, py::arg("path"),
        "Reads an actsee dataset (HDF5, docs/dataset.md) through datagen's checked reader: every\n"
        "attribute, shape and value range and the content hash are checked, and a bad file raises\n"
        "actsee.Error with the command line's message. Returns a dict: 'clusters', 'scenes' and\n"
        "'missed' (objects no cluster matched) hold the columns as numpy arrays named as in the "
        "file\n"
        "('type', 'theta_level', 'occlusion_level', 'cell', 'region_ratio' [rows, 2], ...,\n"
        "'histogram' [rows, H*S*V], 'occupancy' [rows, nx*ny*nz], 'geometry' [rows, dims]);\n"
        "'feature_spec' (a dict), 'type_names' (what 'type' indexes) and the file's provenance\n"
        "attributes ('content_hash', 'seed', 'tool_version', 'config_yaml', 'catalog_json', ...).");
}

}  // namespace actsee::python
