// actsee.confusion: "evaluate classifier confusion by occlusion" without the
// shell. It runs evaluate/dataset_reports.h's report, which `actsee evaluate
// confusion` runs, so the report directory holds the same bytes.
#include <pybind11/stl.h>

#include <filesystem>

#include "core/error.h"
#include "core/output_paths.h"
#include "evaluate/dataset_reports.h"
#include "python/bindings.h"

namespace actsee::python {
namespace {

void CheckRange(const char* name, int value, int low, int high) {
  if (value < low || value > high) {
    throw InputError(std::string(name) + ": must be between " + std::to_string(low) + " and " +
                     std::to_string(high) + ", got " + std::to_string(value));
  }
}

py::dict Confusion(const py::object& data, const py::object& models, const py::object& out,
                   int bootstrap, std::uint64_t seed, int threads) {
  evaluate::DatasetReportOptions o;
  o.data_path = PathArgument(data, "data");
  o.models_dir = PathArgument(models, "models");
  o.out_dir = PathArgument(out, "out");
  CheckRange("bootstrap", bootstrap, 1, 100000);
  CheckRange("threads", threads, 0, 1024);
  o.bootstrap_replicates = bootstrap;
  o.seed = seed;
  o.threads = threads;
  // As the command line: the report directory may not be, hold or lie in an input.
  std::vector<NamedPath> inputs;
  for (const NamedPath& in : {NamedPath{"data", o.data_path}, NamedPath{"models", o.models_dir}}) {
    std::error_code ec;
    if (std::filesystem::exists(in.path, ec)) inputs.push_back(in);
  }
  CheckOutputApart({"out", o.out_dir}, inputs);
  evaluate::DatasetReportSummary s;
  {
    py::gil_scoped_release release;
    s = evaluate::RunConfusionReport(o);
  }
  py::object json = py::module_::import("json");
  py::object file = py::module_::import("io").attr("open")(o.out_dir + "/confusion.json", "r");
  py::object report = json.attr("load")(file);
  file.attr("close")();
  py::dict d;
  d["clusters"] = s.clusters;
  d["merged_left_out"] = s.merged_left_out;
  d["headline"] = s.headline;
  d["out"] = o.out_dir;
  d["report"] = report;
  return d;
}

}  // namespace

void BindEvaluate(py::module_& m) {
  m.def(
      "confusion", &Confusion, py::arg("data"), py::arg("models"), py::arg("out"), py::kw_only(),
      py::arg("bootstrap") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      "`actsee evaluate confusion --data DATA --models MODELS --out OUT` without the shell: the\n"
      "classifier's confusion of true against most likely type per eq. 2 occlusion level and per\n"
      "visib_fract tenth, accuracy (Wilson 95%) and macro-F1 (scene bootstrap of `bootstrap`\n"
      "replicates, `seed`). Writes the same report directory, byte for byte (OUT is replaced\n"
      "whole), and returns {'clusters', 'merged_left_out', 'headline', 'out', 'report'}, 'report'\n"
      "being confusion.json. Raises actsee.Error with the command line's message for a bad file,\n"
      "models that do not fit the dataset, or an OUT that is or holds an input.");
}

}  // namespace actsee::python
