// The world (catalog, shelf, camera) as the JSON text of a dataset's
// attributes, and back: the one writer and the one reader of catalog_json,
// shelf_json and camera_json. Apart from the rest of datagen (std, Eigen,
// core and nlohmann_json only), so that the dataset fuzzers link it too.
#include "datagen/world_json.h"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/world_fields.h"

namespace actsee::datagen {

std::string CatalogJson(const core::Catalog& catalog) {
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  for (const core::ObjectType& t : catalog.types()) {
    nlohmann::ordered_json colours = nlohmann::ordered_json::array();
    for (const core::ColourPart& c : t.colours) {
      colours.push_back(
          {{"region", core::ColourRegionName(c.region)}, {"rgb", {c.rgb[0], c.rgb[1], c.rgb[2]}}});
    }
    types.push_back({{"name", t.name},
                     {"shape", core::ShapeName(t.shape)},
                     {"length_cm", t.length_cm},
                     {"width_cm", t.width_cm},
                     {"height_cm", t.height_cm},
                     {"colours", colours}});
  }
  return nlohmann::ordered_json{{"types", types}}.dump();
}

namespace {

core::ObjectType TypeFromJson(const nlohmann::json& t, const std::string& where) {
  const auto get = [&](const nlohmann::json& j, const char* key,
                       const std::string& at) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key))
      throw InputError("catalog_json: " + at + ": missing '" + key + "'");
    return j.at(key);
  };
  const auto number = [&](const char* key) {
    const nlohmann::json& v = get(t, key, where);
    if (!v.is_number())
      throw InputError("catalog_json: " + where + "." + key + ": expected a number");
    return v.get<double>();
  };
  core::ObjectType type;
  const nlohmann::json& name = get(t, "name", where);
  const nlohmann::json& shape = get(t, "shape", where);
  if (!name.is_string()) throw InputError("catalog_json: " + where + ".name: expected a string");
  const std::optional<core::Shape> s =
      shape.is_string() ? core::ShapeFromName(shape.get<std::string>()) : std::nullopt;
  if (!s) throw InputError("catalog_json: " + where + ".shape: expected a shape name");
  type.name = name.get<std::string>();
  type.shape = *s;
  type.length_cm = number("length_cm");
  type.width_cm = number("width_cm");
  type.height_cm = number("height_cm");
  const nlohmann::json& colours = get(t, "colours", where);
  if (!colours.is_array())
    throw InputError("catalog_json: " + where + ".colours: expected an array");
  for (std::size_t c = 0; c < colours.size(); ++c) {
    const std::string at = where + ".colours[" + std::to_string(c) + "]";
    const nlohmann::json& region = get(colours[c], "region", at);
    const nlohmann::json& rgb = get(colours[c], "rgb", at);
    const std::optional<core::ColourRegion> r =
        region.is_string() ? core::ColourRegionFromName(region.get<std::string>()) : std::nullopt;
    if (!r) throw InputError("catalog_json: " + at + ".region: expected a colour region name");
    core::ColourPart part{*r, {0, 0, 0}};
    if (!rgb.is_array() || rgb.size() != 3)
      throw InputError("catalog_json: " + at + ".rgb: expected [r, g, b]");
    for (int k = 0; k < 3; ++k) {
      // Compared as a double: get<int> would wrap 2^32 + 5 to an accepted 5.
      if (!rgb[k].is_number_integer() || rgb[k].get<double>() < 0 || rgb[k].get<double>() > 255) {
        throw InputError("catalog_json: " + at + ".rgb: expected integers 0..255");
      }
      part.rgb[k] = static_cast<std::uint8_t>(rgb[k].get<int>());
    }
    type.colours.push_back(part);
  }
  return type;
}

}  // namespace

core::Catalog CatalogFromJson(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError("catalog_json: not valid JSON");
  if (!j.is_object() || !j.contains("types") || !j.at("types").is_array()) {
    throw InputError("catalog_json: types: expected an array of object types");
  }
  std::vector<core::ObjectType> types;
  for (std::size_t i = 0; i < j.at("types").size(); ++i) {
    types.push_back(TypeFromJson(j.at("types")[i], "types[" + std::to_string(i) + "]"));
  }
  const std::string why = core::Catalog::Validate(types);
  if (!why.empty()) throw InputError("catalog_json: " + why);
  return core::Catalog(std::move(types));
}

namespace {

// A shelf's or a camera's fields (core/world_fields.h) as one JSON object.
struct JsonWriter {
  nlohmann::ordered_json* out;
  void operator()(const char* key, const Eigen::Vector3d& v) const {
    (*out)[key] = {v.x(), v.y(), v.z()};
  }
  template <typename Number>
  void operator()(const char* key, const Number& v) const {
    (*out)[key] = v;
  }
};

}  // namespace

std::string ShelfJson(const core::Shelf& s) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  core::ForEachShelfField(s, JsonWriter{&out});
  return out.dump();
}

std::string CameraJson(const core::Camera& c) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  core::ForEachCameraField(c, JsonWriter{&out});
  return out.dump();
}

namespace {

// Key `key` of the JSON object `j` (the attribute `what`) as a number. Only
// its kind is checked here: the range is core::Camera's or core::Shelf's
// IsValid's (CheckedWorldPart below), the one copy that the YAML readers of
// configs/camera.yaml and configs/shelf.yaml use too.
double JsonNumber(const nlohmann::json& j, const std::string& what, const char* key) {
  if (!j.contains(key)) throw InputError(what + ": missing '" + key + "'");
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) throw InputError(what + ": " + key + ": expected a number");
  return v.get<double>();
}

// The same for an integer field: one beyond int's range is refused here, as
// casting it would be undefined, before IsValid sees the int.
int JsonInt(const nlohmann::json& j, const std::string& what, const char* key) {
  if (!j.contains(key)) throw InputError(what + ": missing '" + key + "'");
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_integer()) throw InputError(what + ": " + key + ": expected an integer");
  const double d = v.get<double>();  // exact enough to compare with int's bounds
  if (d < std::numeric_limits<int>::min() || d > std::numeric_limits<int>::max()) {
    throw InputError(what + ": " + key + ": " + v.dump() + " is beyond an int's range");
  }
  return static_cast<int>(v.get<std::int64_t>());
}

// A shelf's or a camera's field (core/world_fields.h) by the member's kind.
void ReadJson(const nlohmann::json& j, const std::string& what, const char* key, double& member) {
  member = JsonNumber(j, what, key);
}
void ReadJson(const nlohmann::json& j, const std::string& what, const char* key, int& member) {
  member = JsonInt(j, what, key);
}
void ReadJson(const nlohmann::json& j, const std::string& what, const char* key,
              Eigen::Vector3d& member) {
  if (!j.contains(key)) throw InputError(what + ": missing '" + key + "'");
  const nlohmann::json& p = j.at(key);
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
      !p[2].is_number()) {
    throw InputError(what + ": " + key + ": expected 3 numbers");
  }
  member = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

nlohmann::json JsonObject(const std::string& text, const std::string& what) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) throw InputError(what + ": not a JSON object");
  return j;
}

// `part` when its IsValid holds; else refused as "<what>: <key>: <problem>".
template <typename Part>
Part CheckedWorldPart(const Part& part, const std::string& what) {
  std::string why;
  if (!part.IsValid(&why)) throw InputError(what + ": " + why);
  return part;
}

}  // namespace

core::Shelf ShelfFromJson(const std::string& text, const std::string& what) {
  const nlohmann::json j = JsonObject(text, what);
  core::Shelf s;
  core::ForEachShelfField(s,
                          [&](const char* key, auto& member) { ReadJson(j, what, key, member); });
  return CheckedWorldPart(s, what);
}

core::Camera CameraFromJson(const std::string& text, const std::string& what) {
  const nlohmann::json j = JsonObject(text, what);
  core::Camera c;
  core::ForEachCameraField(c,
                           [&](const char* key, auto& member) { ReadJson(j, what, key, member); });
  return CheckedWorldPart(c, what);
}

}  // namespace actsee::datagen
