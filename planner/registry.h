// The planners by name: the one place a planner is made from its
// name, used by `actsee plan`, `actsee benchmark`, evaluate's Table I and
// the pipeline, so a new baseline added here is available everywhere; and
// the one documented source of the object-search DESPOT defaults.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/despot.h"
#include "planner/object_search.h"
#include "planner/policies.h"

namespace actsee::planner {

// DESPOT's defaults on the object-search model, everywhere (docs/planner.md,
// docs/evaluate.md): K = 100 scenarios, depth 20, default-policy rollouts of
// 3 steps, lambda 0.01, xi 0.95, 1 M particles, and a budget of 1000 ms a
// step on the steady clock, which depends on the machine (entry points that
// must be reproducible, Table I, set max_trials instead). The node pools are
// left to PolicyOptions::max_nodes.
DespotOptions DefaultDespotOptions();

// The trials per step Table I uses when none is given (reproducible).
inline constexpr int kDefaultTableOneTrials = 300;

struct PolicyOptions {
  DespotOptions despot = DefaultDespotOptions();
  // DESPOT's value- and action-node pools; 0: from the budget
  // (ObjectSearchNodePool), so that the budget written is the budget run.
  int max_nodes = 0;
  bool IsValid(std::string* why) const;
};

// The most nodes a pool may hold (~2.2 GB of nodes).
inline constexpr int kMaxNodePool = 20000000;

// The names MakePolicy accepts, in Table I's order: despot, greedy, out-only.
const std::vector<std::string>& PlannerNames();
bool IsPlannerName(const std::string& name);
// "despot, greedy, out-only", for messages and --help.
std::string PlannerNameList();

// The DESPOT options MakePolicy runs with: options.despot with its pools
// sized (max_nodes, or from the budget).
DespotOptions EffectiveDespotOptions(const PolicyOptions& options);

// @throws InputError for an unknown name or invalid options (naming the
// field).
std::unique_ptr<SearchPolicy> MakePolicy(const std::string& name, const ObjectSearchModel& model,
                                         const PolicyOptions& options);

// The seeds of run `run` of a cell with seed `seed`, the same in every entry
// point (common random numbers: run r has the same seeds for every planner):
// the episode's generator SplitMix64(seed * 1000003 + run) and the policy's
// SplitMix64 of that.
struct RunSeeds {
  std::uint64_t episode = 0;
  std::uint64_t policy = 0;
};
RunSeeds SeedsOfRun(std::uint64_t seed, int run);
// The seeds of the run whose episode seed is `episode` (a table1_runs.csv
// row's seed): {episode, SplitMix64(episode)}, which SeedsOfRun ends in.
RunSeeds SeedsOfEpisode(std::uint64_t episode);

}  // namespace actsee::planner
