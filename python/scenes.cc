// actsee.load_scene and actsee.check_scene: scene files (or dicts of the same
// keys) checked by core/yaml's loader, and the eq. 2 occlusion and
// movability that `actsee scene check --json` prints.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/occlusion.h"
#include "core/yaml/world_files.h"
#include "python/bindings.h"

namespace actsee::python {
namespace {

constexpr const char* kDictName = "scene dict";

// A Python value as the YAML node a scene file would hold; `where` is its
// field path for messages.
YAML::Node ToYaml(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::dict>(value)) {
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first)) {
        throw InputError(std::string(kDictName) + ": " + (where.empty() ? "(top level)" : where) +
                         ": keys must be strings, got " + py::repr(item.first).cast<std::string>());
      }
      const std::string key = item.first.cast<std::string>();
      node[key] = ToYaml(item.second, where.empty() ? key : where + "." + key);
    }
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node node(YAML::NodeType::Sequence);
    int index = 0;
    for (const auto& item : value)
      node.push_back(ToYaml(item, where + "[" + std::to_string(index++) + "]"));
    return node;
  }
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return YAML::Node(py::str(value).cast<std::string>());
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  throw InputError(std::string(kDictName) + ": " + where + ": unsupported value of type " +
                   py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

py::dict SceneToDict(const PyScene& s) {
  py::list objects;
  for (const auto& o : s.scene.objects) {
    py::dict d;
    d["type"] = s.world.catalog.type(o.type).name;
    d["x"] = o.pose.i;
    d["y"] = o.pose.j;
    d["theta"] = o.pose.k;
    objects.append(d);
  }
  py::dict out;
  out["target"] = s.world.catalog.type(s.scene.target_type).name;
  out["objects"] = objects;
  return out;
}

// The fields of `actsee scene check --json`, in its order.
py::dict CheckScene(const PyScene& s) {
  const core::Catalog& catalog = s.world.catalog;
  const core::Shelf& shelf = s.world.shelf;
  const std::vector<double> ratios = core::OcclusionRatios(s.scene, catalog, shelf);
  py::list objects;
  for (std::size_t i = 0; i < s.scene.objects.size(); ++i) {
    const core::PlacedObject& o = s.scene.objects[i];
    const core::Footprint f = core::FootprintOf(o, catalog, shelf);
    py::dict d;
    d["index"] = i;
    d["type"] = catalog.type(o.type).name;
    d["x"] = o.pose.i;
    d["y"] = o.pose.j;
    d["theta"] = o.pose.k;
    d["occlusion_ratio"] = ratios[i];
    d["occlusion_level"] = core::OcclusionLevel(ratios[i]);
    d["movable"] = core::IsMovable(ratios[i]);
    d["extent_x_cm"] = f.ExtentXCm();
    d["extent_y_cm"] = f.ExtentYCm();
    objects.append(d);
  }
  py::dict out;
  out["objects"] = objects;
  out["scene"] = s.name;
  out["target"] = catalog.type(s.scene.target_type).name;
  return out;
}

}  // namespace

PyScene SceneArgument(const py::object& scene, const World& world, double margin_cm) {
  if (py::isinstance<PyScene>(scene)) return scene.cast<PyScene>();
  if (!(margin_cm >= 0.0))
    throw InputError("margin_cm: must be >= 0, got " + std::to_string(margin_cm));
  if (py::isinstance<py::dict>(scene)) {
    return PyScene{
        yaml::SceneFromYaml(ToYaml(scene, ""), kDictName, world.catalog, world.shelf, margin_cm),
        world, kDictName};
  }
  const std::string path = PathArgument(scene, "scene");
  return PyScene{yaml::LoadScene(path, world.catalog, world.shelf, margin_cm), world, path};
}

void BindScenes(py::module_& m) {
  py::class_<PyScene>(
      m, "Scene", "A scene: the target type and the objects on the shelf with their grid poses.")
      .def_property_readonly(
          "name", [](const PyScene& s) { return s.name; },
          "the file it was read from, or 'scene dict'")
      .def_property_readonly(
          "target", [](const PyScene& s) { return s.world.catalog.type(s.scene.target_type).name; })
      .def_property_readonly("num_objects", [](const PyScene& s) { return s.scene.objects.size(); })
      .def("to_dict", &SceneToDict,
           "The scene as a dict of a scene file's keys (target, objects: type, x, y, theta).")
      .def("__repr__", [](const PyScene& s) {
        return "<actsee.Scene " + s.name + ": " + std::to_string(s.scene.objects.size()) +
               " objects, target " + s.world.catalog.type(s.scene.target_type).name + ">";
      });

  m.def(
      "load_scene",
      [](const py::object& scene, double margin_cm, const py::object& catalog,
         const py::object& shelf) {
        return SceneArgument(scene, LoadWorld(catalog, shelf), margin_cm);
      },
      py::arg("scene"), py::kw_only(), py::arg("margin_cm") = core::kInitialSceneMarginCm,
      py::arg("catalog") = py::none(), py::arg("shelf") = py::none(),
      "Reads a scene file (YAML; a str or os.PathLike path) or a dict with the same keys\n"
      "({'target': 'pink_blue', 'objects': [{'type': ..., 'x': ..., 'y': ..., 'theta': ...}]}),\n"
      "checked as `actsee scene check` checks it: unknown keys or types, cells out of range, "
      "footprints\n"
      "off the shelf, objects closer than margin_cm (the paper's 3 cm by default), more than 8 "
      "objects.\n"
      "catalog= and shelf= name YAML files (default: the built-in world, = configs/*.yaml).\n"
      "Raises actsee.Error with the command line's message.");
  m.def(
      "check_scene",
      [](const py::object& scene, double margin_cm, const py::object& catalog,
         const py::object& shelf) {
        return CheckScene(SceneArgument(scene, LoadWorld(catalog, shelf), margin_cm));
      },
      py::arg("scene"), py::kw_only(), py::arg("margin_cm") = core::kInitialSceneMarginCm,
      py::arg("catalog") = py::none(), py::arg("shelf") = py::none(),
      "The dict `actsee scene check --json` prints: per object its pose, eq. 2 occlusion ratio and "
      "level,\n"
      "whether it can be grasped (movable) and its footprint's extents; the scene's name and "
      "target.\n"
      "`scene` is a Scene, a path or a dict (as load_scene).");
}

}  // namespace actsee::python
