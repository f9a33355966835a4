// The runs of `actsee plan` (and of actsee.plan in Python, which must give
// the same numbers): N seeded episodes of one planner on one scene, their
// summary, and the clairvoyant bounds beside it. One place, so that the
// command line and the bindings cannot drift apart.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/rewards.h"
#include "core/scene.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/episode_stats.h"
#include "planner/object_search.h"
#include "planner/observation_table.h"
#include "planner/robot_planner.h"

namespace actsee::planner {

// The table of a --table argument: "builtin:synthetic" builds
// synthetic_table.h's table for the catalog in memory; anything else is a
// path read by table_reader.h (whose messages name the file and the field).
ObservationTable LoadTableArgument(const std::string& argument, const core::Catalog& catalog,
                                   int theta_levels);

// @throws InputError "<scenario>: objects[2].type pink_blue is not in the
// table <table>" for the first object whose type the table lacks.
void CheckSceneFitsTable(const core::Scene& scene, const core::Catalog& catalog,
                         const ObservationTable& table, const std::string& scenario_name,
                         const std::string& table_name);

struct PlanRunsOptions {
  int runs = 100;
  std::uint64_t seed = 1;  // run r's seeds: SeedsOfRun(seed, r) (planner/registry.h)
  // When given, the one run (runs must be 1) has SeedsOfEpisode(*episode_seed)
  // instead: the run of a table1_runs.csv row, whose seed column this is.
  std::optional<std::uint64_t> episode_seed;
  int step_cap = 30;
  bool record_trace = false;
  bool IsValid(std::string* why) const;  // names the field
};

// The runs' statistics (episode_stats.h, the same as Table I's cells) and what
// `actsee plan` writes beside them.
struct PlanRunsSummary : EpisodeStats {
  bool is_despot = false;
  DespotOptions despot;                // what DESPOT searched with (pools sized), when is_despot
  std::optional<double> target_prior;  // the belief's prior (absent: uniform)
  double discount = core::kDiscount;   // the problem's (ObjectSearchOptions::discount)
  core::Rewards rewards;               // the problem's (ObjectSearchOptions::rewards)
  std::optional<std::uint64_t> episode_seed;  // PlanRunsOptions::episode_seed, when given
  ClairvoyantResult clairvoyant;              // filtered: the planners' own moves
  ClairvoyantResult clairvoyant_unfiltered;   // every move
  std::vector<EpisodeResult> episodes;        // per run, traces when record_trace
};

// Runs one episode with the policy: the table-sampled loop (RunEpisode) by
// default; the command line passes its perception-in-the-loop runner.
using EpisodeRunner = std::function<EpisodeResult(
    const ObjectSearchModel& model, const SearchState& truth, SearchPolicy& policy, int run,
    std::uint64_t seed, const EpisodeOptions& options)>;

// Makes the planner of `planner` on a model of the scene and runs it.
// `model_hook`, when given, sees the model before the runs (the command line
// builds its perception runner on it).
// @throws InputError for invalid options (naming the field) or a table that
// does not fit the scene (CheckSceneFitsTable, ObjectSearchModel).
PlanRunsSummary RunPlanRuns(const core::Catalog& catalog, const core::Shelf& shelf,
                            const core::Scene& scene, ObservationTable table,
                            const RobotPlannerOptions& planner, const PlanRunsOptions& options,
                            const std::string& scenario_name, const std::string& table_name,
                            const EpisodeRunner& runner = {},
                            const std::function<void(const ObjectSearchModel&)>& model_hook = {});

// "MOVE_INSIDE(1, 10, 5) DECLARE_FIND(0)"; a plan that moves forever ends
// with " (last two repeated forever)".
std::string PlanText(const ClairvoyantResult& result);

}  // namespace actsee::planner
