// Benchmark of the default report set (confusion, position, tables) on a
// seeded synthetic test set of N clusters (default 20 000): prints one JSON
// object with the seconds of each report. `--out DIR` also writes the three
// reports under DIR (to look at the pictures).
//   evaluate_report_bench [--clusters N] [--seed S] [--out DIR]
//   evaluate_report_bench --end-to-end [--clusters N] [--threads T]
// --end-to-end writes an HDF5 test set with the default feature spec, trains
// an SVM and a position regressor on 2 000 other clusters (not timed), and
// times RunConfusionReport, RunPositionReport and RunTablesReport: reading
// the file, the classifier, the reports and writing them, as
// `actsee evaluate` does.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "datagen/dataset.h"
#include "evaluate/confusion_report.h"
#include "evaluate/dataset_reports.h"
#include "evaluate/position_report.h"
#include "evaluate/report_files.h"
#include "evaluate/table_calibration.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "tables/table_file.h"
#include "tests/models/synthetic.h"
#include "tests/support/dataset_builder.h"

namespace {

using namespace actsee::evaluate;
using Clock = std::chrono::steady_clock;

const std::vector<std::string> kNames = {"pink_blue",     "yellow_blue", "orange_block",
                                         "pink_cylinder", "green_block", "purple_cup"};

struct Synthetic {
  std::vector<ClassifiedCluster> classified;
  std::vector<PositionSample> positions;
  std::vector<CalibrationSample> calibration;
};

// The classifier's distribution: mass on the true type falling with
// occlusion; a two-tone box turned sideways looks like the other one.
Synthetic Make(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> type(0, 5), theta(0, 9), occl(0, 9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  Synthetic s;
  for (std::size_t i = 0; i < n; ++i) {
    const int t = type(rng), th = theta(rng), o = occl(rng);
    const std::int64_t scene = static_cast<std::int64_t>(i / 6);
    std::vector<double> q(6, 0.0);
    const double keep = std::max(0.2, 0.95 - 0.07 * o);
    double rest = 1.0 - keep;
    q[t] = keep;
    if ((t == 0 || t == 1) && (th == 2 || th == 3 || th == 7 || th == 8)) {
      q[t] *= 0.6;
      q[1 - t] += keep * 0.4;
    }
    for (int k = 0; k < 6; ++k) {
      if (k != t) q[k] += rest / 5.0;
    }
    double sum = 0.0;
    for (double& v : q) {
      v *= std::exp(0.3 * noise(rng));
      sum += v;
    }
    for (double& v : q) v /= sum;
    // Predicted type: argmax of a draw-perturbed q.
    std::discrete_distribution<int> draw(q.begin(), q.end());
    const int predicted = unit(rng) < 0.5
                              ? draw(rng)
                              : static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
    const double visib = std::clamp(1.0 - 0.1 * o - 0.1 * unit(rng) + 0.05, 0.0, 1.0);
    s.classified.push_back({t, predicted, th, o, visib, scene});
    const double x = 2 * (i % 12) + 1, y = 2 * (i % 17) + 1;
    PositionSample p;
    p.occlusion_level = o;
    p.true_x_cm = x;
    p.true_y_cm = y;
    p.predicted_x_cm = x + noise(rng) * (0.4 + 0.1 * o);
    p.predicted_y_cm = y + noise(rng) * (0.4 + 0.1 * o);
    p.centroid_x_cm = x + 1.0 + noise(rng) * 0.5;  // the visible surface is in front
    p.centroid_y_cm = y + noise(rng) * (0.5 + 0.2 * o);
    s.positions.push_back(p);
    s.calibration.push_back({t, th, o, scene, q});
  }
  return s;
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

int EndToEnd(std::size_t n, int threads) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("actsee-evaluate-bench-" + std::to_string(static_cast<long>(::getpid())));
  fs::create_directories(dir);
  const actsee::datagen::FeatureSpec spec;  // the default: 256-bin histogram
  actsee::testing::SyntheticOptions o;
  o.rows = 2000;
  o.noise = 0.6;
  o.seed = 11;
  const auto train = actsee::testing::MakeSyntheticTable(o, spec);
  actsee::models::ModelProvenance p;
  p.feature_spec = spec;
  p.type_names = kNames;
  const auto svm =
      actsee::models::ColourSvm::Fit(train.histogram, spec.histogram_size(), train.type, 6, {});
  svm.Save((dir / "models").string(), p);
  actsee::models::PositionRegressor::Fit(train, {}, {}).Save((dir / "models").string(), p);
  o.rows = static_cast<int>(n);
  o.seed = 12;
  actsee::datagen::WriteDataset(
      (dir / "test.h5").string(),
      actsee::testing::DatasetOf(actsee::testing::MakeSyntheticTable(o, spec), 1, kNames, "bench"));
  actsee::tables::WriteTableFile((dir / "t.ptab").string(),
                                 actsee::planner::ObservationTable(kNames, 10, 10));

  DatasetReportOptions options;
  options.data_path = (dir / "test.h5").string();
  options.models_dir = (dir / "models").string();
  options.table_path = (dir / "t.ptab").string();
  options.threads = threads;
  auto start = Clock::now();
  options.out_dir = (dir / "confusion").string();
  RunConfusionReport(options);
  const double confusion_s = Seconds(start);
  start = Clock::now();
  options.out_dir = (dir / "position").string();
  RunPositionReport(options);
  const double position_s = Seconds(start);
  start = Clock::now();
  options.out_dir = (dir / "tables").string();
  RunTablesReport(options);
  const double tables_s = Seconds(start);
  std::printf(
      "{\"benchmark\": \"evaluate_end_to_end\", \"clusters\": %zu, \"threads\": %d, "
      "\"support_vectors\": %d, \"confusion_s\": %.3f, \"position_s\": %.3f, \"tables_s\": %.3f, "
      "\"total_s\": %.3f}\n",
      n, threads, svm.num_support_vectors(), confusion_s, position_s, tables_s,
      confusion_s + position_s + tables_s);
  fs::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 20000;
  std::uint64_t seed = 1;
  std::string out;
  bool end_to_end = false;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--end-to-end") {
      end_to_end = true;
      continue;
    }
    if (i + 1 >= argc) break;
    if (flag == "--clusters")
      n = std::strtoull(argv[++i], nullptr, 10);
    else if (flag == "--seed")
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (flag == "--out")
      out = argv[++i];
    else if (flag == "--threads")
      threads = std::atoi(argv[++i]);
  }
  if (end_to_end) return EndToEnd(n, threads);
  const Synthetic data = Make(n, seed);
  // The table under test: add-one counts of a separate synthetic set.
  const Synthetic calib = Make(n, seed + 1);
  const auto table =
      AddOneTable(calib.calibration, actsee::planner::ObservationTable(kNames, 10, 10));

  auto start = Clock::now();
  const ConfusionReport confusion = MakeConfusionReport(data.classified, kNames);
  const auto confusion_files = ConfusionReportFiles(confusion, {{"dataset", "synthetic"}});
  const double confusion_s = Seconds(start);
  start = Clock::now();
  const auto position_files = PositionReportFiles(MakePositionReport(data.positions), {});
  const double position_s = Seconds(start);
  start = Clock::now();
  const auto tables_files =
      TableCalibrationFiles(MakeTableCalibrationReport(table, data.calibration), {});
  const double tables_s = Seconds(start);
  if (!out.empty()) {
    WriteReportDirectory(out + "/confusion", confusion_files);
    WriteReportDirectory(out + "/position", position_files);
    WriteReportDirectory(out + "/tables", tables_files);
  }
  std::printf(
      "{\"benchmark\": \"evaluate_report\", \"clusters\": %zu, \"bootstrap_replicates\": %d, "
      "\"confusion_s\": %.3f, \"position_s\": %.3f, \"tables_s\": %.3f, \"total_s\": %.3f}\n",
      n, confusion.options.bootstrap.replicates, confusion_s, position_s, tables_s,
      confusion_s + position_s + tables_s);
  return 0;
}
