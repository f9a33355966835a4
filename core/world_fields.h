// The fields of a shelf and of a camera, listed once: the keys, in their
// order, that configs/shelf.yaml and configs/camera.yaml hold under `shelf`
// and `camera`, and that a dataset's shelf_json and camera_json attributes
// hold. The YAML readers (core/yaml/world_files.cc), the JSON writer and the
// JSON reader (datagen/world_json.cc) all walk these lists, so a field added
// here is written, read and required by each of them; the ranges are
// Shelf::IsValid's and Camera::IsValid's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <type_traits>
#include <vector>

#include "core/camera.h"
#include "core/shelf.h"

namespace actsee::core {

// Calls visit(key, member) for each field of `shelf` (a Shelf or a const
// Shelf); a member is an int or a double.
template <typename ShelfT, typename Visit>
void ForEachShelfField(ShelfT& shelf, Visit&& visit) {
  static_assert(std::is_same_v<std::remove_const_t<ShelfT>, Shelf>);
  visit("depth_cm", shelf.depth_cm);
  visit("width_cm", shelf.width_cm);
  visit("height_cm", shelf.height_cm);
  visit("cell_cm", shelf.cell_cm);
  visit("cells_x", shelf.cells_x);
  visit("cells_y", shelf.cells_y);
  visit("theta_levels", shelf.theta_levels);
}

// The same for a camera; a member is an int, a double or the
// Eigen::Vector3d position_cm.
template <typename CameraT, typename Visit>
void ForEachCameraField(CameraT& camera, Visit&& visit) {
  static_assert(std::is_same_v<std::remove_const_t<CameraT>, Camera>);
  visit("width_px", camera.width_px);
  visit("height_px", camera.height_px);
  visit("fx", camera.fx);
  visit("fy", camera.fy);
  visit("cx", camera.cx);
  visit("cy", camera.cy);
  visit("position_cm", camera.position_cm);
  visit("yaw_deg", camera.yaw_deg);
  visit("pitch_deg", camera.pitch_deg);
  visit("min_depth_m", camera.min_depth_m);
  visit("max_depth_m", camera.max_depth_m);
}

// The keys of a shelf's and a camera's fields, in the lists' order.
inline std::vector<const char*> ShelfKeys() {
  const Shelf shelf;
  std::vector<const char*> keys;
  ForEachShelfField(shelf, [&keys](const char* key, const auto&) { keys.push_back(key); });
  return keys;
}

inline std::vector<const char*> CameraKeys() {
  const Camera camera;
  std::vector<const char*> keys;
  ForEachCameraField(camera, [&keys](const char* key, const auto&) { keys.push_back(key); });
  return keys;
}

}  // namespace actsee::core
