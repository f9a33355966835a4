// The dataset's columns in the file's order, each with its name and width
// (docs/dataset.md): the one list the HDF5 writer, reader and merge
// (dataset_schema.h), the content hash, the generator's gathering of its
// workers' rows and the Python module's arrays walk, so that none of them
// can name a column differently or miss one.
#pragma once

#include <cstddef>

#include "datagen/dataset.h"

namespace actsee::datagen {

// Every cluster column in schema order: f(name, column, width); width 0 for a
// 1-D column. Table may be const or not. With more tables of the same kind,
// f gets their columns of that name too: f(name, column, width, column of
// each other table...), so that a merge of tables goes column by column.
template <typename Table, typename F, typename... Others>
void ForEachClusterColumn(Table& t, F&& f, Others&... others) {
  f("type", t.type, 0, others.type...);
  f("theta_level", t.theta_level, 0, others.theta_level...);
  f("occlusion_level", t.occlusion_level, 0, others.occlusion_level...);
  f("occlusion_ratio", t.occlusion_ratio, 0, others.occlusion_ratio...);
  f("cell", t.cell, 0, others.cell...);
  f("region_ratio", t.region_ratio, 2, others.region_ratio...);
  f("x_cm", t.x_cm, 0, others.x_cm...);
  f("y_cm", t.y_cm, 0, others.y_cm...);
  f("visib_fract", t.visib_fract, 0, others.visib_fract...);
  f("px_count_all", t.px_count_all, 0, others.px_count_all...);
  f("px_count_visib", t.px_count_visib, 0, others.px_count_visib...);
  f("scene_id", t.scene_id, 0, others.scene_id...);
  f("merged", t.merged, 0, others.merged...);
  f("histogram", t.histogram, static_cast<std::size_t>(t.spec.histogram_size()),
    others.histogram...);
  f("occupancy", t.occupancy, static_cast<std::size_t>(t.spec.occupancy_size()),
    others.occupancy...);
  f("geometry", t.geometry, static_cast<std::size_t>(t.spec.geometry_dims), others.geometry...);
}

// The same for the scene columns and the missed-object columns.
template <typename Table, typename F, typename... Others>
void ForEachSceneColumn(Table& t, F&& f, Others&... others) {
  f("scene_id", t.scene_id, 0, others.scene_id...);
  f("object_count", t.object_count, 0, others.object_count...);
  f("cluster_count", t.cluster_count, 0, others.cluster_count...);
  f("missed_count", t.missed_count, 0, others.missed_count...);
  f("merged_count", t.merged_count, 0, others.merged_count...);
  f("spurious_count", t.spurious_count, 0, others.spurious_count...);
}

template <typename Table, typename F, typename... Others>
void ForEachMissedColumn(Table& t, F&& f, Others&... others) {
  f("scene_id", t.scene_id, 0, others.scene_id...);
  f("type", t.type, 0, others.type...);
  f("theta_level", t.theta_level, 0, others.theta_level...);
  f("cell", t.cell, 0, others.cell...);
  f("occlusion_ratio", t.occlusion_ratio, 0, others.occlusion_ratio...);
  f("region_ratio", t.region_ratio, 2, others.region_ratio...);
  f("visib_fract", t.visib_fract, 0, others.visib_fract...);
  f("px_count_visib", t.px_count_visib, 0, others.px_count_visib...);
}

}  // namespace actsee::datagen
