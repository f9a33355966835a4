// `actsee tables fit|show|compare|synthetic`: fit a table from a calibration
// dataset and the colour SVM, inspect a table file (text, JSON, PNG), compare
// two tables, and write the demo table.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/region_occlusion.h"
#include "core/table_format.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "tables/confusable.h"
#include "tables/fit_driver.h"
#include "tables/table_compare.h"
#include "tables/table_file.h"
#include "tables/table_picture.h"

namespace actsee::apps {
namespace {

// The table's numbers as arrays indexed [type][theta][cell] (a type's cells
// follow its scheme): p of each observed type, P(not seen), the counts and
// the look concentrations.
nlohmann::ordered_json TableArrays(const planner::ObservationTable& t,
                                   nlohmann::ordered_json* types) {
  nlohmann::ordered_json probabilities = nlohmann::ordered_json::array();
  nlohmann::ordered_json not_seen = nlohmann::ordered_json::array();
  nlohmann::ordered_json counts = nlohmann::ordered_json::array();
  nlohmann::ordered_json concentrations = nlohmann::ordered_json::array();
  for (int a = 0; a < t.num_types(); ++a) {
    nlohmann::ordered_json p_type = nlohmann::ordered_json::array(), n_type = p_type,
                           c_type = p_type, a_type = p_type;
    for (int h = 0; h < t.theta_levels(); ++h) {
      nlohmann::ordered_json p_theta = nlohmann::ordered_json::array(), n_theta = p_theta,
                             c_theta = p_theta, a_theta = p_theta;
      for (int c = 0; c < t.cells(a); ++c) {
        const float* row = t.Row(a, h, c);
        p_theta.push_back(std::vector<double>(row, row + t.num_types()));
        n_theta.push_back(row[t.num_types()]);
        c_theta.push_back(t.Count(a, h, c));
        a_theta.push_back(t.Concentration(a, h, c));
      }
      p_type.push_back(p_theta);
      n_type.push_back(n_theta);
      c_type.push_back(c_theta);
      a_type.push_back(a_theta);
    }
    probabilities.push_back(p_type);
    not_seen.push_back(n_type);
    counts.push_back(c_type);
    concentrations.push_back(a_type);
    std::vector<std::string> labels;
    for (int c = 0; c < t.cells(a); ++c)
      labels.push_back(core::CellLabel(t.scheme(a), c, t.region_levels()));
    types->push_back({{"name", t.type_names()[a]},
                      {"cell_scheme", core::CellSchemeName(t.scheme(a))},
                      {"cells", t.cells(a)},
                      {"cell_labels", labels}});
  }
  return {{"probabilities", probabilities},
          {"not_seen", not_seen},
          {"counts", counts},
          {"concentrations", concentrations}};
}

// eps(t, theta) as an array [type][theta] (docs/tables.md "Confusable poses").
nlohmann::ordered_json ConfusableWeightsJson(const planner::ObservationTable& t) {
  nlohmann::ordered_json weights = nlohmann::ordered_json::array();
  for (int a = 0; a < t.num_types(); ++a) {
    nlohmann::ordered_json per_theta = nlohmann::ordered_json::array();
    for (int h = 0; h < t.theta_levels(); ++h) per_theta.push_back(t.ConfusableWeight(a, h));
    weights.push_back(per_theta);
  }
  return weights;
}

// `version` is the file's own, as its header declares it (a 3.0 file says
// 3.0), not the version this actsee writes.
nlohmann::ordered_json TableJson(const std::string& path, const planner::ObservationTable& t,
                                 const planner::TableFileVersion& version) {
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  const nlohmann::ordered_json arrays = TableArrays(t, &types);
  nlohmann::ordered_json provenance = nlohmann::ordered_json::object();
  for (const auto& [key, value] : t.provenance()) provenance[key] = value;
  return {{"file", path},
          {"format_version", fmt::format("{}.{}", version.major, version.minor)},
          {"num_types", t.num_types()},
          {"theta_levels", t.theta_levels()},
          {"whole_levels", t.whole_levels()},
          {"region_levels", t.region_levels()},
          {"region_level_edges", core::RegionLevelEdges(t.region_levels())},
          {"type_names", t.type_names()},
          {"provenance", provenance},
          {"types", types},
          {"probabilities", arrays["probabilities"]},
          {"not_seen", arrays["not_seen"]},
          {"counts", arrays["counts"]},
          {"concentrations", arrays["concentrations"]},
          {"confusion_groups", t.confusion_groups()},
          {"confusable_weights", ConfusableWeightsJson(t)}};
}

// Mean of P(correct) over theta at cell c of type a.
double MeanCorrect(const planner::ObservationTable& t, int a, int c) {
  double sum = 0.0;
  for (int h = 0; h < t.theta_levels(); ++h) sum += t.Row(a, h, c)[a];
  return sum / t.theta_levels();
}

// Min, median and max of type a's look concentrations (the median of an
// even number of rows is the mean of the middle two).
std::array<double, 3> ConcentrationRange(const planner::ObservationTable& t, int a) {
  std::vector<double> values;
  for (int h = 0; h < t.theta_levels(); ++h) {
    for (int c = 0; c < t.cells(a); ++c) values.push_back(t.Concentration(a, h, c));
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return {values.front(), (values[(n - 1) / 2] + values[n / 2]) / 2.0, values.back()};
}

void PrintConcentrations(const planner::ObservationTable& t) {
  std::cout << "look concentration a per row (0: one look per view counts; large: every look "
               "an independent reading)\n";
  std::cout << fmt::format("{:<16} {:>9} {:>9} {:>9}\n", "true type", "a min", "a median", "a max");
  for (int a = 0; a < t.num_types(); ++a) {
    const std::array<double, 3> range = ConcentrationRange(t, a);
    std::cout << fmt::format("{:<16} {:>9.4g} {:>9.4g} {:>9.4g}\n", t.type_names()[a], range[0],
                             range[1], range[2]);
  }
}

// The format version the file declares, with a note when the file is older
// than the look concentrations (3.1: the reader gives its rows a = 0) or
// than the confusable weights (3.2: eps = 0).
std::string VersionLine(const planner::TableFileVersion& version) {
  std::string line = fmt::format("format version {}.{}", version.major, version.minor);
  const bool current = version.major == table_format::kMajorVersion;
  if (!current || version.minor < table_format::kConcentrationsMinorVersion) {
    line += fmt::format(
        ": no look concentrations (they came with {}.{}), so every row's a = 0 and repeated "
        "looks of a view carry no evidence; regenerate it with `actsee tables fit` to get them",
        table_format::kMajorVersion, table_format::kConcentrationsMinorVersion);
  } else if (version.minor < table_format::kConfusionMinorVersion) {
    line += fmt::format(
        ": no confusable weights (they came with {}.{}), so every eps = 0 and the views of one "
        "object are independent evidence; regenerate it with `actsee tables fit` to get them",
        table_format::kMajorVersion, table_format::kConfusionMinorVersion);
  }
  return line;
}

void PrintSummary(const std::string& path, const planner::ObservationTable& t,
                  const planner::TableFileVersion& version) {
  std::cout << fmt::format(
      "{}: {} types x {} theta levels; cells: {} whole-object levels or {} x {} region levels "
      "(edges {})\n",
      path, t.num_types(), t.theta_levels(), t.whole_levels(), t.region_levels(), t.region_levels(),
      fmt::join(core::RegionLevelEdges(t.region_levels()), ", "));
  std::cout << VersionLine(version) << "\n";
  for (const auto& [key, value] : t.provenance()) {
    std::cout << fmt::format("  {} = {}\n", key, value);
  }
  // "cells" is as wide as "16 regions", the widest a type's cells read.
  std::cout << fmt::format("{:<16} {:>10} {:>9} {:>11} {:>11} {:>11} {:>12}  {}\n", "true type",
                           "cells", "clusters", "P(ok) first", "P(ok) mid", "P(ok) last",
                           "P(not seen)", "most likely wrong (mean over cells)");
  for (int a = 0; a < t.num_types(); ++a) {
    std::uint64_t clusters = 0;
    double not_seen = 0.0;
    std::vector<double> wrong(t.num_types(), 0.0);
    for (int h = 0; h < t.theta_levels(); ++h) {
      for (int c = 0; c < t.cells(a); ++c) {
        const float* row = t.Row(a, h, c);
        clusters += t.Count(a, h, c);
        not_seen += row[t.num_types()];
        for (int u = 0; u < t.num_types(); ++u) {
          if (u != a) wrong[u] += row[u];
        }
      }
    }
    int worst = -1;
    for (int u = 0; u < t.num_types(); ++u) {
      if (u != a && (worst < 0 || wrong[u] > wrong[worst])) worst = u;
    }
    const int last = t.cells(a) - 1;
    const double cells = static_cast<double>(t.theta_levels()) * t.cells(a);
    std::cout << fmt::format(
        "{:<16} {:>10} {:>9} {:>11.3f} {:>11.3f} {:>11.3f} {:>12.3f}  {}\n", t.type_names()[a],
        fmt::format("{} {}", t.cells(a), core::CellSchemeName(t.scheme(a))), clusters,
        MeanCorrect(t, a, 0), MeanCorrect(t, a, last / 2), MeanCorrect(t, a, last),
        not_seen / cells,
        worst < 0 ? std::string("-")
                  : fmt::format("{} ({:.3f})", t.type_names()[worst], wrong[worst] / cells));
  }
  PrintConcentrations(t);
  std::cout << tables::ConfusableTableText(t);
}

struct ShowArgs {
  std::string table_path;
  bool json = false;
  std::string png_path;
};

void RunShow(const ShowArgs& args) {
  planner::TableFileVersion version;
  const planner::ObservationTable t = planner::ReadObservationTable(args.table_path, &version);
  if (args.json) {
    std::cout << TableJson(args.table_path, t, version).dump(2) << "\n";
  } else {
    PrintSummary(args.table_path, t, version);
  }
  if (!args.png_path.empty()) {
    tables::WriteTablePicture(args.png_path, t);
    if (!args.json) std::cout << "wrote " << args.png_path << "\n";
  }
}

struct CompareArgs {
  std::string a_path;
  std::string b_path;
  bool json = false;
};

void RunCompare(const CompareArgs& args) {
  const planner::ObservationTable a = planner::ReadObservationTable(args.a_path);
  const planner::ObservationTable b = planner::ReadObservationTable(args.b_path);
  const tables::TableDifference d = tables::CompareTables(a, b, args.a_path, args.b_path);
  if (args.json) {
    nlohmann::ordered_json per_type = nlohmann::ordered_json::array();
    for (const tables::TypeDifference& x : d.per_type) {
      per_type.push_back({{"type", x.type_name},
                          {"max_abs", x.max_abs},
                          {"mean_abs", x.mean_abs},
                          {"mean_kl", x.mean_kl},
                          {"max_abs_concentration", x.max_abs_concentration},
                          {"max_abs_confusable", x.max_abs_confusable},
                          {"confusable_theta", x.confusable_theta}});
    }
    nlohmann::ordered_json out = {{"a", args.a_path},
                                  {"b", args.b_path},
                                  {"overall",
                                   {{"max_abs", d.overall.max_abs},
                                    {"mean_abs", d.overall.mean_abs},
                                    {"mean_kl", d.overall.mean_kl},
                                    {"max_abs_concentration", d.overall.max_abs_concentration},
                                    {"max_abs_confusable", d.overall.max_abs_confusable}}},
                                  {"confusable_where", d.confusable_where},
                                  {"same_confusion_groups", d.same_confusion_groups},
                                  {"per_type", per_type}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format(
      "A = {}\nB = {}\nKL(A || B) in nats per row (B floored at 1e-9); a: the look concentration\n",
      args.a_path, args.b_path);
  std::cout << fmt::format("{:<16} {:>10} {:>10} {:>10} {:>12}\n", "true type", "max |A-B|",
                           "mean |A-B|", "mean KL", "max |a_A-a_B|");
  auto line = [](const tables::TypeDifference& x) {
    return fmt::format("{:<16} {:>10.5f} {:>10.5f} {:>10.5f} {:>12.5g}\n", x.type_name, x.max_abs,
                       x.mean_abs, x.mean_kl, x.max_abs_concentration);
  };
  for (const tables::TypeDifference& x : d.per_type) std::cout << line(x);
  std::cout << line(d.overall);
  std::cout << fmt::format(
      "confusable weights: largest |eps_A-eps_B|: {:.5g}{}; confusion groups {}\n",
      d.overall.max_abs_confusable,
      d.confusable_where.empty() ? "" : " (" + d.confusable_where + ")",
      d.same_confusion_groups ? "the same" : "differ");
}

struct SyntheticArgs {
  WorldOptions world;
  std::string out_path;
  double floor = 0.0;
};

void RunSynthetic(const SyntheticArgs& args) {
  planner::SyntheticTableOptions options;
  options.floor = args.floor;
  const planner::ObservationTable t = planner::MakeSyntheticTable(
      args.world.LoadCatalog(), args.world.LoadShelf().theta_levels, options);
  tables::WriteTableFile(args.out_path, t);
  std::cout << fmt::format("wrote {} (synthetic demo/test table, not a calibration)\n",
                           args.out_path);
}

struct FitArgs {
  WorldOptions world;
  std::string data_path;
  std::string models_dir;
  std::string out_path;
  std::uint64_t seed = 1;
  int folds = 5;
  bool tie_cylinder_theta = false;
  bool no_cross_validation = false;
  std::int64_t look_pair_scenes = tables::kDefaultLookPairScenes;
  int threads = 1;
  std::string confusable = "fit";
  tables::ConfusableOptions confusable_options;
};

// A check of a --confusable-* number: the one rule, ConfusableOptions::IsValid,
// on that field; a usage error naming the option otherwise.
CLI::Validator ConfusableCheck(double tables::ConfusableOptions::*field) {
  return CLI::Validator(
      [field](std::string& text) -> std::string {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return "expected a number, got '" + text + "'";
        tables::ConfusableOptions o;
        o.*field = value;
        std::string why;
        return o.IsValid(&why) ? std::string() : why;
      },
      "");
}

// The fit's confusable weights: per grouped type its pooled eps and its
// largest, and which (type, theta) the cap lowered, from what to what.
void PrintConfusableFit(const planner::ObservationTable& t, const tables::EstimateReport& report,
                        const tables::ConfusableOptions& options) {
  if (!options.fit) {
    std::cout << "confusable poses: off (every eps 0)\n";
    return;
  }
  std::string line;
  for (int a = 0; a < t.num_types(); ++a) {
    if (t.ConfusionGroup(a) == 0) continue;
    double largest = 0.0;
    for (int h = 0; h < t.theta_levels(); ++h)
      largest = std::max(largest, t.ConfusableWeight(a, h));
    line += fmt::format("{}{} {:.4g} (max {:.4g})", line.empty() ? "" : ", ", t.type_names()[a],
                        report.confusable.pooled[a], largest);
  }
  std::string capped;
  for (int a = 0; a < t.num_types(); ++a) {
    for (int h = 0; h < t.theta_levels(); ++h) {
      const std::size_t k = static_cast<std::size_t>(a) * t.theta_levels() + h;
      if (t.ConfusionGroup(a) == 0 ||
          !(report.confusable.uncapped[k] > report.confusable.caps[k])) {
        continue;
      }
      capped += fmt::format("{}{} theta {} {:.3g} to {:.3g}", capped.empty() ? "" : ", ",
                            t.type_names()[a], h, report.confusable.uncapped[k],
                            report.confusable.caps[k]);
    }
  }
  int significant = 0;
  for (std::uint8_t x : report.confusable.significant) significant += x;
  std::cout << fmt::format(
      "confusable pose: {} of (type, theta) hold more far views than their rows expect "
      "(alpha {}, family-wise); eps 0 elsewhere\n",
      significant, options.alpha);
  std::cout << fmt::format(
      "confusable pose eps pooled per grouped type: {}; {} of (type, theta) capped{}\n",
      line.empty() ? std::string("no group of two or more types") : line, report.confusable.capped,
      capped.empty() ? "" : " (eps before the cap to the cap: " + capped + ")");
}

void RunFit(const FitArgs& args) {
  tables::FitDriverOptions options;
  options.data_path = args.data_path;
  options.models_dir = args.models_dir;
  options.out_path = args.out_path;
  options.seed = args.seed;
  options.folds = args.folds;
  options.cross_validate = !args.no_cross_validation;
  options.tie_round_theta = args.tie_cylinder_theta;
  options.look_pair_scenes = args.look_pair_scenes;
  options.threads = args.threads;
  options.confusable = args.confusable_options;
  options.confusable.fit = args.confusable == "fit";
  const bool terminal = isatty(STDERR_FILENO) != 0;
  core::ProgressLine pairs_line("look pairs: re-rendering the calibration scenes", "scenes",
                                &std::cerr, terminal);
  core::ProgressLine line("cross-validation over scenes", "fits", &std::cerr, terminal);
  if (terminal) {
    options.look_pair_progress = [&pairs_line](std::int64_t done, std::int64_t total) {
      pairs_line.Update(done, total);
    };
    options.progress = [&line, &pairs_line](tables::FitPhase phase, int fits) {
      if (phase == tables::FitPhase::kFitting) pairs_line.Finish();
      if (phase == tables::FitPhase::kCrossValidation) line.Update(fits, 0);
    };
  }
  const tables::FitDriverResult fit =
      tables::FitTableFromFiles(options, args.world.LoadCatalog(), args.world.LoadShelf());
  pairs_line.Finish();
  line.Finish();
  const tables::EstimateReport& report = fit.report;
  std::cout << fmt::format("{}: {} clusters and {} missed objects, {} used, {} merged left out\n",
                           args.data_path, fit.calibration.clusters.rows(),
                           fit.calibration.missed.rows(), report.clusters_used,
                           report.merged_left_out);
  if (options.cross_validate) {
    std::cout << fmt::format(
        "priors by {}-fold cross-validation over scenes ({} fits): occlusion {}, theta {}, "
        "pooling {}\n",
        report.cv.folds, report.cv.fits, report.cv.best.occlusion, report.cv.best.theta,
        report.cv.best.pooling);
    std::cout << fmt::format(
        "held-out mean log-likelihood per cluster: fitted table {:.4f}, add-one counts {:.4f}\n",
        report.cv.best_heldout, report.cv.add_one_heldout);
  }
  std::string pooled;
  for (std::size_t t = 0; t < report.concentration.pooled.size(); ++t) {
    pooled += fmt::format("{}{} {}", t == 0 ? "" : ", ", fit.table.type_names()[t],
                          report.concentration.informed[t]
                              ? fmt::format("{:.4g}", report.concentration.pooled[t])
                              : std::string("(no spread: default)"));
  }
  const std::string& scenes = fit.table.provenance().at("fit.concentration_look_pair_scenes");
  std::cout << "look concentration a pooled per true type ("
            << (scenes == "0" ? std::string("across views")
                              : fmt::format("repeated looks at {} scenes", scenes))
            << "): " << pooled << "\n";
  PrintConfusableFit(fit.table, report, options.confusable);
  std::cout << fmt::format("Ceres: {} ({} iterations)\n", report.fit.termination,
                           report.fit.iterations);
  if (!report.fit.converged) {
    std::cerr << "actsee: warning: the final fit stopped before convergence\n";
  }
  std::cout << "wrote " << args.out_path << "\n";
}

}  // namespace

void AddTablesCommands(CLI::App& app) {
  CLI::App* tables =
      app.add_subcommand("tables", "observation tables p(t'|t,theta,cell): fit, inspect, compare");
  tables->require_subcommand(1);

  auto fit_args = std::make_shared<FitArgs>();
  CLI::App* fit = tables->add_subcommand(
      "fit",
      "fit p(t'|t,theta,cell) from a calibration dataset (never the SVM's training set) with "
      "the SVM's probabilities as soft counts; Ceres MAP fit with priors chosen by held-out "
      "log-likelihood");
  fit->add_option("--data", fit_args->data_path, "calibration dataset (HDF5)")->required();
  fit->add_option("--models", fit_args->models_dir, "model directory holding the colour SVM")
      ->required();
  fit->add_option("--out", fit_args->out_path, "output table (.ptab)")->required();
  AddSeedOption(*fit, fit_args->seed, "seed of the cross-validation folds (default 1)");
  fit->add_option("--folds", fit_args->folds, "folds over scenes (default 5)")
      ->check(CLI::Range(2, 100));
  fit->add_flag(
      "--tie-cylinder-theta", fit_args->tie_cylinder_theta,
      "one row per occlusion level for cylinders (every round shape: rotationally symmetric)");
  fit->add_flag("--no-cross-validation", fit_args->no_cross_validation,
                "use the default prior strengths instead of choosing them");
  fit->add_option("--look-pair-scenes", fit_args->look_pair_scenes,
                  "fit the look concentration from two fresh renders of each of the calibration "
                  "run's first N scenes, re-rendered from the dataset's attributes (default "
                  "10000, capped at its scenes); 0: from the calibration samples' spread across "
                  "views, without re-rendering (biased low: it holds each render's noise)");
  fit->add_option("--threads", fit_args->threads,
                  "worker threads of the re-rendering (the table does not depend on it)")
      ->check(CLI::Range(1, 256));
  fit->add_option("--confusable", fit_args->confusable,
                  "the confusable-pose weight eps(t, theta) of each type of a shape class of two "
                  "or more (docs/tables.md): fit (default) from the calibration set's far views, "
                  "or off (eps 0: every view independent evidence, as before)")
      ->check(CLI::IsMember({"fit", "off"}));
  fit->add_option("--confusable-tau", fit_args->confusable_options.tau,
                  "a view is far when the SVM puts more than this on the class's other types "
                  "(default 0.3, in (0, 1))")
      ->check(ConfusableCheck(&tables::ConfusableOptions::tau));
  fit->add_option("--confusable-clear-max", fit_args->confusable_options.clear_max,
                  "a cell is clear (its far views count) when its row puts less than this on the "
                  "class's other types (default 0.15, in (0, 1])")
      ->check(ConfusableCheck(&tables::ConfusableOptions::clear_max));
  fit->add_option("--confusable-prior", fit_args->confusable_options.prior,
                  "m0: each theta's eps is shrunk toward its type's pooled eps by m0 confused "
                  "views' worth of far views (default 20, >= 0)")
      ->check(ConfusableCheck(&tables::ConfusableOptions::prior));
  fit->add_option("--confusable-alpha", fit_args->confusable_options.alpha,
                  "eps(t, theta) is fitted only where the far views exceed what the row expects "
                  "at this family-wise level (Bonferroni over the (type, theta) tested, Poisson "
                  "tail), 0 elsewhere (default 0.05, in (0, 1]; 1: no test)")
      ->check(ConfusableCheck(&tables::ConfusableOptions::alpha));
  RequireAtLeast(*fit, 0, {"--look-pair-scenes"});
  fit_args->world.AddTo(*fit);
  fit->callback([fit, fit_args] { CheckOutputsApart(*fit, {"--out"}), RunFit(*fit_args); });

  auto show_args = std::make_shared<ShowArgs>();
  CLI::App* show = tables->add_subcommand(
      "show", "check a table file and print its dimensions, provenance and a summary");
  show->add_option("table", show_args->table_path, "table file (.ptab)")->required();
  show->add_flag(
      "--json", show_args->json,
      "print the whole table as JSON: dimensions, type names, provenance, "
      "probabilities[t][theta][occl][t'], counts[t][theta][occl], the look concentrations "
      "concentrations[t][theta][occl], confusion_groups[t] and the confusable weights "
      "confusable_weights[t][theta]");
  show->add_option("--png", show_args->png_path,
                   "also draw P(correct type) over theta x occlusion per true type");
  show->callback([show, show_args] { CheckOutputsApart(*show, {"--png"}), RunShow(*show_args); });

  auto compare_args = std::make_shared<CompareArgs>();
  CLI::App* compare = tables->add_subcommand(
      "compare",
      "max and mean absolute difference and mean KL divergence, per true type, and the largest "
      "differences of the look concentrations and of the confusable weights (and where)");
  compare->add_option("a", compare_args->a_path, "first table (.ptab)")->required();
  compare->add_option("b", compare_args->b_path, "second table (.ptab)")->required();
  compare->add_flag("--json", compare_args->json, "print one JSON object on stdout");
  compare->callback([compare_args] { RunCompare(*compare_args); });

  auto synthetic_args = std::make_shared<SyntheticArgs>();
  CLI::App* synthetic = tables->add_subcommand(
      "synthetic",
      "write the synthetic demo/test table (not a calibration), the one `--table "
      "builtin:synthetic` builds: with h = occlusion level / 10, read right with 1 - h, the "
      "rest spread over the other types, except that a type of a two-tone pair is read alike "
      "as itself or its partner with h (docs/tables.md)");
  synthetic->add_option("--out", synthetic_args->out_path, "output table (.ptab)")->required();
  synthetic
      ->add_option("--floor", synthetic_args->floor,
                   "mix every row with the uniform distribution by this weight (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  synthetic_args->world.AddTo(*synthetic);
  synthetic->callback([synthetic, synthetic_args] {
    CheckOutputsApart(*synthetic, {"--out"}), RunSynthetic(*synthetic_args);
  });
}

}  // namespace actsee::apps
