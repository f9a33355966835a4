// `actsee plan ... --perception models/ [--pictures DIR]`: the plan
// command's runs with perception in the loop (perception/), kept apart from
// plan_commands.cc so that its edit there stays a few lines.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/world_options.h"
#include "perception/perception_episode.h"

namespace actsee::apps {

struct PerceptionPlanArgs {
  std::string models;          // model directory; empty: table-sampled runs
  std::string pictures;        // one PNG per run
  std::string datagen_config;  // empty: the built-in datagen config
  std::string on_failure = "recover";
};

void AddPerceptionPlanOptions(CLI::App& plan, PerceptionPlanArgs& args);

class PerceptionPlan {
 public:
  PerceptionPlan(const PerceptionPlanArgs& args, const planner::ObjectSearchModel& model, const core::Camera& camera);
  // One run; its trace (when asked for) is copied into the result's trace.
  planner::EpisodeResult Run(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                             planner::SearchPolicy& policy, int run, std::uint64_t seed,
                             const planner::EpisodeOptions& options);
  void AddToJson(nlohmann::ordered_json* out) const;
  std::string Summary() const;

 private:
  PerceptionPlanArgs args_;
  std::unique_ptr<perception::PerceptionObserver> observer_;
  int runs_ = 0, failure_runs_ = 0, failed_with_failure_ = 0, ended_by_failure_ = 0;
  int merges_ = 0, splits_ = 0, misses_ = 0, association_errors_ = 0, detected_merges_ = 0;
};

// Null without --perception. @throws InputError for --pictures without
// --perception, a bad failure policy, or an unfit model directory.
std::unique_ptr<PerceptionPlan> MakePerceptionPlan(const PerceptionPlanArgs& args,
                                                   const planner::ObjectSearchModel& model,
                                                   const WorldOptions& world);

// `actsee benchmark --perception models/`: Table I with perception in the
// loop (pipeline/benchmark.h), written to out_dir as table1.{json,csv,md}
// and a Fig. 5 strip of run 0 per case and planner under pictures/.
void RunPerceptionBenchmark(const std::string& models, const std::string& table_path,
                            const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                            int runs, std::uint64_t seed, int trials, int num_scenarios, int threads,
                            const std::string& out_dir);

}  // namespace actsee::apps
