// actsee.fit_table: `actsee tables fit` without the shell. It runs the one
// table-fit driver (tables/fit_driver.h) that the command line and the
// pipeline run, so the table file holds the same bytes.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/output_paths.h"
#include "python/bindings.h"
#include "tables/fit_driver.h"

namespace actsee::python {
namespace {

py::object CrossValidationDict(const tables::EstimateReport& report, bool asked) {
  if (!asked) return py::none();
  const tables::CrossValidationResult& cv = report.cv;
  py::dict d;
  d["folds"] = cv.folds;
  d["fits"] = cv.fits;
  d["occlusion"] = cv.best.occlusion;
  d["theta"] = cv.best.theta;
  d["pooling"] = cv.best.pooling;
  d["heldout_loglik"] = cv.best_heldout;
  d["heldout_loglik_add_one"] = cv.add_one_heldout;
  return std::move(d);
}

py::dict FitTable(const py::object& data, const py::object& models, const py::object& out,
                  std::uint64_t seed, int folds, bool tie_cylinder_theta, bool cross_validation,
                  std::int64_t look_pair_scenes, int threads, const std::string& confusable,
                  double confusable_tau, double confusable_clear_max, double confusable_prior,
                  double confusable_alpha, const py::object& catalog, const py::object& shelf) {
  tables::FitDriverOptions o;
  o.data_path = PathArgument(data, "data");
  o.models_dir = PathArgument(models, "models");
  if (!out.is_none()) o.out_path = PathArgument(out, "out");
  o.seed = seed;
  o.folds = folds;
  o.tie_round_theta = tie_cylinder_theta;
  o.cross_validate = cross_validation;
  o.look_pair_scenes = look_pair_scenes;
  o.threads = threads;
  if (confusable != "fit" && confusable != "off") {
    throw InputError("confusable: '" + confusable + "', expected 'fit' or 'off'");
  }
  o.confusable.fit = confusable == "fit";
  o.confusable.tau = confusable_tau;
  o.confusable.clear_max = confusable_clear_max;
  o.confusable.prior = confusable_prior;
  o.confusable.alpha = confusable_alpha;
  CheckOptions(o);
  const World world = LoadWorld(catalog, shelf);
  std::vector<NamedPath> inputs = {{"data", o.data_path}, {"models", o.models_dir}};
  if (!catalog.is_none()) inputs.push_back({"catalog", PathArgument(catalog, "catalog")});
  if (!shelf.is_none()) inputs.push_back({"shelf", PathArgument(shelf, "shelf")});
  if (!o.out_path.empty()) CheckOutApart("out", o.out_path, inputs);
  tables::FitDriverResult fit;
  {
    py::gil_scoped_release release;
    fit = tables::FitTableFromFiles(o, world.catalog, world.shelf);
  }
  const tables::EstimateReport& r = fit.report;
  py::dict d;
  d["out"] = out.is_none() ? py::object(py::none()) : py::object(py::str(o.out_path));
  d["clusters"] = fit.calibration.clusters.rows();
  d["missed_objects"] = fit.calibration.missed.rows();
  d["clusters_used"] = r.clusters_used;
  d["merged_left_out"] = r.merged_left_out;
  d["cross_validation"] = CrossValidationDict(r, o.cross_validate);
  d["termination"] = r.fit.termination;
  d["iterations"] = r.fit.iterations;
  d["converged"] = r.fit.converged;
  d["table"] = PyTable{std::move(fit.table), o.out_path.empty() ? "fitted table" : o.out_path};
  return d;
}

}  // namespace

void BindTableFit(py::module_& m) {
  m.def(
      "fit_table", &FitTable, py::arg("data"), py::arg("models"), py::arg("out"), py::kw_only(),
      py::arg("seed") = 1, py::arg("folds") = 5, py::arg("tie_cylinder_theta") = false,
      py::arg("cross_validation") = true,
      py::arg("look_pair_scenes") = tables::kDefaultLookPairScenes, py::arg("threads") = 1,
      py::arg("confusable") = "fit", py::arg("confusable_tau") = tables::ConfusableOptions{}.tau,
      py::arg("confusable_clear_max") = tables::ConfusableOptions{}.clear_max,
      py::arg("confusable_prior") = tables::ConfusableOptions{}.prior,
      py::arg("confusable_alpha") = tables::ConfusableOptions{}.alpha,
      py::arg("catalog") = py::none(), py::arg("shelf") = py::none(),
      "`actsee tables fit --data DATA --models MODELS --out OUT` without the shell: fits\n"
      "p(t' | t, theta, cell) from a calibration dataset (never the SVM's training set) with the\n"
      "colour SVM's probabilities as soft counts, the prior strengths chosen by `folds`-fold\n"
      "cross-validation over scenes (`seed`; cross_validation=False keeps the defaults, as\n"
      "--no-cross-validation), and writes the same table file, byte for byte (out=None: not\n"
      "written). tie_cylinder_theta=True is --tie-cylinder-theta; look_pair_scenes and threads\n"
      "are --look-pair-scenes (the look concentration from two fresh renders of the calibration\n"
      "run's first N scenes; 0: across views, without re-rendering) and --threads;\n"
      "confusable ('fit' or 'off'), confusable_tau, confusable_clear_max, confusable_prior\n"
      "and confusable_alpha are the command line's --confusable*. Returns\n"
      "{'out', 'clusters',\n"
      "'missed_objects', 'clusters_used', 'merged_left_out', 'cross_validation' (None, or "
      "'folds',\n"
      "'fits', 'occlusion', 'theta', 'pooling', 'heldout_loglik', 'heldout_loglik_add_one'),\n"
      "'termination', 'iterations', 'converged', 'table'} ('table': the fitted Table). Raises\n"
      "actsee.Error with the command line's message for a bad file, models that do not fit the\n"
      "dataset or the catalog, the SVM's training set, or an OUT that is an input.");
}

}  // namespace actsee::python
