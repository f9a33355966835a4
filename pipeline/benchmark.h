// The Table I harness of the pipeline (paper section IV-A): every scenario
// file of a folder, each of the three planners, N seeded runs, with the
// observations sampled from the table or made by perception in the loop.
// Runs use common random numbers: run r of a case has the same seed for
// every planner. The result does not depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/camera.h"
#include "datagen/config.h"
#include "perception/observer.h"

namespace actsee::pipeline {

struct BenchmarkOptions {
  std::vector<std::string> scenarios;  // scene files
  std::vector<std::string> planners = {"despot", "greedy", "out-only"};
  std::string table_path;              // binary observation table
  std::string perception_models;       // model directory; empty: table-sampled
  datagen::DatagenConfig datagen_config;  // for perception
  perception::PerceptionOptions perception;
  int runs = 100;
  std::uint64_t seed = 1;
  int despot_trials = 200;
  int despot_scenarios = 300;
  int despot_depth = 20;
  int step_cap = 30;
  int threads = 1;
  std::string pictures_dir;  // perception only: a Fig. 5 strip of run 0 per case and planner
  std::function<void(int done, int total)> progress;
};

struct BenchmarkRow {
  std::string scenario;  // file stem ("case2")
  std::string planner;
  int runs = 0;
  double mean_reward = 0, std_reward = 0;
  double success_rate = 0;
  double mean_steps = 0;
  double ms_per_step = 0;
  int step_cap_hits = 0;
  // Perception only (0 otherwise): runs with at least one segmentation
  // failure (ground truth), of those the failed runs, and runs ended by
  // FailurePolicy::kFail.
  int failure_runs = 0;
  int failed_runs_with_failure = 0;
  int ended_by_failure = 0;
};

// @throws InputError for a bad scenario, table or model directory.
std::vector<BenchmarkRow> RunBenchmark(const BenchmarkOptions& options);

// table1.json, table1.csv and the markdown table (planners side by side).
std::string BenchmarkJson(const std::vector<BenchmarkRow>& rows, bool perception);
std::string BenchmarkCsv(const std::vector<BenchmarkRow>& rows);
std::string BenchmarkMarkdown(const std::vector<BenchmarkRow>& rows, bool perception);

// The scenario files of a folder: its *.yaml files, sorted; the files of
// its examples/ subfolder when it has none of its own.
std::vector<std::string> ScenarioFiles(const std::string& folder);

}  // namespace actsee::pipeline
