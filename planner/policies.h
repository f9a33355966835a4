// The three planners an episode can run (paper section IV-A): DESPOT over
// the object-search model, Greedy (the lower-bound policy acting alone) and
// Out-only (move outside what hides the likeliest target most). They are
// made by name through planner/registry.h.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
  // Seeds the policy's own randomness for a run (the registry's
  // RunSeeds::policy); a policy without randomness ignores it.
  virtual void Reseed(std::uint64_t /*seed*/) {}
  // How the last Act's search ended; none for a policy that does not search.
  virtual std::optional<SearchStatus> last_status() const { return std::nullopt; }
};

// The number of SearchStatus values (despot.h), for per-status counts.
inline constexpr int kSearchStatusCount = 4;
static_assert(static_cast<int>(SearchStatus::kNoActions) == kSearchStatusCount - 1);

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
// FIND(i) for the likeliest target i once it is graspable and
// P(i) >= declare_probability; once nothing hides any possible target it
// declares the likeliest outcome, NONE when P(no target) >= P(i) (the
// paper's Out-only declares none when the likeliest target is absent) and
// FIND(i) otherwise; else it moves outside the graspable object whose
// back-plane rectangle overlaps i's most (any graspable occluder of a
// possible target when none of i's is), and with nothing left to move it
// declares the likeliest outcome.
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
// seeded by (seed, step) and searches. Its discount is the model's
// (ObjectSearchOptions::discount), whatever options.discount says, so that
// the search and the problem cannot differ.
class DespotPolicy : public SearchPolicy {
 public:
  DespotPolicy(const ObjectSearchModel& model, const DespotOptions& options, std::uint64_t seed);
  std::string name() const override { return "despot"; }
  SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) override;
  void Reseed(std::uint64_t seed) override { seed_ = seed; }
  void set_seed(std::uint64_t seed) { seed_ = seed; }
  std::optional<SearchStatus> last_status() const override { return last_status_; }
  const SearchResult<SearchAction>& last_result() const { return last_; }
  const DespotOptions& options() const { return despot_.options(); }
  // The last search's root actions and their bounds (diagnostics, tests).
  std::vector<Despot<ObjectSearchModel>::RootAction> RootActions() const {
    return despot_.RootActions();
  }

 private:
  const ObjectSearchModel& model_;
  Despot<ObjectSearchModel> despot_;
  std::uint64_t seed_;
  SearchResult<SearchAction> last_;
  std::optional<SearchStatus> last_status_;
};

}  // namespace actsee::planner
