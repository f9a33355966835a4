// The documents of `actsee plan`, written in one place: the --json summary
// and the --trace lines. The command line prints them and the Python
// module's actsee.plan parses them into its dict, so the two share one list
// of keys (docs/embedding.md).
#pragma once

#include <string>

#include "pipeline/perception_runs.h"
#include "planner/plan_runs.h"

namespace actsee::pipeline {

// The "perception" object of runs made by perception in the loop.
struct PlanPerceptionJson {
  std::string models;                   // the model directory given
  std::string on_segmentation_failure;  // "recover" or "fail"
  PerceptionRunCounts counts;
};

// One line of JSON, no newline: planner, scenario, runs, the summary's
// figures, the runs per end as `ends` (evaluate::EpisodeEndsJson, as
// table1.json's cells), both clairvoyant bounds, DESPOT's settings as `despot` when it
// planned (evaluate::DespotSettingsJson, the object table1.json holds) and
// `perception` when non-null.
std::string PlanJson(const std::string& planner_name, const std::string& scenario, int runs,
                     const planner::PlanRunsSummary& summary,
                     const PlanPerceptionJson* perception = nullptr);

// JSON lines, each ending in a newline: per run, its first line (step null:
// the prior and the first look) and one line per step (action, reward,
// readings, P(target) per object, the look). Needs the runs made with
// PlanRunsOptions::record_trace; readings are named after `table`'s types.
std::string PlanTraceJsonLines(const planner::PlanRunsSummary& summary,
                               const core::Catalog& catalog,
                               const planner::ObservationTable& table);

}  // namespace actsee::pipeline
