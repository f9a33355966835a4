// `actsee pipeline`: the whole loop of docs/design.md section 1 as stages of the
// stage runner: datagen (train, calibration and test sets from different
// seeds) -> train (SVM and position regressor) -> tables fit -> evaluate
// (confusion, position, tables) -> benchmark (table-sampled, and perception
// in the loop), then report.md and report.html.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "evaluate/table_one.h"
#include "pipeline/pipeline_config.h"
#include "pipeline/stage_runner.h"

namespace actsee::pipeline {

struct PipelineOptions {
  std::string out;  // run directory
  std::string scale = "default";
  std::string config_path;  // configs/pipeline.yaml; empty: the built-in presets
  std::string scenarios_dir = "scenarios";
  int threads = 1;  // results do not depend on it
  bool force = false;
  std::ostream* log = nullptr;  // one line per stage
  bool terminal = false;        // live progress on progress_out
  std::ostream* progress_out = nullptr;
};

struct PipelineResult {
  std::vector<StageReport> stages;
  std::string report_md;  // paths of the reports
  std::string report_html;
  double seconds = 0;
};

// @throws InputError for a bad config, scale or scenario folder, or a stage
// that fails on its input (the stages before it stay complete).
PipelineResult RunPipeline(const PipelineOptions& options);

// The Table I options of the benchmark stage (perception: the
// perception-in-the-loop one) of a config's scale: runs, seed, DESPOT's
// trials and K, the target prior, the discount, the mode.
evaluate::TableOneOptions BenchmarkOptions(const PipelineConfig& config, const ScaleSettings& scale,
                                           bool perception, int threads);
// The provenance settings of those options (never the thread count);
// target_prior and discount only when the scale sets them.
std::map<std::string, std::string> BenchmarkSettings(const PipelineConfig& config,
                                                     const ScaleSettings& scale, bool perception);
// The tables-fit stage's settings of the confusable options, in every run
// (a run directory from before them reruns the stage, whose fit they
// changed): confusable (fit or off) and, for fit, confusable_tau,
// confusable_clear_max, confusable_prior and confusable_alpha. A changed one reruns the
// stage; its table's bytes change with them, so every stage after it too.
void AddConfusableSettings(const tables::ConfusableOptions& options,
                           std::map<std::string, std::string>* settings);

}  // namespace actsee::pipeline
