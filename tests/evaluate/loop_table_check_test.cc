// Tests of evaluate/loop_table_check.h: per-row checks on a hand-built table
// and records whose answer is worked out by hand (a row the loop matches, a
// row shifted over many runs, a row whose shift is one run's), the records a
// traced episode gives, bad input, the CSV and summary section, and the file
// in Table I's perception mode across thread counts and shards.
#include "evaluate/loop_table_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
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

// Types a and b, 2 orientations, 2 cells each (rows 0..3 of a, 4..7 of b),
// with concentration 1000: the look model's spread of a view (p (1 - p) /
// 1001) is far below the runs' own, so the intervals are the runs'.
planner::ObservationTable HandTable() {
  planner::ObservationTable table({"a", "b"}, 2, 2);
  table.SetRow(0, 0, 0, {0.7f, 0.2f, 0.1f});
  table.SetRow(0, 0, 1, {0.5f, 0.2f, 0.3f});
  table.SetRow(1, 0, 0, {0.1f, 0.8f, 0.1f});
  table.SetRow(1, 1, 1, {0.2f, 0.7f, 0.1f});
  return planner::testing::WithConcentration(table, 1000.0f);
}

// The table's own row (floats) as an outcome vector.
std::vector<double> RowOf(const planner::ObservationTable& table, int t, int theta, int cell) {
  const float* p = table.Row(t, theta, cell);
  return std::vector<double>(p, p + table.row_size());
}

// 40 runs, even ones of planner 0, odd ones of planner 1:
//   a/0/0 (row 0, p(correct) 0.7): 2 views a run, x_a 0.8 and 0.7 in runs r % 4 < 2,
//     0.6 and 0.7 in the others: the loop equals the table, the runs scatter around it;
//   a/0/1 (row 1, 0.5): 3 views a run, x = [v, 0.1, 0.9 - v], v = 0.7 + 0.1 (r % 3):
//     shifted by about +0.3 in every run;
//   b/0/0 (row 4, 0.8): runs 0..19, 10 views each, the row itself except run 0's,
//     [0.3, 0.5, 0.2]: a shift of -0.015 that is all one run's;
//   b/1/1 (row 7): runs 0..8, one view each: 9 views, under min_views;
// run r on scene r % 5.
std::vector<LoopLookRun> HandRuns(const planner::ObservationTable& table) {
  std::vector<LoopLookRun> runs(40);
  for (int r = 0; r < 40; ++r) {
    LoopLookRun& run = runs[static_cast<std::size_t>(r)];
    run.planner = static_cast<std::size_t>(r % 2);
    run.scene = static_cast<std::size_t>(r % 5);
    const double first = r % 4 < 2 ? 0.8 : 0.6;
    for (double a : {first, 0.7}) run.looks.push_back({0, 0, 0, 0, 0, {a, 0.9 - a, 0.1}});
    const double v = 0.7 + 0.1 * (r % 3);
    for (int k = 0; k < 3; ++k) run.looks.push_back({k, 1, 0, 0, 1, {v, 0.1, 0.9 - v}});
    if (r < 20) {
      for (int k = 0; k < 10; ++k) {
        run.looks.push_back(
            {k, 2, 1, 0, 0, r == 0 ? std::vector<double>{0.3, 0.5, 0.2} : RowOf(table, 1, 0, 0)});
      }
    }
    if (r < 9) run.looks.push_back({0, 3, 1, 1, 1, RowOf(table, 1, 1, 1)});
  }
  return runs;
}

const LoopTableRow* Find(const std::vector<LoopTableRow>& rows, std::size_t index) {
  for (const LoopTableRow& r : rows) {
    if (r.row_index == index) return &r;
  }
  return nullptr;
}

TEST(LoopTableCheck, RowsByHand) {
  const planner::ObservationTable table = HandTable();
  const std::vector<LoopTableCheck> checks =
      ComputeLoopTableChecks(table, {"p0", "p1"}, HandRuns(table));
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_EQ(checks[0].planner, "p0");
  EXPECT_EQ(checks[2].planner, "all");
  const LoopTableCheck& all = checks[2];
  EXPECT_EQ(all.views, 40 * 5 + 200 + 9);
  // Rows with at least 10 views, by table index: row 7 (9 views) is left out.
  ASSERT_EQ(all.rows.size(), 3u);
  EXPECT_EQ(all.rows[0].row_index, 0u);
  EXPECT_EQ(all.rows[1].row_index, 1u);
  EXPECT_EQ(all.rows[2].row_index, 4u);

  // The loop equals the table: run totals of x_a - p_a are +-0.1, balanced.
  const LoopTableRow& equal = all.rows[0];
  EXPECT_EQ(equal.views, 80);
  EXPECT_EQ(equal.runs, 40);
  EXPECT_NEAR(equal.loop_p_correct, 0.7, 1e-9);
  EXPECT_NEAR(equal.table_p_correct, 0.7f, 1e-12);
  EXPECT_NEAR(equal.difference, 0.0, 1e-6);  // the table holds floats
  const double equal_half = StudentT975(39) * std::sqrt(40.0 / 39.0 * 40 * 0.01) / 80;
  EXPECT_NEAR(equal.interval.upper, equal_half, 1e-6);
  EXPECT_NEAR(equal.interval.lower, -equal_half, 1e-6);
  EXPECT_FALSE(equal.disagrees);

  // Shifted in every run: v averages (14 * 0.7 + 13 * 0.8 + 13 * 0.9) / 40.
  const LoopTableRow& shifted = all.rows[1];
  EXPECT_EQ(shifted.views, 120);
  EXPECT_NEAR(shifted.loop_p_correct, 31.9 / 40, 1e-9);
  EXPECT_NEAR(shifted.difference, 31.9 / 40 - 0.5, 1e-6);
  EXPECT_TRUE(shifted.disagrees);
  EXPECT_GT(shifted.interval.lower, 0.2);
  EXPECT_EQ(shifted.worst_outcome, 0);  // a: +0.30; not seen -0.20, b -0.10
  ASSERT_EQ(shifted.loop.size(), 3u);
  EXPECT_NEAR(shifted.loop[1], 0.1, 1e-9);
  EXPECT_NEAR(shifted.table[2], 0.3f, 1e-12);

  // One run's shift among 20 runs of 10 views: the ratio estimator's
  // standard error is the shift itself (0.015), so the run-clustered
  // interval holds 0, where one over the 200 views as if independent would not.
  const LoopTableRow& one_run = all.rows[2];
  EXPECT_EQ(one_run.views, 200);
  EXPECT_EQ(one_run.runs, 20);
  EXPECT_NEAR(one_run.difference, -0.015, 1e-6);
  const double half = StudentT975(19) * 0.015;
  EXPECT_NEAR(one_run.interval.lower, -0.015 - half, 1e-6);
  EXPECT_NEAR(one_run.interval.upper, -0.015 + half, 1e-6);
  EXPECT_FALSE(one_run.disagrees);
  EXPECT_EQ(one_run.worst_outcome, 1);  // b -0.015; a +0.010, not seen +0.005
  {
    double sum = 0.0, squares = 0.0;
    std::vector<double> y;
    for (const LoopLookRun& run : HandRuns(table)) {
      for (const LoopLook& l : run.looks) {
        if (l.table_type == 1 && l.theta == 0) y.push_back(l.x[1] - table.Row(1, 0, 0)[1]);
      }
    }
    for (double v : y) sum += v;
    const double mean = sum / y.size();
    for (double v : y) squares += (v - mean) * (v - mean);
    const double per_view = 1.96 * std::sqrt(squares / (y.size() - 1) / y.size());
    EXPECT_LT(mean + per_view, 0.0) << "a per-view interval would flag the row";
  }

  // Per planner: planner 1 has the odd runs only, none of them run 0, so its
  // b/0/0 row is the table exactly; planner 0 has the one shifted run.
  const LoopTableRow* p1 = Find(checks[1].rows, 4);
  ASSERT_NE(p1, nullptr);
  EXPECT_EQ(p1->runs, 10);
  EXPECT_NEAR(p1->difference, 0.0, 1e-12);
  EXPECT_FALSE(p1->disagrees);
  const LoopTableRow* p0 = Find(checks[0].rows, 4);
  ASSERT_NE(p0, nullptr);
  EXPECT_NEAR(p0->difference, -0.03, 1e-6);
  EXPECT_EQ(Find(checks[0].rows, 0)->views, 40);

  // Pooled per type, views-weighted, every view (row 7's too).
  ASSERT_EQ(all.types.size(), 2u);
  EXPECT_EQ(all.types[0].views, 200);
  EXPECT_NEAR(all.types[0].loop_p_correct, (0.7 * 80 + 31.9 / 40 * 120) / 200, 1e-9);
  EXPECT_NEAR(all.types[0].table_p_correct, (0.7 * 80 + 0.5 * 120) / 200, 1e-6);
  EXPECT_TRUE(all.types[0].disagrees);
  EXPECT_EQ(all.types[1].views, 209);
  EXPECT_EQ(all.types[1].runs, 20);
  EXPECT_EQ(all.types[1].row_index, 4u);

  // min_views 9 checks row 7 too, from 9 runs.
  LoopTableCheckOptions nine;
  nine.min_views = 9;
  const auto with_nine = ComputeLoopTableChecks(table, {"p0", "p1"}, HandRuns(table), nine);
  ASSERT_EQ(with_nine[2].rows.size(), 4u);
  EXPECT_EQ(with_nine[2].rows[3].row_index, 7u);
  EXPECT_EQ(with_nine[2].rows[3].runs, 9);
  EXPECT_EQ(with_nine[2].rows[3].scenes, 5);  // runs 0..8 on scenes 0..4
  EXPECT_EQ(equal.scenes, 5);
}

TEST(LoopTableCheck, OneRunSaysNothing) {
  const planner::ObservationTable table = HandTable();
  std::vector<LoopLookRun> runs(1);
  for (int k = 0; k < 12; ++k) runs[0].looks.push_back({k, 0, 0, 0, 1, {1.0, 0.0, 0.0}});
  const LoopTableRow r = ComputeLoopTableChecks(table, {"p"}, runs)[1].rows.at(0);
  EXPECT_NEAR(r.difference, 0.5, 1e-9);
  EXPECT_EQ(r.interval.lower, -1.0);
  EXPECT_EQ(r.interval.upper, 1.0);
  EXPECT_FALSE(r.disagrees);
}

// Views that all read alike have no spread of their own: the interval is
// the table's look model's (with a = 0, p (1 - p) a view), not zero wide.
TEST(LoopTableCheck, AlikeViewsGetTheLookModelsSpread) {
  planner::ObservationTable table = HandTable();
  table.SetRow(0, 1, 0, {0.03f, 0.02f, 0.95f});
  table.SetConcentration(0, 1, 0, 0.0f);
  std::vector<LoopLookRun> runs(15);
  for (LoopLookRun& run : runs) run.looks.push_back({0, 0, 0, 1, 0, {0.0, 0.0, 1.0}});
  const LoopTableRow r = ComputeLoopTableChecks(table, {"p"}, runs)[1].rows.at(0);
  EXPECT_NEAR(r.difference, -0.03, 1e-6);
  const double p = 0.03f;
  const double half = StudentT975(14) * std::sqrt(15 * p * (1 - p)) / 15;
  EXPECT_NEAR(r.interval.lower, r.difference - half, 1e-9);
  EXPECT_NEAR(r.interval.upper, r.difference + half, 1e-9);
  EXPECT_FALSE(r.disagrees);
  // With a = 1000 the same views do disagree: 15 not-seens are then evidence.
  table.SetConcentration(0, 1, 0, 1000.0f);
  EXPECT_TRUE(ComputeLoopTableChecks(table, {"p"}, runs)[1].rows.at(0).disagrees);
}

TEST(LoopTableCheck, RefusesRecordsOutsideTheTable) {
  const planner::ObservationTable table = HandTable();
  const auto refused = [&](std::vector<LoopLookRun> runs, const std::string& field) {
    try {
      ComputeLoopTableChecks(table, {"p0", "p1"}, runs);
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  std::vector<LoopLookRun> runs = HandRuns(table);
  runs[3].looks[1].cell = 2;
  refused(runs, "runs[3].looks[1].cell");
  runs = HandRuns(table);
  runs[5].looks[0].theta = 2;
  refused(runs, "runs[5].looks[0].theta");
  runs = HandRuns(table);
  runs[0].looks[2].x.pop_back();
  refused(runs, "runs[0].looks[2].x");
  runs = HandRuns(table);
  runs[0].looks[2].x = {0.5, 0.5, 0.5};
  refused(runs, "runs[0].looks[2].x");
  runs = HandRuns(table);
  runs[7].planner = 2;
  refused(runs, "runs[7].planner");
  LoopTableCheckOptions bad;
  bad.min_views = 0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("min_views"), std::string::npos);
  EXPECT_THROW(ComputeLoopTableChecks(table, {"p0", "p1"}, HandRuns(table), bad), InputError);
}

TEST(LoopTableCheck, CsvAndSection) {
  const planner::ObservationTable table = HandTable();
  const std::vector<LoopTableCheck> checks =
      ComputeLoopTableChecks(table, {"p0", "p1"}, HandRuns(table));
  const std::string csv = LoopTableCheckCsv(table, checks);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(
      line,
      "planner,scope,true_type,theta,cell,cell_label,row_index,views,runs,scenes,loop_p_correct,"
      "table_p_correct,difference,ci_lower,ci_upper,disagrees,worst_outcome,loop_p_worst,"
      "table_p_worst,loop_p_a,loop_p_b,loop_p_not_seen,table_p_a,table_p_b,table_p_not_seen,"
      "far_threshold,far_outcome,loop_far,loop_share_far,model_share_far,far_ratio");
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  // p0 and p1: 3 rows and 2 types each; all: the same.
  ASSERT_EQ(lines.size(), 15u);
  EXPECT_EQ(lines[0].rfind("p0,row,a,0,0,o0,0,40,20,5,", 0), 0u) << lines[0];
  EXPECT_EQ(lines[3].rfind("p0,type,a,,,,,", 0), 0u) << lines[3];
  EXPECT_EQ(lines[11].rfind("all,row,a,0,1,o1,1,120,40,5,0.7975,0.5,0.2975,", 0), 0u) << lines[11];
  EXPECT_NE(lines[11].find(",1,a,0.7975,0.5,0.7975,0.1,0.1025,0.5,0.2,0.3"), std::string::npos)
      << lines[11];
  EXPECT_EQ(lines[12].rfind("all,row,b,0,0,o0,4,200,20,5,0.785,0.8,-0.015,", 0), 0u) << lines[12];
  EXPECT_NE(lines[12].find(",0,b,"), std::string::npos) << lines[12];  // not flagged

  const std::string md = LoopTableCheckMarkdown(table, checks);
  EXPECT_NE(md.find("## The table in the loop"), std::string::npos);
  EXPECT_NE(md.find("3 rows with at least 10 views checked (400 of 409 views), 1 disagree"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a | 0 | o1 | 120 | 40 (5) | 0.798 | 0.500 | +0.298 ["), std::string::npos)
      << md;
  EXPECT_NE(md.find("p(a) 0.798 vs 0.500"), std::string::npos) << md;
  // No disagreement: the counts and no table.
  std::vector<LoopLookRun> equal_only = HandRuns(table);
  for (LoopLookRun& run : equal_only) run.looks.resize(2);
  const std::string quiet =
      LoopTableCheckMarkdown(table, ComputeLoopTableChecks(table, {"p0", "p1"}, equal_only));
  EXPECT_NE(quiet.find("1 rows with at least 10 views checked (80 of 80 views), 0 disagree"),
            std::string::npos)
      << quiet;
  EXPECT_EQ(quiet.find("| runs (scenes)"), std::string::npos);  // no disagreeing rows' table
  EXPECT_NE(md.find("| runs (scenes)"), std::string::npos);
  EXPECT_NE(quiet.find("Views far from their row (x[w] > 0.3"), std::string::npos) << quiet;
}

// A traced episode's first looks: one record per (object, view) while the
// object is on the shelf, at the look that first saw the view, where the
// object is in the table, and the source's vector as its outcomes.
void CheckRecordsOfATracedEpisode(const planner::ObjectSearchModel& model) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const planner::SearchState truth = HiddenTarget();
  planner::GreedyPolicy greedy(model);
  testing::RowVectorSource source;
  planner::EpisodeOptions options;
  options.record_trace = true;
  const planner::EpisodeResult e = planner::RunEpisode(model, truth, greedy, source, 3, options);
  ASSERT_GE(e.trace.size(), 2u);
  std::vector<LoopLook> looks;
  AddLoopLooks(model, truth, e, &looks);
  ASSERT_FALSE(looks.empty());

  // The looks in order, each with its world, as the loop saw them.
  std::vector<std::pair<const planner::LookRecord*, planner::SearchState>> seen = {
      {&e.first_look, truth}};
  for (const planner::TraceStep& step : e.trace) {
    if (step.look.readings.empty()) continue;
    planner::SearchState world = step.world_before;
    double reward = 0.0;
    model.Apply(world, step.action, &reward);
    seen.emplace_back(&step.look, world);
  }
  std::set<std::pair<int, planner::ViewKey>> views;
  std::size_t next = 0;
  bool moved_view = false;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const planner::LookRecord& look = *seen[k].first;
    const planner::SearchState& world = seen[k].second;
    for (int o = 0; o < world.num_objects; ++o) {
      if (!world.objects[o].present || look.readings[o] == planner::kNoReading) continue;
      if (!views.insert({o, look.view_keys[o]}).second) continue;
      // A view not seen before: the next record is its.
      ASSERT_LT(next, looks.size());
      const LoopLook& r = looks[next++];
      EXPECT_EQ(r.look, static_cast<int>(k));
      EXPECT_EQ(r.object, o);
      if (k > 0) moved_view = true;
      const planner::TrackedObject& t = world.objects[o];
      EXPECT_EQ(r.table_type, model.TableType(t.type));
      EXPECT_EQ(r.theta, t.k);
      EXPECT_EQ(r.cell, look.cells[o]);
      EXPECT_EQ(r.cell, model.ObservationCell(world, o, t.type));
      const float* row = model.table().Row(r.table_type, r.theta, r.cell);
      const int n = model.table().num_types();
      double types = 0.0;  // the row's floats over the types, in double: what x is scaled by
      for (int u = 0; u < n; ++u) types += row[u];
      ASSERT_EQ(r.x.size(), static_cast<std::size_t>(n + 1));
      for (int u = 0; u <= n; ++u) {
        const double want = look.readings[o] == planner::kNotSeen ? (u == n ? 1.0 : 0.0)
                                                                  : (u == n ? 0.0 : row[u] / types);
        EXPECT_NEAR(r.x[u], want, 1e-12) << "look " << k << " object " << o << " outcome " << u;
      }
    }
  }
  EXPECT_EQ(next, looks.size());
  EXPECT_TRUE(moved_view) << "no look after a move saw a new view";

  // The table-sampled source has no classifier: no records.
  greedy.Reseed(1);
  const planner::EpisodeResult plain = planner::RunEpisode(model, truth, greedy, 3, options);
  std::vector<LoopLook> none;
  AddLoopLooks(model, truth, plain, &none);
  EXPECT_TRUE(none.empty());

  // A distribution that is not one per catalog type is refused, naming the look.
  planner::EpisodeResult spoiled = e;
  spoiled.first_look.p_type[0].resize(2);
  try {
    std::vector<LoopLook> out;
    AddLoopLooks(model, truth, spoiled, &out);
    FAIL() << "a short p_type accepted";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("look 0, object 0: p_type has 2 entries"),
              std::string::npos)
        << ex.what();
  }
}

TEST(LoopTableCheck, RecordsOfATracedEpisode) {
  CheckRecordsOfATracedEpisode(planner::testing::MakeNoisyBoxModel());
}

// The same with the table's types in the reverse of the catalog's order: the
// classifier's vector (over catalog types) is mapped onto the table's.
TEST(LoopTableCheck, RecordsMapCatalogTypesOntoTheTables) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const planner::ObservationTable in_order = NoisyBoxTable();
  const int n = in_order.num_types();
  std::vector<std::string> names(in_order.type_names().rbegin(), in_order.type_names().rend());
  std::vector<core::CellScheme> schemes(in_order.schemes().rbegin(), in_order.schemes().rend());
  planner::ObservationTable reversed(names, schemes, in_order.theta_levels(),
                                     in_order.whole_levels(), in_order.region_levels());
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < in_order.theta_levels(); ++k) {
      for (int c = 0; c < in_order.cells(t); ++c) {
        const float* row = in_order.Row(t, k, c);
        std::vector<float> out(static_cast<std::size_t>(n + 1));
        for (int u = 0; u < n; ++u) out[static_cast<std::size_t>(n - 1 - u)] = row[u];
        out[static_cast<std::size_t>(n)] = row[n];
        reversed.SetRow(n - 1 - t, k, c, out);
      }
    }
  }
  const planner::ObjectSearchModel model(core::Catalog::Default(), core::Shelf{}, reversed,
                                         kPinkBlue);
  ASSERT_EQ(model.TableType(kPinkBlue), n - 1);
  CheckRecordsOfATracedEpisode(model);
}

// Table I in perception mode writes loop_table_check.csv and its section of
// table1.md; the bytes are the same for 1 and 2 threads and for 3 shards
// merged; a perception shard without the looks or the table is refused.
TEST(LoopTableCheck, PartOfTableOneAcrossThreadsAndShards) {
  using namespace planner::testing;  // NOLINT: the fixtures' names
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const std::vector<TableOneScenario> scenarios = testing::HiddenAndOpenScenarios();
  TableOneOptions options;
  options.mode = "perception";
  options.planners = {"greedy", "despot"};
  options.policy.despot.max_trials = 50;
  options.runs = 4;
  const auto run = [&](const TableOneOptions& o) {
    return RunTableOne(catalog, shelf, NoisyBoxTable(), scenarios, o, {},
                       [](const planner::ObjectSearchModel&) {
                         return std::make_unique<testing::RowVectorSource>();
                       });
  };
  const auto by_name = [](const std::vector<ReportFile>& files) {
    std::map<std::string, std::string> m;
    for (const ReportFile& f : files) m[f.name] = f.bytes;
    return m;
  };
  options.threads = 2;
  const auto full = by_name(TableOneFiles(run(options), "builtin:noisy"));
  options.threads = 1;
  const auto one = by_name(TableOneFiles(run(options), "builtin:noisy"));
  ASSERT_EQ(full.count("loop_table_check.csv"), 1u);
  const std::string& csv = full.at("loop_table_check.csv");
  EXPECT_EQ(csv, one.at("loop_table_check.csv"));
  EXPECT_EQ(full.at("table1.md"), one.at("table1.md"));
  EXPECT_NE(csv.find("\ngreedy,row,pink_blue,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ndespot,type,yellow_blue,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nall,row,"), std::string::npos) << csv;
  {
    // The pink_blue is on both scenes and looked at in every run: 2 planners
    // x 2 scenes x 4 runs, on 2 scenes.
    const std::size_t at = csv.find("\nall,type,pink_blue,");
    ASSERT_NE(at, std::string::npos);
    std::vector<std::string> cells;
    std::stringstream line(csv.substr(at + 1, csv.find('\n', at + 1) - at - 1));
    for (std::string cell; std::getline(line, cell, ',');) cells.push_back(cell);
    ASSERT_GT(cells.size(), 9u);
    EXPECT_EQ(cells[8], "16");
    EXPECT_EQ(cells[9], "2");
  }
  EXPECT_NE(full.at("table1.md").find("## The table in the loop"), std::string::npos);

  actsee::testing::TempDir dir;
  std::vector<std::string> dirs;
  for (int i = 0; i < 3; ++i) {
    options.shard = {i, 3};
    dirs.push_back(dir.File("s" + std::to_string(i)));
    std::filesystem::create_directories(dirs.back());
    std::ofstream(dirs.back() + "/shard.json")
        << ShardJson(run(options), scenarios, "builtin:noisy", NoisyBoxTable(), {});
  }
  const MergedShards merged = MergeShards(dirs);
  const auto files = by_name(TableOneFiles(merged.result, merged.table_path));
  EXPECT_EQ(files.at("loop_table_check.csv"), csv);
  EXPECT_EQ(files.at("table1.md"), full.at("table1.md"));

  const auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto refused = [&](const std::string& what) {
    try {
      MergeShards(dirs);
      ADD_FAILURE() << "merged: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("shard.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  std::vector<std::string> texts;
  for (const std::string& d : dirs) texts.push_back(read(d + "/shard.json"));
  // A run without its looks.
  {
    std::string text = texts[1];
    const std::size_t at = text.find("\"loop_looks\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "\"loop_lookZ\"");
    std::ofstream(dirs[1] + "/shard.json") << text;
    refused("loop_looks: missing");
    std::ofstream(dirs[1] + "/shard.json") << texts[1];
  }
  // Every shard without the table, or with one that is not the hashed table
  // (the same in each, so that the settings agree).
  for (const bool drop : {true, false}) {
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      nlohmann::json doc = nlohmann::json::parse(texts[k]);
      nlohmann::json& settings = doc.at("settings");
      ASSERT_TRUE(settings.contains("loop_table"));
      if (drop) {
        settings.erase("loop_table");
      } else {
        nlohmann::json& p = settings.at("loop_table").at("probabilities");
        const double first = p.at(0).get<double>(), second = p.at(1).get<double>();
        p.at(0) = second;  // a row that still sums to 1
        p.at(1) = first;
        ASSERT_NE(first, second);
      }
      std::ofstream(dirs[k] + "/shard.json") << doc.dump(1) << "\n";
    }
    refused(drop ? "settings.loop_table: missing"
                 : "settings.loop_table: does not match settings.table_hash");
    for (std::size_t k = 0; k < dirs.size(); ++k)
      std::ofstream(dirs[k] + "/shard.json") << texts[k];
  }
  EXPECT_EQ(
      by_name(TableOneFiles(MergeShards(dirs).result, "builtin:noisy")).at("loop_table_check.csv"),
      csv);

  // A table with confusion groups and weights (format 3.2): its shards carry
  // and hash them, the merge reads them back (SetConfusion's checks), and a
  // changed weight no longer matches the hash; the shards of the table
  // without (above) hold neither key, as before they existed.
  EXPECT_EQ(texts[0].find("confusable_weights"), std::string::npos);
  planner::ObservationTable confused = NoisyBoxTable();
  std::vector<float> eps(static_cast<std::size_t>(confused.num_types()) * confused.theta_levels(),
                         0.0f);
  eps[static_cast<std::size_t>(kPinkBlue) * confused.theta_levels() + 3] = 0.125f;
  std::vector<std::uint8_t> groups(confused.num_types(), 0);
  groups[kPinkBlue] = groups[kYellowBlue] = 1;
  confused.SetConfusion(groups, eps);
  for (int i = 0; i < 3; ++i) {
    options.shard = {i, 3};
    std::ofstream(dirs[i] + "/shard.json")
        << ShardJson(run(options), scenarios, "builtin:noisy", confused, {});
  }
  EXPECT_EQ(
      by_name(TableOneFiles(MergeShards(dirs).result, "builtin:noisy")).at("loop_table_check.csv"),
      csv);
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    nlohmann::json doc = nlohmann::json::parse(read(dirs[k] + "/shard.json"));
    nlohmann::json& table = doc.at("settings").at("loop_table");
    EXPECT_EQ(table.at("confusion_groups").at(kYellowBlue), 1);
    EXPECT_NE(doc.at("settings").at("table_hash"),
              nlohmann::json::parse(texts[k]).at("settings").at("table_hash"));
    table.at("confusable_weights").at(kPinkBlue * confused.theta_levels() + 3) = 0.0625;
    std::ofstream(dirs[k] + "/shard.json") << doc.dump(1) << "\n";
  }
  refused("settings.loop_table: does not match settings.table_hash");
}

}  // namespace
}  // namespace actsee::evaluate
