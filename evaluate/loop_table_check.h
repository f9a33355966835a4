// The table checked against the loop's own looks. The planner's look model
// says that the first look at a view of an object of true type t,
// orientation theta, observation cell c reads t' with the table row's
// p(t' | t, theta, c): the classifier's vector at a view is a Dirichlet(a p)
// draw, so its mean over views is the row. `evaluate tables` checks the
// rows on random scenes; this checks them on the views the planner makes,
// from the traces of the benchmark's perception runs: per row, the mean
// classifier vector of the first look at each view against the row, with a
// 95% interval of the difference in p(correct) clustered by run (the views
// of one run share its scene and its looks: they are not independent).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluate/report_directory.h"
#include "evaluate/stats.h"
#include "planner/episode.h"
#include "planner/object_search.h"
#include "planner/observation_table.h"

namespace actsee::evaluate {

// The first look at one view of one object: where it is in the table and
// what the classifier said.
struct LoopLook {
  int look = 0;        // which look of the episode (0: before the first action)
  int object = 0;      // the tracked object
  int table_type = 0;  // its true type, as a table index
  int theta = 0;       // its orientation level (the table's theta axis)
  int cell = 0;        // its observation cell at its true type
  // The outcome vector over the table's num_types() + 1 outcomes: the
  // classifier's distribution mapped onto the table's types, 0 for "not
  // seen", when a cluster was matched; one-hot "not seen" when none was.
  std::vector<double> x;
};

// The records of one episode's trace (EpisodeOptions::record_trace), run
// from `truth`: one LoopLook per first look at each distinct (object,
// ViewKeyOf) while the object is on the shelf, in the order of the looks
// (first_look, then each step's), appended to *looks. A look gives no
// record when the source has no classifier distribution (the table-sampled
// source: its p_type is empty), and an object gives none at a look whose
// reading is kNoReading (a cluster the perception source suspects of being
// a merge of two objects, whose reading it throws away, or an object off the
// shelf) or a table type without a distribution; such a look does not
// count as the view's first, as the belief does not remember it. Merges
// the robot does not detect cannot be told from the trace and stay in.
// @throws InputError when a distribution has not one entry per catalog type
// or no mass on the table's types.
void AddLoopLooks(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                  const planner::EpisodeResult& episode, std::vector<LoopLook>* looks);

struct LoopTableCheckOptions {
  int min_views = 10;  // a row is checked with at least this many views
  // A view is far from its row when x[w] > far_threshold, w the row's worst
  // wrong outcome (LoopTableRow::far_outcome). In (0, 1).
  double far_threshold = 0.3;
  bool IsValid(std::string* why) const;
};

// The options as table1.json's settings.loop_check and a shard's options
// record them ({"min_views", "far_threshold"}), and their reader, which
// `actsee benchmark merge` uses. @throws nlohmann::json::exception for a
// missing or mistyped key (the caller names the file).
nlohmann::json LoopCheckJson(const LoopTableCheckOptions& options);
LoopTableCheckOptions LoopCheckOptionsOf(const nlohmann::json& j);

// One table row (or one true type, pooled over all its views) checked.
struct LoopTableRow {
  int table_type = 0;
  int theta = -1;  // -1 (with cell) for a type pooled over its rows
  int cell = -1;
  std::size_t row_index = 0;  // ObservationTable::RowIndex (a type: its first row)
  long long views = 0;
  long long runs = 0;  // distinct runs among the views
  // Distinct scenes among them (LoopLookRun::scene): the runs of one case
  // share its scene, so a row seen in many runs of few scenes speaks for
  // those scenes.
  long long scenes = 0;
  std::vector<double> loop;     // mean outcome vector over the views
  std::vector<double> table;    // the row (a type: the views-weighted mean of its rows)
  double loop_p_correct = 0.0;  // loop[table_type]
  double table_p_correct = 0.0;
  double difference = 0.0;  // loop_p_correct - table_p_correct
  // 95% interval of the difference, clustered by run: the ratio estimator
  // over run totals (sum over a run's views of x[t] - p[t], over its views),
  // its variance R / (R - 1) sum_r (Y_r - d N_r)^2 / N^2 with Student's t of
  // R - 1 degrees of freedom; its standard error never below the one the
  // table's look model gives views drawn independently (each view's x a
  // Dirichlet(a p) draw of its row: variance p[t] (1 - p[t]) / (a + 1), a the
  // row's concentration), so that views that all read alike (one-hot "not
  // seen") do not make a zero-width interval. With one run nothing is
  // known: [-1, 1].
  Interval interval;
  bool disagrees = false;  // the interval excludes 0
  int worst_outcome = 0;   // the outcome of largest |loop - table| (lowest index on ties)
  // The views far from the row (the look model's tail): w = far_outcome is
  // the row's worst wrong outcome, the outcome other than the true type
  // (not_seen included) of largest table probability (lowest index on
  // ties; a type: of its views-weighted mean row).
  int far_outcome = 0;
  long long loop_far = 0;        // views whose x[w] > far_threshold
  double loop_share_far = 0.0;   // loop_far / views
  double model_share_far = 0.0;  // mean over the views of LookModelFarShare(a, p[w], threshold)
  // loop_share_far / model_share_far; +infinity when the model gives 0 and
  // the loop does not, NaN (an empty CSV field) when both are 0.
  double far_ratio = 0.0;
};

struct LoopTableCheck {
  std::string planner;
  double far_threshold = 0.3;       // LoopTableCheckOptions::far_threshold
  long long views = 0;              // every record, checked rows or not
  std::vector<LoopTableRow> rows;   // rows with >= min_views views, by table index
  std::vector<LoopTableRow> types;  // per true type with any view, by table index
};

// One run's records and the planner that ran it (an index into `planners`).
struct LoopLookRun {
  std::size_t planner = 0;
  std::vector<LoopLook> looks;
  std::size_t scene = 0;  // which scene it ran on (a scenario file or random scene)
};

// One check per planner, in the order of `planners`, then "all" over every
// run; each run is its own cluster (its index in `runs`), and its scene is
// counted (LoopTableRow::scenes), not clustered on.
// @throws InputError for invalid options, a run whose planner is not one of
// `planners`, or a record outside the table (naming run and record).
std::vector<LoopTableCheck> ComputeLoopTableChecks(const planner::ObservationTable& table,
                                                   const std::vector<std::string>& planners,
                                                   const std::vector<LoopLookRun>& runs,
                                                   const LoopTableCheckOptions& options = {});

// loop_table_check.csv: a header, then per check (planner) its rows, then
// its types (scope "type", theta and cell empty). The far columns
// (far_threshold, far_outcome, loop_far, loop_share_far, model_share_far,
// far_ratio: empty when both shares are 0, "inf" when only the model's is)
// come last.
std::string LoopTableCheckCsv(const planner::ObservationTable& table,
                              const std::vector<LoopTableCheck>& checks);

// The section of table1.md (and so of the pipeline's summary.md): how many
// rows of the pooled check ("all", the last) were checked, how many
// disagree, and the worst five of those by |difference|; then the views far
// from their row over the pooled check's rows, loop against the look model,
// and the five rows of largest loop_share_far - model_share_far.
std::string LoopTableCheckMarkdown(const planner::ObservationTable& table,
                                   const std::vector<LoopTableCheck>& checks,
                                   const LoopTableCheckOptions& options = {});

}  // namespace actsee::evaluate
