// Tests of evaluate/posterior_calibration.h: reliability bins and
// declaration rates on records whose answer is worked out by hand, per
// planner and pooled with the runs behind each bin, the records an
// episode's trace gives, bad input, the files, and perception shards
// merged into the unsharded files.
#include "evaluate/posterior_calibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rewards.h"
#include "evaluate/table_one.h"
#include "evaluate/table_one_shards.h"
#include "planner/observation_source.h"
#include "planner/policies.h"
#include "tests/evaluate/loop_source.h"
#include "tests/evaluate/scenarios.h"
#include "tests/planner/test_world.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

// 100 pairs at P = 0.25 of which 25 are the target, 50 at P = 0.95 of which
// 40 are (an overconfident bin), and 10 at P = 1 all the target.
PosteriorRecords KnownRecords() {
  PosteriorRecords r;
  for (int k = 0; k < 100; ++k) r.pairs.push_back({0.25, k < 25});
  for (int k = 0; k < 50; ++k) r.pairs.push_back({0.95, k < 40});
  for (int k = 0; k < 10; ++k) r.pairs.push_back({1.0, true});
  // Finds at 0.999 (9 right of 10), at 0.95 (1 right of 2); nones at 0.995 (all 5 right).
  for (int k = 0; k < 10; ++k) r.declarations.push_back({false, 0.999, k < 9});
  for (int k = 0; k < 2; ++k) r.declarations.push_back({false, 0.95, k < 1});
  for (int k = 0; k < 5; ++k) r.declarations.push_back({true, 0.995, true});
  return r;
}

TEST(PosteriorCalibration, BinsAndRatesByHand) {
  const PosteriorCalibration c = ComputePosteriorCalibration(KnownRecords());
  ASSERT_EQ(c.bins.size(), 10u);
  EXPECT_EQ(c.pairs, 160);
  EXPECT_EQ(c.bins[2].pairs, 100);
  EXPECT_DOUBLE_EQ(c.bins[2].mean_p, 0.25);
  EXPECT_DOUBLE_EQ(c.bins[2].frequency, 0.25);
  // Bin 9 holds the 50 at 0.95 and the 10 at 1: mean 0.9583, 50 of 60 targets.
  EXPECT_EQ(c.bins[9].pairs, 60);
  EXPECT_NEAR(c.bins[9].mean_p, (50 * 0.95 + 10) / 60.0, 1e-12);
  EXPECT_NEAR(c.bins[9].frequency, 50.0 / 60.0, 1e-12);
  EXPECT_LT(c.bins[9].interval.upper, c.bins[9].mean_p);  // overconfident beyond its interval
  EXPECT_EQ(c.bins[0].pairs, 0);
  const double brier = (25 * 0.75 * 0.75 + 75 * 0.0625 + 40 * 0.0025 + 10 * 0.9025) / 160.0;
  EXPECT_NEAR(c.brier, brier, 1e-12);
  EXPECT_NEAR(c.ece, 60.0 / 160.0 * std::abs((50 * 0.95 + 10) / 60.0 - 50.0 / 60.0), 1e-12);
  // Declarations at P >= 0.99: 10 finds (9 right), 5 nones (5 right).
  int seen = 0;
  for (const DeclarationRow& d : c.declarations) {
    if (d.threshold != 0.99) continue;
    ++seen;
    if (d.kind == "find") {
      EXPECT_EQ(d.declarations, 10);
      EXPECT_EQ(d.right, 9);
    } else if (d.kind == "none") {
      EXPECT_EQ(d.declarations, 5);
      EXPECT_EQ(d.right, 5);
    } else {
      EXPECT_EQ(d.kind, "all");
      EXPECT_EQ(d.declarations, 15);
      EXPECT_NEAR(d.rate, 14.0 / 15.0, 1e-12);
      EXPECT_LT(d.interval.lower, d.rate);
      EXPECT_GT(d.interval.upper, d.rate);
    }
  }
  EXPECT_EQ(seen, 3);
  for (const DeclarationRow& d : c.declarations) {
    if (d.threshold == 0.9 && d.kind == "find") {
      EXPECT_EQ(d.declarations, 12);
    }
  }
}

TEST(PosteriorCalibration, RefusesProbabilitiesOutsideTheUnitInterval) {
  PosteriorRecords r = KnownRecords();
  r.pairs[7].p = std::nan("");
  try {
    ComputePosteriorCalibration(r);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pairs[7]"), std::string::npos) << e.what();
  }
  r = KnownRecords();
  r.declarations[3].p = 1.5;
  EXPECT_THROW(ComputePosteriorCalibration(r), InputError);
  PosteriorCalibrationOptions bad;
  bad.bins = 0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("bins"), std::string::npos);
  EXPECT_THROW(ComputePosteriorCalibration(KnownRecords(), bad), InputError);
}

// Two planners' runs, in the order a harness gives them:
//   run 0 despot: 2 at P = 0.15 (not the target), 1 at 0.95 (the target); finds at 0.95, right
//   run 1 greedy: 30 at 0.55 (3 the target), looping; declares none at 0.6, wrong
//   run 2 despot: 2 at 0.55 (both the target), 1 at 0.15 (not); finds at 0.99, right
//   run 3 greedy: 1 at 0.55 (the target), 1 at 0.95 (the target); finds at 0.95, right
std::vector<PlannerRun> TwoPlannersRuns() {
  std::vector<PlannerRun> runs(4);
  runs[0].planner = 0;
  runs[0].records.pairs = {{0.15, false}, {0.15, false}, {0.95, true}};
  runs[0].records.declarations = {{false, 0.95, true}};
  runs[1].planner = 1;
  for (int k = 0; k < 30; ++k) runs[1].records.pairs.push_back({0.55, k < 3});
  runs[1].records.declarations = {{true, 0.6, false}};
  runs[2].planner = 0;
  runs[2].records.pairs = {{0.55, true}, {0.55, true}, {0.15, false}};
  runs[2].records.declarations = {{false, 0.99, true}};
  runs[3].planner = 1;
  runs[3].records.pairs = {{0.55, true}, {0.95, true}};
  runs[3].records.declarations = {{false, 0.95, true}};
  return runs;
}

const DeclarationRow& Row(const PosteriorCalibration& c, double threshold, const char* kind) {
  for (const DeclarationRow& d : c.declarations) {
    if (d.threshold == threshold && d.kind == kind) return d;
  }
  throw std::logic_error("no declaration row");
}

void ExpectBin(const PosteriorBin& bin, long long pairs, long long runs, double frequency) {
  EXPECT_EQ(bin.pairs, pairs);
  EXPECT_EQ(bin.runs, runs);
  EXPECT_NEAR(bin.frequency, frequency, 1e-12);
}

TEST(PosteriorCalibration, PerPlannerAndPooledWithTheirRunsByHand) {
  const std::vector<PlannerCalibration> c =
      ComputePlannerCalibrations({"despot", "greedy"}, TwoPlannersRuns());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].planner, "despot");
  EXPECT_EQ(c[1].planner, "greedy");
  EXPECT_EQ(c[2].planner, "all");
  const PosteriorCalibration &despot = c[0].calibration, &greedy = c[1].calibration,
                             &all = c[2].calibration;
  // despot: bin 1 holds 3 pairs of runs 0 and 2, bin 5 two of run 2, bin 9 one of run 0.
  EXPECT_EQ(despot.pairs, 6);
  ExpectBin(despot.bins[1], 3, 2, 0.0);
  ExpectBin(despot.bins[5], 2, 1, 1.0);
  ExpectBin(despot.bins[9], 1, 1, 1.0);
  // greedy: bin 5 holds 31 pairs (30 of the looping run 1, 1 of run 3), 4 of them the target.
  EXPECT_EQ(greedy.pairs, 32);
  ExpectBin(greedy.bins[1], 0, 0, 0.0);
  ExpectBin(greedy.bins[5], 31, 2, 4.0 / 31.0);
  ExpectBin(greedy.bins[9], 1, 1, 1.0);
  // all: 33 pairs at 0.55 from 3 runs, 6 the target; 2 at 0.95 from 2 runs.
  EXPECT_EQ(all.pairs, 38);
  ExpectBin(all.bins[1], 3, 2, 0.0);
  ExpectBin(all.bins[5], 33, 3, 6.0 / 33.0);
  ExpectBin(all.bins[9], 2, 2, 1.0);
  // Declarations at P >= 0.5: despot 2 finds, both right; greedy a right
  // find and a wrong none; all 4, 3 right.
  EXPECT_EQ(Row(despot, 0.5, "all").declarations, 2);
  EXPECT_EQ(Row(despot, 0.5, "all").right, 2);
  EXPECT_EQ(Row(despot, 0.5, "none").declarations, 0);
  EXPECT_EQ(Row(greedy, 0.5, "find").right, 1);
  EXPECT_EQ(Row(greedy, 0.5, "none").declarations, 1);
  EXPECT_EQ(Row(greedy, 0.5, "none").right, 0);
  EXPECT_EQ(Row(all, 0.5, "all").declarations, 4);
  EXPECT_EQ(Row(all, 0.5, "all").right, 3);
  EXPECT_EQ(Row(all, 0.99, "all").declarations, 1);
  // "all" is the calibration of the records concatenated in the order given,
  // the same numbers to the bit.
  PosteriorRecords pooled;
  for (const PlannerRun& run : TwoPlannersRuns()) {
    pooled.pairs.insert(pooled.pairs.end(), run.records.pairs.begin(), run.records.pairs.end());
    pooled.declarations.insert(pooled.declarations.end(), run.records.declarations.begin(),
                               run.records.declarations.end());
  }
  const PosteriorCalibration direct = ComputePosteriorCalibration(pooled);
  EXPECT_EQ(all.brier, direct.brier);
  EXPECT_EQ(all.ece, direct.ece);
  for (std::size_t b = 0; b < direct.bins.size(); ++b) {
    EXPECT_EQ(all.bins[b].pairs, direct.bins[b].pairs);
    EXPECT_EQ(all.bins[b].mean_p, direct.bins[b].mean_p);
    EXPECT_EQ(all.bins[b].frequency, direct.bins[b].frequency);
  }
  // The records alone are one run: every non-empty bin stands on 1.
  EXPECT_EQ(direct.bins[5].runs, 1);
  // A run of a planner that is not listed, and a bad P named among all records.
  std::vector<PlannerRun> bad = TwoPlannersRuns();
  bad[3].planner = 2;
  EXPECT_THROW(ComputePlannerCalibrations({"despot", "greedy"}, bad), InputError);
  bad = TwoPlannersRuns();
  bad[2].records.pairs[0].p = 1.5;
  try {
    ComputePlannerCalibrations({"despot", "greedy"}, bad);
    FAIL() << "P = 1.5 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pairs[33]"), std::string::npos) << e.what();
  }
}

TEST(PosteriorCalibration, FilesHoldTheCsvAndPng) {
  const std::vector<ReportFile> files = PosteriorCalibrationFiles(
      ComputePlannerCalibrations({"despot", "greedy"}, TwoPlannersRuns()), "test");
  ASSERT_EQ(files.size(), 5u);
  EXPECT_EQ(files[0].name, "posterior_reliability.csv");
  EXPECT_EQ(files[3].name, "posterior_reliability_by_views.csv");
  EXPECT_EQ(files[4].name, "posterior_top_by_views.csv");
  std::istringstream csv(files[0].bytes);
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "planner,bin_lower,bin_upper,pairs,runs,mean_p_target,target_frequency,"
            "frequency_ci_lower,frequency_ci_upper,objects,object_mean_p,object_frequency,"
            "object_ci_lower,object_ci_upper");
  std::vector<std::string> planners;
  while (std::getline(csv, line)) planners.push_back(line.substr(0, line.find(',')));
  ASSERT_EQ(planners.size(), 30u);  // 10 bins of despot, greedy, all
  EXPECT_EQ(planners[0], "despot");
  EXPECT_EQ(planners[10], "greedy");
  EXPECT_EQ(planners[29], "all");
  EXPECT_NE(files[0].bytes.find("\ngreedy,0.5,0.6,31,2,0.55,0.129032,"), std::string::npos)
      << files[0].bytes;
  EXPECT_NE(files[0].bytes.find("\nall,0.5,0.6,33,3,0.55,0.181818,"), std::string::npos)
      << files[0].bytes;
  EXPECT_NE(files[0].bytes.find("\ndespot,0,0.1,0,0,0,0,"), std::string::npos) << files[0].bytes;
  EXPECT_EQ(files[1].name, "posterior_declarations.csv");
  EXPECT_EQ(files[1].bytes.rfind("planner,min_p,kind,declarations,right,", 0), 0u);
  EXPECT_NE(files[1].bytes.find("\ngreedy,0.5,none,1,0,0,"), std::string::npos) << files[1].bytes;
  EXPECT_NE(files[1].bytes.find("\nall,0.5,all,4,3,0.75,"), std::string::npos) << files[1].bytes;
  EXPECT_EQ(files[2].name, "posterior_reliability.png");
  EXPECT_EQ(files[2].bytes.substr(1, 3), "PNG");
  // One curve per planner: another planner set draws another picture.
  const std::vector<ReportFile> one = PosteriorCalibrationFiles(
      ComputePlannerCalibrations({"despot"}, {TwoPlannersRuns()[0]}), "test");
  EXPECT_NE(one[2].bytes, files[2].bytes);
}

// A traced episode's records: a pair per possible target per step, the
// declaration with its probability, and nothing for objects that cannot
// be the target.
TEST(PosteriorCalibration, RecordsOfATracedEpisode) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const planner::ObjectSearchModel model = MakeNoisyBoxModel();
  // Object 0 the pink_blue (in the open), 1 a yellow_blue, 2 a green block.
  const planner::SearchState s =
      MakeState({{kPinkBlue, {5, 3, 0}}, {kYellowBlue, {5, 12, 0}}, {kGreen, {9, 8, 0}}});
  planner::GreedyPolicy greedy(model);
  // Each look reads both boxes as pink_blue (0.8 vs 0.1); the greedy moves
  // the boxes to fresh views until the pink_blue's P passes 0.99.
  planner::FixedObservationSource source({{kPinkBlue, kYellowBlue, kGreen}});
  planner::EpisodeOptions options;
  options.record_trace = true;
  const planner::EpisodeResult e = planner::RunEpisode(model, s, greedy, source, 1, options);
  ASSERT_TRUE(e.success());
  PosteriorRecords records;
  AddEpisode(model, e, &records);
  EXPECT_EQ(records.pairs.size(), 2 * e.trace.size());
  ASSERT_EQ(records.declarations.size(), 1u);
  EXPECT_FALSE(records.declarations[0].none);
  EXPECT_TRUE(records.declarations[0].correct);
  EXPECT_GE(records.declarations[0].p, 0.99);
  EXPECT_EQ(records.declarations[0].p, e.trace.back().p_target_before[0]);
  for (std::size_t k = 0; k < records.pairs.size(); ++k)
    EXPECT_EQ(records.pairs[k].target, k % 2 == 0);
}

// Table I in perception mode reports the calibration of every run (here
// with the table's own source standing in for perception).
TEST(PosteriorCalibration, IsPartOfTableOneInPerceptionMode) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const TableOneScenario scenario = testing::HiddenScenario();
  TableOneOptions options;
  options.planners = {"greedy"};
  options.runs = 4;
  options.threads = 1;
  for (const char* mode : {"table", "perception"}) {
    options.mode = mode;
    const TableOneResult result =
        RunTableOne(catalog, shelf, NoisyBoxTable(), {scenario}, options, {},
                    [](const planner::ObjectSearchModel&) {
                      return std::make_unique<planner::TableObservationSource>();
                    });
    const std::vector<ReportFile> files = TableOneFiles(result, "builtin:noisy");
    const ReportFile* declarations = nullptr;
    for (const ReportFile& f : files) {
      if (f.name == "posterior_declarations.csv") declarations = &f;
    }
    if (std::string(mode) == "table") {
      EXPECT_EQ(declarations, nullptr);
      continue;
    }
    ASSERT_NE(declarations, nullptr);
    // Every run ends in a declaration at P >= 0.5: 4 in the "all" row at
    // 0.5, of the one planner and pooled.
    EXPECT_NE(declarations->bytes.find("\ngreedy,0.5,all,4,"), std::string::npos)
        << declarations->bytes;
    EXPECT_NE(declarations->bytes.find("\nall,0.5,all,4,"), std::string::npos)
        << declarations->bytes;
  }
}

// A perception run in three shards, merged, writes the unsharded files byte
// for byte (loop_table_check.csv too): each run's posterior records travel
// in its shard, so the runs behind each bin survive; a perception shard
// without them is refused.
TEST(PosteriorCalibration, PerceptionShardsMergeIntoTheUnshardedFiles) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const std::vector<TableOneScenario> scenarios = testing::HiddenAndOpenScenarios();
  TableOneOptions options;
  options.mode = "perception";
  options.planners = {"greedy", "despot"};
  options.policy.despot.max_trials = 50;
  options.runs = 3;
  options.threads = 2;
  // The table's readings with a classifier vector each, so that the loop
  // table check (loop_table_check.csv) has rows to merge too.
  const auto run = [&](const TableOneOptions& o) {
    return RunTableOne(catalog, shelf, NoisyBoxTable(), scenarios, o, {},
                       [](const planner::ObjectSearchModel&) {
                         return std::make_unique<testing::RowVectorSource>();
                       });
  };
  const std::vector<ReportFile> full = TableOneFiles(run(options), "builtin:noisy");
  actsee::testing::TempDir dir;
  std::vector<std::string> dirs;
  options.threads = 1;
  for (int i = 0; i < 3; ++i) {
    options.shard = {i, 3};
    dirs.push_back(dir.File("s" + std::to_string(i)));
    std::filesystem::create_directories(dirs.back());
    std::ofstream(dirs.back() + "/shard.json")
        << ShardJson(run(options), scenarios, "builtin:noisy", NoisyBoxTable(), {});
  }
  const MergedShards merged = MergeShards(dirs);
  const std::vector<ReportFile> files = TableOneFiles(merged.result, merged.table_path);
  ASSERT_EQ(files.size(), full.size());
  int posterior = 0;
  for (std::size_t k = 0; k < files.size(); ++k) {
    EXPECT_EQ(files[k].name, full[k].name);
    if (files[k].name == "table1_timing.csv") continue;  // wall clock
    EXPECT_EQ(files[k].bytes, full[k].bytes) << files[k].name;
    if (files[k].name.rfind("posterior_", 0) == 0) ++posterior;
    if (files[k].name == "loop_table_check.csv") {
      ++posterior;
      EXPECT_NE(files[k].bytes.find("\nall,row,pink_blue,"), std::string::npos) << files[k].bytes;
    }
    if (files[k].name == "posterior_reliability.csv") {
      // Both planners' rows, each run counted: no bin of a planner stands on
      // more than its 6 runs, and some bin of each on more than one.
      EXPECT_NE(files[k].bytes.find("\ngreedy,"), std::string::npos);
      EXPECT_NE(files[k].bytes.find("\ndespot,"), std::string::npos);
      std::istringstream csv(files[k].bytes);
      std::string line;
      std::getline(csv, line);
      long long most = 0;
      while (std::getline(csv, line)) {
        std::vector<std::string> cells;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 14u) << line;
        const long long runs = std::stoll(cells[4]), pairs = std::stoll(cells[3]);
        EXPECT_LE(runs, cells[0] == "all" ? 12 : 6) << line;
        EXPECT_LE(runs, pairs) << line;
        EXPECT_EQ(runs == 0, pairs == 0) << line;
        most = std::max(most, runs);
      }
      EXPECT_GT(most, 1);
    }
  }
  EXPECT_EQ(posterior, 6);
  // A perception shard whose runs lack their posterior records is refused, naming it.
  std::string text;
  {
    std::ifstream in(dirs[0] + "/shard.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // A pair of a shard written before pairs named their object and views,
  // [p, target], is refused, naming the file and the field.
  nlohmann::json older = nlohmann::json::parse(text);
  for (auto& scenario : older.at("results")) {
    for (auto& record : scenario.at("runs")) {
      auto& pairs = record.at("posterior").at("pairs");
      if (pairs.empty()) continue;
      EXPECT_EQ(pairs.at(0).size(), 4u) << pairs.at(0);
      pairs.at(0).erase(2);
      pairs.at(0).erase(2);
      break;
    }
  }
  std::ofstream(dirs[0] + "/shard.json") << older.dump(1) << "\n";
  try {
    MergeShards(dirs);
    FAIL() << "a perception shard whose pairs lack object and views merged";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("s0/shard.json"), std::string::npos) << what;
    EXPECT_NE(what.find("posterior: pairs[0]: expected [p, target, object, views]"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  const std::size_t at = text.find("\"posterior\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "\"posterioR\"");
  std::ofstream(dirs[0] + "/shard.json") << text;
  try {
    MergeShards(dirs);
    FAIL() << "a perception shard without posterior records merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s0/shard.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("posterior: missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::evaluate
