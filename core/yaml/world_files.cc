// Loading and validating the world's config files and scene files.
#include "core/yaml/world_files.h"

#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/world_fields.h"
#include "core/yaml/yaml_fields.h"

namespace actsee::yaml {
namespace {

// The region names are core's (ColourRegionName), the ones the dataset's
// catalog_json uses too.
core::ColourRegion ParseRegion(const Field& f) {
  const std::string s = f.AsString();
  if (const std::optional<core::ColourRegion> r = core::ColourRegionFromName(s)) return *r;
  f.Fail("unknown region '" + s + "' (expected " +
         core::ColourRegionName(core::ColourRegion::kAll) + ", " +
         core::ColourRegionName(core::ColourRegion::kNegativeY) + " or " +
         core::ColourRegionName(core::ColourRegion::kPositiveY) + ")");
}

std::array<std::uint8_t, 3> ParseRgb(const Field& f) {
  const std::vector<Field> items = f.Items();
  if (items.size() != 3) f.Fail("expected [r, g, b] with three integers 0..255");
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<std::uint8_t>(items[c].AsIntInRange(0, 255));
  }
  return rgb;
}

// Reports an IsValid message ("<key>: <problem>", core/camera.h, shelf.h) at
// the line of the field it names: the ranges are checked there alone, this
// reader checks only each value's kind.
[[noreturn]] void FailAtField(const Field& map, const std::string& why) {
  const std::size_t colon = why.find(": ");
  const std::string key = why.substr(0, colon);
  if (colon == std::string::npos || !map.Has(key)) map.Fail(why);
  map.Child(key).Fail(why.substr(colon + 2));
}

// A shelf's or a camera's field (core/world_fields.h) from key `key` of
// `map`, by the member's kind; the range is IsValid's.
void Read(const Field& map, const char* key, int& member) { member = map.Child(key).AsInt(); }
void Read(const Field& map, const char* key, double& member) { member = map.Child(key).AsDouble(); }
void Read(const Field& map, const char* key, Eigen::Vector3d& member) {
  const std::vector<double> p = map.Child(key).AsDoubles(3);
  member = {p[0], p[1], p[2]};
}

}  // namespace

core::Catalog LoadCatalog(const std::string& path) {
  const Field root = Root(path);
  root.ExpectMap({"types"});
  std::vector<core::ObjectType> types;
  const std::vector<Field> items = root.Child("types").Items();
  if (items.empty()) root.Child("types").Fail("at least one object type is required");
  for (const Field& item : items) {
    item.ExpectMap(
        {"name", "shape", "length_cm", "width_cm", "diameter_cm", "height_cm", "colours"});
    core::ObjectType t;
    t.name = item.Child("name").AsString();
    if (t.name.empty()) item.Child("name").Fail("must not be empty");
    for (const core::ObjectType& other : types) {
      if (other.name == t.name) item.Child("name").Fail("duplicate name '" + t.name + "'");
    }
    const Field shape = item.Child("shape");
    const std::string shape_name = shape.AsString();
    const std::optional<core::Shape> kind = core::ShapeFromName(shape_name);
    if (kind == core::Shape::kBox) {
      t.shape = core::Shape::kBox;
      if (item.Has("diameter_cm")) item.Child("diameter_cm").Fail("a box has no diameter_cm");
      t.length_cm = item.Child("length_cm").AsPositiveDouble();
      t.width_cm = item.Child("width_cm").AsPositiveDouble();
    } else if (kind == core::Shape::kCylinder) {
      t.shape = core::Shape::kCylinder;
      for (const char* key : {"length_cm", "width_cm"}) {
        if (item.Has(key)) item.Child(key).Fail("a cylinder has diameter_cm instead");
      }
      t.length_cm = t.width_cm = item.Child("diameter_cm").AsPositiveDouble();
    } else {
      shape.Fail("unknown shape '" + shape_name + "' (expected " +
                 core::ShapeName(core::Shape::kBox) + " or " +
                 core::ShapeName(core::Shape::kCylinder) + ")");
    }
    t.height_cm = item.Child("height_cm").AsPositiveDouble();
    for (const Field& c : item.Child("colours").Items()) {
      c.ExpectMap({"region", "rgb"});
      t.colours.push_back({ParseRegion(c.Child("region")), ParseRgb(c.Child("rgb"))});
    }
    const std::string why = core::Catalog::Validate({t});
    if (!why.empty()) {
      // Report at the type's own line; drop the "types[0]" of the one-type check.
      item.Fail(why.substr(why.find(' ') == std::string::npos ? 0 : why.find(' ') + 1));
    }
    types.push_back(std::move(t));
  }
  return core::Catalog(std::move(types));
}

core::Shelf LoadShelf(const std::string& path) {
  const Field root = Root(path);
  root.ExpectMap({"shelf"});
  const Field s = root.Child("shelf");
  s.ExpectMap(core::ShelfKeys());
  core::Shelf shelf;
  core::ForEachShelfField(shelf, [&s](const char* key, auto& member) { Read(s, key, member); });
  std::string why;
  if (!shelf.IsValid(&why)) FailAtField(s, why);
  return shelf;
}

core::Camera LoadCamera(const std::string& path) {
  const Field root = Root(path);
  root.ExpectMap({"camera"});
  const Field c = root.Child("camera");
  c.ExpectMap(core::CameraKeys());
  core::Camera camera;
  core::ForEachCameraField(camera, [&c](const char* key, auto& member) { Read(c, key, member); });
  std::string why;
  if (!camera.IsValid(&why)) FailAtField(c, why);
  return camera;
}

core::Scene LoadScene(const std::string& path, const core::Catalog& catalog,
                      const core::Shelf& shelf, double margin_cm) {
  return SceneFromYaml(LoadFile(path), path, catalog, shelf, margin_cm);
}

core::Scene SceneFromYaml(const YAML::Node& node, const std::string& path,
                          const core::Catalog& catalog, const core::Shelf& shelf,
                          double margin_cm) {
  const Field root(node, path, "");
  root.ExpectMap({"description", "target", "objects"});
  core::Scene scene;
  const Field target = root.Child("target");
  const std::string target_name = target.AsString();
  const auto target_type = catalog.Find(target_name);
  if (!target_type) target.Fail("unknown type '" + target_name + "'");
  scene.target_type = *target_type;
  const Field objects = root.Child("objects");
  const std::vector<Field> items = objects.Items();
  if (static_cast<int>(items.size()) > core::kMaxObjects) {
    objects.Fail(std::to_string(items.size()) + " objects, at most " +
                 std::to_string(core::kMaxObjects) + " fit the model");
  }
  for (const Field& item : items) {
    item.ExpectMap({"type", "x", "y", "theta"});
    core::PlacedObject o;
    const Field type = item.Child("type");
    const auto id = catalog.Find(type.AsString());
    if (!id) type.Fail("unknown type '" + type.AsString() + "'");
    o.type = *id;
    o.pose.i = item.Child("x").AsIntInRange(0, shelf.cells_x - 1);
    o.pose.j = item.Child("y").AsIntInRange(0, shelf.cells_y - 1);
    o.pose.k = item.Child("theta").AsIntInRange(0, shelf.theta_levels - 1);
    scene.objects.push_back(o);
  }
  const auto problems = core::FindSceneProblems(scene, catalog, shelf, margin_cm);
  if (!problems.empty()) {
    const core::SceneProblem& p = problems.front();
    if (p.object >= 0) {
      // Strip the "objects[i]: " prefix: Fail() puts the path back with the line.
      const std::string m = p.message.substr(p.message.find(": ") + 2);
      items[p.object].Fail(m);
    }
    throw InputError(path + ": " + p.message);
  }
  return scene;
}

std::string SceneToYaml(const core::Scene& scene, const core::Catalog& catalog,
                        const std::string& description) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (!description.empty()) out << YAML::Key << "description" << YAML::Value << description;
  out << YAML::Key << "target" << YAML::Value << catalog.type(scene.target_type).name;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const core::PlacedObject& o : scene.objects) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << catalog.type(o.type).name;
    out << YAML::Key << "x" << YAML::Value << o.pose.i;
    out << YAML::Key << "y" << YAML::Value << o.pose.j;
    out << YAML::Key << "theta" << YAML::Value << o.pose.k;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace actsee::yaml
