// planner_bench: prints one JSON object with
//  * for RockSample(7, 8) and (11, 11) at each per-step budget: the mean
//    discounted return and its standard error over the episodes, trials per
//    step and per second, and the wall time per step (mean and max) against
//    the budget;
//  * for each object-search case file given: DESPOT's mean discounted
//    reward at each per-step budget.
// usage: planner_bench [--episodes N] [--budgets-ms 10,100] [--case-runs N]
//                      [--case-budgets-ms 10,30,100,300,1000] [case.yaml ...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/yaml/world_files.h"
#include "planner/clairvoyant.h"
#include "planner/episode.h"
#include "planner/policies.h"
#include "planner/rock_sample.h"
#include "planner/synthetic_table.h"

namespace {

using namespace actsee::planner;  // NOLINT

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(std::stoi(item));
  return out;
}

struct Stats {
  double mean = 0.0, stderr_ = 0.0;
};
Stats MeanStdErr(const std::vector<double>& v) {
  Stats st;
  for (double x : v) st.mean += x;
  st.mean /= v.size();
  double var = 0.0;
  for (double x : v) var += (x - st.mean) * (x - st.mean);
  st.stderr_ = v.size() > 1 ? std::sqrt(var / (v.size() - 1) / v.size()) : 0.0;
  return st;
}

std::string RockSampleRun(const RockSample& m, const std::string& name, int budget_ms, int episodes) {
  DespotOptions o;
  o.num_scenarios = 500;
  o.max_depth = 90;
  o.time_per_step = std::chrono::milliseconds(budget_ms);
  o.max_particles = 4000000;
  o.max_value_nodes = 400000;
  o.max_action_nodes = 800000;
  Despot<RockSample> despot(m, o);
  std::vector<double> returns;
  double trials = 0.0, search_ms = 0.0, max_ms = 0.0;
  long steps = 0;
  for (int e = 0; e < episodes; ++e) {
    std::mt19937_64 world(1000 + e), belief_rng(7000 + e);
    RockState s = m.Start(static_cast<std::uint32_t>(world()) & ((1u << m.num_rocks()) - 1));
    std::vector<double> p(m.num_rocks(), 0.5);
    double value = 0.0, discount = 1.0;
    std::vector<RockState> particles(o.num_scenarios);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int step = 0; step < 90; ++step) {
      for (auto& q : particles) {
        q = s;
        q.good = 0;
        for (int r = 0; r < m.num_rocks(); ++r) q.good |= (u(belief_rng) < p[r] ? 1u : 0u) << r;
      }
      const auto started = std::chrono::steady_clock::now();
      const auto result = despot.Search(particles, world());
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
      search_ms += ms;
      max_ms = std::max(max_ms, ms);
      trials += result.trials;
      ++steps;
      const int a = result.action;
      const StepResult r = m.Step(s, world(), a);
      value += discount * r.reward;
      discount *= 0.95;
      if (r.terminal) break;
      if (a == RockSample::kSample) {
        const int rock = m.RockAt(s.x, s.y);
        if (rock >= 0) p[rock] = 0.0;
      } else if (a >= 5) {
        const int rock = a - 5;
        const double acc = m.CheckAccuracy(s, rock);
        const double lg = r.observation == RockSample::kGood ? acc : 1.0 - acc;
        p[rock] = lg * p[rock] / (lg * p[rock] + (1.0 - lg) * (1.0 - p[rock]));
      }
    }
    returns.push_back(value);
  }
  const Stats st = MeanStdErr(returns);
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "{\"model\":\"%s\",\"budget_ms\":%d,\"episodes\":%d,\"mean_return\":%.3f,\"stderr\":%.3f,"
                "\"trials_per_step\":%.1f,\"trials_per_second\":%.0f,\"wall_ms_per_step\":%.2f,"
                "\"max_wall_ms_per_step\":%.2f}",
                name.c_str(), budget_ms, episodes, st.mean, st.stderr_, trials / steps,
                trials / (search_ms / 1000.0), search_ms / steps, max_ms);
  return buffer;
}

std::string CaseRun(const std::string& path, int budget_ms, int runs) {
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const actsee::core::Shelf shelf;
  const auto scene = actsee::yaml::LoadScene(path, catalog, shelf);
  const ObjectSearchModel model(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels), scene.target_type);
  const SearchState truth = model.FromScene(scene);
  DespotOptions o;
  o.num_scenarios = 100;
  o.max_depth = 20;
  o.max_rollout_steps = 3;
  o.max_particles = 1000000;
  o.time_per_step = std::chrono::milliseconds(budget_ms);
  DespotPolicy despot(model, o, 1);
  std::vector<double> rewards;
  double ms = 0.0;
  long steps = 0;
  int successes = 0;
  for (int r = 0; r < runs; ++r) {
    despot.set_seed(100 + r);
    const EpisodeResult e = RunEpisode(model, truth, despot, 500 + r);
    rewards.push_back(e.discounted_reward);
    ms += e.planning_ms;
    steps += e.steps;
    successes += e.success ? 1 : 0;
  }
  const Stats st = MeanStdErr(rewards);
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "{\"case\":\"%s\",\"budget_ms\":%d,\"runs\":%d,\"mean_reward\":%.3f,\"stderr\":%.3f,"
                "\"success_rate\":%.2f,\"wall_ms_per_step\":%.1f,\"clairvoyant\":%.3f}",
                path.substr(path.find_last_of('/') + 1).c_str(), budget_ms, runs, st.mean, st.stderr_,
                static_cast<double>(successes) / runs, ms / steps, ClairvoyantValue(model, truth).value);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  int episodes = 200, case_runs = 20;
  std::vector<int> budgets{10, 100}, case_budgets{10, 30, 100, 300, 1000};
  std::vector<std::string> cases;
  bool rock = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "planner_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--episodes") episodes = std::stoi(next());
    else if (a == "--budgets-ms") budgets = ParseList(next());
    else if (a == "--case-runs") case_runs = std::stoi(next());
    else if (a == "--case-budgets-ms") case_budgets = ParseList(next());
    else if (a == "--no-rocksample") rock = false;
    else cases.push_back(a);
  }
  std::cout << "{\"rocksample\":[";
  bool first = true;
  if (rock) {
    for (const auto& [model, name] : {std::pair{RockSample::Standard78(), std::string("RockSample(7,8)")},
                                      std::pair{RockSample::Standard1111(), std::string("RockSample(11,11)")}}) {
      for (int b : budgets) {
        std::cout << (first ? "" : ",") << "\n  " << RockSampleRun(model, name, b, episodes) << std::flush;
        first = false;
      }
    }
  }
  std::cout << "\n],\"object_search\":[";
  first = true;
  for (const std::string& c : cases) {
    for (int b : case_budgets) {
      std::cout << (first ? "" : ",") << "\n  " << CaseRun(c, b, case_runs) << std::flush;
      first = false;
    }
  }
  std::cout << "\n]}\n";
  return 0;
}
