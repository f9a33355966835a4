// actsee.confusion, actsee.position and actsee.table_calibration: `actsee
// evaluate confusion|position|tables` without the shell. Each runs
// evaluate/dataset_reports.h's report, which the command line runs, so the
// report directory holds the same bytes.
#include <pybind11/stl.h>

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/output_paths.h"
#include "evaluate/dataset_reports.h"
#include "python/bindings.h"

namespace actsee::python {

void CheckOutApart(const std::string& option, const std::string& out,
                   const std::vector<NamedPath>& inputs) {
  std::vector<NamedPath> existing;
  for (const NamedPath& in : inputs) {
    std::error_code ec;
    if (std::filesystem::exists(in.path, ec)) existing.push_back(in);
  }
  CheckOutputApart({option, out}, existing);
}

namespace {

void CheckRange(const char* name, int value, int low, int high) {
  if (value < low || value > high) {
    throw InputError(std::string(name) + ": must be between " + std::to_string(low) + " and " +
                     std::to_string(high) + ", got " + std::to_string(value));
  }
}

// The options every report takes: the test set, the models, the report
// directory, the classifier's threads and allow_training_data.
evaluate::DatasetReportOptions CommonOptions(const py::object& data, const py::object& models,
                                             const py::object& out, int threads,
                                             bool allow_training_data) {
  evaluate::DatasetReportOptions o;
  o.allow_training_data = allow_training_data;
  o.data_path = PathArgument(data, "data");
  o.models_dir = PathArgument(models, "models");
  o.out_dir = PathArgument(out, "out");
  CheckRange("threads", threads, 0, 1024);
  o.threads = threads;
  return o;
}

using ReportFn = evaluate::DatasetReportSummary (*)(const evaluate::DatasetReportOptions&);

// Runs the report with the GIL released (as the command line: the report
// directory may not be, hold or lie in an input) and returns its summary
// with `json_name` parsed as 'report'.
py::dict RunReport(ReportFn run, const evaluate::DatasetReportOptions& o,
                   const std::vector<NamedPath>& inputs, const char* json_name) {
  CheckOutApart("out", o.out_dir, inputs);
  evaluate::DatasetReportSummary s;
  {
    py::gil_scoped_release release;
    s = run(o);
  }
  py::object file = py::module_::import("io").attr("open")(o.out_dir + "/" + json_name, "r");
  py::object report = py::module_::import("json").attr("load")(file);
  file.attr("close")();
  py::dict d;
  d["clusters"] = s.clusters;
  d["merged_left_out"] = s.merged_left_out;
  d["headline"] = s.headline;
  d["out"] = o.out_dir;
  d["report"] = report;
  return d;
}

py::dict Confusion(const py::object& data, const py::object& models, const py::object& out,
                   int bootstrap, std::uint64_t seed, int threads, bool allow_training_data) {
  evaluate::DatasetReportOptions o = CommonOptions(data, models, out, threads, allow_training_data);
  CheckRange("bootstrap", bootstrap, 1, 100000);
  o.bootstrap_replicates = bootstrap;
  o.seed = seed;
  return RunReport(&evaluate::RunConfusionReport, o,
                   {{"data", o.data_path}, {"models", o.models_dir}}, "confusion.json");
}

py::dict Position(const py::object& data, const py::object& models, const py::object& out,
                  int threads, bool allow_training_data) {
  const evaluate::DatasetReportOptions o =
      CommonOptions(data, models, out, threads, allow_training_data);
  return RunReport(&evaluate::RunPositionReport, o,
                   {{"data", o.data_path}, {"models", o.models_dir}}, "position.json");
}

py::dict TableCalibration(const py::object& data, const py::object& models, const py::object& table,
                          const py::object& out, const py::object& calib, int folds, int threads,
                          bool allow_training_data) {
  evaluate::DatasetReportOptions o = CommonOptions(data, models, out, threads, allow_training_data);
  o.table_path = PathArgument(table, "table");
  if (!calib.is_none()) o.calib_path = PathArgument(calib, "calib");
  CheckRange("folds", folds, 2, 100);
  o.folds = folds;
  std::vector<NamedPath> inputs = {
      {"data", o.data_path}, {"models", o.models_dir}, {"table", o.table_path}};
  if (!o.calib_path.empty()) inputs.push_back({"calib", o.calib_path});
  return RunReport(&evaluate::RunTablesReport, o, inputs, "tables.json");
}

}  // namespace

void BindEvaluate(py::module_& m) {
  m.def(
      "confusion", &Confusion, py::arg("data"), py::arg("models"), py::arg("out"), py::kw_only(),
      py::arg("bootstrap") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("allow_training_data") = false,
      "`actsee evaluate confusion --data DATA --models MODELS --out OUT` without the shell: the\n"
      "classifier's confusion of true against most likely type per eq. 2 occlusion level and per\n"
      "visib_fract tenth, accuracy (Wilson 95%) and macro-F1 (scene bootstrap of `bootstrap`\n"
      "replicates, `seed`). Writes the same report directory, byte for byte (OUT is replaced\n"
      "whole), and returns {'clusters', 'merged_left_out', 'headline', 'out', 'report'}, 'report'\n"
      "being confusion.json. Raises actsee.Error with the command line's message for a bad file,\n"
      "models that do not fit the dataset, DATA that is the SVM's training set (unless\n"
      "allow_training_data=True, as --allow-training-data: the report then records\n"
      "on_training_data: true), or an OUT that is or holds an input.");
  m.def("position", &Position, py::arg("data"), py::arg("models"), py::arg("out"), py::kw_only(),
        py::arg("threads") = 0, py::arg("allow_training_data") = false,
        "`actsee evaluate position --data DATA --models MODELS --out OUT` without the shell: MAE\n"
        "and RMSE (cm) of the position regressor by eq. 2 occlusion level against the\n"
        "cluster-centroid baseline, and the share in the right grid cell. Writes the same report\n"
        "directory, byte for byte (OUT is replaced whole), and returns {'clusters',\n"
        "'merged_left_out', 'headline', 'out', 'report'}, 'report' being position.json. Raises\n"
        "actsee.Error with the command line's message for a bad file, a regressor that does not\n"
        "fit the dataset, DATA that is the regressor's training set (unless\n"
        "allow_training_data=True, as --allow-training-data: the report then records\n"
        "on_training_data: true), or an OUT that is or holds an input.");
  m.def(
      "table_calibration", &TableCalibration, py::arg("data"), py::arg("models"), py::arg("table"),
      py::arg("out"), py::kw_only(), py::arg("calib") = py::none(), py::arg("folds") = 5,
      py::arg("threads") = 0, py::arg("allow_training_data") = false,
      "`actsee evaluate tables --data DATA --models MODELS --table TABLE --out OUT` without the\n"
      "shell: the held-out log-likelihood of the table file TABLE on the test set against add-one\n"
      "counts (from the calibration dataset `calib`, else `folds`-fold cross-validation over the\n"
      "test scenes, as --calib and --folds), the reliability diagram and the cells ranked by\n"
      "disagreement x sample count. Writes the same report directory, byte for byte (OUT is\n"
      "replaced whole), and returns {'clusters', 'merged_left_out', 'headline', 'out', 'report'},\n"
      "'report' being tables.json. Raises actsee.Error with the command line's message for a bad\n"
      "file, a table or models of other types, a set that is not held out (unless\n"
      "allow_training_data=True, as --allow-training-data: the report then records which): DATA\n"
      "that is the SVM's training set (on_training_data: true) or the calibration set TABLE was\n"
      "fit on (on_calibration_data: true), `calib` that is the SVM's training set\n"
      "(calibration_on_training_data: true); or for an OUT that is or holds an input.");
}

}  // namespace actsee::python
