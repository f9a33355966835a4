// Where an episode's observations come from (one loop over an
// observation source). The episode loop (planner/episode.h) asks a source
// for each step's readings and fuses them; the table-sampled source is here,
// the perception source (render, segment, classify) in perception/.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "planner/object_search.h"
#include "planner/observation_table.h"

namespace actsee::planner {

// One look at the world. A struct so that fields can be added without
// touching every source and caller.
struct StepObservation {
  // Per tracked object: a table type index t' >= 0, or kNoReading /
  // kNotSeen (planner/observation_table.h).
  std::vector<int> readings;
  // The source ends the episode here, before the next action (perception
  // with FailurePolicy::kFail after a detected merge).
  bool end_episode = false;
  // Whatever the source counts (summed over the episode's looks by name in
  // EpisodeResult::source_counts): perception's merges, misses, ...
  std::vector<std::pair<std::string, int>> counts;
  // Per tracked object, the classifier's distribution over catalog types
  // behind its reading (perception), for traces; empty when the source has none.
  std::vector<std::vector<double>> p_type;
  // Per tracked object, the world's confusable-pose latent z (0 or 1) when
  // the source has one (the table-sampled world of a table with
  // confusion), for traces; empty otherwise.
  std::vector<std::uint8_t> confused;
};

class ObservationSource {
 public:
  virtual ~ObservationSource() = default;
  // Called by the loop before an episode's first look.
  virtual void BeginEpisode() {}
  // The readings of the true state `world`: the first look (look 0) and
  // one after each action (look k after step k - 1). Deterministic for the
  // state of `rng`, the episode's generator.
  virtual StepObservation Observe(const ObjectSearchModel& model, const SearchState& world,
                                  int look, std::mt19937_64& rng) = 0;
};

// Observations sampled from the model's table: one cluster per object on
// the shelf, its type drawn at the object's observation cell, the clusters
// in a shuffled order associated back to the tracked objects by the
// Hungarian algorithm on distance (docs/design.md section 7, "Episodes").
// The readings follow the look model (ObjectSearchModel::ClassifyLook):
// a repeated look at a view is drawn from the model's predictive given the
// readings the source drew there before, so the world is the one the
// model describes (with a = 0 the table's draw, which the belief then
// skips). The source remembers the looks the belief fuses, by the rule
// the belief and DESPOT's Step follow (SampleObservedTypes with a memory,
// which classifies each look once). Where the table has confusion
// (ObservationTable::has_confusion) the first look after BeginEpisode
// first draws each object's confusable-pose latent z, 1 with probability
// eps(type, theta), one uniform of `rng` per object whose eps > 0 (an
// episode with none plays to the byte as without confusion), and every reading of
// the episode comes from the object's latent row (docs/planner.md
// "Confusable poses"); `world`'s own `confused` is not read. A table
// without confusion draws nothing more. A robot loop's simulated camera
// too (examples/embed/).
class TableObservationSource : public ObservationSource {
 public:
  void BeginEpisode() override {
    views_ = ViewMemory{};
    confused_.clear();
    drawn_ = false;
  }
  StepObservation Observe(const ObjectSearchModel& model, const SearchState& world, int look,
                          std::mt19937_64& rng) override;
  // The world's z per object, drawn at the episode's first look (empty
  // before it, and for a table without confusion).
  const std::vector<std::uint8_t>& confused() const { return confused_; }

 private:
  ViewMemory views_;  // the world's looks so far, per object and view
  std::vector<std::uint8_t> confused_;
  bool drawn_ = false;  // z drawn for this episode (or nothing to draw)
};

// A fixed script of readings (tests): look k gives looks[k], the last one
// once the script runs out.
class FixedObservationSource : public ObservationSource {
 public:
  explicit FixedObservationSource(std::vector<std::vector<int>> looks) : looks_(std::move(looks)) {}
  StepObservation Observe(const ObjectSearchModel& model, const SearchState& world, int look,
                          std::mt19937_64& rng) override;

 private:
  std::vector<std::vector<int>> looks_;
};

}  // namespace actsee::planner
