// actsee.load_dataset: an actsee dataset (docs/dataset.md) as numpy arrays,
// read and checked by datagen's reader (datagen/dataset.h), so a bad file
// raises actsee.Error with the message the command line prints.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "datagen/dataset.h"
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

// The /clusters columns, named as in the file.
py::dict ClusterColumns(const datagen::ClusterTable& c) {
  const std::size_t n = c.rows();
  py::dict d;
  d["type"] = Column(c.type, n);
  d["theta_level"] = Column(c.theta_level, n);
  d["occlusion_level"] = Column(c.occlusion_level, n);
  d["occlusion_ratio"] = Column(c.occlusion_ratio, n);
  d["cell"] = Column(c.cell, n);
  d["region_ratio"] = Column(c.region_ratio, n, 2);
  d["x_cm"] = Column(c.x_cm, n);
  d["y_cm"] = Column(c.y_cm, n);
  d["visib_fract"] = Column(c.visib_fract, n);
  d["px_count_all"] = Column(c.px_count_all, n);
  d["px_count_visib"] = Column(c.px_count_visib, n);
  d["scene_id"] = Column(c.scene_id, n);
  d["merged"] = Column(c.merged, n);
  d["histogram"] = Column(c.histogram, n, static_cast<std::size_t>(c.spec.histogram_size()));
  d["occupancy"] = Column(c.occupancy, n, static_cast<std::size_t>(c.spec.occupancy_size()));
  d["geometry"] = Column(c.geometry, n, static_cast<std::size_t>(c.spec.geometry_dims));
  return d;
}

// The /missed columns (objects no cluster matched), named as in the file.
py::dict MissedColumns(const datagen::MissedTable& m) {
  const std::size_t n = m.rows();
  py::dict d;
  d["scene_id"] = Column(m.scene_id, n);
  d["type"] = Column(m.type, n);
  d["theta_level"] = Column(m.theta_level, n);
  d["cell"] = Column(m.cell, n);
  d["occlusion_ratio"] = Column(m.occlusion_ratio, n);
  d["region_ratio"] = Column(m.region_ratio, n, 2);
  d["visib_fract"] = Column(m.visib_fract, n);
  d["px_count_visib"] = Column(m.px_count_visib, n);
  return d;
}

py::dict SceneColumns(const datagen::SceneTable& s) {
  const std::size_t n = s.rows();
  py::dict d;
  d["scene_id"] = Column(s.scene_id, n);
  d["object_count"] = Column(s.object_count, n);
  d["cluster_count"] = Column(s.cluster_count, n);
  d["missed_count"] = Column(s.missed_count, n);
  d["merged_count"] = Column(s.merged_count, n);
  d["spurious_count"] = Column(s.spurious_count, n);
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
  out["clusters"] = ClusterColumns(data.clusters);
  out["scenes"] = SceneColumns(data.scenes);
  out["missed"] = MissedColumns(data.missed);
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
