// The `actsee` Python module: scripting the toolkit without shelling out
// (docs/embedding.md). Every bad input raises actsee.Error with the
// one-line message the command line prints.
#include <pybind11/pybind11.h>

#include <string>

#include "core/error.h"
#include "core/version.h"
#include "python/bindings.h"

PYBIND11_MODULE(actsee, m) {
  namespace py = pybind11;
  m.doc() =
      "actsee: the observation tables (reading and fitting), scenes, datasets, evaluation reports\n"
      "and embedded object-search planner of the actsee toolkit.\n\n"
      "Bad input raises actsee.Error with the command line's one-line message.";
  m.attr("__version__") = actsee::kVersion;
  static py::exception<actsee::InputError> error(m, "Error", PyExc_ValueError);
  error.doc() =
      "Bad input (a file, a field, an argument): the message names it, as the command line's does.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const actsee::InputError& e) {
      // One line, as the command line prints it (apps/main.cc).
      std::string text = e.what();
      for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      error(text.c_str());
    }
  });
  actsee::python::BindTables(m);
  actsee::python::BindTableFit(m);
  actsee::python::BindScenes(m);
  actsee::python::BindPlanner(m);
  actsee::python::BindDatasets(m);
  actsee::python::BindEvaluate(m);
}
