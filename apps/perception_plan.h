// `actsee plan|benchmark ... --perception models/`: the flags of perception
// in the loop, the plan command's runs through the perception source
// (perception/perception_source.h), and the setup the benchmark hands to the
// one Table I harness; kept apart so that their commands' edits stay small.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/world_options.h"
#include "evaluate/report_directory.h"
#include "perception/perception_source.h"
#include "pipeline/benchmark.h"

namespace actsee::apps {

struct PerceptionPlanArgs {
  std::string models;          // model directory; empty: table-sampled runs
  std::string pictures;        // plan: one PNG per run
  std::string datagen_config;  // empty: the built-in datagen config
  std::string on_failure;      // empty: recover
};

// --perception, --datagen-config, --on-segmentation-failure, and for plan
// (not benchmark, whose pictures go into its report directory) --pictures.
void AddPerceptionOptions(CLI::App& command, PerceptionPlanArgs& args, bool benchmark);

// @throws InputError for a perception flag given without --perception.
void RefusePerceptionFlags(const PerceptionPlanArgs& args);

// The harness's perception setup on the user's world (its camera).
// @throws InputError for a bad failure policy or datagen config.
pipeline::PerceptionSetup PerceptionSetupOf(const PerceptionPlanArgs& args, const WorldOptions& world);

// Moves the PNGs of `dir` (if any) into `files` as pictures_<name>, and
// removes the directory.
void AddPictureFiles(const std::string& dir, std::vector<evaluate::ReportFile>* files);

class PerceptionPlan {
 public:
  PerceptionPlan(const PerceptionPlanArgs& args, const planner::ObjectSearchModel& model,
                 const pipeline::PerceptionSetup& setup);
  // One run of the one episode loop through the perception source; the
  // picture (with --pictures) is written here.
  planner::EpisodeResult Run(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                             planner::SearchPolicy& policy, int run, std::uint64_t seed,
                             const planner::EpisodeOptions& options);
  void AddToJson(nlohmann::ordered_json* out) const;
  std::string Summary() const;

 private:
  PerceptionPlanArgs args_;
  std::unique_ptr<perception::PerceptionSource> source_;
  int runs_ = 0, failure_runs_ = 0, failed_with_failure_ = 0, ended_by_failure_ = 0;
  int merges_ = 0, splits_ = 0, misses_ = 0, association_errors_ = 0, detected_merges_ = 0;
};

// Null without --perception. @throws InputError for a perception flag
// without --perception, a bad failure policy, or an unfit model directory.
std::unique_ptr<PerceptionPlan> MakePerceptionPlan(const PerceptionPlanArgs& args,
                                                   const planner::ObjectSearchModel& model,
                                                   const WorldOptions& world);

}  // namespace actsee::apps
