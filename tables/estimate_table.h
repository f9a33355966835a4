// The whole estimation of the table (docs/tables.md) from plain calibration samples
// (clusters and missed objects): check
// them, choose the prior strengths by cross-validation over scenes, fit the
// table on all clusters, and return it with its provenance and a report.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tables/concentration.h"
#include "tables/confusable.h"
#include "tables/soft_counts.h"
#include "tables/table_file.h"
#include "tables/table_fit.h"

namespace actsee::tables {

struct EstimateOptions {
  FitOptions fit;                      // priors here start the search
  CrossValidationOptions cv;           // folds, seed, grids
  bool cross_validate = true;          // false: use fit.priors as they are
  ConcentrationOptions concentration;  // the look concentration of every row
  // Repeated looks at the calibration run's views (tables/look_pairs.h):
  // the look concentration from them (EstimateConcentrationFromPairs);
  // null: from the samples' spread across views (FitConcentrations, biased
  // low by each render's noise). Not owned.
  const std::vector<RepeatedView>* look_pairs = nullptr;
  // Each type's confusion group (ConfusionGroupsOf; empty: none) and the
  // fit of the confusable weights (docs/tables.md "Confusable poses").
  std::vector<std::uint8_t> confusion_groups;
  ConfusableOptions confusable;
};

struct EstimateReport {
  std::size_t clusters_used = 0;  // clusters and missed objects counted
  std::size_t missed_used = 0;    // of which missed objects
  std::size_t merged_left_out = 0;
  CrossValidationResult cv;        // empty when cross_validate is false
  FitResult fit;                   // the final fit on all clusters
  ConcentrationFit concentration;  // every row's look concentration, on all clusters
  ConfusableFit confusable;        // the confusable weights (empty with confusable.fit false)
};

// @throws InputError for invalid clusters (ValidateClusters), or when
// cross-validation is asked for and there are fewer than two scenes.
// The provenance of the table holds `kind` = fit, tool_version, and fit.*
// (priors, folds, seed, held-out log-likelihoods, termination, the
// concentration settings and each type's pooled concentration); the caller
// adds the calibration.* and model.* keys.
// The table has `shape`'s cells (its cell scheme per type) and a "not seen"
// column learned from the missed-object samples, and every row's look
// concentration (EstimateConcentrationFromPairs with options.look_pairs,
// else FitConcentrations; fit.concentration_method says which:
// `look_pairs` or `across_views`), and its confusion groups and confusable
// weights (FitConfusableWeights on the fitted rows and concentrations, or
// eps 0 with options.confusable.fit false; fit.confusable_* in provenance).
// @throws InputError also for confusion groups that are neither empty nor
// one per type, or confusable options out of range.
ObservationTable EstimateTable(const std::vector<CalibrationCluster>& clusters,
                               const std::vector<std::string>& type_names, const TableShape& shape,
                               const EstimateOptions& options, EstimateReport* report);

}  // namespace actsee::tables
