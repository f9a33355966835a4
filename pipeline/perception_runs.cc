// The runs of `actsee plan --perception models/` (pipeline/perception_runs.h).
#include "pipeline/perception_runs.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.h"
#include "perception/episode_picture.h"
#include "perception/perception_source.h"

namespace actsee::pipeline {

PerceptionRuns::PerceptionRuns(const planner::ObjectSearchModel& model,
                               const PerceptionSetup& setup)
    : pictures_dir_(setup.pictures_dir) {
  perception::PerceptionOptions options = setup.options;
  options.keep_frame = !pictures_dir_.empty();
  source_ = std::make_unique<perception::PerceptionSource>(
      std::make_unique<perception::PerceptionObserver>(perception::PerceptionObserver::Load(
          model, setup.camera, setup.datagen_config, setup.models_dir, options)),
      !pictures_dir_.empty());
  if (!pictures_dir_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(pictures_dir_, ec);
    if (!std::filesystem::is_directory(pictures_dir_, ec)) {
      throw InputError(pictures_dir_ + ": cannot create the pictures directory");
    }
  }
}

planner::EpisodeResult PerceptionRuns::Run(const planner::ObjectSearchModel& model,
                                           const planner::SearchState& truth,
                                           planner::SearchPolicy& policy, int run,
                                           std::uint64_t seed,
                                           const planner::EpisodeOptions& options) {
  planner::EpisodeOptions o = options;
  o.record_trace = options.record_trace || !pictures_dir_.empty();
  planner::EpisodeResult episode = planner::RunEpisode(model, truth, policy, *source_, seed, o);
  const perception::PerceptionEpisodeResult r = perception::PerceptionEpisode(episode, *source_);
  PerceptionRunCounts& c = counts_;
  ++c.runs;
  const bool had_failure = r.failure_steps > 0;
  c.segmentation_failure_runs += had_failure ? 1 : 0;
  c.failed_runs_with_segmentation_failure += had_failure && !r.episode.success() ? 1 : 0;
  c.runs_ended_by_segmentation_failure += r.ended_by_failure() ? 1 : 0;
  c.merges += r.merges;
  c.splits += r.splits;
  c.misses += r.misses;
  c.association_errors += r.association_errors;
  c.detected_merges += r.detected_merges;
  if (!pictures_dir_.empty()) {
    perception::EpisodePictureOptions po;
    po.title = fmt::format("{} run {}", policy.name(), run);
    perception::WriteEpisodePicture(
        (std::filesystem::path(pictures_dir_) / fmt::format("run_{:03d}.png", run)).string(), model,
        source_->observer().camera(), r, po);
  }
  if (!options.record_trace) episode.trace.clear();
  return episode;
}

std::unique_ptr<PerceptionRuns> MakePerceptionRuns(const PerceptionSetup& setup,
                                                   const planner::ObjectSearchModel& model,
                                                   const std::string& table_path) {
  CheckPerceptionSetup(setup, model.catalog(), model.shelf(), model.table(), table_path,
                       model.target_type());
  return std::make_unique<PerceptionRuns>(model, setup);
}

}  // namespace actsee::pipeline
