// Cross-validation, final fit and export of the fitted table.
#include "tables/estimate_table.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/version.h"

namespace actsee::tables {
namespace {

// The table's confusion groups and its confusable weights, fitted on its
// rows and concentrations (or 0 with the fit off).
void SetConfusableWeights(const std::vector<CalibrationCluster>& clusters,
                          const EstimateOptions& options, ObservationTable* table,
                          ConfusableFit* fit) {
  std::string why;
  if (!options.confusable.IsValid(&why)) {
    throw InputError("table fit: confusable options: " + why);
  }
  std::vector<std::uint8_t> groups = options.confusion_groups;
  if (groups.empty()) groups.assign(table->num_types(), 0);
  if (static_cast<int>(groups.size()) != table->num_types()) {
    throw InputError(fmt::format("table fit: {} confusion groups for {} types", groups.size(),
                                 table->num_types()));
  }
  std::vector<float> weights(static_cast<std::size_t>(table->num_types()) * table->theta_levels(),
                             0.0f);
  if (options.confusable.fit) {
    *fit = FitConfusableWeights(clusters, *table, groups, options.confusable);
    weights = fit->weights;
  }
  table->SetConfusion(std::move(groups), std::move(weights));
}

}  // namespace

ObservationTable EstimateTable(const std::vector<CalibrationCluster>& clusters,
                               const std::vector<std::string>& type_names, const TableShape& shape,
                               const EstimateOptions& options, EstimateReport* report) {
  if (static_cast<int>(type_names.size()) != shape.num_types) {
    throw InputError(
        fmt::format("table fit: {} type names for {} types", type_names.size(), shape.num_types));
  }
  ObservationTable table(type_names, shape.schemes, shape.theta_levels, shape.whole_levels,
                         shape.region_levels);
  const std::string problem = ValidateTable(table);
  if (!problem.empty()) throw InputError("table fit: " + problem);
  ValidateClusters(clusters, shape);
  EstimateReport local;
  EstimateReport& out = report != nullptr ? *report : local;
  FitOptions fit_options = options.fit;
  if (options.cross_validate) {
    out.cv = ChoosePriorStrengths(clusters, shape, options.fit, options.cv);
    fit_options.priors = out.cv.best;
  }
  const SoftCounts counts = AccumulateSoftCounts(clusters, shape);
  if (counts.used == 0) throw InputError("table fit: no usable (non-merged) calibration cluster");
  out.clusters_used = counts.used;
  out.missed_used = counts.missed;
  out.merged_left_out = counts.merged_left_out;
  out.fit = FitTable(counts, fit_options);
  out.concentration =
      options.look_pairs != nullptr
          ? EstimateConcentrationFromPairs(*options.look_pairs, shape, options.concentration)
          : FitConcentrations(clusters, shape, options.concentration);

  const int n = table.num_types();
  const int k = shape.outcomes();
  // Rows in the shape's order, which is the table's; float rounding is
  // renormalised so that each row sums to 1 in float.
  std::vector<float> row(k);
  for (int t = 0; t < n; ++t) {
    for (int h = 0; h < shape.theta_levels; ++h) {
      for (int c = 0; c < shape.cells(t); ++c) {
        const std::size_t r = shape.RowIndex(t, h, c);
        double sum = 0.0;
        for (int u = 0; u < k; ++u) {
          row[u] = static_cast<float>(out.fit.probabilities[r * k + u]);
          sum += row[u];
        }
        for (int u = 0; u < k; ++u) row[u] = static_cast<float>(row[u] / sum);
        table.SetRow(t, h, c, row);
        table.SetCount(t, h, c, counts.clusters[r]);
        table.SetConcentration(t, h, c, static_cast<float>(out.concentration.concentrations[r]));
      }
    }
  }

  SetConfusableWeights(clusters, options, &table, &out.confusable);

  auto& p = table.provenance();
  p["kind"] = "fit";
  p["tool_version"] = kVersion;
  p["fit.clusters_used"] = std::to_string(out.clusters_used);
  p["fit.merged_left_out"] = std::to_string(out.merged_left_out);
  p["fit.missed_objects_used"] = std::to_string(out.missed_used);
  p["fit.prior_occlusion"] = fmt::format("{}", fit_options.priors.occlusion);
  p["fit.prior_theta"] = fmt::format("{}", fit_options.priors.theta);
  p["fit.prior_pooling"] = fmt::format("{}", fit_options.priors.pooling);
  p["fit.ridge"] = fmt::format("{}", fit_options.ridge);
  std::string tied;
  for (int t = 0; t < n; ++t) {
    if (!fit_options.tie_theta.empty() && fit_options.tie_theta[t]) {
      tied += (tied.empty() ? "" : ",") + type_names[t];
    }
  }
  p["fit.theta_tied_types"] = tied;
  const ConcentrationOptions& a = options.concentration;
  p["fit.concentration_method"] = options.look_pairs != nullptr ? "look_pairs" : "across_views";
  p["fit.concentration_prior_samples"] = fmt::format("{}", a.prior_samples);
  p["fit.concentration_max"] = fmt::format("{}", a.max);
  p["fit.concentration_default"] = fmt::format("{}", a.default_value);
  std::string pooled;
  for (int t = 0; t < n; ++t) {
    pooled += fmt::format("{}{}={}", t == 0 ? "" : ",", type_names[t],
                          out.concentration.informed[t]
                              ? fmt::format("{:.6g}", out.concentration.pooled[t])
                              : std::string("default"));
  }
  p["fit.concentration_pooled"] = pooled;
  AddConfusableProvenance(options.confusable, out.confusable, table, &p);
  p["fit.termination"] = out.fit.termination;
  p["fit.iterations"] = std::to_string(out.fit.iterations);
  if (options.cross_validate) {
    p["fit.cv_folds"] = std::to_string(out.cv.folds);
    p["fit.cv_seed"] = std::to_string(options.cv.seed);
    p["fit.cv_fits"] = std::to_string(out.cv.fits);
    p["fit.heldout_loglik"] = fmt::format("{:.6f}", out.cv.best_heldout);
    p["fit.heldout_loglik_add_one"] = fmt::format("{:.6f}", out.cv.add_one_heldout);
  }
  return table;
}

}  // namespace actsee::tables
