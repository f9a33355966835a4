// Table I: scenarios x planners x seeded runs, over a pool of threads.
#include "evaluate/table_one.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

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

std::string DisplayName(const std::string& planner) {
  if (planner == "despot") return "DESPOT";
  if (planner == "greedy") return "Greedy";
  if (planner == "out-only") return "\"Out-only\"";
  return planner;
}

// "case3" -> 3; 0 when the name is not caseN with N in 1..8.
int CaseNumber(const std::string& name) {
  if (name.size() == 5 && name.compare(0, 4, "case") == 0 && name[4] >= '1' && name[4] <= '8') {
    return name[4] - '0';
  }
  return 0;
}

std::string Column(const std::string& name) {
  const int n = CaseNumber(name);
  return n > 0 ? "(" + std::to_string(n) + ")" : name;
}

std::string Fixed(double v, int decimals = 2) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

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
  r.run = run;
  r.seed = seed;
  r.reward = e.discounted_reward;
  r.success = e.success;
  r.steps = e.steps;
  r.step_cap_hit = e.step_cap_hit;
  r.memory_full_steps = e.memory_full_steps;
  r.planning_ms = e.planning_ms;
  r.search_status_steps = e.search_status_steps;
  r.source_counts = e.source_counts;
  if (e.ended_by_source) r.source_counts.emplace_back("ended_by_source", 1);
  return r;
}

long long CountOf(const RunRecord& r, const std::string& name) {
  long long total = 0;
  for (const auto& [n, v] : r.source_counts) total += n == name ? v : 0;
  return total;
}

// DESPOT's settings as the files write them (the budget, and whether it
// depends on the machine, included).
nlohmann::json DespotJson(const planner::DespotOptions& d) {
  nlohmann::json j = {{"scenarios_k", d.num_scenarios},
                      {"depth", d.max_depth},
                      {"rollout_steps", d.max_rollout_steps},
                      {"lambda", d.lambda},
                      {"xi", d.xi},
                      {"max_value_nodes", d.max_value_nodes},
                      {"max_action_nodes", d.max_action_nodes},
                      {"max_particles", d.max_particles}};
  if (d.max_trials) {
    j["trials_per_step"] = *d.max_trials;
  } else {
    j["ms_per_step"] = std::chrono::duration<double, std::milli>(d.time_per_step).count();
    j["budget_depends_on_the_machine"] = true;
  }
  return j;
}

nlohmann::json StatusJson(const planner::SearchStatusCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < planner::kSearchStatusCount; ++k) {
    j[planner::SearchStatusName(static_cast<planner::SearchStatus>(k))] = counts[k];
  }
  return j;
}

std::string BudgetText(const planner::DespotOptions& d) {
  if (d.max_trials) return std::to_string(*d.max_trials) + " trials per step";
  return Fixed(std::chrono::duration<double, std::milli>(d.time_per_step).count(), 0) +
         " ms per step (depends on the machine)";
}

}  // namespace

std::vector<TableOneScenario> RandomScenarios(const core::Catalog& catalog,
                                              const core::Shelf& shelf, std::uint64_t seed,
                                              int count) {
  core::RandomSceneOptions options;
  if (const auto target = catalog.Find("pink_blue")) options.target_type = *target;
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
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    *why = "--shard: expected I/N with 1 <= I <= N, got " + std::to_string(shard.index) + "/" +
           std::to_string(shard.count);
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
  CellStats c;
  c.runs = static_cast<int>(runs.size());
  if (runs.empty()) return c;
  double sum = 0.0, steps = 0.0, ms = 0.0;
  int successes = 0;
  for (const RunRecord& e : runs) {
    sum += e.reward;
    steps += e.steps;
    ms += e.planning_ms;
    successes += e.success ? 1 : 0;
    c.step_cap_hits += e.step_cap_hit ? 1 : 0;
    c.memory_full_steps += e.memory_full_steps;
    for (int k = 0; k < planner::kSearchStatusCount; ++k)
      c.search_status_steps[k] += e.search_status_steps[k];
    for (const auto& [name, value] : e.source_counts) {
      auto it = std::find_if(c.source_counts.begin(), c.source_counts.end(),
                             [&name](const auto& entry) { return entry.first == name; });
      if (it == c.source_counts.end()) {
        c.source_counts.emplace_back(name, value);
      } else {
        it->second += value;
      }
    }
    const bool had_failure = CountOf(e, "segmentation_failure_steps") > 0;
    c.runs_with_failure += had_failure ? 1 : 0;
    c.failed_runs_with_failure += had_failure && !e.success ? 1 : 0;
    c.runs_ended_by_source += CountOf(e, "ended_by_source") > 0 ? 1 : 0;
  }
  // The same arithmetic, in the same order, as `actsee plan`.
  const double n = static_cast<double>(runs.size());
  c.mean_reward = sum / n;
  double var = 0.0;
  for (const RunRecord& e : runs) var += (e.reward - c.mean_reward) * (e.reward - c.mean_reward);
  c.std_reward = runs.size() > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;
  c.success_rate = static_cast<double>(successes) / n;
  c.mean_steps = steps / n;
  c.ms_per_step = steps > 0 ? ms / steps : 0.0;
  return c;
}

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

  const auto make_model = [&](const TableOneScenario& sc) {
    try {
      return std::make_unique<planner::ObjectSearchModel>(catalog, shelf, table,
                                                          sc.scene.target_type);
    } catch (const InputError& e) {
      throw InputError(sc.path + ": " + e.what());
    }
  };
  // Check every scenario against the table before any thread starts.
  for (const TableOneScenario& sc : scenarios) {
    for (std::size_t o = 0; o < sc.scene.objects.size(); ++o) {
      const std::string& name = catalog.type(sc.scene.objects[o].type).name;
      const auto& names = table.type_names();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw InputError(sc.path + ": objects[" + std::to_string(o) + "].type " + name +
                         " is not in the table");
      }
    }
    const auto model = make_model(sc);
    try {
      (void)model->FromScene(sc.scene);
    } catch (const InputError& e) {
      throw InputError(sc.path + ": " + e.what());
    }
  }

  const std::size_t num_s = scenarios.size(), num_p = options.planners.size();
  const auto runs_of = [&](std::size_t s) {
    return static_cast<std::size_t>(scenarios[s].runs.value_or(options.runs));
  };
  for (std::size_t s = 0; s < num_s; ++s) {
    if (runs_of(s) < 1) throw InputError(scenarios[s].path + ": runs must be >= 1");
  }
  // records[s][p][run]; jobs: one clairvoyant bound per scenario, then
  // every episode, then (with traced runs) run 0 of each unpooled cell again.
  std::vector<std::vector<std::vector<RunRecord>>> records(num_s);
  std::vector<double> clairvoyant(num_s, 0.0);
  std::vector<char> clairvoyant_exact(num_s, 1);
  struct Job {
    std::size_t s, p;
    int run;  // -1: the clairvoyant bound
    bool traced;
  };
  // A shard I of N runs bound s when s % N == I - 1 and the k-th cell
  // (planner, scenario, run, in this order) when k % N == I - 1.
  const int shard = options.shard.index - 1, shards = options.shard.count;
  std::vector<Job> jobs;
  std::vector<std::vector<std::vector<char>>> ran(num_s);
  std::vector<char> bound_ran(num_s, 0);
  for (std::size_t s = 0; s < num_s; ++s) {
    if (static_cast<int>(s % shards) == shard) {
      jobs.push_back({s, num_p, -1, false});
      bound_ran[s] = 1;
    }
  }
  long long cell = 0;
  for (std::size_t p = 0; p < num_p; ++p) {
    for (std::size_t s = 0; s < num_s; ++s) {
      records[s].resize(num_p);
      records[s][p].resize(runs_of(s));
      ran[s].resize(num_p);
      ran[s][p].assign(runs_of(s), 0);
      for (std::size_t r = 0; r < runs_of(s); ++r, ++cell) {
        if (static_cast<int>(cell % shards) != shard) continue;
        jobs.push_back({s, p, static_cast<int>(r), false});
        ran[s][p][r] = 1;
      }
    }
  }
  if (traced.on_episode) {
    for (std::size_t p = 0; p < num_p; ++p) {
      for (std::size_t s = 0; s < num_s; ++s) {
        if (scenarios[s].pool.empty() && ran[s][p][0]) jobs.push_back({s, p, 0, true});
      }
    }
  }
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
        if (calibration) AddEpisode(model, e, &record.posterior);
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
    raw[s].ran = std::move(ran[s]);
    raw[s].has_bound = bound_ran[s] != 0;
  }
  return AssembleTableOne(options, std::move(raw));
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

std::optional<PaperFigure> PaperTableOne(int case_number, const std::string& planner) {
  // Table I of the paper, columns (1)..(8); NaN marks the paper's "-".
  static const double kMean[3][8] = {
      {-11.87, 0.50, -4.50, -16.25, -5.52, -190.50, -190.50, -10.50},
      {-12.43, 0.50, -8.58, -19.66, -5.52, -190.50, NAN, NAN},
      {-354.31, -190.50, -190.50, -380.98, -190.50, -190.50, -190.50, -190.50}};
  static const double kStd[3][8] = {{4.41, 0.00, 0.00, 0.56, 0.00, 0.00, 0.00, 0.15},
                                    {0.00, 0.00, 0.00, 0.0, 0.00, 0.00, NAN, NAN},
                                    {66.09, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00}};
  static const double kSuccess[3][8] = {{0.92, 0.97, 0.98, 0.84, 1.00, 1.00, 1.00, 0.83},
                                        {1.00, 1.00, 1.00, 1.00, 1.00, 1.00, NAN, NAN},
                                        {1.00, 1.00, 1.00, 1.00, 1.00, 1.00, 1.00, 1.00}};
  if (case_number < 1 || case_number > 8) return std::nullopt;
  int row = -1;
  if (planner == "despot") row = 0;
  if (planner == "greedy") row = 1;
  if (planner == "out-only") row = 2;
  if (row < 0 || std::isnan(kMean[row][case_number - 1])) return std::nullopt;
  return PaperFigure{kMean[row][case_number - 1], kStd[row][case_number - 1],
                     kSuccess[row][case_number - 1]};
}

namespace {

// table1.png: grouped bars with 95% intervals of the mean, the clairvoyant
// bound beside, on a symmetric-log axis so that a -10000 run does not
// flatten the others.
std::vector<unsigned char> TableOneChart(const TableOneOptions& o,
                                         const std::vector<ScenarioResult>& all,
                                         const std::string& table_path) {
  BarChartSpec bars;
  bars.title =
      "Table I: mean discounted reward per scenario (error bars: 95% interval of the mean)";
  bars.y_label = "mean discounted reward";
  for (const ScenarioResult& s : all) bars.categories.push_back(Column(s.name));
  for (std::size_t p = 0; p < o.planners.size(); ++p) {
    bars.series.push_back(o.planners[p]);
    bars.values.emplace_back();
    bars.errors.emplace_back();
    for (const ScenarioResult& s : all) {
      bars.values.back().push_back(s.cells[p].mean_reward);
      const Interval ci = MeanWithInterval(s.rewards[p]).ci95;
      bars.errors.back().push_back(0.5 * (ci.upper - ci.lower));
    }
  }
  bars.series.push_back("clairvoyant bound");
  bars.values.emplace_back();
  bars.errors.emplace_back();
  for (const ScenarioResult& s : all) {
    bars.values.back().push_back(s.clairvoyant);
    bars.errors.back().push_back(0.0);
  }
  bars.symlog = true;
  bars.note = std::to_string(o.runs) + " runs per bar, seed " + std::to_string(o.seed) +
              ", table " + table_path;
  return DrawBarChart(bars);
}

}  // namespace

namespace {

// The paired difference DESPOT - Greedy of a scenario (same seeds), when
// both ran.
std::optional<PairedDifference> DespotMinusGreedy(const TableOneOptions& o,
                                                  const ScenarioResult& s) {
  const auto find = [&](const std::string& name) -> int {
    for (std::size_t p = 0; p < o.planners.size(); ++p) {
      if (o.planners[p] == name) return static_cast<int>(p);
    }
    return -1;
  };
  const int d = find("despot"), g = find("greedy");
  if (d < 0 || g < 0 || s.rewards.size() != o.planners.size()) return std::nullopt;
  return PairedDifferenceOf(s.rewards[d], s.rewards[g]);
}

std::string IntervalText(const Interval& i) {
  return "[" + Fixed(i.lower) + ", " + Fixed(i.upper) + "]";
}

nlohmann::json CellJson(const TableOneOptions& o, const ScenarioResult& s, std::size_t p) {
  const CellStats& c = s.cells[p];
  const MeanInterval m = MeanWithInterval(s.rewards[p]);
  const Interval wilson = WilsonInterval(std::llround(c.success_rate * c.runs), c.runs);
  nlohmann::json cell = {{"planner", o.planners[p]},
                         {"runs", c.runs},
                         {"mean_discounted_reward", c.mean_reward},
                         {"std_discounted_reward", c.std_reward},
                         {"mean_ci95", {m.ci95.lower, m.ci95.upper}},
                         {"success_rate", c.success_rate},
                         {"success_rate_wilson95", {wilson.lower, wilson.upper}},
                         {"mean_steps", c.mean_steps},
                         {"step_cap_hits", c.step_cap_hits},
                         {"memory_full_steps", c.memory_full_steps},
                         {"search_status_steps", StatusJson(c.search_status_steps)}};
  if (o.mode == "perception") {
    nlohmann::json counts = nlohmann::json::object();
    for (const auto& [name, value] : c.source_counts) counts[name] = value;
    cell["source_counts"] = counts;
    cell["runs_with_segmentation_failure"] = c.runs_with_failure;
    cell["failed_runs_with_segmentation_failure"] = c.failed_runs_with_failure;
    cell["runs_ended_by_segmentation_failure"] = c.runs_ended_by_source;
  }
  if (const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p])) {
    cell["paper"] = {{"mean_discounted_reward", paper->mean_reward},
                     {"std_discounted_reward", paper->std_reward},
                     {"success_rate", paper->success_rate}};
  }
  return cell;
}

nlohmann::json PairedJson(const PairedDifference& d) {
  return {{"a", "despot"},
          {"b", "greedy"},
          {"runs", d.difference.n},
          {"mean_difference", d.difference.mean},
          {"std_difference", d.difference.sd},
          {"ci95", {d.difference.ci95.lower, d.difference.ci95.upper}},
          {"verdict", d.verdict}};
}

std::string TableOneJson(const TableOneResult& result, const std::vector<ScenarioResult>& all,
                         const std::string& table_path) {
  const TableOneOptions& o = result.options;
  nlohmann::json j;
  j["report"] = "table1";
  j["schema_version"] = 2;
  j["mode"] = o.mode;
  j["table"] = table_path;
  j["tool_version"] = kVersion;
  j["settings"] = {
      {"runs", o.runs},
      {"seed", o.seed},
      {"despot", DespotJson(planner::EffectiveDespotOptions(o.policy))},
      {"step_cap", o.step_cap},
      {"planners", o.planners},
      {"seeds",
       "run r: SplitMix64(seed * 1000003 + r), as actsee plan, the same for every planner"}};
  j["scenarios"] = nlohmann::json::array();
  for (std::size_t index = 0; index < all.size(); ++index) {
    const ScenarioResult& s = all[index];
    nlohmann::json js = {{"scenario", s.name},
                         {"pooled", index >= result.scenarios.size()},
                         {"clairvoyant", s.clairvoyant},
                         {"clairvoyant_exact", s.clairvoyant_exact}};
    js["planners"] = nlohmann::json::array();
    for (std::size_t p = 0; p < o.planners.size(); ++p) js["planners"].push_back(CellJson(o, s, p));
    if (const auto d = DespotMinusGreedy(o, s)) js["paired_difference"] = PairedJson(*d);
    j["scenarios"].push_back(js);
  }
  return j.dump(2) + "\n";
}

std::string TableOneCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "scenario,planner,runs,mean_discounted_reward,std_discounted_reward,ci95_lower,ci95_upper,"
         "success_rate,"
         "success_wilson95_lower,success_wilson95_upper,mean_steps,step_cap_hits,memory_full_steps,"
         "clairvoyant,"
         "paper_mean,paper_std,paper_success_rate\n";
  for (const ScenarioResult& s : all) {
    for (std::size_t p = 0; p < o.planners.size(); ++p) {
      const CellStats& c = s.cells[p];
      const MeanInterval m = MeanWithInterval(s.rewards[p]);
      const Interval wilson = WilsonInterval(std::llround(c.success_rate * c.runs), c.runs);
      const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p]);
      csv << CsvField(s.name) << ',' << o.planners[p] << ',' << c.runs << ','
          << CsvNumber(c.mean_reward) << ',' << CsvNumber(c.std_reward) << ','
          << CsvNumber(m.ci95.lower) << ',' << CsvNumber(m.ci95.upper) << ','
          << CsvNumber(c.success_rate) << ',' << CsvNumber(wilson.lower) << ','
          << CsvNumber(wilson.upper) << ',' << CsvNumber(c.mean_steps) << ',' << c.step_cap_hits
          << ',' << c.memory_full_steps << ',' << CsvNumber(s.clairvoyant) << ','
          << (paper ? CsvNumber(paper->mean_reward) : "") << ','
          << (paper ? CsvNumber(paper->std_reward) : "") << ','
          << (paper ? CsvNumber(paper->success_rate) : "") << '\n';
    }
  }
  return csv.str();
}

std::string RunsCsv(const TableOneOptions& o, const std::vector<ScenarioRuns>& scenarios) {
  std::ostringstream csv;
  csv << "scenario,planner,run,seed,reward,success,steps,step_cap_hit,memory_full_steps\n";
  for (const ScenarioRuns& s : scenarios) {
    for (std::size_t p = 0; p < o.planners.size() && p < s.runs.size(); ++p) {
      for (const RunRecord& r : s.runs[p]) {
        csv << CsvField(s.name) << ',' << o.planners[p] << ',' << r.run << ',' << r.seed << ','
            << CsvNumber(r.reward) << ',' << (r.success ? 1 : 0) << ',' << r.steps << ','
            << (r.step_cap_hit ? 1 : 0) << ',' << r.memory_full_steps << '\n';
      }
    }
  }
  return csv.str();
}

std::string PairedCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "scenario,a,b,runs,mean_difference,std_difference,ci95_lower,ci95_upper,verdict\n";
  for (const ScenarioResult& s : all) {
    if (const auto d = DespotMinusGreedy(o, s)) {
      csv << CsvField(s.name) << ",despot,greedy," << d->difference.n << ','
          << CsvNumber(d->difference.mean) << ',' << CsvNumber(d->difference.sd) << ','
          << CsvNumber(d->difference.ci95.lower) << ',' << CsvNumber(d->difference.ci95.upper)
          << ',' << d->verdict << '\n';
    }
  }
  return csv.str();
}

// Planning time: wall clock, so it depends on the machine and its load
// (the one file whose bytes differ between runs).
std::string TimingCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "# planning time on the steady clock: depends on the machine and its load\n";
  csv << "scenario,planner,steps,planning_ms,mean_planning_ms_per_step\n";
  for (const ScenarioResult& s : all) {
    for (std::size_t p = 0; p < o.planners.size() && p < s.runs.size(); ++p) {
      long long steps = 0;
      double ms = 0.0;
      for (const RunRecord& r : s.runs[p]) {
        steps += r.steps;
        ms += r.planning_ms;
      }
      csv << CsvField(s.name) << ',' << o.planners[p] << ',' << steps << ',' << CsvNumber(ms) << ','
          << CsvNumber(steps > 0 ? ms / static_cast<double>(steps) : 0.0) << '\n';
    }
  }
  return csv.str();
}

std::string TableOneMarkdown(const TableOneOptions& o, const std::vector<ScenarioResult>& all,
                             bool any_pool, const std::string& table_path) {
  const planner::DespotOptions despot = planner::EffectiveDespotOptions(o.policy);
  std::ostringstream md;
  md << "# Table I: comparison of POMDP planning and baseline algorithms\n\n";
  md << "Observations "
     << (o.mode == "perception" ? "made by perception in the loop" : "sampled from the table")
     << "; table `" << table_path << "`; " << o.runs << " runs per cell, seed " << o.seed
     << " (run r has the same seeds for every planner); DESPOT K = " << despot.num_scenarios
     << ", depth " << despot.max_depth << ", " << BudgetText(despot) << ", node pools "
     << despot.max_value_nodes << "; step cap " << o.step_cap
     << ". Rows marked *paper* are the figures of the paper's Table I (\"-\": the paper's greedy "
        "loops).\n\n";
  std::string header = "| |", rule = "|---|";
  for (const ScenarioResult& s : all) {
    header += " " + Column(s.name) + " |";
    rule += "---|";
  }
  const std::string top = header + "\n" + rule + "\n";
  // One row per planner from `text`, the paper's row below when `paper` gives one.
  const auto rows = [&](const std::function<std::string(const ScenarioResult&, std::size_t)>& text,
                        const std::function<std::string(const PaperFigure&)>& paper_text) {
    std::string out;
    for (std::size_t p = 0; p < o.planners.size(); ++p) {
      std::string ours = "| " + DisplayName(o.planners[p]) + " |", paper_row = "| *paper* |";
      bool any_paper = false;
      for (const ScenarioResult& s : all) {
        ours += " " + text(s, p) + " |";
        const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p]);
        const bool known_case = CaseNumber(s.name) > 0;
        any_paper = any_paper || known_case;
        if (paper_text)
          paper_row +=
              " " + (paper ? paper_text(*paper) : std::string(known_case ? "-" : "")) + " |";
      }
      out += ours + "\n";
      if (any_paper && paper_text) out += paper_row + "\n";
    }
    return out;
  };
  md << "## Average discounted reward (std)\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              return Fixed(s.cells[p].mean_reward) + " (" + Fixed(s.cells[p].std_reward) + ")";
            },
            [](const PaperFigure& f) {
              return Fixed(f.mean_reward) + " (" + Fixed(f.std_reward) + ")";
            });
  md << "| Clairvoyant bound |";
  for (const ScenarioResult& s : all)
    md << " " << Fixed(s.clairvoyant) << (s.clairvoyant_exact ? "" : "*") << " |";
  if (any_pool) md << "\n\nA pooled column (random scenes) gives the mean bound over its scenes.";
  md << "\n\n## 95% confidence interval of the mean (Student t)\n\n"
     << top
     << rows([](const ScenarioResult& s,
                std::size_t p) { return IntervalText(MeanWithInterval(s.rewards[p]).ci95); },
             {});
  md << "\n## DESPOT - Greedy, paired over the same seeds (mean [95% interval], verdict)\n\n"
     << top << "| paired |";
  for (const ScenarioResult& s : all) {
    const auto d = DespotMinusGreedy(o, s);
    md << " "
       << (d ? Fixed(d->difference.mean) + " " + IntervalText(d->difference.ci95) + " " + d->verdict
             : "")
       << " |";
  }
  md << "\n\n\"same\": the interval holds 0, the runs do not tell the two planners apart; \"too "
        "few runs\": "
        "fewer than 3 paired runs, no verdict.\n";
  md << "\n## Success rate [Wilson 95%]\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              const CellStats& c = s.cells[p];
              return Fixed(c.success_rate) + " " +
                     IntervalText(WilsonInterval(std::llround(c.success_rate * c.runs), c.runs));
            },
            [](const PaperFigure& f) { return Fixed(f.success_rate); });
  md << "\n## Mean steps / step-cap hits / memory-full steps\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              const CellStats& c = s.cells[p];
              return Fixed(c.mean_steps) + " / " + std::to_string(c.step_cap_hits) + " / " +
                     std::to_string(c.memory_full_steps);
            },
            {});
  md << "\nMemory-full steps: steps whose DESPOT search a full node pool cut short (the budget "
        "above was not all "
        "run there). Clairvoyant bound: the best discounted reward with the true types known (no "
        "planner can beat "
        "it); * marks a bound that is not exact within its move limit. Planning times: "
        "table1_timing.csv.\n";
  if (o.mode == "perception") {
    md << "\n## Runs with a segmentation failure (of those, failed)\n\n"
       << top
       << rows(
              [](const ScenarioResult& s, std::size_t p) {
                return std::to_string(s.cells[p].runs_with_failure) + " (" +
                       std::to_string(s.cells[p].failed_runs_with_failure) + ")";
              },
              {});
  }
  return md.str();
}

}  // namespace

std::vector<ReportFile> TableOneFiles(const TableOneResult& result, const std::string& table_path) {
  const TableOneOptions& o = result.options;
  std::vector<ScenarioResult> all = result.scenarios;
  all.insert(all.end(), result.pools.begin(), result.pools.end());
  const std::vector<unsigned char> png = TableOneChart(o, all, table_path);
  std::vector<ReportFile> files = {
      {"table1.md", TableOneMarkdown(o, all, !result.pools.empty(), table_path)},
      {"table1.json", TableOneJson(result, all, table_path)},
      {"table1.csv", TableOneCsv(o, all)},
      {"table1_runs.csv", RunsCsv(o, result.raw)},
      {"table1_paired.csv", PairedCsv(o, all)},
      {"table1_timing.csv", TimingCsv(o, all)},
      {"table1.png", std::string(png.begin(), png.end())}};
  if (o.mode == "perception") {
    // The posterior's calibration over every run of every scenario and
    // planner, in (scenario, planner, run) order.
    PosteriorRecords posterior;
    for (const ScenarioResult& sr : all) {
      for (const std::vector<RunRecord>& cell : sr.runs) {
        for (const RunRecord& run : cell) {
          posterior.pairs.insert(posterior.pairs.end(), run.posterior.pairs.begin(),
                                 run.posterior.pairs.end());
          posterior.declarations.insert(posterior.declarations.end(),
                                        run.posterior.declarations.begin(),
                                        run.posterior.declarations.end());
        }
      }
    }
    for (ReportFile& f :
         PosteriorCalibrationFiles(ComputePosteriorCalibration(posterior),
                                   "posterior calibration, perception in the loop")) {
      files.push_back(std::move(f));
    }
  }
  return files;
}

}  // namespace actsee::evaluate
