// The perception flags of plan and benchmark, and plan's perception runs.
#include "apps/perception_plan.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "datagen/config.h"

namespace actsee::apps {

void AddPerceptionOptions(CLI::App& command, PerceptionPlanArgs& args, bool benchmark) {
  command.add_option(
      "--perception", args.models,
      "model directory (actsee train): each look is made by perception in the loop (the true scene "
      "rendered with sensor noise, segmented, each cluster classified by the SVM and placed by the "
      "regressor, associated with the tracked objects) instead of sampled from the table; the "
      "planner's own model and belief update are unchanged; segmentation failures are counted" +
          std::string(benchmark ? "; a Fig. 5 strip of run 0 per case and planner is written"
                                : ""));
  if (!benchmark) {
    command.add_option(
        "--pictures", args.pictures,
        "with --perception: write one PNG per run (camera image, clusters with P(target), action)");
  }
  command.add_option(
      "--datagen-config", args.datagen_config,
      "with --perception: datagen config of the rendering and segmentation (default: built-in)");
  command.add_option("--on-segmentation-failure", args.on_failure,
                     "with --perception: recover (drop the merged cluster's observation, default) "
                     "or fail (end the "
                     "run unsuccessfully, as in the paper)");
}

void RefusePerceptionFlags(const PerceptionPlanArgs& args) {
  if (!args.models.empty()) return;
  if (!args.pictures.empty())
    throw InputError("--pictures: needs --perception models/ (pictures show the camera)");
  if (!args.datagen_config.empty())
    throw InputError("--datagen-config: needs --perception models/");
  if (!args.on_failure.empty())
    throw InputError("--on-segmentation-failure: needs --perception models/");
}

pipeline::PerceptionSetup PerceptionSetupOf(const PerceptionPlanArgs& args,
                                            const WorldOptions& world) {
  pipeline::PerceptionSetup setup;
  setup.models_dir = args.models;
  setup.camera = world.LoadCamera();
  if (args.on_failure.empty() || args.on_failure == "recover") {
    setup.options.on_failure = perception::FailurePolicy::kRecover;
  } else if (args.on_failure == "fail") {
    setup.options.on_failure = perception::FailurePolicy::kFail;
  } else {
    throw InputError("--on-segmentation-failure: expected recover or fail, got '" +
                     args.on_failure + "'");
  }
  setup.datagen_config =
      args.datagen_config.empty()
          ? datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<built-in datagen config>")
          : datagen::LoadDatagenConfig(args.datagen_config);
  setup.pictures_dir = args.pictures;
  return setup;
}

void AddPictureFiles(const std::string& dir, std::vector<evaluate::ReportFile>* files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir, ec)) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  for (const fs::path& path : paths) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files->push_back({"pictures_" + path.filename().string(), bytes.str()});
  }
  fs::remove_all(dir, ec);
}

PerceptionPlan::PerceptionPlan(const PerceptionPlanArgs& args,
                               const planner::ObjectSearchModel& model,
                               const pipeline::PerceptionSetup& setup)
    : args_(args) {
  if (!args.pictures.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.pictures, ec);
    if (!std::filesystem::is_directory(args.pictures, ec)) {
      throw InputError("--pictures: " + args.pictures + ": cannot create the directory");
    }
  }
  runs_ = std::make_unique<pipeline::PerceptionRuns>(model, setup);
}

pipeline::PlanPerceptionJson PerceptionPlan::JsonPart() const {
  return {args_.models, args_.on_failure.empty() ? "recover" : args_.on_failure, runs_->counts()};
}

std::string PerceptionPlan::Summary() const {
  const pipeline::PerceptionRunCounts& c = runs_->counts();
  return fmt::format(
      "  perception in the loop ({}): {} of {} runs saw a segmentation failure ({} of those "
      "failed, {} ended by it); "
      "{} merges, {} splits, {} misses, {} association errors, {} merges detected\n",
      args_.on_failure.empty() ? "recover" : args_.on_failure, c.segmentation_failure_runs, c.runs,
      c.failed_runs_with_segmentation_failure, c.runs_ended_by_segmentation_failure, c.merges,
      c.splits, c.misses, c.association_errors, c.detected_merges);
}

std::unique_ptr<PerceptionPlan> MakePerceptionPlan(const PerceptionPlanArgs& args,
                                                   const planner::ObjectSearchModel& model,
                                                   const WorldOptions& world,
                                                   const std::string& table_path) {
  RefusePerceptionFlags(args);
  if (args.models.empty()) return nullptr;
  const pipeline::PerceptionSetup setup = PerceptionSetupOf(args, world);
  pipeline::CheckPerceptionSetup(setup, model.catalog(), model.shelf(), model.table(), table_path,
                                 model.target_type());
  return std::make_unique<PerceptionPlan>(args, model, setup);
}

}  // namespace actsee::apps
