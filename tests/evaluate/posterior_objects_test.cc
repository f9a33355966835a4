// Tests of the object-level figures of evaluate/posterior_calibration.h:
// each (run, object) once per bin against the pairs, worked out by hand;
// the views an episode's trace gives each pair (fused looks only, a repeat
// at one view not counted); the views groups and their top rows; the files
// and table1.md's section.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "evaluate/posterior_calibration.h"
#include "evaluate/table_one.h"
#include "planner/observation_source.h"
#include "planner/policies.h"
#include "tests/evaluate/scenarios.h"
#include "tests/planner/test_world.h"

namespace actsee::evaluate {
namespace {

// One planner's two runs (P, target, object, views):
//   run 0 object 0: 0.85 not the target, then 10 pairs at 0.95, none the
//     target, all at 3 views (one object that weighs 10 pairs in bin 9);
//   run 0 object 1: 0.92, the target, at 1 view;
//   run 1 object 0: 0.97 at 1 view, then 0.99 at 2 views, both the target;
//   run 1 object 1: 0.5 at 0 views, not the target.
std::vector<PlannerRun> ObjectRuns() {
  std::vector<PlannerRun> runs(2);
  runs[0].records.pairs.push_back({0.85, false, 0, 0, 3});
  for (int k = 0; k < 10; ++k) runs[0].records.pairs.push_back({0.95, false, 0, 0, 3});
  runs[0].records.pairs.push_back({0.92, true, 0, 1, 1});
  runs[1].records.pairs = {{0.97, true, 0, 0, 1}, {0.99, true, 0, 0, 2}, {0.5, false, 0, 1, 0}};
  return runs;
}

TEST(PosteriorObjects, PairsAndObjectsByHand) {
  const std::vector<PlannerCalibration> c = ComputePlannerCalibrations({"despot"}, ObjectRuns());
  ASSERT_EQ(c.size(), 2u);
  const PosteriorCalibration& despot = c[0].calibration;
  // Bin 9, pairs: 13 (10 of one object), 3 the target, mean (9.5 + 0.92 + 0.97 + 0.99) / 13.
  const PosteriorBin& top = despot.bins[9];
  EXPECT_EQ(top.pairs, 13);
  EXPECT_EQ(top.runs, 2);
  EXPECT_NEAR(top.frequency, 3.0 / 13.0, 1e-12);
  EXPECT_NEAR(top.mean_p, (9.5 + 0.92 + 0.97 + 0.99) / 13.0, 1e-12);
  // Objects: (0, 0) by its 0.95, (0, 1) by 0.92, (1, 0) by 0.97: 2 of 3 the target.
  EXPECT_EQ(top.objects, 3);
  EXPECT_NEAR(top.object_frequency, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(top.object_mean_p, (0.95 + 0.92 + 0.97) / 3.0, 1e-12);
  EXPECT_EQ(top.object_interval.lower, WilsonInterval(2, 3).lower);
  EXPECT_EQ(top.object_interval.upper, WilsonInterval(2, 3).upper);
  // Over 3 objects the interval is wider than over 13 pairs.
  EXPECT_GT(top.object_interval.upper - top.object_interval.lower,
            top.interval.upper - top.interval.lower);
  // Object (0, 0) is also bin 8's one object, by its 0.85.
  EXPECT_EQ(despot.bins[8].pairs, 1);
  EXPECT_EQ(despot.bins[8].objects, 1);
  EXPECT_EQ(despot.bins[0].objects, 0);
  EXPECT_EQ(despot.bins[0].object_mean_p, 0.0);

  // The views groups partition every bin's pairs.
  ASSERT_EQ(despot.by_views.size(), 4u);
  const char* names[] = {"0", "1", "2", "3+"};
  for (std::size_t g = 0; g < 4; ++g) EXPECT_EQ(despot.by_views[g].views, names[g]);
  for (std::size_t b = 0; b < despot.bins.size(); ++b) {
    long long pairs = 0;
    for (const PosteriorViewsGroup& g : despot.by_views) pairs += g.bins[b].pairs;
    EXPECT_EQ(pairs, despot.bins[b].pairs) << b;
  }
  EXPECT_EQ(despot.by_views[0].bins[5].pairs, 1);
  EXPECT_EQ(despot.by_views[1].bins[9].pairs, 2);
  EXPECT_EQ(despot.by_views[1].bins[9].objects, 2);
  EXPECT_DOUBLE_EQ(despot.by_views[1].bins[9].object_frequency, 1.0);
  EXPECT_EQ(despot.by_views[2].bins[9].objects, 1);  // (1, 0) again, at its second view
  EXPECT_EQ(despot.by_views[3].bins[9].pairs, 10);
  EXPECT_EQ(despot.by_views[3].bins[9].objects, 1);
  EXPECT_DOUBLE_EQ(despot.by_views[3].bins[9].object_mean_p, 0.95);

  // The top rows (P >= 0.9): objects, wrong against the sum of 1 - P.
  ASSERT_EQ(despot.top.size(), 4u);
  const PosteriorTopRow &none = despot.top[0], &one = despot.top[1], &two = despot.top[2],
                        &more = despot.top[3];
  EXPECT_EQ(none.objects, 0);  // its one pair is at 0.5
  EXPECT_EQ(none.verdict, "no objects");
  EXPECT_EQ(one.views, "1");
  EXPECT_EQ(one.objects, 2);
  EXPECT_EQ(one.wrong, 0);
  EXPECT_NEAR(one.expected_wrong, 0.08 + 0.03, 1e-12);
  EXPECT_EQ(one.verdict, "consistent");  // Wilson (2 of 2) reaches down to 0.34
  EXPECT_EQ(two.objects, 1);
  EXPECT_EQ(two.wrong, 0);
  EXPECT_EQ(more.views, "3+");
  EXPECT_EQ(more.objects, 1);  // not 10: the one object
  EXPECT_EQ(more.wrong, 1);
  EXPECT_NEAR(more.expected_wrong, 0.05, 1e-12);
  EXPECT_EQ(more.frequency, 0.0);
  EXPECT_LT(more.interval.upper, 0.95);  // Wilson (0 of 1): [0, 0.79]
  EXPECT_EQ(more.verdict, "overconfident");
  // With the default 10 bins the top is bin 9: the same figures.
  EXPECT_EQ(more.mean_p, despot.by_views[3].bins[9].object_mean_p);
  EXPECT_EQ(one.interval.lower, despot.by_views[1].bins[9].object_interval.lower);
  // "all" of one planner is the same.
  EXPECT_EQ(c[1].calibration.top[3].objects, 1);
  EXPECT_EQ(c[1].calibration.bins[9].objects, 3);

  // A lower top takes bin 8 in too: object (0, 0) is still one entry, by its 0.85.
  PosteriorCalibrationOptions options;
  options.top_p = 0.8;
  const PosteriorTopRow lower =
      ComputePlannerCalibrations({"despot"}, ObjectRuns(), options)[0].calibration.top[3];
  EXPECT_EQ(lower.objects, 1);
  EXPECT_NEAR(lower.mean_p, 0.85, 1e-12);
  options.top_p = 1.5;
  EXPECT_THROW(ComputePlannerCalibrations({"despot"}, ObjectRuns(), options), InputError);
  std::vector<PlannerRun> bad = ObjectRuns();
  bad[1].records.pairs[0].views = -1;
  EXPECT_THROW(ComputePlannerCalibrations({"despot"}, bad), InputError);
}

TEST(PosteriorObjects, FilesByHand) {
  const std::vector<ReportFile> files =
      PosteriorCalibrationFiles(ComputePlannerCalibrations({"despot"}, ObjectRuns()), "test");
  ASSERT_EQ(files.size(), 5u);
  // The pair columns as before, the object ones after them.
  EXPECT_NE(files[0].bytes.find("\ndespot,0.9,1,13,2,0.952308,0.230769,"), std::string::npos)
      << files[0].bytes;
  EXPECT_NE(files[0].bytes.find(",3,0.946667,0.666667,"), std::string::npos) << files[0].bytes;
  EXPECT_EQ(files[3].name, "posterior_reliability_by_views.csv");
  EXPECT_EQ(files[3].bytes.rfind("planner,views,bin_lower,bin_upper,pairs,runs,objects,"
                                 "object_mean_p,object_frequency,object_ci_lower,object_ci_upper\n",
                                 0),
            0u);
  EXPECT_NE(files[3].bytes.find("\ndespot,3+,0.9,1,10,1,1,0.95,0,0,"), std::string::npos)
      << files[3].bytes;
  EXPECT_NE(files[3].bytes.find("\nall,1,0.9,1,2,2,2,0.945,1,"), std::string::npos)
      << files[3].bytes;
  // 2 calibrations x 4 groups x 10 bins, and the header.
  EXPECT_EQ(std::count(files[3].bytes.begin(), files[3].bytes.end(), '\n'), 81);
  EXPECT_EQ(files[4].name, "posterior_top_by_views.csv");
  EXPECT_EQ(files[4].bytes.rfind("planner,views,min_p,objects,wrong,expected_wrong,", 0), 0u);
  EXPECT_NE(files[4].bytes.find("\ndespot,3+,0.9,1,1,0.05,0.95,0,0,"), std::string::npos)
      << files[4].bytes;
  EXPECT_NE(files[4].bytes.find(",overconfident\n"), std::string::npos) << files[4].bytes;
  EXPECT_NE(files[4].bytes.find("\nall,0,0.9,0,0,0,0,0,0,0,no objects\n"), std::string::npos)
      << files[4].bytes;
  EXPECT_EQ(std::count(files[4].bytes.begin(), files[4].bytes.end(), '\n'), 9);
  const std::string md = PosteriorTopMarkdown(ComputePlannerCalibrations({"despot"}, ObjectRuns()));
  EXPECT_NE(md.find("## Posterior at P >= 0.9, per object, by views fused"), std::string::npos);
  EXPECT_NE(md.find("| despot | 3+ | 1 | 1 | 0.05 | 0.9500 | 0.0000 [0.0000, 0.7935] | "
                    "overconfident |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| despot | 0 | 0 | 0 | - | - | - | no objects |"), std::string::npos) << md;
}

// A trace built by hand: object 0 fused at view 10 (the first look), then
// at a fresh view 11; a repeat at 11 not fused (seen_view), and 10 fused
// again (fused_again): 1, 2, 2, 2. Object 1: no reading, then fused at 20,
// then 20 again and an impossible reading at 21: 0, 1, 1, 1. Object 2 (the
// green block) cannot be the target: no pairs.
TEST(PosteriorObjects, ViewsFromATraceByHand) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  using planner::LookOutcome;
  const planner::ObjectSearchModel model = MakeNoisyBoxModel();
  const planner::SearchState s =
      MakeState({{kPinkBlue, {5, 3, 0}}, {kYellowBlue, {5, 12, 0}}, {kGreen, {9, 8, 0}}});
  const auto look = [](std::vector<planner::ViewKey> keys, std::vector<LookOutcome> outcomes) {
    planner::LookRecord r;
    r.view_keys = std::move(keys);
    r.outcomes = std::move(outcomes);
    return r;
  };
  planner::EpisodeResult e;
  e.first_look =
      look({10, 20, 30}, {LookOutcome::kFused, LookOutcome::kNoReading, LookOutcome::kNotInDoubt});
  const std::vector<planner::LookRecord> looks = {
      look({11, 20, 30}, {LookOutcome::kFused, LookOutcome::kFused, LookOutcome::kNotInDoubt}),
      look({11, 20, 30},
           {LookOutcome::kSeenView, LookOutcome::kFusedAgain, LookOutcome::kNotInDoubt}),
      look({10, 21, 30},
           {LookOutcome::kFusedAgain, LookOutcome::kImpossible, LookOutcome::kNotInDoubt}),
      {}};  // the last step's declaration: no look after it
  for (std::size_t k = 0; k < looks.size(); ++k) {
    planner::TraceStep step;
    step.step = static_cast<int>(k);
    step.world_before = s;
    step.p_target_before = {0.6, 0.3, 0.0};
    step.look = looks[k];
    step.action.kind = planner::ActionKind::kMoveInside;
    e.trace.push_back(step);
  }
  PosteriorRecords records;
  AddEpisode(model, e, &records);
  ASSERT_EQ(records.pairs.size(), 8u);
  const int views[4][2] = {{1, 0}, {2, 1}, {2, 1}, {2, 1}};
  for (std::size_t k = 0; k < records.pairs.size(); ++k) {
    const PosteriorPair& pair = records.pairs[k];
    EXPECT_EQ(pair.object, static_cast<int>(k % 2)) << k;
    EXPECT_EQ(pair.views, views[k / 2][k % 2]) << k;
    EXPECT_EQ(pair.target, k % 2 == 0) << k;
  }
}

// A declaration is right or wrong by the world before it, not by its
// reward: under other rewards, and with each step's reward left at 0, the
// records say which declarations were right.
TEST(PosteriorObjects, DeclarationsAreJudgedByTheWorld) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  planner::ObjectSearchOptions options;
  options.rewards.find_correct = 30.0;
  options.rewards.none_wrong = -1000.0;
  const planner::ObjectSearchModel model = MakeModel(options);
  const planner::SearchState with =
      MakeState({{kPinkBlue, {5, 3, 0}}, {kYellowBlue, {5, 12, 0}}, {kGreen, {9, 8, 0}}});
  const planner::SearchState without =
      MakeState({{kYellowBlue, {5, 3, 0}}, {kYellowBlue, {5, 12, 0}}, {kGreen, {9, 8, 0}}});
  ASSERT_TRUE(model.IsMovable(with, 0));
  ASSERT_TRUE(model.IsMovable(with, 1));
  planner::EpisodeResult e;
  const std::pair<planner::SearchState, planner::SearchAction> steps[] = {
      {with, planner::DeclareFind(0)},
      {with, planner::DeclareFind(1)},
      {with, planner::DeclareNone()},
      {without, planner::DeclareNone()}};
  for (const auto& [world, action] : steps) {
    planner::TraceStep step;
    step.world_before = world;
    step.p_target_before = {0.6, 0.3, 0.0};
    step.action = action;
    step.reward = 0.0;
    e.trace.push_back(step);
  }
  PosteriorRecords records;
  AddEpisode(model, e, &records);
  ASSERT_EQ(records.declarations.size(), 4u);
  const bool none[4] = {false, false, true, true}, correct[4] = {true, false, false, true};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(records.declarations[k].none, none[k]) << k;
    EXPECT_EQ(records.declarations[k].correct, correct[k]) << k;
  }
}

// A real traced episode: the greedy moves the boxes to fresh views, so the
// pink_blue's views rise from its first look's one, never fall, and never
// outrun the looks.
TEST(PosteriorObjects, ViewsOfATracedEpisode) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const planner::ObjectSearchModel model = MakeNoisyBoxModel();
  const planner::SearchState s =
      MakeState({{kPinkBlue, {5, 3, 0}}, {kYellowBlue, {5, 12, 0}}, {kGreen, {9, 8, 0}}});
  planner::GreedyPolicy greedy(model);
  planner::FixedObservationSource source({{kPinkBlue, kYellowBlue, kGreen}});
  planner::EpisodeOptions options;
  options.record_trace = true;
  const planner::EpisodeResult e = planner::RunEpisode(model, s, greedy, source, 1, options);
  PosteriorRecords records;
  AddEpisode(model, e, &records);
  ASSERT_EQ(records.pairs.size(), 2 * e.trace.size());
  ASSERT_GE(e.trace.size(), 2u);
  int last[2] = {0, 0};
  for (std::size_t k = 0; k < records.pairs.size(); ++k) {
    const PosteriorPair& pair = records.pairs[k];
    const int o = static_cast<int>(k % 2);
    EXPECT_EQ(pair.object, o);
    if (k < 2) {
      EXPECT_EQ(pair.views, 1) << k;  // the first look, fused
    }
    EXPECT_GE(pair.views, last[o]) << k;
    EXPECT_LE(pair.views, static_cast<int>(k / 2) + 1) << k;
    last[o] = pair.views;
  }
  EXPECT_GE(last[0], 2);
}

// Table I in perception mode: table1.md ends with the top rows, and the
// views files come with the others; in table mode neither.
TEST(PosteriorObjects, TableOneMarkdownHoldsTheTopRows) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const TableOneScenario scenario = testing::HiddenScenario();
  TableOneOptions options;
  options.planners = {"greedy"};
  options.runs = 3;
  options.threads = 1;
  for (const char* mode : {"table", "perception"}) {
    options.mode = mode;
    const TableOneResult result =
        RunTableOne(core::Catalog::Default(), core::Shelf{}, NoisyBoxTable(), {scenario}, options,
                    {}, [](const planner::ObjectSearchModel&) {
                      return std::make_unique<planner::TableObservationSource>();
                    });
    const std::vector<ReportFile> files = TableOneFiles(result, "builtin:noisy");
    ASSERT_EQ(files.front().name, "table1.md");
    const bool perception = std::string(mode) == "perception";
    const std::string& md = files.front().bytes;
    EXPECT_EQ(md.find("## Posterior at P >= 0.9, per object, by views fused") != std::string::npos,
              perception)
        << mode;
    int views_files = 0;
    for (const ReportFile& f : files) {
      if (f.name == "posterior_reliability_by_views.csv" || f.name == "posterior_top_by_views.csv")
        ++views_files;
    }
    EXPECT_EQ(views_files, perception ? 2 : 0) << mode;
    if (perception) {
      EXPECT_NE(md.find("| greedy | 1 |"), std::string::npos) << md;
      EXPECT_NE(md.find("| all | 3+ |"), std::string::npos) << md;
    }
  }
}

}  // namespace
}  // namespace actsee::evaluate
