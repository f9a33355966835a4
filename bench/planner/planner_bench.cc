// planner_bench: how good DESPOT's plans are for the time it is given, on
// RockSample (against the DESPOT literature) and on the paper's
// object-search cases (against the clairvoyant bound). Prints one JSON
// object (and writes it atomically with --out):
//  * per RockSample model and per-step budget: the mean discounted return and
//    its standard error over the episodes (and those of DESPOT's default
//    policy acting alone on the same worlds), trials per step and per second,
//    and the search's wall time per step (mean and max) against the budget;
//  * per case file and budget: DESPOT's mean discounted reward, its standard
//    error, success rate, trials and wall time per step, and the clairvoyant
//    value (table builtin:synthetic, planner/synthetic_table.h).
// Episodes run on --threads worker threads, each with its own planner; an
// episode's seeds depend on its index only, so with --trials (a fixed trial
// budget) the output is the same whatever the thread count. Time budgets
// depend on the machine and its load: the JSON records both, and the
// process's peak resident memory.
#include <sys/resource.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/yaml/world_files.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/policies.h"
#include "planner/rock_sample.h"
#include "planner/synthetic_table.h"

namespace {

using namespace actsee::planner;  // NOLINT

struct Args {
  int episodes = 200;
  std::vector<int> budgets_ms{10, 100};
  std::vector<std::string> models{"7x8", "11x11"};
  int scenarios = 500;
  double lambda = 0.0;
  std::optional<int> trials;
  int case_runs = 20;
  std::vector<int> case_budgets_ms{10, 30, 100, 300, 1000};
  int threads = 1;
  std::uint64_t seed = 1;
  int max_particles = 6000000;  // RockSample's particle pool; each node pool 1/6 of it
  std::string out;
  std::vector<std::string> cases;
  std::string command;
};

[[noreturn]] void Fail(const std::string& message) {
  std::cerr << "planner_bench: " << message << "\n";
  std::exit(1);
}

Args ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 0; i < argc; ++i) a.command += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{
      "planner_bench: DESPOT's value and timing against its per-step budget, on RockSample and on "
      "the paper's object-search cases (case files as positional arguments); prints one JSON "
      "object"};
  const auto positive = CLI::Range(1, 1000000000);
  const CLI::Validator non_negative(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < 0.0) {
          return "expected a number >= 0, got '" + text + "'";
        }
        return "";
      },
      "NUMBER >= 0");
  app.add_option("--episodes", a.episodes, "RockSample episodes per model and budget")
      ->check(positive);
  app.add_option("--budgets-ms", a.budgets_ms, "RockSample per-step budgets, ms")
      ->delimiter(',')
      ->check(positive);
  std::vector<std::string> models = a.models;
  app.add_option("--models", models, "RockSample maps: 7x8, 11x11, or none")
      ->delimiter(',')
      ->check(CLI::IsMember({"7x8", "11x11", "none"}));
  app.add_option("--scenarios", a.scenarios, "K, DESPOT's scenarios on RockSample")
      ->check(positive);
  app.add_option("--lambda", a.lambda, "DESPOT's regularisation on RockSample")
      ->check(non_negative);
  int trials = 0;
  CLI::Option* trials_option =
      app.add_option("--trials", trials,
                     "a fixed number of trials per step instead of every time budget")
          ->check(positive);
  app.add_option("--case-runs", a.case_runs, "runs per case file and budget")->check(positive);
  app.add_option("--case-budgets-ms", a.case_budgets_ms, "object-search per-step budgets, ms")
      ->delimiter(',')
      ->check(positive);
  app.add_option("--threads", a.threads, "worker threads (each with its own planner)")
      ->check(positive);
  app.add_option("--seed", a.seed, "seed of every episode's seeds");
  app.add_option("--max-particles", a.max_particles,
                 "RockSample's particle pool; each node pool 1/6 of it")
      ->check(positive);
  app.add_option("--out", a.out, "also write the JSON here (atomically)");
  app.add_option("cases", a.cases, "object-search case files (scenarios/caseN.yaml)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    Fail(e.what());
  }
  if (*trials_option) a.trials = trials;
  a.models.clear();
  for (const std::string& m : models) {
    if (m == "none") {
      if (models.size() > 1) Fail("--models: 'none' cannot be listed with models");
    } else {
      a.models.push_back(m);
    }
  }
  return a;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = 0.0, five = 0.0, fifteen = 0.0;
  if (!(in >> one >> five >> fifteen)) return "null";
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "[%.2f,%.2f,%.2f]", one, five, fifteen);
  return buffer;
}

// CPU time of the calling thread, ms (POSIX): beside the wall time it shows
// how much of a step's budget the search got on a loaded machine.
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

struct MeanErr {
  double mean = 0.0, stderr_ = 0.0;
};
MeanErr MeanStdErr(const std::vector<double>& v) {
  MeanErr st;
  if (v.empty()) return st;
  for (double x : v) st.mean += x;
  st.mean /= static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - st.mean) * (x - st.mean);
  st.stderr_ =
      v.size() > 1
          ? std::sqrt(var / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()))
          : 0.0;
  return st;
}

// What one episode gave; summed in episode order, so the totals do not
// depend on which thread ran what.
struct EpisodeStats {
  double value = 0.0;
  int steps = 0;
  bool success = false;
  long trials = 0;
  double search_ms = 0.0;
  double cpu_ms = 0.0;  // thread CPU time of the planner's calls
  double max_ms = 0.0;
  double max_cpu_ms = 0.0;
  int memory_full_steps = 0;
  int max_particles = 0;
  int max_value_nodes = 0;
};

std::string Summary(const std::vector<EpisodeStats>& e, const char* success_name) {
  std::vector<double> values;
  long steps = 0, trials = 0;
  double ms = 0.0, cpu_ms = 0.0, max_ms = 0.0, max_cpu_ms = 0.0;
  int successes = 0, memory_full = 0, max_particles = 0, max_nodes = 0;
  for (const EpisodeStats& s : e) {
    values.push_back(s.value);
    steps += s.steps;
    trials += s.trials;
    ms += s.search_ms;
    cpu_ms += s.cpu_ms;
    max_ms = std::max(max_ms, s.max_ms);
    max_cpu_ms = std::max(max_cpu_ms, s.max_cpu_ms);
    successes += s.success ? 1 : 0;
    memory_full += s.memory_full_steps;
    max_particles = std::max(max_particles, s.max_particles);
    max_nodes = std::max(max_nodes, s.max_value_nodes);
  }
  const MeanErr st = MeanStdErr(values);
  const double n = static_cast<double>(e.size());
  const double per_step = steps > 0 ? 1.0 / static_cast<double>(steps) : 0.0;
  char buffer[768];
  std::snprintf(
      buffer, sizeof buffer,
      "\"mean_return\":%.3f,\"stderr\":%.3f,\"%s\":%.3f,\"mean_steps\":%.2f,\"steps\":%ld,"
      "\"trials_per_step\":%.1f,\"trials_per_second\":%.0f,\"wall_ms_per_step\":%.3f,"
      "\"max_wall_ms_per_step\":%.3f,\"cpu_ms_per_step\":%.3f,\"max_cpu_ms_per_step\":%.3f,"
      "\"memory_full_steps\":%d,\"max_particles_used\":%d,"
      "\"max_value_nodes_used\":%d",
      st.mean, st.stderr_, success_name, successes / n, static_cast<double>(steps) / n, steps,
      static_cast<double>(trials) * per_step,
      ms > 0.0 ? static_cast<double>(trials) / (ms / 1000.0) : 0.0, ms * per_step, max_ms,
      cpu_ms * per_step, max_cpu_ms, memory_full, max_particles, max_nodes);
  return buffer;
}

DespotOptions RockOptions(const Args& a, int budget_ms) {
  DespotOptions o;
  o.num_scenarios = a.scenarios;
  o.max_depth = 90;
  o.lambda = a.lambda;
  o.max_trials = a.trials;
  o.time_per_step = std::chrono::milliseconds(budget_ms);
  // Sized for 100 ms steps (max_particles_used in the output shows the
  // headroom); a step that fills a pool stops early and is counted.
  o.max_particles = std::max(a.max_particles, a.scenarios);
  o.max_value_nodes = std::max(1, a.max_particles / 6);
  o.max_action_nodes = std::max(1, a.max_particles / 6);
  return o;
}

std::string RockSampleRun(const Args& a, const RockSample& m, const std::string& name,
                          int budget_ms) {
  const DespotOptions o = RockOptions(a, budget_ms);
  std::string why;
  if (!o.IsValid(&why)) Fail("despot options: " + why);
  std::vector<std::unique_ptr<RockSampleDespot>> planners(
      std::max(1, std::min(a.threads, a.episodes)));
  std::vector<EpisodeStats> stats(a.episodes);
  actsee::core::ParallelFor(a.episodes, a.threads, [&](int worker, std::int64_t e) {
    if (!planners[worker]) planners[worker] = std::make_unique<RockSampleDespot>(m, o);
    RockSampleDespot& despot = *planners[worker];
    despot.ResetCounters();
    despot.set_seed(actsee::planner::internal::SplitMix64(a.seed * 7919 + e + 1));
    double cpu_ms = 0.0, max_cpu_ms = 0.0;
    const RockEpisode r =
        PlayRockSample(m, a.seed * 1000003 + e, [&](int x, int y, const RockBelief& b, int step) {
          const double before = ThreadCpuMs();
          const int action = despot(x, y, b, step);
          const double used = ThreadCpuMs() - before;
          cpu_ms += used;
          max_cpu_ms = std::max(max_cpu_ms, used);
          return action;
        });
    EpisodeStats& s = stats[e];
    s.value = r.discounted_return;
    s.steps = r.steps;
    s.success = r.exited;
    s.trials = despot.total_trials();
    s.search_ms = despot.total_search_ms();
    s.cpu_ms = cpu_ms;
    s.max_cpu_ms = max_cpu_ms;
    s.max_ms = despot.max_search_ms();
    s.memory_full_steps = despot.memory_full_steps();
    s.max_particles = despot.max_particles_used();
    s.max_value_nodes = despot.max_value_nodes_used();
  });
  // DESPOT's default policy acting alone on the same worlds (each step
  // its first action from K particles of the exact belief): what the
  // search adds to it.
  std::vector<double> alone(a.episodes);
  actsee::core::ParallelFor(a.episodes, a.threads, [&](int, std::int64_t e) {
    std::mt19937_64 draw(actsee::planner::internal::SplitMix64(a.seed * 7919 + e + 1));
    std::vector<RockState> particles;
    alone[e] =
        PlayRockSample(m, a.seed * 1000003 + e, [&](int x, int y, const RockBelief& b, int) {
          b.Sample(x, y, a.scenarios, draw, &particles);
          return m.DefaultAction(ParticleView<RockState>(particles.data(), nullptr, a.scenarios));
        }).discounted_return;
  });
  const MeanErr default_policy = MeanStdErr(alone);
  char head[384];
  std::snprintf(head, sizeof head,
                "{\"model\":\"%s\",\"budget_ms\":%s,\"trials_budget\":%s,\"episodes\":%d,"
                "\"scenarios\":%d,\"lambda\":%g,"
                "\"default_policy_return\":%.3f,\"default_policy_stderr\":%.3f,",
                name.c_str(), a.trials ? "null" : std::to_string(budget_ms).c_str(),
                a.trials ? std::to_string(*a.trials).c_str() : "null", a.episodes, a.scenarios,
                a.lambda, default_policy.mean, default_policy.stderr_);
  return head + Summary(stats, "exit_rate") + "}";
}

// DespotPolicy that also counts its trials and the search's wall time.
class CountingDespot : public SearchPolicy {
 public:
  CountingDespot(const ObjectSearchModel& model, const DespotOptions& o) : inner_(model, o, 1) {}
  std::string name() const override { return "despot"; }
  SearchAction Act(const TypeBelief& belief, const SearchState& geometry, int step) override {
    const auto started = std::chrono::steady_clock::now();
    const double cpu_before = ThreadCpuMs();
    const SearchAction a = inner_.Act(belief, geometry, step);
    const double used = ThreadCpuMs() - cpu_before;
    stats.cpu_ms += used;
    stats.max_cpu_ms = std::max(stats.max_cpu_ms, used);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    stats.trials += inner_.last_result().trials;
    stats.search_ms += ms;
    stats.max_ms = std::max(stats.max_ms, ms);
    stats.memory_full_steps += inner_.last_result().status == SearchStatus::kMemoryFull ? 1 : 0;
    stats.max_particles = std::max(stats.max_particles, inner_.last_result().particles);
    stats.max_value_nodes = std::max(stats.max_value_nodes, inner_.last_result().value_nodes);
    return a;
  }
  void set_seed(std::uint64_t seed) { inner_.set_seed(seed); }
  EpisodeStats stats;

 private:
  DespotPolicy inner_;
};

std::vector<std::string> CaseRuns(const Args& a, const std::string& path) {
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const actsee::core::Shelf shelf;
  actsee::core::Scene scene;
  try {
    scene = actsee::yaml::LoadScene(path, catalog, shelf);
  } catch (const std::exception& e) {
    Fail(e.what());
  }
  const ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  const int workers = std::max(1, std::min(a.threads, a.case_runs));
  std::vector<std::unique_ptr<ObjectSearchModel>> models;
  for (int w = 0; w < workers; ++w) {
    models.push_back(std::make_unique<ObjectSearchModel>(catalog, shelf, table, scene.target_type));
  }
  const SearchState truth = models[0]->FromScene(scene);
  const double clairvoyant = ClairvoyantValue(*models[0], truth).value;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  std::vector<std::string> out;
  for (int budget_ms : a.case_budgets_ms) {
    DespotOptions o;  // as `actsee plan`: K 100, depth 20, rollouts of 3
    o.num_scenarios = 100;
    o.max_depth = 20;
    o.max_rollout_steps = 3;
    // Particles are stored on expansion only (a 1 s step stores < 60 000);
    // the node pools are what a 1 s search fills (100 000, the default,
    // filled on cases 1, 4, 6, 7; 1 M on case 1 since the trials got
    // cheaper), sized from the budget as `actsee plan` sizes them.
    o.max_particles = 1000000;
    o.max_trials = a.trials;
    o.time_per_step = std::chrono::milliseconds(budget_ms);
    o.max_value_nodes = ObjectSearchNodePool(o);
    o.max_action_nodes = o.max_value_nodes;
    std::vector<std::unique_ptr<CountingDespot>> planners(workers);
    std::vector<EpisodeStats> stats(a.case_runs);
    actsee::core::ParallelFor(a.case_runs, a.threads, [&](int worker, std::int64_t r) {
      if (!planners[worker])
        planners[worker] = std::make_unique<CountingDespot>(*models[worker], o);
      CountingDespot& despot = *planners[worker];
      despot.stats = EpisodeStats{};
      despot.set_seed(100 + static_cast<std::uint64_t>(r) + 1000 * (a.seed - 1));
      const EpisodeResult e =
          RunEpisode(*models[worker], truth, despot, 500 + r + 1000 * (a.seed - 1));
      EpisodeStats s = despot.stats;
      s.value = e.discounted_reward;
      s.steps = e.steps;
      s.success = e.success();
      stats[r] = s;
    });
    char head[320];
    std::snprintf(
        head, sizeof head,
        "{\"case\":\"%s\",\"budget_ms\":%s,\"trials_budget\":%s,\"runs\":%d,\"clairvoyant\":%.3f,",
        name.c_str(), a.trials ? "null" : std::to_string(budget_ms).c_str(),
        a.trials ? std::to_string(*a.trials).c_str() : "null", a.case_runs, clairvoyant);
    out.push_back(head + Summary(stats, "success_rate") + "}");
    std::cerr << "planner_bench: " << name << " at " << budget_ms << " ms done\n";
    if (a.trials) break;  // every budget would give the same figures
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = ParseArgs(argc, argv);
  const auto started = std::chrono::steady_clock::now();
  std::string json = "{\"command\":\"";
  for (char c : a.command)
    json += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  json += "\",\"threads\":" + std::to_string(a.threads) +
          ",\"hardware_threads\":" + std::to_string(std::thread::hardware_concurrency()) +
          ",\"loadavg_start\":" + LoadAverage() + ",\n\"rocksample\":[";
  bool first = true;
  for (const std::string& m : a.models) {
    const RockSample model = m == "7x8" ? RockSample::Standard78() : RockSample::Standard1111();
    const std::string name = m == "7x8" ? "RockSample(7,8)" : "RockSample(11,11)";
    for (int b : a.budgets_ms) {
      json += (first ? "\n  " : ",\n  ") + RockSampleRun(a, model, name, b);
      first = false;
      std::cerr << "planner_bench: " << name << " at " << b << " ms done\n";
      if (a.trials) break;
    }
  }
  json += "\n],\n\"object_search\":[";
  first = true;
  for (const std::string& c : a.cases) {
    for (const std::string& line : CaseRuns(a, c)) {
      json += (first ? "\n  " : ",\n  ") + line;
      first = false;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The process's peak resident memory: the planners' node and particle
  // pools hold what their largest search used (planner/despot.h), so this is
  // what a budget costs in memory, per worker thread.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  char tail[200];
  std::snprintf(tail, sizeof tail,
                "\n],\n\"loadavg_end\":%s,\"wall_seconds\":%.1f,\"peak_rss_mb\":%.1f}\n",
                LoadAverage().c_str(), seconds, static_cast<double>(usage.ru_maxrss) / 1024.0);
  json += tail;
  std::cout << json;
  if (!a.out.empty()) {
    try {
      actsee::WriteFileAtomically(a.out, json);
    } catch (const std::exception& e) {
      Fail(e.what());
    }
  }
  return 0;
}
