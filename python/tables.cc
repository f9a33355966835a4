// actsee.load_table: an observation table (tables/FORMAT.md) as numpy arrays,
// one per true type, with the names of their axes; read by
// planner/table_reader.h (never parsed here).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>

#include "core/error.h"
#include "core/region_occlusion.h"
#include "core/yaml/world_files.h"
#include "planner/plan_runs.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "python/bindings.h"

namespace actsee::python {

World LoadWorld(const py::object& catalog_path, const py::object& shelf_path) {
  World world{core::Catalog::Default(), core::Shelf{}};
  if (!catalog_path.is_none())
    world.catalog = yaml::LoadCatalog(PathArgument(catalog_path, "catalog"));
  if (!shelf_path.is_none()) world.shelf = yaml::LoadShelf(PathArgument(shelf_path, "shelf"));
  return world;
}

std::string PathArgument(const py::handle& path, const std::string& what) {
  py::object os = py::module_::import("os");
  if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__")) {
    throw InputError(what + ": expected a path (str or os.PathLike), got " +
                     py::str(py::type::of(path).attr("__name__")).cast<std::string>());
  }
  return py::str(os.attr("fspath")(path)).cast<std::string>();
}

namespace {

// A type argument: its name or its index in the table.
int TypeIndex(const PyTable& t, const py::object& type) {
  const auto& names = t.table.type_names();
  if (py::isinstance<py::str>(type)) {
    const std::string name = type.cast<std::string>();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw InputError(t.name + ": type '" + name + "' is not in the table");
    return static_cast<int>(it - names.begin());
  }
  const int index = type.cast<int>();
  if (index < 0 || index >= t.table.num_types()) {
    throw InputError(t.name + ": type index " + std::to_string(index) + " out of range 0.." +
                     std::to_string(t.table.num_types() - 1));
  }
  return index;
}

// [theta, cell, observed] of one true type: row_size() entries a row.
py::array_t<float> Probabilities(const PyTable& t, const py::object& type) {
  const auto& tab = t.table;
  const int a = TypeIndex(t, type);
  const std::vector<py::ssize_t> shape = {tab.theta_levels(), tab.cells(a), tab.row_size()};
  py::array_t<float> out(shape);
  const float* first = tab.Row(a, 0, 0);
  std::copy(first,
            first + static_cast<std::size_t>(tab.theta_levels()) * tab.cells(a) * tab.row_size(),
            out.mutable_data());
  return out;
}

py::array_t<std::uint32_t> Counts(const PyTable& t, const py::object& type) {
  const auto& tab = t.table;
  const int a = TypeIndex(t, type);
  const std::vector<py::ssize_t> shape = {tab.theta_levels(), tab.cells(a)};
  py::array_t<std::uint32_t> out(shape);
  const std::uint32_t* first = tab.counts().data() + tab.RowIndex(a, 0, 0);
  std::copy(first, first + static_cast<std::size_t>(tab.theta_levels()) * tab.cells(a),
            out.mutable_data());
  return out;
}

py::array_t<float> Concentrations(const PyTable& t, const py::object& type) {
  const auto& tab = t.table;
  const int a = TypeIndex(t, type);
  const std::vector<py::ssize_t> shape = {tab.theta_levels(), tab.cells(a)};
  py::array_t<float> out(shape);
  const float* first = tab.concentrations().data() + tab.RowIndex(a, 0, 0);
  std::copy(first, first + static_cast<std::size_t>(tab.theta_levels()) * tab.cells(a),
            out.mutable_data());
  return out;
}

// [type, theta]: eps(t, theta), t-major as the table holds it.
py::array_t<float> ConfusableWeights(const PyTable& t) {
  const auto& tab = t.table;
  const std::vector<py::ssize_t> shape = {tab.num_types(), tab.theta_levels()};
  py::array_t<float> out(shape);
  std::copy(tab.confusable_weights().begin(), tab.confusable_weights().end(), out.mutable_data());
  return out;
}

std::vector<std::string> CellLabels(const PyTable& t, const py::object& type) {
  const int a = TypeIndex(t, type);
  std::vector<std::string> labels;
  for (int c = 0; c < t.table.cells(a); ++c) {
    labels.push_back(core::CellLabel(t.table.scheme(a), c, t.table.region_levels()));
  }
  return labels;
}

}  // namespace

void BindTables(py::module_& m) {
  py::class_<PyTable>(
      m, "Table",
      "An observation table p(t' | t, theta, cell) (the paper's eq. 3 with occlusion cells and\n"
      "'not seen'; tables/FORMAT.md). Each true type has its own cells (its occlusion, by its\n"
      "scheme), so the arrays are per type: probabilities(t) is [theta, cell, observed].")
      .def_property_readonly(
          "name", [](const PyTable& t) { return t.name; }, "the path it was read from, or its name")
      .def_property_readonly(
          "type_names", [](const PyTable& t) { return t.table.type_names(); },
          "the table's types (true and observed)")
      .def_property_readonly(
          "observed_names",
          [](const PyTable& t) {
            std::vector<std::string> names = t.table.type_names();
            names.push_back("not_seen");
            return names;
          },
          "the names of the observed axis: the types, then 'not_seen'")
      .def_property_readonly("theta_levels",
                             [](const PyTable& t) { return t.table.theta_levels(); })
      .def_property_readonly(
          "schemes",
          [](const PyTable& t) {
            std::vector<std::string> out;
            for (core::CellScheme s : t.table.schemes()) out.push_back(core::CellSchemeName(s));
            return out;
          },
          "per type, how its occlusion becomes a cell (core/region_occlusion.h)")
      .def_property_readonly(
          "axes", [](const PyTable&) { return py::make_tuple("theta", "cell", "observed"); },
          "names of the axes of probabilities(t) (counts(t) and concentrations(t) have the first "
          "two)")
      .def(
          "cells",
          [](const PyTable& t, const py::object& type) {
            return t.table.cells(TypeIndex(t, type));
          },
          py::arg("type"), "the number of cells of a true type (a name or an index)")
      .def(
          "cell_labels", &CellLabels, py::arg("type"),
          "the cells of a true type by name: 'o3' (whole level 3), 'n2p0' (colour regions' levels)")
      .def("probabilities", &Probabilities, py::arg("type"),
           "float32 array [theta, cell, observed] of a true type (a name or an index); each row "
           "sums to 1")
      .def("counts", &Counts, py::arg("type"),
           "uint32 array [theta, cell] of a true type: the effective samples behind each row")
      .def("concentrations", &Concentrations, py::arg("type"),
           "float32 array [theta, cell] of a true type: each row's look concentration a (0 in a "
           "table before format 3.1, and in the synthetic table)")
      .def_property_readonly(
          "confusion_groups",
          [](const PyTable& t) {
            return std::vector<int>(t.table.confusion_groups().begin(),
                                    t.table.confusion_groups().end());
          },
          "per type, its confusion group (0: none; docs/tables.md \"Confusable poses\")")
      .def_property_readonly(
          "confusable_weights", &ConfusableWeights,
          "float32 array [type, theta]: eps(t, theta), the share of objects of type t at theta "
          "whose every view reads as their group's mean row (0 before format 3.2, and in the "
          "synthetic table)")
      .def_property_readonly(
          "provenance", [](const PyTable& t) { return t.table.provenance(); },
          "free-form provenance: dataset identity, model hash, fit settings, tool version")
      .def("__repr__", [](const PyTable& t) {
        return "<actsee.Table " + t.name + ": " + std::to_string(t.table.num_types()) + " types, " +
               std::to_string(t.table.theta_levels()) + " theta levels, " +
               std::to_string(t.table.num_rows()) + " rows>";
      });

  m.def(
      "load_table",
      [](const py::object& path, const py::object& catalog, const py::object& shelf) {
        const std::string argument = PathArgument(path, "table");
        const World world = argument == "builtin:synthetic" ? LoadWorld(catalog, shelf) : World{};
        return PyTable{
            planner::LoadTableArgument(argument, world.catalog, world.shelf.theta_levels),
            argument};
      },
      py::arg("path"), py::kw_only(), py::arg("catalog") = py::none(),
      py::arg("shelf") = py::none(),
      "Reads a binary observation table (.ptab). 'builtin:synthetic' builds the command line's "
      "synthetic\n"
      "demo table for the catalog and shelf (default: the built-in ones). Raises actsee.Error "
      "naming the\n"
      "file, the field and the byte offset for a malformed file.");
  m.def(
      "table_from_bytes",
      [](const py::bytes& data, const std::string& name) {
        return PyTable{planner::ParseObservationTable(std::string(data), name), name};
      },
      py::arg("data"), py::arg("name") = "table bytes",
      "Parses a table held in memory (the bytes of a .ptab file) with the checks of load_table; "
      "`name`\n"
      "stands for the file in messages.");
}

}  // namespace actsee::python
