// Test support: every kind of bad camera_json a dataset could carry, with
// the message the one reader (datagen::CameraFromJson) gives for it, so that
// each caller of the reader is tested on the same list.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/camera.h"
#include "datagen/generator.h"

namespace actsee::testing {

// The reference camera's camera_json, as every datagen run writes it, with
// `edit` applied to its JSON.
inline std::string CameraJsonWith(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(datagen::CameraJson(core::Camera{}));
  edit(j);
  return j.dump();
}

struct BadCameraJson {
  std::string text;     // the attribute's value
  std::string message;  // what the reader says after "<what>: "
};

// Not JSON, not an object, each of the eleven keys missing, a number of the
// wrong kind, and a position that is not three numbers.
inline std::vector<BadCameraJson> BadCameraJsons() {
  std::vector<BadCameraJson> cases = {{"", "not a JSON object"},
                                      {"not json", "not a JSON object"},
                                      {"[84, 17, 12]", "not a JSON object"},
                                      {"{}", "missing 'width_px'"}};
  for (const char* key : {"width_px", "height_px", "fx", "fy", "cx", "cy", "position_cm", "yaw_deg",
                          "pitch_deg", "min_depth_m", "max_depth_m"}) {
    cases.push_back({CameraJsonWith([&](nlohmann::json& j) { j.erase(key); }),
                     std::string("missing '") + key + "'"});
  }
  using J = nlohmann::json;
  const std::vector<std::pair<std::function<void(J&)>, std::string>> edits = {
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
  };
  for (const auto& [edit, message] : edits) cases.push_back({CameraJsonWith(edit), message});
  return cases;
}

}  // namespace actsee::testing
