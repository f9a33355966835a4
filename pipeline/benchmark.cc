// Table I: cases x planners x runs, in parallel over (case, planner).
#include "pipeline/benchmark.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "perception/episode_picture.h"
#include "perception/perception_episode.h"
#include "planner/episode.h"
#include "planner/policies.h"
#include "planner/table_reader.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

BenchmarkRow RunCase(const BenchmarkOptions& o, const planner::ObservationTable& table, int case_index,
                     const std::string& planner_name) {
  const std::string& scenario = o.scenarios[case_index];
  const datagen::World world;
  const core::Scene scene = yaml::LoadScene(scenario, world.catalog, world.shelf);
  const planner::ObjectSearchModel model(world.catalog, world.shelf, table, scene.target_type);
  const planner::SearchState truth = model.FromScene(scene);
  std::unique_ptr<planner::SearchPolicy> policy;
  planner::DespotPolicy* despot = nullptr;
  if (planner_name == "despot") {
    planner::DespotOptions d;
    d.num_scenarios = o.despot_scenarios;
    d.max_depth = o.despot_depth;
    d.max_trials = o.despot_trials;
    auto p = std::make_unique<planner::DespotPolicy>(model, d, o.seed);
    despot = p.get();
    policy = std::move(p);
  } else if (planner_name == "greedy") {
    policy = std::make_unique<planner::GreedyPolicy>(model);
  } else if (planner_name == "out-only") {
    policy = std::make_unique<planner::OutOnlyPolicy>(model);
  } else {
    throw InputError("benchmark: unknown planner '" + planner_name + "'");
  }
  const bool perception = !o.perception_models.empty();
  std::unique_ptr<perception::PerceptionObserver> observer, picture_observer;
  if (perception) {
    observer = std::make_unique<perception::PerceptionObserver>(perception::PerceptionObserver::Load(
        model, world.camera, o.datagen_config, o.perception_models, o.perception));
    if (!o.pictures_dir.empty()) {
      perception::PerceptionOptions keep = o.perception;
      keep.keep_frame = true;
      picture_observer = std::make_unique<perception::PerceptionObserver>(perception::PerceptionObserver::Load(
          model, world.camera, o.datagen_config, o.perception_models, keep));
    }
  }
  BenchmarkRow row;
  row.scenario = Stem(scenario);
  row.planner = planner_name;
  row.runs = o.runs;
  std::vector<double> rewards;
  long long steps = 0;
  double ms = 0;
  int successes = 0;
  for (int run = 0; run < o.runs; ++run) {
    const std::uint64_t run_seed =
        planner::internal::SplitMix64(o.seed * 1000003ULL + static_cast<std::uint64_t>(case_index) * 10007ULL + run);
    if (despot) despot->set_seed(planner::internal::SplitMix64(run_seed));
    planner::EpisodeOptions e;
    e.step_cap = o.step_cap;
    planner::EpisodeResult r;
    if (perception) {
      const bool picture = picture_observer && run == 0;
      e.record_trace = picture;
      const perception::PerceptionEpisodeResult pr = perception::RunPerceptionEpisode(
          model, truth, *policy, picture ? *picture_observer : *observer, run_seed, e);
      r = pr.episode;
      const bool had_failure = pr.failure_steps > 0;
      row.failure_runs += had_failure ? 1 : 0;
      row.failed_runs_with_failure += had_failure && !r.success ? 1 : 0;
      row.ended_by_failure += pr.ended_by_failure ? 1 : 0;
      if (picture) {
        perception::EpisodePictureOptions po;
        po.title = fmt::format("{} {} run 0", row.scenario, planner_name);
        perception::WriteEpisodePicture(
            (fs::path(o.pictures_dir) / fmt::format("{}_{}.png", row.scenario, planner_name)).string(), model,
            world.camera, pr, po);
      }
    } else {
      r = planner::RunEpisode(model, truth, *policy, run_seed, e);
    }
    rewards.push_back(r.discounted_reward);
    successes += r.success ? 1 : 0;
    row.step_cap_hits += r.step_cap_hit ? 1 : 0;
    steps += r.steps;
    ms += r.planning_ms;
  }
  double mean = 0;
  for (double x : rewards) mean += x;
  mean /= rewards.size();
  double var = 0;
  for (double x : rewards) var += (x - mean) * (x - mean);
  row.mean_reward = mean;
  row.std_reward = rewards.size() > 1 ? std::sqrt(var / (rewards.size() - 1)) : 0.0;
  row.success_rate = static_cast<double>(successes) / o.runs;
  row.mean_steps = static_cast<double>(steps) / o.runs;
  row.ms_per_step = steps > 0 ? ms / steps : 0.0;
  return row;
}

}  // namespace

std::vector<std::string> ScenarioFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder + ": scenario folder does not exist");
  auto list = [](const fs::path& dir) {
    std::vector<std::string> files;
    std::error_code e;
    for (const auto& entry : fs::directory_iterator(dir, e)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
  };
  std::vector<std::string> files = list(folder);
  if (files.empty() && fs::is_directory(fs::path(folder) / "examples", ec)) files = list(fs::path(folder) / "examples");
  if (files.empty()) throw InputError(folder + ": no scenario files (*.yaml)");
  return files;
}

std::vector<BenchmarkRow> RunBenchmark(const BenchmarkOptions& o) {
  if (o.runs < 1) throw InputError("benchmark: runs must be >= 1, got " + std::to_string(o.runs));
  if (o.scenarios.empty()) throw InputError("benchmark: no scenarios");
  const planner::ObservationTable table = planner::ReadObservationTable(o.table_path);
  if (!o.pictures_dir.empty()) fs::create_directories(o.pictures_dir);
  struct Job {
    int case_index;
    std::string planner;
  };
  std::vector<Job> jobs;
  for (int c = 0; c < static_cast<int>(o.scenarios.size()); ++c) {
    for (const std::string& p : o.planners) jobs.push_back({c, p});
  }
  std::vector<BenchmarkRow> rows(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        rows[j] = RunCase(o, table, jobs[j].case_index, jobs[j].planner);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
        return;
      }
      const int d = ++done;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(mutex);
        o.progress(d, static_cast<int>(jobs.size()));
      }
    }
  };
  const int workers = std::max(1, std::min<int>(o.threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

std::string BenchmarkJson(const std::vector<BenchmarkRow>& rows, bool perception) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const BenchmarkRow& r : rows) {
    nlohmann::ordered_json row = {{"scenario", r.scenario},
                                  {"planner", r.planner},
                                  {"runs", r.runs},
                                  {"mean_discounted_reward", r.mean_reward},
                                  {"std_discounted_reward", r.std_reward},
                                  {"success_rate", r.success_rate},
                                  {"mean_steps", r.mean_steps},
                                  {"mean_planning_ms_per_step", r.ms_per_step},
                                  {"step_cap_hits", r.step_cap_hits}};
    if (perception) {
      row["segmentation_failure_runs"] = r.failure_runs;
      row["failed_runs_with_segmentation_failure"] = r.failed_runs_with_failure;
      row["runs_ended_by_segmentation_failure"] = r.ended_by_failure;
    }
    out.push_back(row);
  }
  return nlohmann::ordered_json{{"mode", perception ? "perception" : "table"}, {"rows", out}}.dump(2) + "\n";
}

std::string BenchmarkCsv(const std::vector<BenchmarkRow>& rows) {
  std::string csv =
      "scenario,planner,runs,mean_discounted_reward,std_discounted_reward,success_rate,mean_steps,"
      "mean_planning_ms_per_step,step_cap_hits,segmentation_failure_runs,failed_runs_with_segmentation_failure,"
      "runs_ended_by_segmentation_failure\n";
  for (const BenchmarkRow& r : rows) {
    csv += fmt::format("{},{},{},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{},{},{},{}\n", r.scenario, r.planner, r.runs,
                       r.mean_reward, r.std_reward, r.success_rate, r.mean_steps, r.ms_per_step, r.step_cap_hits,
                       r.failure_runs, r.failed_runs_with_failure, r.ended_by_failure);
  }
  return csv;
}

std::string BenchmarkMarkdown(const std::vector<BenchmarkRow>& rows, bool perception) {
  std::vector<std::string> planners, cases;
  for (const BenchmarkRow& r : rows) {
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
    if (std::find(cases.begin(), cases.end(), r.scenario) == cases.end()) cases.push_back(r.scenario);
  }
  std::string md = "| case |";
  std::string rule = "|---|";
  for (const std::string& p : planners) {
    md += " " + p + " reward (std) | " + p + " success |";
    rule += "---|---|";
    if (perception) {
      md += " " + p + " seg. failure runs (failed) |";
      rule += "---|";
    }
  }
  md += "\n" + rule + "\n";
  for (const std::string& c : cases) {
    md += "| " + c + " |";
    for (const std::string& p : planners) {
      for (const BenchmarkRow& r : rows) {
        if (r.scenario != c || r.planner != p) continue;
        md += fmt::format(" {:.1f} ({:.1f}) | {:.2f} |", r.mean_reward, r.std_reward, r.success_rate);
        if (perception) md += fmt::format(" {} ({}) |", r.failure_runs, r.failed_runs_with_failure);
      }
    }
    md += "\n";
  }
  return md;
}

}  // namespace actsee::pipeline
