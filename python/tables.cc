// actsee.load_table: an observation table (tables/FORMAT.md) as numpy arrays
// with the names of their axes, read by planner/table_reader.h.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "python/bindings.h"

namespace actsee::python {

World LoadWorld(const py::object& catalog_path, const py::object& shelf_path) {
  World world{core::Catalog::Default(), core::Shelf{}};
  if (!catalog_path.is_none()) world.catalog = yaml::LoadCatalog(PathArgument(catalog_path, "catalog"));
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

py::array_t<float> Probabilities(const PyTable& t) {
  const auto& tab = t.table;
  const std::vector<py::ssize_t> shape = {tab.num_types(), tab.theta_levels(), tab.occlusion_levels(), tab.num_types()};
  py::array_t<float> out(shape);
  std::copy(tab.probabilities().begin(), tab.probabilities().end(), out.mutable_data());
  return out;
}

py::array_t<std::uint32_t> Counts(const PyTable& t) {
  const auto& tab = t.table;
  const std::vector<py::ssize_t> shape = {tab.num_types(), tab.theta_levels(), tab.occlusion_levels()};
  py::array_t<std::uint32_t> out(shape);
  std::copy(tab.counts().begin(), tab.counts().end(), out.mutable_data());
  return out;
}

}  // namespace

void BindTables(py::module_& m) {
  py::class_<PyTable>(m, "Table",
                      "An observation table p(t' | t, theta, occl) (the paper's eq. 3; tables/FORMAT.md).")
      .def_property_readonly("name", [](const PyTable& t) { return t.name; }, "the path it was read from, or its name")
      .def_property_readonly("type_names", [](const PyTable& t) { return t.table.type_names(); },
                             "the table's types, in the order of its first and last axes")
      .def_property_readonly("theta_levels", [](const PyTable& t) { return t.table.theta_levels(); })
      .def_property_readonly("occlusion_levels", [](const PyTable& t) { return t.table.occlusion_levels(); })
      .def_property_readonly(
          "axes", [](const PyTable&) { return py::make_tuple("true_type", "theta", "occlusion", "observed_type"); },
          "names of the axes of `probabilities` (counts has the first three)")
      .def_property_readonly("probabilities", &Probabilities,
                             "float32 array [true_type, theta, occlusion, observed_type]; each row sums to 1")
      .def_property_readonly("counts", &Counts,
                             "uint32 array [true_type, theta, occlusion]: the effective samples behind each row")
      .def_property_readonly("provenance", [](const PyTable& t) { return t.table.provenance(); },
                             "free-form provenance: dataset identity, model hash, fit settings, tool version")
      .def("__repr__", [](const PyTable& t) {
        return "<actsee.Table " + t.name + ": " + std::to_string(t.table.num_types()) + " types, " +
               std::to_string(t.table.theta_levels()) + " theta levels, " +
               std::to_string(t.table.occlusion_levels()) + " occlusion levels>";
      });

  m.def(
      "load_table",
      [](const py::object& path, const py::object& catalog, const py::object& shelf) {
        if (py::isinstance<py::str>(path) && path.cast<std::string>() == "builtin:synthetic") {
          const World world = LoadWorld(catalog, shelf);
          return PyTable{planner::MakeSyntheticTable(world.catalog, world.shelf.theta_levels), "builtin:synthetic"};
        }
        const std::string p = PathArgument(path, "table");
        return PyTable{planner::ReadObservationTable(p), p};
      },
      py::arg("path"), py::kw_only(), py::arg("catalog") = py::none(), py::arg("shelf") = py::none(),
      "Reads a binary observation table (.ptab). 'builtin:synthetic' builds the command line's synthetic\n"
      "demo table for the catalog and shelf (default: the built-in ones). Raises actsee.Error naming the\n"
      "file, the field and the byte offset for a malformed file.");
  m.def(
      "table_from_bytes",
      [](const py::bytes& data, const std::string& name) {
        return PyTable{planner::ParseObservationTable(std::string(data), name), name};
      },
      py::arg("data"), py::arg("name") = "table bytes",
      "Parses a table held in memory (the bytes of a .ptab file) with the checks of load_table; `name`\n"
      "stands for the file in messages.");
}

}  // namespace actsee::python
