// The perception mode of `actsee plan`.
#include "apps/perception_plan.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "datagen/config.h"
#include "perception/episode_picture.h"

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

}  // namespace actsee::apps
