// What the binding files of the `actsee` Python module share: the world
// (catalog and shelf) a call runs in, and the Python objects that wrap the
// toolkit's types.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/error.h"
#include "core/output_paths.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/observation_table.h"

namespace actsee::python {

namespace py = pybind11;

// The catalog and shelf of a call: the files given (catalog=, shelf=
// keyword arguments), else the built-in defaults (= configs/*.yaml).
struct World {
  core::Catalog catalog;
  core::Shelf shelf;
};
World LoadWorld(const py::object& catalog_path, const py::object& shelf_path);

// A scene with the world it was checked against and the name its messages
// use (the file's path, or "scene dict").
struct PyScene {
  core::Scene scene;
  World world;
  std::string name;
};

// A table with the name its messages use (the path, or the name given).
struct PyTable {
  planner::ObservationTable table;
  std::string name;
};

// A scene argument: a PyScene, a path (str or os.PathLike) or a dict.
PyScene SceneArgument(const py::object& scene, const World& world, double margin_cm);
// A path argument as a string (str or os.PathLike); @throws InputError naming `what`.
std::string PathArgument(const py::handle& path, const std::string& what);
// As the command line: the output `out` (named `option`) may not be, hold or
// lie in one of the inputs that exist. @throws InputError (CheckOutputApart).
void CheckOutApart(const std::string& option, const std::string& out,
                   const std::vector<NamedPath>& inputs);

// Options made from keyword arguments, checked as the command line checks
// them: @throws InputError with the message IsValid gives (naming the field).
template <typename Options>
void CheckOptions(const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
}

void BindTables(py::module_& m);
void BindTableFit(py::module_& m);
void BindScenes(py::module_& m);
void BindPlanner(py::module_& m);
void BindDatasets(py::module_& m);
void BindEvaluate(py::module_& m);

}  // namespace actsee::python
