// The table in the loop: first looks from the traces, per-row means against
// the table with run-clustered intervals, and their CSV and summary section.
#include "evaluate/loop_table_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/look_tail.h"
#include "core/region_occlusion.h"

namespace actsee::evaluate {
namespace {

// The records of one look at the world `world`, its look index `index`.
void AddLook(const planner::ObjectSearchModel& model, const planner::LookRecord& look,
             const planner::SearchState& world, int index,
             std::set<std::pair<int, planner::ViewKey>>* seen, std::vector<LoopLook>* looks) {
  if (look.p_type.empty()) return;  // a source without a classifier
  const planner::ObservationTable& table = model.table();
  const int catalog_types = model.catalog().size();
  for (int o = 0; o < world.num_objects; ++o) {
    const planner::TrackedObject& t = world.objects[o];
    if (!t.present || o >= static_cast<int>(look.readings.size())) continue;
    const int reading = look.readings[o];
    const int table_type = model.TableType(t.type);
    if (reading == planner::kNoReading || table_type < 0) continue;
    const planner::ViewKey key = look.view_keys.at(o);
    ACTSEE_DEMAND(key == model.ViewKeyOf(world, o),
                  "AddLoopLooks: the look's view is not the world's the trace implies");
    if (seen->count({o, key})) continue;
    LoopLook r;
    r.look = index;
    r.object = o;
    r.table_type = table_type;
    r.theta = t.k;
    r.cell = look.cells.at(o);
    r.x.assign(static_cast<std::size_t>(table.row_size()), 0.0);
    if (reading == planner::kNotSeen) {
      r.x.back() = 1.0;
    } else {
      const std::size_t u = static_cast<std::size_t>(o);
      if (u >= look.p_type.size() || look.p_type[u].empty()) continue;
      const std::vector<double>& p = look.p_type[u];
      const std::string where = "look " + std::to_string(index) + ", object " + std::to_string(o);
      if (static_cast<int>(p.size()) != catalog_types) {
        throw InputError("loop table check: " + where + ": p_type has " + std::to_string(p.size()) +
                         " entries, expected one per catalog type (" +
                         std::to_string(catalog_types) + ")");
      }
      double sum = 0.0;
      for (int c = 0; c < catalog_types; ++c) {
        const int tt = model.TableType(c);
        if (tt < 0) continue;  // a catalog type the table does not have
        r.x[static_cast<std::size_t>(tt)] += p[static_cast<std::size_t>(c)];
        sum += p[static_cast<std::size_t>(c)];
      }
      if (!(sum > 0.0) || !std::isfinite(sum)) {
        throw InputError("loop table check: " + where +
                         ": p_type has no mass on the table's types");
      }
      for (int tt = 0; tt < table.num_types(); ++tt) r.x[static_cast<std::size_t>(tt)] /= sum;
    }
    seen->insert({o, key});
    looks->push_back(std::move(r));
  }
}

// One row's (or type's) views: outcome sums, and per run its views and its
// sum of x[t] - p[t], in the order the runs come.
struct Accumulator {
  int table_type = 0, theta = -1, cell = -1;
  std::size_t row_index = 0;
  long long views = 0;
  std::vector<double> sum_x, sum_p;
  std::vector<double> run_views, run_shift;
  long long last_run = -1;
  std::set<std::size_t> scenes;
  double model_variance = 0.0;  // sum over the views of p[t] (1 - p[t]) / (a + 1)
  double far_threshold = 0.3;
  // Per outcome u: views with x[u] > far_threshold, and the sum over the
  // views of the look model's share of such views (`tails`, the view's row's).
  std::vector<long long> far;
  std::vector<double> sum_tail;

  void Add(long long run, std::size_t scene, const std::vector<double>& x, const float* p, double a,
           const std::vector<double>& tails) {
    scenes.insert(scene);
    if (sum_x.empty()) {
      sum_x.assign(x.size(), 0.0);
      sum_p.assign(x.size(), 0.0);
      far.assign(x.size(), 0);
      sum_tail.assign(x.size(), 0.0);
    }
    ++views;
    for (std::size_t u = 0; u < x.size(); ++u) {
      sum_x[u] += x[u];
      sum_p[u] += p[u];
      if (x[u] > far_threshold) ++far[u];
      sum_tail[u] += tails[u];
    }
    if (run != last_run) {
      run_views.push_back(0.0);
      run_shift.push_back(0.0);
      last_run = run;
    }
    run_views.back() += 1.0;
    const std::size_t t = static_cast<std::size_t>(table_type);
    run_shift.back() += x[t] - p[t];
    model_variance += p[t] * (1.0 - p[t]) / (a + 1.0);
  }

  LoopTableRow Finish() const {
    LoopTableRow r;
    r.table_type = table_type;
    r.theta = theta;
    r.cell = cell;
    r.row_index = row_index;
    r.views = views;
    r.runs = static_cast<long long>(run_views.size());
    r.scenes = static_cast<long long>(scenes.size());
    const double n = static_cast<double>(views);
    for (std::size_t u = 0; u < sum_x.size(); ++u) {
      r.loop.push_back(sum_x[u] / n);
      r.table.push_back(sum_p[u] / n);
    }
    const std::size_t t = static_cast<std::size_t>(table_type);
    r.loop_p_correct = r.loop[t];
    r.table_p_correct = r.table[t];
    r.difference = r.loop_p_correct - r.table_p_correct;
    r.interval = {-1.0, 1.0};
    if (r.runs >= 2) {
      double squares = 0.0;
      for (std::size_t k = 0; k < run_views.size(); ++k) {
        const double e = run_shift[k] - r.difference * run_views[k];
        squares += e * e;
      }
      const double g = static_cast<double>(r.runs);
      // Never narrower than the table's own look model makes the views'
      // spread (LoopTableRow::interval): a row whose views all read alike
      // (an object hidden at every look, one-hot "not seen") has no spread
      // of its own.
      const double se = std::max(std::sqrt(g / (g - 1.0) * squares), std::sqrt(model_variance)) / n;
      const double half = StudentT975(static_cast<int>(r.runs - 1)) * se;
      r.interval = {r.difference - half, r.difference + half};
    }
    r.disagrees = r.interval.lower > 0.0 || r.interval.upper < 0.0;
    for (std::size_t u = 0; u < r.loop.size(); ++u) {
      if (std::abs(r.loop[u] - r.table[u]) >
          std::abs(r.loop[r.worst_outcome] - r.table[r.worst_outcome])) {
        r.worst_outcome = static_cast<int>(u);
      }
    }
    r.far_outcome = table_type == 0 ? 1 : 0;
    for (std::size_t u = 0; u < r.table.size(); ++u) {
      if (u != t && r.table[u] > r.table[static_cast<std::size_t>(r.far_outcome)]) {
        r.far_outcome = static_cast<int>(u);
      }
    }
    const std::size_t w = static_cast<std::size_t>(r.far_outcome);
    r.loop_far = far[w];
    r.loop_share_far = static_cast<double>(far[w]) / n;
    r.model_share_far = sum_tail[w] / n;
    if (r.model_share_far > 0.0) {
      r.far_ratio = r.loop_share_far / r.model_share_far;
    } else {
      r.far_ratio = r.loop_far > 0 ? std::numeric_limits<double>::infinity()
                                   : std::numeric_limits<double>::quiet_NaN();
    }
    return r;
  }
};

void CheckLook(const planner::ObservationTable& table, const LoopLook& l,
               const std::string& where) {
  const auto bad = [&](const std::string& field, const std::string& why) {
    return InputError("loop table check: " + where + "." + field + ": " + why);
  };
  if (l.table_type < 0 || l.table_type >= table.num_types())
    throw bad("table_type", "expected 0 to " + std::to_string(table.num_types() - 1));
  if (l.theta < 0 || l.theta >= table.theta_levels())
    throw bad("theta", "expected 0 to " + std::to_string(table.theta_levels() - 1));
  if (l.cell < 0 || l.cell >= table.cells(l.table_type))
    throw bad("cell", "expected 0 to " + std::to_string(table.cells(l.table_type) - 1));
  if (static_cast<int>(l.x.size()) != table.row_size())
    throw bad("x", "expected " + std::to_string(table.row_size()) + " outcomes");
  double sum = 0.0;
  for (double v : l.x) {
    if (!(v >= 0.0 && v <= 1.0)) throw bad("x", "expected probabilities in [0, 1]");
    sum += v;
  }
  if (std::abs(sum - 1.0) > 1e-6) throw bad("x", "sums to " + SixDigits(sum) + ", expected 1");
}

// A record with its run (the cluster) and scene.
struct View {
  long long run;
  std::size_t scene;
  const LoopLook* look;
};

LoopTableCheck CheckOf(const planner::ObservationTable& table, const std::string& planner,
                       const std::vector<View>& views, const LoopTableCheckOptions& options) {
  std::map<std::size_t, Accumulator> rows;
  std::map<int, Accumulator> types;
  std::map<std::size_t, std::vector<double>> tails;  // per row, per outcome
  for (const auto& [run, scene, look] : views) {
    const std::size_t index = table.RowIndex(look->table_type, look->theta, look->cell);
    const float* p = table.Row(look->table_type, look->theta, look->cell);
    const double a = table.Concentration(look->table_type, look->theta, look->cell);
    std::vector<double>& tail = tails[index];
    if (tail.empty()) {
      for (int u = 0; u < table.row_size(); ++u)
        tail.push_back(core::LookModelFarShare(a, p[u], options.far_threshold));
    }
    Accumulator& row = rows[index];
    row.table_type = look->table_type;
    row.theta = look->theta;
    row.cell = look->cell;
    row.row_index = index;
    row.far_threshold = options.far_threshold;
    row.Add(run, scene, look->x, p, a, tail);
    Accumulator& type = types[look->table_type];
    type.table_type = look->table_type;
    type.row_index = table.RowIndex(look->table_type, 0, 0);
    type.far_threshold = options.far_threshold;
    type.Add(run, scene, look->x, p, a, tail);
  }
  LoopTableCheck check;
  check.planner = planner;
  check.far_threshold = options.far_threshold;
  check.views = static_cast<long long>(views.size());
  for (const auto& [index, acc] : rows) {
    if (acc.views >= options.min_views) check.rows.push_back(acc.Finish());
  }
  for (const auto& [type, acc] : types) check.types.push_back(acc.Finish());
  return check;
}

}  // namespace

void AddLoopLooks(const planner::ObjectSearchModel& model, const planner::SearchState& truth,
                  const planner::EpisodeResult& episode, std::vector<LoopLook>* looks) {
  std::set<std::pair<int, planner::ViewKey>> seen;
  AddLook(model, episode.first_look, truth, 0, &seen, looks);
  for (std::size_t k = 0; k < episode.trace.size(); ++k) {
    const planner::TraceStep& step = episode.trace[k];
    if (step.look.readings.empty()) continue;  // the last step: no look after it
    // The look after step k saw the world the step's action left.
    planner::SearchState world = step.world_before;
    double reward = 0.0;
    (void)model.Apply(world, step.action, &reward);
    AddLook(model, step.look, world, static_cast<int>(k) + 1, &seen, looks);
  }
}

bool LoopTableCheckOptions::IsValid(std::string* why) const {
  if (min_views < 1) {
    *why = "min_views: expected >= 1, got " + std::to_string(min_views);
    return false;
  }
  if (!(far_threshold > 0.0 && far_threshold < 1.0)) {
    *why = "far_threshold: expected in (0, 1), got " + SixDigits(far_threshold);
    return false;
  }
  return true;
}

nlohmann::json LoopCheckJson(const LoopTableCheckOptions& options) {
  return {{"min_views", options.min_views}, {"far_threshold", options.far_threshold}};
}

LoopTableCheckOptions LoopCheckOptionsOf(const nlohmann::json& j) {
  LoopTableCheckOptions o;
  o.min_views = j.at("min_views").get<int>();
  o.far_threshold = j.at("far_threshold").get<double>();
  return o;
}

std::vector<LoopTableCheck> ComputeLoopTableChecks(const planner::ObservationTable& table,
                                                   const std::vector<std::string>& planners,
                                                   const std::vector<LoopLookRun>& runs,
                                                   const LoopTableCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("loop table check options: " + why);
  std::vector<std::vector<View>> of(planners.size() + 1);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string where = "runs[" + std::to_string(r) + "]";
    if (runs[r].planner >= planners.size()) {
      throw InputError("loop table check: " + where +
                       ".planner = " + std::to_string(runs[r].planner) + ", expected one of the " +
                       std::to_string(planners.size()) + " planners");
    }
    for (std::size_t i = 0; i < runs[r].looks.size(); ++i) {
      const LoopLook& look = runs[r].looks[i];
      CheckLook(table, look, where + ".looks[" + std::to_string(i) + "]");
      const View view{static_cast<long long>(r), runs[r].scene, &look};
      of[runs[r].planner].push_back(view);
      of.back().push_back(view);
    }
  }
  std::vector<LoopTableCheck> out;
  for (std::size_t p = 0; p < planners.size(); ++p)
    out.push_back(CheckOf(table, planners[p], of[p], options));
  out.push_back(CheckOf(table, "all", of.back(), options));
  return out;
}

namespace {

std::string OutcomeName(const planner::ObservationTable& table, int u) {
  return u < table.num_types() ? table.type_names()[static_cast<std::size_t>(u)] : "not_seen";
}

std::string CellText(const planner::ObservationTable& table, const LoopTableRow& r) {
  return core::CellLabel(table.scheme(r.table_type), r.cell, table.region_levels());
}

}  // namespace

std::string LoopTableCheckCsv(const planner::ObservationTable& table,
                              const std::vector<LoopTableCheck>& checks) {
  std::ostringstream out;
  out << "planner,scope,true_type,theta,cell,cell_label,row_index,views,runs,scenes,"
         "loop_p_correct,"
         "table_p_correct,difference,ci_lower,ci_upper,disagrees,worst_outcome,loop_p_worst,"
         "table_p_worst";
  for (const char* side : {"loop_p_", "table_p_"}) {
    for (int u = 0; u < table.row_size(); ++u) out << ',' << side << OutcomeName(table, u);
  }
  out << ",far_threshold,far_outcome,loop_far,loop_share_far,model_share_far,far_ratio\n";
  const auto write = [&](const LoopTableCheck& c, const LoopTableRow& r, bool type) {
    const std::string& planner = c.planner;
    out << planner << ',' << (type ? "type" : "row") << ','
        << table.type_names()[static_cast<std::size_t>(r.table_type)] << ',';
    if (type) {
      out << ",,,,";
    } else {
      out << r.theta << ',' << r.cell << ',' << CellText(table, r) << ',' << r.row_index << ',';
    }
    out << r.views << ',' << r.runs << ',' << r.scenes << ',' << SixDigits(r.loop_p_correct) << ','
        << SixDigits(r.table_p_correct) << ',' << SixDigits(r.difference) << ','
        << SixDigits(r.interval.lower) << ',' << SixDigits(r.interval.upper) << ','
        << (r.disagrees ? 1 : 0) << ',' << OutcomeName(table, r.worst_outcome) << ','
        << SixDigits(r.loop[static_cast<std::size_t>(r.worst_outcome)]) << ','
        << SixDigits(r.table[static_cast<std::size_t>(r.worst_outcome)]);
    for (const std::vector<double>* side : {&r.loop, &r.table}) {
      for (double v : *side) out << ',' << SixDigits(v);
    }
    out << ',' << SixDigits(c.far_threshold) << ',' << OutcomeName(table, r.far_outcome) << ','
        << r.loop_far << ',' << SixDigits(r.loop_share_far) << ',' << SixDigits(r.model_share_far)
        << ',';
    if (std::isinf(r.far_ratio)) {
      out << "inf";
    } else if (!std::isnan(r.far_ratio)) {
      out << SixDigits(r.far_ratio);
    }
    out << '\n';
  };
  for (const LoopTableCheck& c : checks) {
    for (const LoopTableRow& r : c.rows) write(c, r, false);
    for (const LoopTableRow& r : c.types) write(c, r, true);
  }
  return out.str();
}

namespace {

// The worst five disagreeing rows (sorted) as a table.
void DisagreeingRows(const planner::ObservationTable& table,
                     const std::vector<const LoopTableRow*>& disagreeing, std::ostringstream* out) {
  std::ostringstream& md = *out;
  md << "\n| true type | theta | cell | views | runs (scenes) | loop p(correct) | table "
        "p(correct) | difference [95%] | largest gap: loop vs table |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < disagreeing.size() && k < 5; ++k) {
    const LoopTableRow& r = *disagreeing[k];
    const std::size_t w = static_cast<std::size_t>(r.worst_outcome);
    md << "| " << table.type_names()[static_cast<std::size_t>(r.table_type)] << " | " << r.theta
       << " | " << CellText(table, r) << " | " << r.views << " | " << r.runs << " (" << r.scenes
       << ") | "
       << fmt::format("{:.3f} | {:.3f} | {:+.3f} [{:+.3f}, {:+.3f}]", r.loop_p_correct,
                      r.table_p_correct, r.difference, r.interval.lower, r.interval.upper)
       << " | p(" << OutcomeName(table, r.worst_outcome) << ") "
       << fmt::format("{:.3f} vs {:.3f}", r.loop[w], r.table[w]) << " |\n";
  }
  md << "\nA disagreement: the table may be right on random scenes and wrong on the views the "
        "planner makes (docs/evaluate.md, \"The table in the loop\").\n";
}

// The views far from their row over the pooled check's rows, and the five
// rows (of at least 10 views) whose loop share exceeds the model's most.
void FarViews(const planner::ObservationTable& table, const LoopTableCheck& all,
              std::ostringstream* out) {
  std::ostringstream& md = *out;
  long long far = 0, views = 0;
  double expected = 0.0;
  std::vector<const LoopTableRow*> rows;
  for (const LoopTableRow& r : all.rows) {
    far += r.loop_far;
    views += r.views;
    expected += r.model_share_far * static_cast<double>(r.views);
    if (r.views >= 10) rows.push_back(&r);
  }
  const double n = views > 0 ? static_cast<double>(views) : 1.0;
  md << "\n"
     << fmt::format(
            "Views far from their row (x[w] > {}, w the row's worst wrong outcome): loop {} of {} "
            "({:.2f}%), look model expects {:.1f} ({:.2f}%).\n",
            SixDigits(all.far_threshold), far, views, 100.0 * far / n, expected,
            100.0 * expected / n);
  if (rows.empty()) return;
  const auto excess = [](const LoopTableRow* r) { return r->loop_share_far - r->model_share_far; };
  std::stable_sort(rows.begin(), rows.end(), [&](const LoopTableRow* a, const LoopTableRow* b) {
    return excess(a) > excess(b);
  });
  md << "\n| true type | theta | cell | views | far outcome w | loop share far | model share far "
        "| loop - model |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size() && k < 5; ++k) {
    const LoopTableRow& r = *rows[k];
    md << "| " << table.type_names()[static_cast<std::size_t>(r.table_type)] << " | " << r.theta
       << " | " << CellText(table, r) << " | " << r.views << " | "
       << OutcomeName(table, r.far_outcome) << " | "
       << fmt::format("{:.3f} ({} views) | {:.3g} | {:+.3f}", r.loop_share_far, r.loop_far,
                      r.model_share_far, excess(&r))
       << " |\n";
  }
}

}  // namespace

std::string LoopTableCheckMarkdown(const planner::ObservationTable& table,
                                   const std::vector<LoopTableCheck>& checks,
                                   const LoopTableCheckOptions& options) {
  ACTSEE_DEMAND(!checks.empty(), "LoopTableCheckMarkdown: no checks");
  const LoopTableCheck& all = checks.back();
  std::vector<const LoopTableRow*> disagreeing;
  long long checked_views = 0;
  for (const LoopTableRow& r : all.rows) {
    checked_views += r.views;
    if (r.disagrees) disagreeing.push_back(&r);
  }
  std::stable_sort(disagreeing.begin(), disagreeing.end(),
                   [](const LoopTableRow* a, const LoopTableRow* b) {
                     return std::abs(a->difference) > std::abs(b->difference);
                   });
  std::ostringstream md;
  md << "\n## The table in the loop\n\n"
     << "The classifier's vector at the first look at each view of each object, every run and "
        "planner, against the table row of the object's true type, orientation and cell "
        "(`loop_table_check.csv`): "
     << all.rows.size() << " rows with at least " << options.min_views << " views checked ("
     << checked_views << " of " << all.views << " views), " << disagreeing.size()
     << " disagree (the 95% interval of loop - table p(correct), clustered by run, excludes "
        "0).\n";
  if (!disagreeing.empty()) DisagreeingRows(table, disagreeing, &md);
  FarViews(table, all, &md);
  return md.str();
}

}  // namespace actsee::evaluate
