// The three planners an episode can run (paper section IV-A): DESPOT over
// the object-search model, Greedy (the lower-bound policy acting alone) and
// Out-only (move outside what hides the likeliest target most).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "planner/belief.h"
#include "planner/despot.h"
#include "planner/object_search.h"

namespace actsee::planner {

class SearchPolicy {
 public:
  virtual ~SearchPolicy() = default;
  virtual std::string name() const = 0;
  // The action for the belief; `geometry` holds the observed poses with
  // each type set to its most probable one (the true types stay hidden).
  virtual SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) = 0;
};

// ObjectSearchModel::GreedyAction on the exact belief.
class GreedyPolicy : public SearchPolicy {
 public:
  explicit GreedyPolicy(const ObjectSearchModel& model) : model_(model) {}
  std::string name() const override { return "greedy"; }
  SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) override;

 private:
  const ObjectSearchModel& model_;
};

// Out-only: declares NONE when P(no target) >= declare_probability; declares
// FIND(i) for the likeliest target i once it is graspable and either
// P(i) >= declare_probability or nothing hides any possible target; else
// moves outside the graspable object whose back-plane rectangle overlaps i's
// most (any graspable occluder of a possible target when none of i's is).
class OutOnlyPolicy : public SearchPolicy {
 public:
  explicit OutOnlyPolicy(const ObjectSearchModel& model) : model_(model) {}
  std::string name() const override { return "out-only"; }
  SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) override;

 private:
  const ObjectSearchModel& model_;
};

// The value- and action-node pools DESPOT needs on the object-search model
// for the budget of `options` (`actsee plan` without --max-nodes, and
// planner_bench): a full expansion on the paper's eight cases creates up to
// ~7 500 value nodes a trial (case 8) and a 1 s step on a 2-core x86_64 VM
// up to ~2 000 a millisecond (case 1, ~330 trials), so 8 000 a trial with a
// trial budget and 3 000 a millisecond with a time budget, at least
// DespotOptions' 100 000 and at most 20 M (~110 bytes a node, allocated when
// the searcher is built). A pool that still fills ends its step's search
// early with SearchStatus::kMemoryFull (the tree so far is used).
int ObjectSearchNodePool(const DespotOptions& options);

// DESPOT: each step draws K scenarios from the belief with a generator
// seeded by (seed, step) and searches.
class DespotPolicy : public SearchPolicy {
 public:
  DespotPolicy(const ObjectSearchModel& model, const DespotOptions& options, std::uint64_t seed);
  std::string name() const override { return "despot"; }
  SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) override;
  void set_seed(std::uint64_t seed) { seed_ = seed; }
  const SearchResult<SearchAction>& last_result() const { return last_; }

 private:
  const ObjectSearchModel& model_;
  Despot<ObjectSearchModel> despot_;
  std::uint64_t seed_;
  SearchResult<SearchAction> last_;
};

}  // namespace actsee::planner
