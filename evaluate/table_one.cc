// Table I: scenarios x planners x seeded runs, over a pool of threads, and
// their statistics (the files they become are table_one_files.cc).
#include "evaluate/table_one.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/parallel_for.h"
#include "core/random_scene.h"
#include "core/version.h"
#include "evaluate/plot.h"
#include "evaluate/report_files.h"
#include "evaluate/stats.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/object_search.h"
#include "planner/policies.h"

namespace actsee::evaluate {
namespace {

// What one worker thread owns: a model and an observation source per
// target type and a policy per (target type, planner), made on first use
// (models hold caches, so threads never share one; a scene's model depends
// on its target type only, so DESPOT's node pools are allocated once per
// worker, not once per scene).
struct Worker {
  struct PerTarget {
    int target_type = -1;
    std::unique_ptr<planner::ObjectSearchModel> model;
    std::unique_ptr<planner::ObservationSource> source, traced_source;
    std::vector<std::unique_ptr<planner::SearchPolicy>> policies;  // per planner
  };
  std::vector<PerTarget> targets;
};

RunRecord RecordOf(int run, std::uint64_t seed, const planner::EpisodeResult& e) {
  RunRecord r;
  static_cast<planner::EpisodeOutcome&>(r) = planner::OutcomeOf(e);
  r.run = run;
  r.seed = seed;
  return r;
}

// Perception mode's records of a run, from its trace: the posterior's
// (posterior_calibration.h) and the first looks (loop_table_check.h).
void AddTraceRecords(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                     const planner::EpisodeResult& e, RunRecord* record) {
  AddEpisode(model, e, &record->posterior);
  AddLoopLooks(model, truth, e, &record->loop_looks);
}

}  // namespace

std::vector<TableOneScenario> RandomScenarios(const core::Catalog& catalog,
                                              const core::Shelf& shelf, std::uint64_t seed,
                                              int count) {
  core::RandomSceneOptions options;
  options.target_type = core::DefaultTarget(catalog);
  std::vector<TableOneScenario> out;
  for (int i = 0; i < count; ++i) {
    TableOneScenario s;
    s.name = "random" + std::to_string(i);
    s.path = "random scene " + std::to_string(i) + " (seed " + std::to_string(seed) + ")";
    s.scene = core::RandomScene(catalog, shelf, seed, i, options);
    s.seed = RunSeed(seed, 1000000 + i);
    s.runs = 1;
    s.pool = "random";
    out.push_back(std::move(s));
  }
  return out;
}

std::uint64_t RunSeed(std::uint64_t seed, int run) {
  return planner::SeedsOfRun(seed, run).episode;
}

planner::PolicyOptions TableOnePolicyDefaults() {
  planner::PolicyOptions o;
  o.despot.max_trials = planner::kDefaultTableOneTrials;
  return o;
}

bool TableOneOptions::IsValid(std::string* why) const {
  if (planners.empty()) {
    *why = "--planners: no planners";
    return false;
  }
  for (const std::string& p : planners) {
    if (!planner::IsPlannerName(p)) {
      *why =
          "--planners: unknown planner '" + p + "' (expected " + planner::PlannerNameList() + ")";
      return false;
    }
  }
  if (runs < 1) {
    *why = "--runs: must be >= 1, got " + std::to_string(runs);
    return false;
  }
  if (step_cap < 1) {
    *why = "--step-cap: must be >= 1, got " + std::to_string(step_cap);
    return false;
  }
  if (!planner::IsValidTargetPrior(target_prior)) {
    *why = "--target-prior: must be in (0, 1), got " + std::to_string(*target_prior);
    return false;
  }
  if (!planner::IsValidDiscount(discount)) {
    *why = "--discount: must be in (0, 1), got " + std::to_string(discount);
    return false;
  }
  std::string rewards_why;
  if (!rewards.IsValid(&rewards_why)) {
    *why = "--rewards: " + rewards_why;
    return false;
  }
  std::string loop_why;  // "min_views: ...": the flag is --loop-check-min-views
  if (!loop_check.IsValid(&loop_why)) {
    std::string field = loop_why.substr(0, loop_why.find(':'));
    std::replace(field.begin(), field.end(), '_', '-');
    *why = "--loop-check-" + field + loop_why.substr(field.size());
    return false;
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    *why = "--shard: expected I/N with 0 <= I < N (0-based), got " + std::to_string(shard.index) +
           "/" + std::to_string(shard.count);
    return false;
  }
  std::string despot_why;
  if (!policy.IsValid(&despot_why)) {
    *why = "despot options: " + despot_why;
    return false;
  }
  return true;
}

CellStats StatsOfRuns(const std::vector<RunRecord>& runs) {
  planner::EpisodeStatsBuilder stats;
  for (const RunRecord& r : runs) stats.Add(r);
  return stats.Finish();
}

namespace {

std::size_t RunsOf(const TableOneScenario& sc, const TableOneOptions& options) {
  return static_cast<std::size_t>(sc.runs.value_or(options.runs));
}

std::unique_ptr<planner::ObjectSearchModel> ModelOf(const core::Catalog& catalog,
                                                    const core::Shelf& shelf,
                                                    const planner::ObservationTable& table,
                                                    const TableOneScenario& sc,
                                                    const TableOneOptions& options) {
  planner::ObjectSearchOptions model_options;
  model_options.target_prior = options.target_prior;
  model_options.discount = options.discount;
  model_options.rewards = options.rewards;
  try {
    return std::make_unique<planner::ObjectSearchModel>(catalog, shelf, table, sc.scene.target_type,
                                                        model_options);
  } catch (const InputError& e) {
    throw InputError(sc.path + ": " + e.what());
  }
}

// Every scenario against the table and its run count, before any thread starts.
void CheckScenarios(const core::Catalog& catalog, const core::Shelf& shelf,
                    const planner::ObservationTable& table,
                    const std::vector<TableOneScenario>& scenarios,
                    const TableOneOptions& options) {
  for (const TableOneScenario& sc : scenarios) {
    for (std::size_t o = 0; o < sc.scene.objects.size(); ++o) {
      const std::string& name = catalog.type(sc.scene.objects[o].type).name;
      const auto& names = table.type_names();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw InputError(sc.path + ": objects[" + std::to_string(o) + "].type " + name +
                         " is not in the table");
      }
    }
    const auto model = ModelOf(catalog, shelf, table, sc, options);
    try {
      (void)model->FromScene(sc.scene);
    } catch (const InputError& e) {
      throw InputError(sc.path + ": " + e.what());
    }
  }
  for (const TableOneScenario& sc : scenarios) {
    if (sc.runs.value_or(options.runs) < 1) throw InputError(sc.path + ": runs must be >= 1");
  }
}

struct Job {
  std::size_t s, p;
  int run;  // -1: the clairvoyant bound
  bool traced;
};

// What this shard runs: one clairvoyant bound per scenario, then every
// episode, then (with traced runs) run 0 of each unpooled cell again; which
// of them ran ([s][p][run], per s), and the records they fill, [s][p][run].
// A shard I of N (0-based) runs bound s when s % N == I and the k-th cell
// (planner, scenario, run, in this order) when k % N == I.
struct JobPlan {
  std::vector<Job> jobs;
  std::vector<std::vector<std::vector<char>>> ran;
  std::vector<char> bound_ran;
  std::vector<std::vector<std::vector<RunRecord>>> records;
};

JobPlan PlanJobs(const std::vector<TableOneScenario>& scenarios, const TableOneOptions& options,
                 bool traced) {
  const std::size_t num_s = scenarios.size(), num_p = options.planners.size();
  const int shard = options.shard.index, shards = options.shard.count;
  JobPlan plan;
  plan.records.resize(num_s);
  plan.ran.resize(num_s);
  plan.bound_ran.assign(num_s, 0);
  for (std::size_t s = 0; s < num_s; ++s) {
    if (static_cast<int>(s % shards) == shard) {
      plan.jobs.push_back({s, num_p, -1, false});
      plan.bound_ran[s] = 1;
    }
  }
  long long cell = 0;
  for (std::size_t p = 0; p < num_p; ++p) {
    for (std::size_t s = 0; s < num_s; ++s) {
      const std::size_t runs = RunsOf(scenarios[s], options);
      plan.records[s].resize(num_p);
      plan.records[s][p].resize(runs);
      plan.ran[s].resize(num_p);
      plan.ran[s][p].assign(runs, 0);
      for (std::size_t r = 0; r < runs; ++r, ++cell) {
        if (static_cast<int>(cell % shards) != shard) continue;
        plan.jobs.push_back({s, p, static_cast<int>(r), false});
        plan.ran[s][p][r] = 1;
      }
    }
  }
  if (traced) {
    for (std::size_t p = 0; p < num_p; ++p) {
      for (std::size_t s = 0; s < num_s; ++s) {
        if (scenarios[s].pool.empty() && plan.ran[s][p][0]) plan.jobs.push_back({s, p, 0, true});
      }
    }
  }
  return plan;
}

}  // namespace

TableOneResult RunTableOne(const core::Catalog& catalog, const core::Shelf& shelf,
                           const planner::ObservationTable& table,
                           const std::vector<TableOneScenario>& scenarios,
                           const TableOneOptions& options, const Progress& progress,
                           const SourceFactory& make_source, const TracedRuns& traced) {
  if (scenarios.empty()) throw InputError("benchmark: no scenarios");
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  planner::EpisodeOptions episode;
  episode.step_cap = options.step_cap;
  // Perception mode reports the posterior's calibration, from the traces.
  const bool calibration = options.mode == "perception";
  episode.record_trace = calibration;
  CheckScenarios(catalog, shelf, table, scenarios, options);
  const auto make_model = [&](const TableOneScenario& sc) {
    return ModelOf(catalog, shelf, table, sc, options);
  };

  const std::size_t num_s = scenarios.size(), num_p = options.planners.size();
  JobPlan plan = PlanJobs(scenarios, options, static_cast<bool>(traced.on_episode));
  const std::vector<Job>& jobs = plan.jobs;
  auto& records = plan.records;
  std::vector<double> clairvoyant(num_s, 0.0);
  std::vector<char> clairvoyant_exact(num_s, 1);
  const long long total = static_cast<long long>(jobs.size());
  std::mutex mutex;  // traced.on_episode
  std::vector<Worker> workers(static_cast<std::size_t>(core::WorkerCount(total, options.threads)));
  const auto work = [&](int worker, std::int64_t index) {
    Worker& w = workers[static_cast<std::size_t>(worker)];
    const auto target_of = [&](std::size_t s) -> Worker::PerTarget& {
      const int target = scenarios[s].scene.target_type;
      for (Worker::PerTarget& t : w.targets) {
        if (t.target_type == target) return t;
      }
      Worker::PerTarget t;
      t.target_type = target;
      t.model = make_model(scenarios[s]);
      t.source =
          make_source ? make_source(*t.model) : std::make_unique<planner::TableObservationSource>();
      t.policies.resize(num_p);
      w.targets.push_back(std::move(t));
      return w.targets.back();
    };
    const Job& job = jobs[static_cast<std::size_t>(index)];
    const std::size_t s = job.s, p = job.p;
    Worker::PerTarget& t = target_of(s);
    const planner::ObjectSearchModel& model = *t.model;
    const planner::SearchState truth = model.FromScene(scenarios[s].scene);
    if (job.run < 0) {
      const planner::ClairvoyantResult c = planner::ClairvoyantValue(model, truth);
      clairvoyant[s] = c.value;
      clairvoyant_exact[s] = c.exact ? 1 : 0;
    } else {
      std::unique_ptr<planner::SearchPolicy>& policy = t.policies[p];
      if (!policy) policy = planner::MakePolicy(options.planners[p], model, options.policy);
      const planner::RunSeeds seeds =
          planner::SeedsOfRun(scenarios[s].seed.value_or(options.seed), job.run);
      policy->Reseed(seeds.policy);
      if (job.traced) {
        if (!t.traced_source) {
          t.traced_source = traced.make_source
                                ? traced.make_source(model)
                                : std::make_unique<planner::TableObservationSource>();
        }
        planner::EpisodeOptions with_trace = episode;
        with_trace.record_trace = true;
        const planner::EpisodeResult e =
            planner::RunEpisode(model, truth, *policy, *t.traced_source, seeds.episode, with_trace);
        std::lock_guard<std::mutex> lock(mutex);
        traced.on_episode(scenarios[s].name, options.planners[p], model, *t.traced_source, e);
      } else {
        const planner::EpisodeResult e =
            planner::RunEpisode(model, truth, *policy, *t.source, seeds.episode, episode);
        RunRecord& record = records[s][p][static_cast<std::size_t>(job.run)];
        record = RecordOf(job.run, seeds.episode, e);
        if (calibration) AddTraceRecords(model, truth, e, &record);
      }
    }
  };
  core::ParallelFor(total, options.threads, work, [&progress](std::int64_t done, std::int64_t all) {
    if (progress) progress(done, all);
  });
  workers.clear();  // the planners' node pools go before the tables are assembled

  std::vector<ScenarioRuns> raw(num_s);
  for (std::size_t s = 0; s < num_s; ++s) {
    raw[s].name = scenarios[s].name;
    raw[s].pool = scenarios[s].pool;
    raw[s].clairvoyant = clairvoyant[s];
    raw[s].clairvoyant_exact = clairvoyant_exact[s] != 0;
    raw[s].runs = std::move(records[s]);
    raw[s].ran = std::move(plan.ran[s]);
    raw[s].has_bound = plan.bound_ran[s] != 0;
  }
  TableOneResult result = AssembleTableOne(options, std::move(raw));
  result.table = table;
  return result;
}

TableOneResult AssembleTableOne(const TableOneOptions& options, std::vector<ScenarioRuns> raw) {
  TableOneResult result;
  result.options = options;
  const std::size_t num_p = options.planners.size();
  std::vector<std::string> pool_names;
  std::vector<std::vector<std::size_t>> pool_members;
  const auto add_cell = [&](ScenarioResult* r, std::vector<RunRecord> runs) {
    r->cells.push_back(StatsOfRuns(runs));
    r->rewards.emplace_back();
    for (const RunRecord& e : runs) r->rewards.back().push_back(e.reward);
    r->runs.push_back(std::move(runs));
  };
  for (std::size_t s = 0; s < raw.size(); ++s) {
    ACTSEE_DEMAND(raw[s].runs.size() == num_p, "AssembleTableOne: one run list per planner");
    const std::string& pool_name = raw[s].pool;
    if (!pool_name.empty()) {
      const auto it = std::find(pool_names.begin(), pool_names.end(), pool_name);
      if (it == pool_names.end()) {
        pool_names.push_back(pool_name);
        pool_members.push_back({s});
      } else {
        pool_members[static_cast<std::size_t>(it - pool_names.begin())].push_back(s);
      }
      continue;
    }
    ScenarioResult r;
    r.name = raw[s].name;
    r.clairvoyant = raw[s].clairvoyant;
    r.clairvoyant_exact = raw[s].clairvoyant_exact;
    for (std::size_t p = 0; p < num_p; ++p) add_cell(&r, raw[s].runs[p]);
    result.scenarios.push_back(std::move(r));
  }
  for (std::size_t k = 0; k < pool_names.size(); ++k) {
    ScenarioResult r;
    r.name = pool_names[k] + " (" + std::to_string(pool_members[k].size()) + " scenes)";
    double bound = 0.0;
    for (std::size_t s : pool_members[k]) {
      bound += raw[s].clairvoyant;
      r.clairvoyant_exact = r.clairvoyant_exact && raw[s].clairvoyant_exact;
    }
    r.clairvoyant = bound / static_cast<double>(pool_members[k].size());
    for (std::size_t p = 0; p < num_p; ++p) {
      std::vector<RunRecord> pooled;
      for (std::size_t s : pool_members[k])
        pooled.insert(pooled.end(), raw[s].runs[p].begin(), raw[s].runs[p].end());
      add_cell(&r, std::move(pooled));
    }
    result.pools.push_back(std::move(r));
  }
  result.raw = std::move(raw);
  return result;
}

}  // namespace actsee::evaluate
