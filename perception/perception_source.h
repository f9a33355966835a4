// Perception in the loop as an observation source of the one episode loop
// (planner/episode.h): each look is made by the PerceptionObserver
// from the true scene (render, segment, classify, regress, associate)
// instead of being sampled from the table. The planner's own model, and so
// its belief update, is unchanged. The source counts segmentation failures
// per look and keeps the looks for pictures when asked.
#pragma once

#include <memory>
#include <vector>

#include "perception/observer.h"
#include "planner/episode.h"
#include "planner/observation_source.h"

namespace actsee::perception {

class PerceptionSource : public planner::ObservationSource {
 public:
  // `observer` must outlive the source. keep_looks: keep every look's
  // Perception (frames too, when the observer keeps them) for pictures.
  explicit PerceptionSource(PerceptionObserver& observer, bool keep_looks = false)
      : observer_(observer), keep_looks_(keep_looks) {}
  // A source that owns its observer.
  explicit PerceptionSource(std::unique_ptr<PerceptionObserver> observer, bool keep_looks = false)
      : owned_(std::move(observer)), observer_(*owned_), keep_looks_(keep_looks) {}
  void BeginEpisode() override { looks_.clear(); }
  // Counts per look: segmentation_failure_steps, merges, splits, misses,
  // association_errors, detected_merges; with FailurePolicy::kFail a
  // detected merge ends the episode.
  planner::StepObservation Observe(const planner::ObjectSearchModel& model,
                                   const planner::SearchState& world, int look,
                                   std::mt19937_64& rng) override;
  // The looks of the current (last) episode, when keep_looks.
  const std::vector<Perception>& looks() const { return looks_; }
  const PerceptionObserver& observer() const { return observer_; }

 private:
  std::unique_ptr<PerceptionObserver> owned_;
  PerceptionObserver& observer_;
  bool keep_looks_;
  std::vector<Perception> looks_;
};

// A step of a perception episode as the pictures need it.
struct PerceptionStep {
  planner::TraceStep step;  // as the loop records it
  Perception before;        // what was seen before the step's action
};

struct PerceptionEpisodeResult {
  planner::EpisodeResult episode;
  // Looks whose observation held a segmentation failure (ground truth).
  int failure_steps = 0;
  int merges = 0, splits = 0, misses = 0, association_errors = 0, detected_merges = 0;
  // By FailurePolicy::kFail: the episode's end, asked.
  bool ended_by_failure() const { return episode.ended_by_source(); }
  std::vector<PerceptionStep>
      trace;  // when the episode recorded a trace and the source kept its looks
};

// The episode with the source's counts and looks joined in.
PerceptionEpisodeResult PerceptionEpisode(const planner::EpisodeResult& episode,
                                          const PerceptionSource& source);

}  // namespace actsee::perception
