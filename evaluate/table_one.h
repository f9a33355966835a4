// The one harness behind the paper's Table I (section IV-B; docs/evaluate.md),
// for `actsee benchmark`, the pipeline and the evaluate stage alike:
// each scenario x planner (made by name, planner/registry.h) run for N
// seeded episodes of the one episode loop (planner/episode.h), observations
// sampled from the table or made by another ObservationSource (perception in
// the loop), reporting mean discounted reward (sample std), success rate and
// the clairvoyant bound. Run r of a cell uses exactly the seeds `actsee plan
// --seed S` gives its run r (planner::SeedsOfRun), so a cell equals `actsee
// plan` for the same seed; runs are spread over threads and the numbers
// depend on the seed only.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/rewards.h"
#include "core/scene.h"
#include "core/shard.h"
#include "core/shelf.h"
#include "evaluate/loop_table_check.h"
#include "evaluate/posterior_calibration.h"
#include "evaluate/report_directory.h"
#include "planner/episode.h"
#include "planner/episode_stats.h"
#include "planner/observation_source.h"
#include "planner/observation_table.h"
#include "planner/registry.h"

namespace actsee::evaluate {

struct TableOneScenario {
  std::string name;  // file stem: "case1"
  std::string path;
  core::Scene scene;
  // Overrides of TableOneOptions::seed and ::runs for this scenario.
  std::optional<std::uint64_t> seed;
  std::optional<int> runs;
  // Scenarios sharing a non-empty pool are also reported together as one
  // column (the random scenes), their runs pooled.
  std::string pool;
};

// The policy options of Table I: the registry's DESPOT defaults with a
// fixed budget of planner::kDefaultTableOneTrials trials a step.
planner::PolicyOptions TableOnePolicyDefaults();

struct TableOneOptions {
  std::vector<std::string> planners = planner::PlannerNames();
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  // DESPOT (K, depth, trials a step, node pools from the budget).
  planner::PolicyOptions policy = TableOnePolicyDefaults();
  int step_cap = 30;
  // The belief's prior P(target type) (planner::ObjectSearchOptions::
  // target_prior); absent: uniform over each shape class (ours: the paper
  // states no initial belief).
  std::optional<double> target_prior;
  // The problem's discount (planner::ObjectSearchOptions::discount: the
  // discounted reward, the bounds and DESPOT's search), in (0, 1).
  double discount = core::kDiscount;
  // The problem's rewards (planner::ObjectSearchOptions::rewards), the
  // paper's by default; recorded (table1.json, shards) only when changed.
  core::Rewards rewards;
  // "table" or "perception": what the observation source is, for the files.
  std::string mode = "table";
  // In perception mode: the table checked against the loop's first looks
  // (loop_table_check.csv; `actsee benchmark --loop-check-min-views`,
  // `--loop-check-far-threshold`).
  LoopTableCheckOptions loop_check;
  // Run only shard `index` of `count` (0-based, as datagen's) of the bounds and the
  // (planner, scenario, run) cells: evaluate/table_one_shards.h.
  Shard shard;
  // @returns false naming the field (unknown planner, runs < 1, ...).
  bool IsValid(std::string* why) const;
};

// Where a worker's observations come from. Null make_source: sampled from
// the table. Each worker thread calls it once per model it builds (models
// hold caches, so threads never share a source).
using SourceFactory =
    std::function<std::unique_ptr<planner::ObservationSource>(const planner::ObjectSearchModel&)>;

// Run 0 of every (scenario, planner) cell again with a trace, through a
// source of its own, for pictures (the Fig. 5 strips); optional.
struct TracedRuns {
  SourceFactory make_source;  // e.g. perception keeping its frames
  std::function<void(const std::string& scenario, const std::string& planner,
                     const planner::ObjectSearchModel& model,
                     const planner::ObservationSource& source,
                     const planner::EpisodeResult& episode)>
      on_episode;  // serialised by the harness
};

// One run: what the statistics see (planner/episode_stats.h), its run index
// and seed, and in perception mode its posterior records.
struct RunRecord : planner::EpisodeOutcome {
  int run = 0;
  std::uint64_t seed = 0;  // the episode's seed (planner::SeedsOfRun)
  // In perception mode: the posterior at each step and the declaration
  // (evaluate/posterior_calibration.h).
  PosteriorRecords posterior;
  // In perception mode: the first look at each view, for the table check in
  // the loop (evaluate/loop_table_check.h); empty for a source without a
  // classifier distribution.
  std::vector<LoopLook> loop_looks;
};

// A cell's statistics: the one aggregation of planner/episode_stats.h, the
// same numbers `actsee plan` prints for the same runs.
using CellStats = planner::EpisodeStats;

// The statistics of a cell's runs, in run order.
CellStats StatsOfRuns(const std::vector<RunRecord>& runs);

struct ScenarioResult {
  std::string name;
  double clairvoyant = 0.0;
  bool clairvoyant_exact = true;
  std::vector<CellStats> cells;              // one per options.planners, same order
  std::vector<std::vector<double>> rewards;  // [planner][run]
  std::vector<std::vector<RunRecord>> runs;  // [planner][run]
};

// What the harness (or a shard of it) ran for one scenario file or random
// scene: its bound and every run, [planner][run].
struct ScenarioRuns {
  std::string name;
  std::string pool;  // TableOneScenario::pool
  double clairvoyant = 0.0;
  bool clairvoyant_exact = true;
  std::vector<std::vector<RunRecord>> runs;
  // Of a shard: the runs [planner][run] and the bound it ran (all of them
  // without shards).
  std::vector<std::vector<char>> ran;
  bool has_bound = true;
};

// With options.shard.count > 1 only raw's runs marked `ran` hold results
// (write them with evaluate/table_one_shards.h); the cells are partial.
struct TableOneResult {
  TableOneOptions options;
  std::vector<ScenarioRuns> raw;          // every scenario, pooled or not, in the order given
  std::vector<ScenarioResult> scenarios;  // the scenarios with no pool
  // One per pool, named after it: every run of its scenarios, pooled
  // (clairvoyant = mean bound over its scenarios).
  std::vector<ScenarioResult> pools;
  // The table the runs used (RunTableOne; a perception merge reads it from
  // the shards): the loop table check's rows. Absent: no check.
  std::optional<planner::ObservationTable> table;
};

// The result of the runs `raw` (one run list per planner of `options`):
// cells, pools, as RunTableOne returns it (shards are merged through it).
TableOneResult AssembleTableOne(const TableOneOptions& options, std::vector<ScenarioRuns> raw);

// `count` random scenes (core/random_scene.h) as scenarios of the pool
// "random": scene i is RandomScene(seed, i), run once with its own seed.
std::vector<TableOneScenario> RandomScenarios(const core::Catalog& catalog,
                                              const core::Shelf& shelf, std::uint64_t seed,
                                              int count);

// The episode seed of run `run` of a cell (planner::SeedsOfRun).
std::uint64_t RunSeed(std::uint64_t seed, int run);

// Called after each finished episode with (done, total), from any thread
// (serialised by the harness).
using Progress = std::function<void(long long done, long long total)>;

// @throws InputError for an unknown planner name, invalid counts, or a
// scenario whose types are not in the table (naming the scenario file).
TableOneResult RunTableOne(const core::Catalog& catalog, const core::Shelf& shelf,
                           const planner::ObservationTable& table,
                           const std::vector<TableOneScenario>& scenarios,
                           const TableOneOptions& options, const Progress& progress = {},
                           const SourceFactory& make_source = {}, const TracedRuns& traced = {});

// The paper's Table I figures for case N (1..8) and a planner; empty for
// "-" (Greedy on cases 7 and 8, which loops).
struct PaperFigure {
  double mean_reward = 0.0;
  double std_reward = 0.0;
  double success_rate = 0.0;
};
std::optional<PaperFigure> PaperTableOne(int case_number, const std::string& planner);

// table1.md (laid out like the paper's Table I, the paper's figures beside
// ours), table1.json, table1.csv and table1.png (grouped bars with std).
std::vector<ReportFile> TableOneFiles(const TableOneResult& result, const std::string& table_path);

}  // namespace actsee::evaluate
