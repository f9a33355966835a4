// Test support: every kind of bad camera_json and shelf_json a dataset could
// carry, with the message the one reader of each (datagen::CameraFromJson,
// datagen::ShelfFromJson) gives for it, so that each caller of the readers is
// tested on the same lists.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/shelf.h"
#include "datagen/world_json.h"

namespace actsee::testing {

// The reference camera's camera_json, as every datagen run writes it, with
// `edit` applied to its JSON.
inline std::string CameraJsonWith(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(datagen::CameraJson(core::Camera{}));
  edit(j);
  return j.dump();
}

// The same for the reference shelf's shelf_json.
inline std::string ShelfJsonWith(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(datagen::ShelfJson(core::Shelf{}));
  edit(j);
  return j.dump();
}

struct BadWorldJson {
  std::string text;     // the attribute's value
  std::string message;  // what the reader says after "<what>: "
};
using BadCameraJson = BadWorldJson;

namespace internal {

using JsonEdits = std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>>;

// Not JSON, not an object, each key missing, then each of `edits`.
inline std::vector<BadWorldJson> BadJsons(
    const std::function<std::string(const std::function<void(nlohmann::json&)>&)>& with,
    const std::vector<const char*>& keys, const JsonEdits& edits) {
  std::vector<BadWorldJson> cases = {{"", "not a JSON object"},
                                     {"not json", "not a JSON object"},
                                     {"[84, 17, 12]", "not a JSON object"},
                                     {"{}", std::string("missing '") + keys.front() + "'"}};
  for (const char* key : keys) {
    cases.push_back(
        {with([&](nlohmann::json& j) { j.erase(key); }), std::string("missing '") + key + "'"});
  }
  for (const auto& [edit, message] : edits) cases.push_back({with(edit), message});
  return cases;
}

}  // namespace internal

// Not JSON, not an object, each of the eleven keys missing, a number of the
// wrong kind, a position that is not three numbers (23 cases), then values
// out of range (core::Camera::IsValid's bounds) and integers beyond int's
// range (15 cases).
inline std::vector<BadWorldJson> BadCameraJsons() {
  using J = nlohmann::json;
  const internal::JsonEdits edits = {
      {[](J& j) { j["fx"] = "525"; }, "fx: expected a number"},
      {[](J& j) { j["yaw_deg"] = nullptr; }, "yaw_deg: expected a number"},
      {[](J& j) { j["max_depth_m"] = J::array({4}); }, "max_depth_m: expected a number"},
      {[](J& j) { j["width_px"] = 640.5; }, "width_px: expected an integer"},
      {[](J& j) { j["height_px"] = "480"; }, "height_px: expected an integer"},
      {[](J& j) {
         j["position_cm"] = J::array({84, 17});
       },
       "position_cm: expected 3 numbers"},
      {[](J& j) {
         j["position_cm"] = J::array({84, "17", 12});
       },
       "position_cm: expected 3 numbers"},
      {[](J& j) { j["position_cm"] = 84; }, "position_cm: expected 3 numbers"},
      // Out of range.
      {[](J& j) { j["width_px"] = 0; }, "width_px: must be in 1..16384, got 0"},
      {[](J& j) { j["height_px"] = -480; }, "height_px: must be in 1..16384, got -480"},
      {[](J& j) { j["width_px"] = 16385; }, "width_px: must be in 1..16384, got 16385"},
      {[](J& j) { j["width_px"] = std::int64_t{10000000000}; },
       "width_px: 10000000000 is beyond an int's range"},
      {[](J& j) { j["height_px"] = std::uint64_t{18446744073709551615u}; },
       "height_px: 18446744073709551615 is beyond an int's range"},
      {[](J& j) { j["fx"] = -525; }, "fx: must be in (0, 1000000], got -525"},
      {[](J& j) { j["fy"] = 0; }, "fy: must be in (0, 1000000], got 0"},
      {[](J& j) { j["fx"] = 1e300; }, "fx: must be in (0, 1000000], got 1e+300"},
      {[](J& j) { j["cx"] = -1; }, "cx: must be in [0, width_px = 640], got -1"},
      {[](J& j) { j["cy"] = 1e300; }, "cy: must be in [0, height_px = 480], got 1e+300"},
      {[](J& j) { j["pitch_deg"] = 90; }, "pitch_deg: must lie in (-90, 90), got 90"},
      {[](J& j) { j["min_depth_m"] = 0; }, "min_depth_m: must be in (0, 1000), got 0"},
      {[](J& j) { j["max_depth_m"] = 0.3; },
       "max_depth_m: must be in (min_depth_m = 0.4, 1000], got 0.3"},
      {[](J& j) { j["max_depth_m"] = 1e300; },
       "max_depth_m: must be in (min_depth_m = 0.4, 1000], got 1e+300"},
      {[](J& j) { j["min_depth_m"] = -1e300; }, "min_depth_m: must be in (0, 1000), got -1e+300"},
  };
  return internal::BadJsons(CameraJsonWith,
                            {"width_px", "height_px", "fx", "fy", "cx", "cy", "position_cm",
                             "yaw_deg", "pitch_deg", "min_depth_m", "max_depth_m"},
                            edits);
}

// Not JSON, not an object, each of the seven keys missing, a number of the
// wrong kind (14 cases), then values out of range (core::Shelf::IsValid's
// bounds, a grid larger than the interior) and an integer beyond int's range
// (11 cases).
inline std::vector<BadWorldJson> BadShelfJsons() {
  using J = nlohmann::json;
  const internal::JsonEdits edits = {
      {[](J& j) { j["depth_cm"] = "24"; }, "depth_cm: expected a number"},
      {[](J& j) { j["cells_x"] = 12.5; }, "cells_x: expected an integer"},
      {[](J& j) { j["theta_levels"] = nullptr; }, "theta_levels: expected an integer"},
      // Out of range.
      {[](J& j) { j["depth_cm"] = 0; }, "depth_cm: must be in (0, 10000], got 0"},
      {[](J& j) { j["width_cm"] = -34; }, "width_cm: must be in (0, 10000], got -34"},
      {[](J& j) { j["height_cm"] = 1e300; }, "height_cm: must be in (0, 10000], got 1e+300"},
      {[](J& j) { j["cell_cm"] = 0; }, "cell_cm: must be in (0, 10000], got 0"},
      {[](J& j) { j["cells_x"] = 0; }, "cells_x: must be in 1..1000, got 0"},
      {[](J& j) { j["cells_y"] = 1001; }, "cells_y: must be in 1..1000, got 1001"},
      {[](J& j) { j["theta_levels"] = 0; }, "theta_levels: must be in 1..360, got 0"},
      {[](J& j) { j["theta_levels"] = 361; }, "theta_levels: must be in 1..360, got 361"},
      {[](J& j) { j["cells_x"] = std::int64_t{-10000000000}; },
       "cells_x: -10000000000 is beyond an int's range"},
      {[](J& j) { j["cells_x"] = 13; }, "cells_x: cells_x * cell_cm = 26 exceeds depth_cm = 24"},
      {[](J& j) { j["cells_y"] = 18; }, "cells_y: cells_y * cell_cm = 36 exceeds width_cm = 34"},
  };
  return internal::BadJsons(
      ShelfJsonWith,
      {"depth_cm", "width_cm", "height_cm", "cell_cm", "cells_x", "cells_y", "theta_levels"},
      edits);
}

}  // namespace actsee::testing
