// `actsee tables fit|show|compare|synthetic`: fit a table from a calibration
// dataset and the colour SVM, inspect a table file (text, JSON, PNG), compare
// two tables, and write the demo table (issue 5).
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/occlusion.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "planner/table_reader.h"
#include "tables/calibration_input.h"
#include "tables/estimate_table.h"
#include "tables/synthetic_table.h"
#include "tables/table_compare.h"
#include "tables/table_file.h"
#include "tables/table_picture.h"

namespace actsee::apps {
namespace {

tables::TableData LoadTable(const std::string& path) {
  const planner::ObservationTable t = planner::ReadObservationTable(path);
  tables::TableData d;
  d.type_names = t.type_names();
  d.theta_levels = t.theta_levels();
  d.occlusion_levels = t.whole_levels();
  // Version 1 tables only (whole-object cells, P(not seen) = 0): drop the
  // "not seen" entry of each row.
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    const float* row = t.probabilities().data() + r * t.row_size();
    d.probabilities.insert(d.probabilities.end(), row, row + t.num_types());
  }
  d.counts = t.counts();
  d.provenance = t.provenance();
  return d;
}

nlohmann::ordered_json TableJson(const std::string& path, const tables::TableData& t) {
  nlohmann::ordered_json probabilities = nlohmann::ordered_json::array();
  nlohmann::ordered_json counts = nlohmann::ordered_json::array();
  for (int a = 0; a < t.num_types(); ++a) {
    nlohmann::ordered_json p_type = nlohmann::ordered_json::array();
    nlohmann::ordered_json c_type = nlohmann::ordered_json::array();
    for (int h = 0; h < t.theta_levels; ++h) {
      nlohmann::ordered_json p_theta = nlohmann::ordered_json::array();
      nlohmann::ordered_json c_theta = nlohmann::ordered_json::array();
      for (int o = 0; o < t.occlusion_levels; ++o) {
        const float* row = t.Row(a, h, o);
        p_theta.push_back(std::vector<double>(row, row + t.num_types()));
        c_theta.push_back(t.counts[t.RowIndex(a, h, o)]);
      }
      p_type.push_back(p_theta);
      c_type.push_back(c_theta);
    }
    probabilities.push_back(p_type);
    counts.push_back(c_type);
  }
  nlohmann::ordered_json provenance = nlohmann::ordered_json::object();
  for (const auto& [key, value] : t.provenance) provenance[key] = value;
  return {{"file", path},
          {"format_version", fmt::format("{}.{}", tables::kTableMajorVersion,
                                         tables::kTableMinorVersion)},
          {"num_types", t.num_types()},
          {"theta_levels", t.theta_levels},
          {"occlusion_levels", t.occlusion_levels},
          {"type_names", t.type_names},
          {"provenance", provenance},
          {"probabilities", probabilities},
          {"counts", counts}};
}

void PrintSummary(const std::string& path, const tables::TableData& t) {
  std::cout << fmt::format("{}: {} types x {} theta levels x {} occlusion levels\n", path,
                           t.num_types(), t.theta_levels, t.occlusion_levels);
  for (const auto& [key, value] : t.provenance) {
    std::cout << fmt::format("  {} = {}\n", key, value);
  }
  const int last = t.occlusion_levels - 1;
  const int mid = t.occlusion_levels / 2;
  std::cout << fmt::format("{:<16} {:>10} {:>11} {:>11} {:>11}  {}\n", "true type", "clusters",
                           "P(ok) o=0", fmt::format("P(ok) o={}", mid),
                           fmt::format("P(ok) o={}", last), "most likely wrong (mean over cells)");
  for (int a = 0; a < t.num_types(); ++a) {
    std::uint64_t clusters = 0;
    double correct[3] = {0, 0, 0};
    std::vector<double> wrong(t.num_types(), 0.0);
    for (int h = 0; h < t.theta_levels; ++h) {
      for (int o = 0; o < t.occlusion_levels; ++o) {
        const float* row = t.Row(a, h, o);
        clusters += t.counts[t.RowIndex(a, h, o)];
        if (o == 0) correct[0] += row[a] / t.theta_levels;
        if (o == mid) correct[1] += row[a] / t.theta_levels;
        if (o == last) correct[2] += row[a] / t.theta_levels;
        for (int u = 0; u < t.num_types(); ++u) {
          if (u != a) wrong[u] += row[u];
        }
      }
    }
    int worst = -1;
    for (int u = 0; u < t.num_types(); ++u) {
      if (u != a && (worst < 0 || wrong[u] > wrong[worst])) worst = u;
    }
    const double cells = static_cast<double>(t.theta_levels) * t.occlusion_levels;
    std::cout << fmt::format("{:<16} {:>10} {:>11.3f} {:>11.3f} {:>11.3f}  {}\n",
                             t.type_names[a], clusters, correct[0], correct[1], correct[2],
                             worst < 0 ? std::string("-")
                                       : fmt::format("{} ({:.3f})", t.type_names[worst],
                                                     wrong[worst] / cells));
  }
}

struct ShowArgs {
  std::string table_path;
  bool json = false;
  std::string png_path;
};

void RunShow(const ShowArgs& args) {
  const tables::TableData t = LoadTable(args.table_path);
  if (args.json) {
    std::cout << TableJson(args.table_path, t).dump(2) << "\n";
  } else {
    PrintSummary(args.table_path, t);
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
  const tables::TableData a = LoadTable(args.a_path);
  const tables::TableData b = LoadTable(args.b_path);
  const tables::TableDifference d = tables::CompareTables(a, b);
  if (args.json) {
    nlohmann::ordered_json per_type = nlohmann::ordered_json::array();
    for (const tables::TypeDifference& x : d.per_type) {
      per_type.push_back({{"type", x.type_name},
                          {"max_abs", x.max_abs},
                          {"mean_abs", x.mean_abs},
                          {"mean_kl", x.mean_kl}});
    }
    nlohmann::ordered_json out = {
        {"a", args.a_path},
        {"b", args.b_path},
        {"overall",
         {{"max_abs", d.overall.max_abs}, {"mean_abs", d.overall.mean_abs}, {"mean_kl", d.overall.mean_kl}}},
        {"per_type", per_type}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("A = {}\nB = {}\nKL(A || B) in nats per row (B floored at 1e-9)\n",
                           args.a_path, args.b_path);
  std::cout << fmt::format("{:<16} {:>10} {:>10} {:>10}\n", "true type", "max |A-B|",
                           "mean |A-B|", "mean KL");
  for (const tables::TypeDifference& x : d.per_type) {
    std::cout << fmt::format("{:<16} {:>10.5f} {:>10.5f} {:>10.5f}\n", x.type_name, x.max_abs,
                             x.mean_abs, x.mean_kl);
  }
  std::cout << fmt::format("{:<16} {:>10.5f} {:>10.5f} {:>10.5f}\n", "all", d.overall.max_abs,
                           d.overall.mean_abs, d.overall.mean_kl);
}

struct SyntheticArgs {
  WorldOptions world;
  std::string out_path;
  double floor = 0.0;
};

void RunSynthetic(const SyntheticArgs& args) {
  const tables::TableData t = tables::SyntheticTable(args.world.LoadCatalog(),
                                                     args.world.LoadShelf(),
                                                     core::kOcclusionLevels, args.floor);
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
};

void RunFit(const FitArgs& args) {
  const datagen::Dataset data = datagen::ReadDataset(args.data_path);
  models::ModelProvenance model;
  const models::ColourSvm svm = models::ColourSvm::Load(args.models_dir, data.clusters.spec, &model);
  tables::CheckNotTrainingData(data, model);
  if (!data.type_names.empty() && data.type_names != model.type_names) {
    throw InputError(fmt::format("{}: the dataset's type names differ from the model's in {}",
                                 args.data_path, args.models_dir));
  }
  if (!svm.has_probability()) {
    throw InputError(fmt::format("{}: the SVM was trained without probability estimates",
                                 args.models_dir));
  }
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  if (model.type_names != catalog.Names()) {
    throw InputError(fmt::format("{}: the model's types are not the catalog's", args.models_dir));
  }
  const std::vector<tables::CalibrationCluster> clusters = tables::ClustersFromDataset(
      data.clusters, svm.PredictProba(data.clusters), svm.num_types());

  tables::EstimateOptions options;
  options.cv.seed = args.seed;
  options.cv.folds = args.folds;
  options.cross_validate = !args.no_cross_validation;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  auto line = std::make_shared<core::ProgressLine>("cross-validation over scenes", "fits", &std::cerr, terminal);
  if (terminal) options.cv.progress = [line](int fits) { line->Update(fits, 0); };
  if (args.tie_cylinder_theta) {
    for (const core::ObjectType& type : catalog.types()) {
      options.fit.tie_theta.push_back(core::TraitsOf(type.shape).round);
    }
  }
  tables::EstimateReport report;
  tables::TableData table = tables::EstimateTable(clusters, catalog.Names(), shelf.theta_levels,
                                                  core::kOcclusionLevels, options, &report);
  line->Finish();
  auto& p = table.provenance;
  p["calibration.path"] = args.data_path;
  p["calibration.content_hash"] = data.content_hash;
  p["calibration.clusters"] = std::to_string(data.clusters.rows());
  p["calibration.merged_left_out"] = std::to_string(report.merged_left_out);
  p["calibration.seed"] = std::to_string(data.seed);
  p["model.directory"] = args.models_dir;
  p["model.manifest_hash"] = tables::FileHash(args.models_dir + "/manifest.json");
  p["model.training_content_hash"] = model.training_data.content_hash;
  tables::WriteTableFile(args.out_path, table);

  std::cout << fmt::format("{}: {} clusters, {} used, {} merged left out\n", args.data_path,
                           data.clusters.rows(), report.clusters_used, report.merged_left_out);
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
  std::cout << fmt::format("Ceres: {} ({} iterations)\n", report.fit.termination,
                           report.fit.iterations);
  if (!report.fit.converged) {
    std::cerr << "actsee: warning: the final fit stopped before convergence\n";
  }
  std::cout << "wrote " << args.out_path << "\n";
}

}  // namespace

void AddTablesCommands(CLI::App& app) {
  CLI::App* tables = app.add_subcommand(
      "tables", "observation tables p(t'|t,theta,occl): fit, inspect, compare");
  tables->require_subcommand(1);

  auto fit_args = std::make_shared<FitArgs>();
  CLI::App* fit = tables->add_subcommand(
      "fit",
      "fit p(t'|t,theta,occl) from a calibration dataset (never the SVM's training set) with "
      "the SVM's probabilities as soft counts; Ceres MAP fit with priors chosen by held-out "
      "log-likelihood");
  fit->add_option("--data", fit_args->data_path, "calibration dataset (HDF5)")->required();
  fit->add_option("--models", fit_args->models_dir, "model directory holding the colour SVM")
      ->required();
  fit->add_option("--out", fit_args->out_path, "output table (.ptab)")->required();
  AddSeedOption(*fit, fit_args->seed, "seed of the cross-validation folds (default 1)");
  fit->add_option("--folds", fit_args->folds, "folds over scenes (default 5)")
      ->check(CLI::Range(2, 100));
  fit->add_flag("--tie-cylinder-theta", fit_args->tie_cylinder_theta,
                "one row per occlusion level for cylinders (every round shape: rotationally symmetric)");
  fit->add_flag("--no-cross-validation", fit_args->no_cross_validation,
                "use the default prior strengths instead of choosing them");
  fit_args->world.AddTo(*fit);
  fit->callback([fit, fit_args] { CheckOutputsApart(*fit, {"--out"}), RunFit(*fit_args); });

  auto show_args = std::make_shared<ShowArgs>();
  CLI::App* show = tables->add_subcommand(
      "show", "check a table file and print its dimensions, provenance and a summary");
  show->add_option("table", show_args->table_path, "table file (.ptab)")->required();
  show->add_flag("--json", show_args->json,
                 "print the whole table as JSON: dimensions, type names, provenance, "
                 "probabilities[t][theta][occl][t'] and counts[t][theta][occl]");
  show->add_option("--png", show_args->png_path,
                   "also draw P(correct type) over theta x occlusion per true type");
  show->callback([show, show_args] { CheckOutputsApart(*show, {"--png"}), RunShow(*show_args); });

  auto compare_args = std::make_shared<CompareArgs>();
  CLI::App* compare = tables->add_subcommand(
      "compare", "max and mean absolute difference and mean KL divergence, per true type");
  compare->add_option("a", compare_args->a_path, "first table (.ptab)")->required();
  compare->add_option("b", compare_args->b_path, "second table (.ptab)")->required();
  compare->add_flag("--json", compare_args->json, "print one JSON object on stdout");
  compare->callback([compare_args] { RunCompare(*compare_args); });

  auto synthetic_args = std::make_shared<SyntheticArgs>();
  CLI::App* synthetic = tables->add_subcommand(
      "synthetic",
      "write the synthetic demo/test table (not a calibration): correct with probability "
      "1 - occl/10, the rest spread over the other types, pink_blue read as yellow_blue when "
      "its pink half is hidden");
  synthetic->add_option("--out", synthetic_args->out_path, "output table (.ptab)")->required();
  synthetic->add_option("--floor", synthetic_args->floor,
                        "mix every row with the uniform distribution by this weight (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  synthetic_args->world.AddTo(*synthetic);
  synthetic->callback([synthetic, synthetic_args] {
    CheckOutputsApart(*synthetic, {"--out"}), RunSynthetic(*synthetic_args);
  });
}

}  // namespace actsee::apps
