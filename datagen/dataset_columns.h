// The dataset's columns in the file's order, each with its name and width
// (docs/dataset.md): the one list the HDF5 writer, reader and merge
// (dataset_schema.h), the content hash and the Python module's arrays
// walk, so that none of them can name a column differently or miss one.
#pragma once

#include <cstddef>

#include "datagen/dataset.h"

namespace actsee::datagen {

// Every cluster column in schema order: f(name, column, width); width 0 for a
// 1-D column. Table may be const or not.
template <typename Table, typename F>
void ForEachClusterColumn(Table& t, F&& f) {
  f("type", t.type, 0);
  f("theta_level", t.theta_level, 0);
  f("occlusion_level", t.occlusion_level, 0);
  f("occlusion_ratio", t.occlusion_ratio, 0);
  f("cell", t.cell, 0);
  f("region_ratio", t.region_ratio, 2);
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

template <typename Table, typename F>
void ForEachMissedColumn(Table& t, F&& f) {
  f("scene_id", t.scene_id, 0);
  f("type", t.type, 0);
  f("theta_level", t.theta_level, 0);
  f("cell", t.cell, 0);
  f("occlusion_ratio", t.occlusion_ratio, 0);
  f("region_ratio", t.region_ratio, 2);
  f("visib_fract", t.visib_fract, 0);
  f("px_count_visib", t.px_count_visib, 0);
}

}  // namespace actsee::datagen
