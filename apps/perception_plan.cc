// The perception mode of `actsee plan`.
#include "apps/perception_plan.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "datagen/config.h"
#include "evaluate/report_directory.h"
#include "perception/episode_picture.h"
#include "pipeline/benchmark.h"

namespace actsee::apps {

void AddPerceptionPlanOptions(CLI::App& plan, PerceptionPlanArgs& args) {
  plan.add_option("--perception", args.models,
                  "model directory (actsee train): observations made by perception in the loop (render, segment, "
                  "classify, regress, associate) instead of sampled from the table");
  plan.add_option("--pictures", args.pictures,
                  "with --perception: write one PNG per run (camera image, clusters with P(target), action)");
  plan.add_option("--datagen-config", args.datagen_config,
                  "with --perception: datagen config of the rendering and segmentation (default: built-in)");
  plan.add_option("--on-segmentation-failure", args.on_failure,
                  "with --perception: recover (drop the merged cluster's observation, default) or fail (end the run "
                  "unsuccessfully, as in the paper)");
}

PerceptionPlan::PerceptionPlan(const PerceptionPlanArgs& args, const planner::ObjectSearchModel& model,
                               const core::Camera& camera)
    : args_(args) {
  perception::PerceptionOptions options;
  if (args.on_failure == "recover") {
    options.on_failure = perception::FailurePolicy::kRecover;
  } else if (args.on_failure == "fail") {
    options.on_failure = perception::FailurePolicy::kFail;
  } else {
    throw InputError("--on-segmentation-failure: expected recover or fail, got '" + args.on_failure + "'");
  }
  options.keep_frame = !args.pictures.empty();
  datagen::DatagenConfig config =
      args.datagen_config.empty() ? datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<built-in datagen config>")
                                  : datagen::LoadDatagenConfig(args.datagen_config);
  observer_ = std::make_unique<perception::PerceptionObserver>(
      perception::PerceptionObserver::Load(model, camera, std::move(config), args.models, options));
  if (!args.pictures.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.pictures, ec);
    if (!std::filesystem::is_directory(args.pictures, ec)) {
      throw InputError("--pictures: " + args.pictures + ": cannot create the directory");
    }
  }
}

planner::EpisodeResult PerceptionPlan::Run(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                                           planner::SearchPolicy& policy, int run, std::uint64_t seed,
                                           const planner::EpisodeOptions& options) {
  planner::EpisodeOptions o = options;
  o.record_trace = options.record_trace || !args_.pictures.empty();
  const perception::PerceptionEpisodeResult r =
      perception::RunPerceptionEpisode(model, truth, policy, *observer_, seed, o);
  ++runs_;
  const bool had_failure = r.failure_steps > 0;
  failure_runs_ += had_failure ? 1 : 0;
  failed_with_failure_ += had_failure && !r.episode.success ? 1 : 0;
  ended_by_failure_ += r.ended_by_failure ? 1 : 0;
  merges_ += r.merges;
  splits_ += r.splits;
  misses_ += r.misses;
  association_errors_ += r.association_errors;
  detected_merges_ += r.detected_merges;
  if (!args_.pictures.empty()) {
    perception::EpisodePictureOptions po;
    po.title = fmt::format("{} run {}", policy.name(), run);
    perception::WriteEpisodePicture((std::filesystem::path(args_.pictures) / fmt::format("run_{:03d}.png", run)).string(),
                                    model, observer_->camera(), r, po);
  }
  planner::EpisodeResult out = r.episode;
  if (options.record_trace) {
    for (const perception::PerceptionStep& s : r.trace) out.trace.push_back(s.step);
  }
  return out;
}

void PerceptionPlan::AddToJson(nlohmann::ordered_json* out) const {
  (*out)["perception"] = {{"models", args_.models},
                          {"on_segmentation_failure", args_.on_failure},
                          {"segmentation_failure_runs", failure_runs_},
                          {"failed_runs_with_segmentation_failure", failed_with_failure_},
                          {"runs_ended_by_segmentation_failure", ended_by_failure_},
                          {"merges", merges_},
                          {"splits", splits_},
                          {"misses", misses_},
                          {"association_errors", association_errors_},
                          {"detected_merges", detected_merges_}};
}

std::string PerceptionPlan::Summary() const {
  return fmt::format(
      "  perception in the loop ({}): {} of {} runs saw a segmentation failure ({} of those failed, {} ended by it); "
      "{} merges, {} splits, {} misses, {} association errors, {} merges detected\n",
      args_.on_failure, failure_runs_, runs_, failed_with_failure_, ended_by_failure_, merges_, splits_, misses_,
      association_errors_, detected_merges_);
}

std::unique_ptr<PerceptionPlan> MakePerceptionPlan(const PerceptionPlanArgs& args,
                                                   const planner::ObjectSearchModel& model,
                                                   const WorldOptions& world) {
  if (args.models.empty()) {
    if (!args.pictures.empty()) throw InputError("--pictures: needs --perception models/ (pictures show the camera)");
    if (!args.datagen_config.empty()) throw InputError("--datagen-config: needs --perception models/");
    return nullptr;
  }
  return std::make_unique<PerceptionPlan>(args, model, world.LoadCamera());
}

void RunPerceptionBenchmark(const std::string& models, const std::string& table_path,
                            const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                            int runs, std::uint64_t seed, int trials, int num_scenarios, int threads,
                            const std::string& out_dir) {
  if (table_path == "builtin:synthetic") throw InputError("--perception: needs a table file, not builtin:synthetic");
  namespace fs = std::filesystem;
  const std::string temp = out_dir + ".partial-perception";
  std::error_code ec;
  fs::remove_all(temp, ec);
  pipeline::BenchmarkOptions o;
  o.scenarios = scenarios;
  o.planners = planners;
  o.table_path = table_path;
  o.perception_models = models;
  o.datagen_config = datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<built-in datagen config>");
  o.runs = runs;
  o.seed = seed;
  o.despot_trials = trials;
  o.despot_scenarios = num_scenarios;
  o.threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.pictures_dir = temp;
  const std::vector<pipeline::BenchmarkRow> rows = pipeline::RunBenchmark(o);
  std::vector<evaluate::ReportFile> files = {{"table1.json", pipeline::BenchmarkJson(rows, true)},
                                             {"table1.csv", pipeline::BenchmarkCsv(rows)},
                                             {"table1.md", pipeline::BenchmarkMarkdown(rows, true)}};
  for (const auto& entry : fs::directory_iterator(temp, ec)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files.push_back({"pictures_" + entry.path().filename().string(), bytes.str()});
  }
  fs::remove_all(temp, ec);
  evaluate::WriteReportDirectory(out_dir, files);
  std::cout << "benchmark (perception in the loop): " << scenarios.size() << " scenarios x " << planners.size()
            << " planners x " << runs << " runs; wrote " << out_dir << "\n" << pipeline::BenchmarkMarkdown(rows, true);
}

}  // namespace actsee::apps
