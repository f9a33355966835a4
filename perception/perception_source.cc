// The perception source: observe through the pipeline, count, keep.
#include "perception/perception_source.h"

#include <string>

namespace actsee::perception {

planner::StepObservation PerceptionSource::Observe(const planner::ObjectSearchModel&,
                                                   const planner::SearchState& world, int,
                                                   std::mt19937_64& rng) {
  Perception seen = observer_.Observe(world, rng);
  planner::StepObservation out;
  out.readings = seen.observed_table_types;
  out.p_type.assign(world.num_objects, {});
  for (const PerceivedCluster& c : seen.clusters) {
    if (c.tracked >= 0) out.p_type[c.tracked] = c.p_type;
  }
  const PerceptionCounts& c = seen.counts;
  out.counts = {{"segmentation_failure_steps", c.any_failure() ? 1 : 0},
                {"merges", c.merges},
                {"splits", c.splits},
                {"misses", c.misses},
                {"association_errors", c.association_errors},
                {"detected_merges", c.detected_merges}};
  out.end_episode = observer_.options().on_failure == FailurePolicy::kFail && c.detected_merges > 0;
  if (keep_looks_) looks_.push_back(std::move(seen));
  return out;
}

PerceptionEpisodeResult PerceptionEpisode(const planner::EpisodeResult& episode,
                                          const PerceptionSource& source) {
  PerceptionEpisodeResult r;
  r.episode = episode;
  for (const auto& [name, value] : episode.source_counts) {
    const int v = static_cast<int>(value);
    if (name == "segmentation_failure_steps") r.failure_steps = v;
    if (name == "merges") r.merges = v;
    if (name == "splits") r.splits = v;
    if (name == "misses") r.misses = v;
    if (name == "association_errors") r.association_errors = v;
    if (name == "detected_merges") r.detected_merges = v;
  }
  const std::vector<Perception>& looks = source.looks();
  for (std::size_t k = 0; k < episode.trace.size() && k < looks.size(); ++k) {
    r.trace.push_back({episode.trace[k], looks[k]});
  }
  return r;
}

}  // namespace actsee::perception
