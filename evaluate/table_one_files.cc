// Table I's files: the paper's figures beside each cell, table1.json, .csv,
// _runs.csv, _paired.csv, _timing.csv, .md and the chart (docs/evaluate.md).
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/version.h"
#include "evaluate/despot_settings.h"
#include "evaluate/episode_ends.h"
#include "evaluate/plot.h"
#include "evaluate/report_files.h"
#include "evaluate/stats.h"
#include "evaluate/table_one.h"

namespace actsee::evaluate {
namespace {

std::string DisplayName(const std::string& planner) {
  if (planner == "despot") return "DESPOT";
  if (planner == "greedy") return "Greedy";
  if (planner == "out-only") return "\"Out-only\"";
  return planner;
}

// "case3" -> 3; 0 when the name is not caseN with N in 1..8.
int CaseNumber(const std::string& name) {
  if (name.size() == 5 && name.compare(0, 4, "case") == 0 && name[4] >= '1' && name[4] <= '8') {
    return name[4] - '0';
  }
  return 0;
}

std::string Column(const std::string& name) {
  const int n = CaseNumber(name);
  return n > 0 ? "(" + std::to_string(n) + ")" : name;
}

nlohmann::json StatusJson(const planner::SearchStatusCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < planner::kSearchStatusCount; ++k) {
    j[planner::SearchStatusName(static_cast<planner::SearchStatus>(k))] = counts[k];
  }
  return j;
}

std::string BudgetText(const planner::DespotOptions& d) {
  if (d.max_trials) return std::to_string(*d.max_trials) + " trials per step";
  return fmt::format("{:.0f}", std::chrono::duration<double, std::milli>(d.time_per_step).count()) +
         " ms per step (depends on the machine)";
}

}  // namespace

std::optional<PaperFigure> PaperTableOne(int case_number, const std::string& planner) {
  // Table I of the paper, columns (1)..(8); NaN marks the paper's "-".
  static const double kMean[3][8] = {
      {-11.87, 0.50, -4.50, -16.25, -5.52, -190.50, -190.50, -10.50},
      {-12.43, 0.50, -8.58, -19.66, -5.52, -190.50, NAN, NAN},
      {-354.31, -190.50, -190.50, -380.98, -190.50, -190.50, -190.50, -190.50}};
  static const double kStd[3][8] = {{4.41, 0.00, 0.00, 0.56, 0.00, 0.00, 0.00, 0.15},
                                    {0.00, 0.00, 0.00, 0.0, 0.00, 0.00, NAN, NAN},
                                    {66.09, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00}};
  static const double kSuccess[3][8] = {{0.92, 0.97, 0.98, 0.84, 1.00, 1.00, 1.00, 0.83},
                                        {1.00, 1.00, 1.00, 1.00, 1.00, 1.00, NAN, NAN},
                                        {1.00, 1.00, 1.00, 1.00, 1.00, 1.00, 1.00, 1.00}};
  if (case_number < 1 || case_number > 8) return std::nullopt;
  int row = -1;
  if (planner == "despot") row = 0;
  if (planner == "greedy") row = 1;
  if (planner == "out-only") row = 2;
  if (row < 0 || std::isnan(kMean[row][case_number - 1])) return std::nullopt;
  return PaperFigure{kMean[row][case_number - 1], kStd[row][case_number - 1],
                     kSuccess[row][case_number - 1]};
}

namespace {

// table1.png: grouped bars with 95% intervals of the mean, the clairvoyant
// bound beside, on a symmetric-log axis so that a -10000 run does not
// flatten the others.
std::vector<unsigned char> TableOneChart(const TableOneOptions& o,
                                         const std::vector<ScenarioResult>& all,
                                         const std::string& table_path) {
  BarChartSpec bars;
  bars.title =
      "Table I: mean discounted reward per scenario (error bars: 95% interval of the mean)";
  bars.y_label = "mean discounted reward";
  for (const ScenarioResult& s : all) bars.categories.push_back(Column(s.name));
  for (std::size_t p = 0; p < o.planners.size(); ++p) {
    bars.series.push_back(o.planners[p]);
    bars.values.emplace_back();
    bars.errors.emplace_back();
    for (const ScenarioResult& s : all) {
      bars.values.back().push_back(s.cells[p].mean_discounted_reward);
      const Interval ci = MeanWithInterval(s.rewards[p]).ci95;
      bars.errors.back().push_back(0.5 * (ci.upper - ci.lower));
    }
  }
  bars.series.push_back("clairvoyant bound");
  bars.values.emplace_back();
  bars.errors.emplace_back();
  for (const ScenarioResult& s : all) {
    bars.values.back().push_back(s.clairvoyant);
    bars.errors.back().push_back(0.0);
  }
  bars.symlog = true;
  bars.note = std::to_string(o.runs) + " runs per bar, seed " + std::to_string(o.seed) +
              ", table " + table_path;
  return DrawBarChart(bars);
}

}  // namespace

namespace {

// The paired difference DESPOT - Greedy of a scenario (same seeds), when
// both ran.
std::optional<PairedDifference> DespotMinusGreedy(const TableOneOptions& o,
                                                  const ScenarioResult& s) {
  const auto find = [&](const std::string& name) -> int {
    for (std::size_t p = 0; p < o.planners.size(); ++p) {
      if (o.planners[p] == name) return static_cast<int>(p);
    }
    return -1;
  };
  const int d = find("despot"), g = find("greedy");
  if (d < 0 || g < 0 || s.rewards.size() != o.planners.size()) return std::nullopt;
  return PairedDifferenceOf(s.rewards[d], s.rewards[g]);
}

std::string IntervalText(const Interval& i) {
  return "[" + fmt::format("{:.2f}", i.lower) + ", " + fmt::format("{:.2f}", i.upper) + "]";
}

nlohmann::json CellJson(const TableOneOptions& o, const ScenarioResult& s, std::size_t p) {
  const CellStats& c = s.cells[p];
  const MeanInterval m = MeanWithInterval(s.rewards[p]);
  const Interval wilson = WilsonInterval(std::llround(c.success_rate * c.runs), c.runs);
  nlohmann::json cell = {{"planner", o.planners[p]},
                         {"runs", c.runs},
                         {"mean_discounted_reward", c.mean_discounted_reward},
                         {"std_discounted_reward", c.std_discounted_reward},
                         {"mean_ci95", {m.ci95.lower, m.ci95.upper}},
                         {"success_rate", c.success_rate},
                         {"success_rate_wilson95", {wilson.lower, wilson.upper}},
                         {"mean_steps", c.mean_steps},
                         {"step_cap_hits", c.step_cap_hits},
                         {"ends", EpisodeEndsJson(c.ends)},
                         {"memory_full_steps", c.memory_full_steps},
                         {"search_status_steps", StatusJson(c.search_status_steps)}};
  if (o.mode == "perception") {
    nlohmann::json counts = nlohmann::json::object();
    for (const auto& [name, value] : c.source_counts) counts[name] = value;
    cell["source_counts"] = counts;
    cell["runs_with_segmentation_failure"] = c.runs_with_failure;
    cell["failed_runs_with_segmentation_failure"] = c.failed_runs_with_failure;
    cell["runs_ended_by_segmentation_failure"] = c.runs_ended_by_source;
  }
  if (const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p])) {
    cell["paper"] = {{"mean_discounted_reward", paper->mean_reward},
                     {"std_discounted_reward", paper->std_reward},
                     {"success_rate", paper->success_rate}};
  }
  return cell;
}

nlohmann::json PairedJson(const PairedDifference& d) {
  return {{"a", "despot"},
          {"b", "greedy"},
          {"runs", d.difference.n},
          {"mean_difference", d.difference.mean},
          {"std_difference", d.difference.sd},
          {"ci95", {d.difference.ci95.lower, d.difference.ci95.upper}},
          {"verdict", d.verdict}};
}

std::string TableOneJson(const TableOneResult& result, const std::vector<ScenarioResult>& all,
                         const std::string& table_path) {
  const TableOneOptions& o = result.options;
  nlohmann::json j;
  j["report"] = "table1";
  j["schema_version"] = 2;
  j["mode"] = o.mode;
  j["table"] = table_path;
  j["tool_version"] = kVersion;
  j["settings"] = {
      {"runs", o.runs},
      {"seed", o.seed},
      {"despot", DespotSettingsJson(planner::EffectiveDespotOptions(o.policy))},
      {"step_cap", o.step_cap},
      {"discount", o.discount},
      {"target_prior", o.target_prior ? nlohmann::json(*o.target_prior) : nlohmann::json()},
      {"planners", o.planners},
      {"seeds",
       "run r: SplitMix64(seed * 1000003 + r), as actsee plan, the same for every planner"}};
  if (o.rewards != core::Rewards::Paper()) j["settings"]["rewards"] = RewardsJson(o.rewards);
  if (o.mode == "perception") j["settings"]["loop_check"] = LoopCheckJson(o.loop_check);
  j["scenarios"] = nlohmann::json::array();
  for (std::size_t index = 0; index < all.size(); ++index) {
    const ScenarioResult& s = all[index];
    nlohmann::json js = {{"scenario", s.name},
                         {"pooled", index >= result.scenarios.size()},
                         {"clairvoyant", s.clairvoyant},
                         {"clairvoyant_exact", s.clairvoyant_exact}};
    js["planners"] = nlohmann::json::array();
    for (std::size_t p = 0; p < o.planners.size(); ++p) js["planners"].push_back(CellJson(o, s, p));
    if (const auto d = DespotMinusGreedy(o, s)) js["paired_difference"] = PairedJson(*d);
    j["scenarios"].push_back(js);
  }
  return j.dump(2) + "\n";
}

std::string TableOneCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "scenario,planner,runs,mean_discounted_reward,std_discounted_reward,ci95_lower,ci95_upper,"
         "success_rate,"
         "success_wilson95_lower,success_wilson95_upper,mean_steps,step_cap_hits,memory_full_steps,"
         "clairvoyant,"
         "paper_mean,paper_std,paper_success_rate\n";
  for (const ScenarioResult& s : all) {
    for (std::size_t p = 0; p < o.planners.size(); ++p) {
      const CellStats& c = s.cells[p];
      const MeanInterval m = MeanWithInterval(s.rewards[p]);
      const Interval wilson = WilsonInterval(std::llround(c.success_rate * c.runs), c.runs);
      const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p]);
      csv << CsvField(s.name) << ',' << o.planners[p] << ',' << c.runs << ','
          << CsvNumber(c.mean_discounted_reward) << ',' << CsvNumber(c.std_discounted_reward) << ','
          << CsvNumber(m.ci95.lower) << ',' << CsvNumber(m.ci95.upper) << ','
          << CsvNumber(c.success_rate) << ',' << CsvNumber(wilson.lower) << ','
          << CsvNumber(wilson.upper) << ',' << CsvNumber(c.mean_steps) << ',' << c.step_cap_hits
          << ',' << c.memory_full_steps << ',' << CsvNumber(s.clairvoyant) << ','
          << (paper ? CsvNumber(paper->mean_reward) : "") << ','
          << (paper ? CsvNumber(paper->std_reward) : "") << ','
          << (paper ? CsvNumber(paper->success_rate) : "") << '\n';
    }
  }
  return csv.str();
}

std::string RunsCsv(const TableOneOptions& o, const std::vector<ScenarioRuns>& scenarios) {
  std::ostringstream csv;
  csv << "scenario,planner,run,seed,reward,success,steps,step_cap_hit,memory_full_steps,end\n";
  for (const ScenarioRuns& s : scenarios) {
    for (std::size_t p = 0; p < o.planners.size() && p < s.runs.size(); ++p) {
      for (const RunRecord& r : s.runs[p]) {
        csv << CsvField(s.name) << ',' << o.planners[p] << ',' << r.run << ',' << r.seed << ','
            << CsvNumber(r.reward) << ',' << (r.success() ? 1 : 0) << ',' << r.steps << ','
            << (r.step_cap_hit() ? 1 : 0) << ',' << r.memory_full_steps << ','
            << planner::EpisodeEndName(r.end) << '\n';
      }
    }
  }
  return csv.str();
}

std::string PairedCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "scenario,a,b,runs,mean_difference,std_difference,ci95_lower,ci95_upper,verdict\n";
  for (const ScenarioResult& s : all) {
    if (const auto d = DespotMinusGreedy(o, s)) {
      csv << CsvField(s.name) << ",despot,greedy," << d->difference.n << ','
          << CsvNumber(d->difference.mean) << ',' << CsvNumber(d->difference.sd) << ','
          << CsvNumber(d->difference.ci95.lower) << ',' << CsvNumber(d->difference.ci95.upper)
          << ',' << d->verdict << '\n';
    }
  }
  return csv.str();
}

// Planning time: wall clock, so it depends on the machine and its load
// (the one file whose bytes differ between runs).
std::string TimingCsv(const TableOneOptions& o, const std::vector<ScenarioResult>& all) {
  std::ostringstream csv;
  csv << "# planning time on the steady clock: depends on the machine and its load\n";
  csv << "scenario,planner,steps,planning_ms,mean_planning_ms_per_step\n";
  for (const ScenarioResult& s : all) {
    for (std::size_t p = 0; p < o.planners.size() && p < s.runs.size(); ++p) {
      long long steps = 0;
      double ms = 0.0;
      for (const RunRecord& r : s.runs[p]) {
        steps += r.steps;
        ms += r.planning_ms;
      }
      csv << CsvField(s.name) << ',' << o.planners[p] << ',' << steps << ',' << CsvNumber(ms) << ','
          << CsvNumber(steps > 0 ? ms / static_cast<double>(steps) : 0.0) << '\n';
    }
  }
  return csv.str();
}

// One row per planner from `text`, the paper's row below when `paper_text`
// is given and the scenario is one of the paper's cases.
std::string PlannerRows(const TableOneOptions& o, const std::vector<ScenarioResult>& all,
                        const std::function<std::string(const ScenarioResult&, std::size_t)>& text,
                        const std::function<std::string(const PaperFigure&)>& paper_text) {
  std::string out;
  for (std::size_t p = 0; p < o.planners.size(); ++p) {
    std::string ours = "| " + DisplayName(o.planners[p]) + " |", paper_row = "| *paper* |";
    bool any_paper = false;
    for (const ScenarioResult& s : all) {
      ours += " " + text(s, p) + " |";
      const auto paper = PaperTableOne(CaseNumber(s.name), o.planners[p]);
      const bool known_case = CaseNumber(s.name) > 0;
      any_paper = any_paper || known_case;
      if (paper_text)
        paper_row += " " + (paper ? paper_text(*paper) : std::string(known_case ? "-" : "")) + " |";
    }
    out += ours + "\n";
    if (any_paper && paper_text) out += paper_row + "\n";
  }
  return out;
}

// "How the runs ended": per planner and scenario the failed runs by end.
std::string EndsSection(const TableOneOptions& o, const std::vector<ScenarioResult>& all,
                        const std::string& top) {
  return "\n## How the runs ended\n\n" + top +
         PlannerRows(
             o, all,
             [](const ScenarioResult& s, std::size_t p) { return FailedEndsText(s.cells[p].ends); },
             {}) +
         "\nThe failed runs by how they ended (\"-\": every run succeeded): wrong_find, "
         "DECLARE_FIND of an object that is not the target; none_wrong, DECLARE_NONE while the "
         "target is on the shelf; step_cap, no declaration within the step cap; source_ended, the "
         "observation source ended the run (perception's failure policy). Per run: the end "
         "column of table1_runs.csv.\n";
}

std::string TableOneMarkdown(const TableOneOptions& o, const std::vector<ScenarioResult>& all,
                             bool any_pool, const std::string& table_path) {
  const planner::DespotOptions despot = planner::EffectiveDespotOptions(o.policy);
  std::ostringstream md;
  md << "# Table I: comparison of POMDP planning and baseline algorithms\n\n";
  md << "Observations "
     << (o.mode == "perception" ? "made by perception in the loop" : "sampled from the table")
     << "; table `" << table_path << "`; " << o.runs << " runs per cell, seed " << o.seed
     << " (run r has the same seeds for every planner); DESPOT K = " << despot.num_scenarios
     << ", depth " << despot.max_depth << ", " << BudgetText(despot) << ", node pools "
     << despot.max_value_nodes << "; step cap " << o.step_cap << "; discount "
     << fmt::format("{:g}", o.discount)
     << (o.rewards == core::Rewards::Paper() ? "" : "; rewards " + o.rewards.Describe())
     << "; type prior "
     << (o.target_prior
             ? fmt::format("P(target type) {:g} for each object that could be the target",
                           *o.target_prior)
             : std::string("uniform over each shape class"))
     << ". Rows marked *paper* are the figures of the paper's Table I (\"-\": the paper's greedy "
        "loops).\n\n";
  std::string header = "| |", rule = "|---|";
  for (const ScenarioResult& s : all) {
    header += " " + Column(s.name) + " |";
    rule += "---|";
  }
  const std::string top = header + "\n" + rule + "\n";
  const auto rows = [&](const std::function<std::string(const ScenarioResult&, std::size_t)>& text,
                        const std::function<std::string(const PaperFigure&)>& paper_text) {
    return PlannerRows(o, all, text, paper_text);
  };
  md << "## Average discounted reward (std)\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              return fmt::format("{:.2f}", s.cells[p].mean_discounted_reward) + " (" +
                     fmt::format("{:.2f}", s.cells[p].std_discounted_reward) + ")";
            },
            [](const PaperFigure& f) {
              return fmt::format("{:.2f}", f.mean_reward) + " (" +
                     fmt::format("{:.2f}", f.std_reward) + ")";
            });
  md << "| Clairvoyant bound |";
  for (const ScenarioResult& s : all)
    md << " " << fmt::format("{:.2f}", s.clairvoyant) << (s.clairvoyant_exact ? "" : "*") << " |";
  if (any_pool) md << "\n\nA pooled column (random scenes) gives the mean bound over its scenes.";
  md << "\n\n## 95% confidence interval of the mean (Student t)\n\n"
     << top
     << rows([](const ScenarioResult& s,
                std::size_t p) { return IntervalText(MeanWithInterval(s.rewards[p]).ci95); },
             {});
  md << "\n## DESPOT - Greedy, paired over the same seeds (mean [95% interval], verdict)\n\n"
     << top << "| paired |";
  for (const ScenarioResult& s : all) {
    const auto d = DespotMinusGreedy(o, s);
    md << " "
       << (d ? fmt::format("{:.2f}", d->difference.mean) + " " + IntervalText(d->difference.ci95) +
                   " " + d->verdict
             : "")
       << " |";
  }
  md << "\n\n\"same\": the interval holds 0, the runs do not tell the two planners apart; \"too "
        "few runs\": "
        "fewer than 3 paired runs, no verdict.\n";
  md << "\n## Success rate [Wilson 95%]\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              const CellStats& c = s.cells[p];
              return fmt::format("{:.2f}", c.success_rate) + " " +
                     IntervalText(WilsonInterval(std::llround(c.success_rate * c.runs), c.runs));
            },
            [](const PaperFigure& f) { return fmt::format("{:.2f}", f.success_rate); });
  md << "\n## Mean steps / step-cap hits / memory-full steps\n\n"
     << top
     << rows(
            [](const ScenarioResult& s, std::size_t p) {
              const CellStats& c = s.cells[p];
              return fmt::format("{:.2f}", c.mean_steps) + " / " + std::to_string(c.step_cap_hits) +
                     " / " + std::to_string(c.memory_full_steps);
            },
            {});
  md << "\nMemory-full steps: steps whose DESPOT search a full node pool cut short (the budget "
        "above was not all "
        "run there). Clairvoyant bound: the best discounted reward with the true types known (no "
        "planner can beat "
        "it); * marks a bound that is not exact within its move limit. Planning times: "
        "table1_timing.csv.\n";
  md << EndsSection(o, all, top);
  if (o.mode == "perception") {
    md << "\n## Runs with a segmentation failure (of those, failed)\n\n"
       << top
       << rows(
              [](const ScenarioResult& s, std::size_t p) {
                return std::to_string(s.cells[p].runs_with_failure) + " (" +
                       std::to_string(s.cells[p].failed_runs_with_failure) + ")";
              },
              {});
  }
  return md.str();
}

}  // namespace

std::vector<ReportFile> TableOneFiles(const TableOneResult& result, const std::string& table_path) {
  const TableOneOptions& o = result.options;
  std::vector<ScenarioResult> all = result.scenarios;
  all.insert(all.end(), result.pools.begin(), result.pools.end());
  const std::vector<unsigned char> png = TableOneChart(o, all, table_path);
  std::vector<ReportFile> files = {
      {"table1.md", TableOneMarkdown(o, all, !result.pools.empty(), table_path)},
      {"table1.json", TableOneJson(result, all, table_path)},
      {"table1.csv", TableOneCsv(o, all)},
      {"table1_runs.csv", RunsCsv(o, result.raw)},
      {"table1_paired.csv", PairedCsv(o, all)},
      {"table1_timing.csv", TimingCsv(o, all)},
      {"table1.png", std::string(png.begin(), png.end())}};
  if (o.mode == "perception") {
    // The posterior's calibration per planner and over every run of every
    // scenario and planner, each in (scenario, planner, run) order.
    std::vector<PlannerRun> runs;
    for (const ScenarioResult& sr : all) {
      for (std::size_t p = 0; p < sr.runs.size(); ++p) {
        for (const RunRecord& run : sr.runs[p]) runs.push_back({p, run.posterior});
      }
    }
    const std::vector<PlannerCalibration> calibration =
        ComputePlannerCalibrations(o.planners, runs);
    files.front().bytes += PosteriorTopMarkdown(calibration);  // table1.md
    for (ReportFile& f :
         PosteriorCalibrationFiles(calibration, "posterior calibration, perception in the loop")) {
      files.push_back(std::move(f));
    }
    // The table against the first looks of the same runs, each with its
    // scene, in (scene, planner, run) order (evaluate/loop_table_check.h):
    // its CSV, and its section of table1.md.
    ACTSEE_DEMAND(result.table.has_value(), "TableOneFiles: a perception result without its table");
    std::vector<LoopLookRun> looks;
    for (std::size_t s = 0; s < result.raw.size(); ++s) {
      for (std::size_t p = 0; p < result.raw[s].runs.size(); ++p) {
        for (const RunRecord& run : result.raw[s].runs[p]) looks.push_back({p, run.loop_looks, s});
      }
    }
    const std::vector<LoopTableCheck> checks =
        ComputeLoopTableChecks(*result.table, o.planners, looks, o.loop_check);
    files.push_back({"loop_table_check.csv", LoopTableCheckCsv(*result.table, checks)});
    files[0].bytes += LoopTableCheckMarkdown(*result.table, checks, o.loop_check);
  }
  return files;
}

}  // namespace actsee::evaluate