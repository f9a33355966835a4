// `actsee plan|benchmark ... --perception models/`: the flags of perception
// in the loop, the plan command's runs through the perception source (their
// loop is pipeline/perception_runs.h, which the Python module runs too), and
// the setup the benchmark hands to the one Table I harness; kept apart so
// that their commands' edits stay small.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "apps/world_options.h"
#include "evaluate/report_directory.h"
#include "perception/perception_source.h"
#include "pipeline/benchmark.h"
#include "pipeline/perception_runs.h"
#include "pipeline/plan_json.h"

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
pipeline::PerceptionSetup PerceptionSetupOf(const PerceptionPlanArgs& args,
                                            const WorldOptions& world);

// Moves the PNGs of `dir` (if any) into `files` as pictures_<name>, and
// removes the directory.
void AddPictureFiles(const std::string& dir, std::vector<evaluate::ReportFile>* files);

// The plan command's perception runs (pipeline::PerceptionRuns) with the
// flags they were made from, printed as `actsee plan` prints them.
class PerceptionPlan {
 public:
  PerceptionPlan(const PerceptionPlanArgs& args, const planner::ObjectSearchModel& model,
                 const pipeline::PerceptionSetup& setup);
  planner::EpisodeResult Run(const planner::ObjectSearchModel& model,
                             const planner::SearchState& truth, planner::SearchPolicy& policy,
                             int run, std::uint64_t seed, const planner::EpisodeOptions& options) {
    return runs_->Run(model, truth, policy, run, seed, options);
  }
  // The "perception" object of `actsee plan --json` (pipeline/plan_json.h).
  pipeline::PlanPerceptionJson JsonPart() const;
  std::string Summary() const;

 private:
  PerceptionPlanArgs args_;
  std::unique_ptr<pipeline::PerceptionRuns> runs_;
};

// Null without --perception. @throws InputError for a perception flag
// without --perception, a bad failure policy, or an unfit model directory.
std::unique_ptr<PerceptionPlan> MakePerceptionPlan(const PerceptionPlanArgs& args,
                                                   const planner::ObjectSearchModel& model,
                                                   const WorldOptions& world,
                                                   const std::string& table_path);

}  // namespace actsee::apps
