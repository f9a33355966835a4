// Tests of evaluate/posterior_calibration.h: reliability bins and
// declaration rates on records whose answer is worked out by hand, the
// records an episode's trace gives, bad input, and the files.
#include "evaluate/posterior_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "core/rewards.h"
#include "evaluate/table_one.h"
#include "planner/observation_source.h"
#include "planner/policies.h"
#include "tests/planner/test_world.h"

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

TEST(PosteriorCalibration, FilesHoldTheCsvAndPng) {
  const std::vector<ReportFile> files =
      PosteriorCalibrationFiles(ComputePosteriorCalibration(KnownRecords()), "test");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].name, "posterior_reliability.csv");
  std::istringstream csv(files[0].bytes);
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("bin_lower,bin_upper,pairs,", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 10);
  EXPECT_NE(files[0].bytes.find("\n0.2,0.3,100,0.25,0.25,"), std::string::npos) << files[0].bytes;
  EXPECT_EQ(files[1].name, "posterior_declarations.csv");
  EXPECT_EQ(files[1].bytes.rfind("min_p,kind,declarations,right,", 0), 0u);
  EXPECT_NE(files[1].bytes.find("\n0.99,all,15,14,"), std::string::npos) << files[1].bytes;
  EXPECT_EQ(files[2].name, "posterior_reliability.png");
  EXPECT_EQ(files[2].bytes.substr(1, 3), "PNG");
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
  TableOneScenario scenario;
  scenario.name = "hidden";
  scenario.path = "hidden.yaml";
  scenario.scene.target_type = kPinkBlue;
  scenario.scene.objects = {
      {kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, 2, 0}}};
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
    // Every run ends in a declaration at P >= 0.5: 4 in the "all" row at 0.5.
    EXPECT_NE(declarations->bytes.find("\n0.5,all,4,"), std::string::npos) << declarations->bytes;
  }
}

}  // namespace
}  // namespace actsee::evaluate
