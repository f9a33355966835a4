// From TEST.h5 + models/ (+ T.ptab) to a report directory.
#include "evaluate/dataset_reports.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "core/parallel_for.h"
#include "datagen/dataset.h"
#include "evaluate/confusion_report.h"
#include "evaluate/position_report.h"
#include "evaluate/report_files.h"
#include "evaluate/table_calibration.h"
#include "models/colour_svm.h"
#include "models/model_provenance.h"
#include "models/position_regressor.h"
#include "planner/table_reader.h"

namespace actsee::evaluate {
namespace {

constexpr int kOcclusionLevels = 10;

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out + "]";
}

std::string ManifestOf(const std::string& dir) { return dir + "/manifest.json"; }

// The dataset's type names must be the models' (same order: the type column
// indexes both).
void CheckTypeNames(const datagen::Dataset& data, const models::ModelProvenance& model,
                    const std::string& models_dir, const std::string& model_name) {
  if (data.type_names != model.type_names) {
    throw InputError(ManifestOf(models_dir) + ": " + model_name + " type names " +
                     JoinNames(model.type_names) + " differ from " + data.path + "'s " +
                     JoinNames(data.type_names) + ": dataset and models do not belong together");
  }
}

// Rows that are not merges; @throws InputError when there are none.
std::vector<std::size_t> UsableRows(const datagen::Dataset& data, std::size_t* merged) {
  const datagen::ClusterTable& c = data.clusters;
  std::vector<std::size_t> rows;
  *merged = 0;
  for (std::size_t r = 0; r < c.rows(); ++r) {
    if (c.merged[r] != 0) {
      ++*merged;
    } else {
      rows.push_back(r);
    }
  }
  if (rows.empty()) {
    throw InputError(data.path + ": clusters: the test set is empty" +
                     (*merged > 0 ? std::string(" (every cluster is a merge)") : std::string()));
  }
  return rows;
}

// PredictProba over the given rows, in blocks of 64 rows spread over the
// threads; every row's result is independent of the split.
std::vector<double> Classify(const models::ColourSvm& svm, const datagen::ClusterTable& table,
                             const std::vector<std::size_t>& rows, int threads) {
  const int n = svm.num_types();
  const int width = svm.width();
  if (table.spec.histogram_size() != width) {
    throw InputError("histogram width " + std::to_string(table.spec.histogram_size()) +
                     " differs from the SVM's " + std::to_string(width));
  }
  std::vector<double> out(rows.size() * static_cast<std::size_t>(n));
  constexpr std::size_t kBlock = 64;
  const std::size_t blocks = (rows.size() + kBlock - 1) / kBlock;
  core::ParallelFor(static_cast<std::int64_t>(blocks), threads, [&](int, std::int64_t b) {
    const std::size_t begin = static_cast<std::size_t>(b) * kBlock,
                      end = std::min(rows.size(), begin + kBlock);
    for (std::size_t i = begin; i < end; ++i) {
      svm.PredictProba(table.histogram.data() + rows[i] * static_cast<std::size_t>(width),
                       out.data() + i * n);
    }
  });
  return out;
}

// What a refused set is told to do (the command line's flag and the Python
// keyword): a test set that is the SVM's or the regressor's training set, a
// tables test set that is the table's calibration set, a --calib set that is
// the SVM's training set.
constexpr const char* kUseHeldOutData =
    "evaluate on a held-out test set, or pass --allow-training-data (Python: "
    "allow_training_data=True) for training-set figures on purpose";
constexpr const char* kUseHeldOutTableData =
    "evaluate the table on a held-out test set, or pass --allow-training-data (Python: "
    "allow_training_data=True) for figures on its calibration set on purpose";
constexpr const char* kUseHeldOutCalibration =
    "fit the add-one baseline (--calib) on a set the SVM was not trained on, such as the "
    "table's calibration set, or pass --allow-training-data (Python: allow_training_data=True) "
    "for a baseline fitted on it on purpose";

// Whether `match` (models::DatasetMatch: `data` is a set the figures are not
// held out from) is not empty, which only --allow-training-data lets
// through. @throws InputError "<data.path>: <match>; <what_to_do>" otherwise.
bool NotHeldOut(const DatasetReportOptions& o, const datagen::Dataset& data,
                const std::string& match, const char* what_to_do) {
  if (!o.allow_training_data) models::CheckNoMatch(data, match, what_to_do);
  return !match.empty();
}

// Whether the tables test set is the calibration set the table (read from
// o.table_path) was fit on: its provenance's calibration.path and
// calibration.content_hash, as `tables fit` records them; only
// --allow-training-data lets it through. A table without them (`tables
// synthetic`) was fit on no dataset.
bool OnCalibrationData(const DatasetReportOptions& o, const datagen::Dataset& data,
                       const planner::ObservationTable& table) {
  const auto& p = table.provenance();
  const auto value = [&p](const char* key) {
    const auto it = p.find(key);
    return it == p.end() ? std::string() : it->second;
  };
  const models::DatasetIdentity fit_on{value("calibration.path"), 0,
                                       value("calibration.content_hash")};
  const std::string table_name = "table " + o.table_path;
  const std::string match = models::DatasetMatch(
      data, fit_on,
      {table_name + " was fit on", "calibration.path", table_name + "'s calibration data"});
  return NotHeldOut(o, data, match, kUseHeldOutTableData);
}

struct Loaded {
  datagen::Dataset data;
  models::ColourSvm svm;
  models::ModelProvenance provenance;
  std::vector<std::size_t> rows;
  std::size_t merged = 0;
  std::vector<double> probabilities;  // [rows.size()][num_types]
  bool on_training_data = false;      // the SVM's training set (--allow-training-data)
  bool on_calibration_data = false;   // `fit_table`'s calibration set (likewise)
};

// A test set or the tables report's --calib set, checked against the SVM's
// training set (refused with `what_to_do` unless --allow-training-data) and,
// for the tables test set, against `fit_table`'s calibration set, before it
// is classified.
Loaded LoadClassified(const DatasetReportOptions& o, const std::string& data_path,
                      const char* what_to_do,
                      const planner::ObservationTable* fit_table = nullptr) {
  Loaded l;
  l.data = datagen::ReadDataset(data_path);
  l.svm = models::ColourSvm::Load(o.models_dir, l.data.clusters.spec, &l.provenance);
  l.on_training_data =
      NotHeldOut(o, l.data, models::TrainingDataMatch(l.data, l.provenance, "SVM"), what_to_do);
  if (fit_table != nullptr) l.on_calibration_data = OnCalibrationData(o, l.data, *fit_table);
  CheckTypeNames(l.data, l.provenance, o.models_dir, "colour_svm");
  // Before classifying: a table of other types is refused at once.
  if (fit_table != nullptr && fit_table->type_names() != l.provenance.type_names) {
    throw InputError(o.table_path + ": type names " + JoinNames(fit_table->type_names()) +
                     " differ from the models' " + JoinNames(l.provenance.type_names) + " (" +
                     ManifestOf(o.models_dir) + ")");
  }
  if (!l.svm.has_probability()) {
    throw InputError(ManifestOf(o.models_dir) +
                     ": colour_svm.probability: false, but the "
                     "reports need the SVM's probability outputs");
  }
  l.rows = UsableRows(l.data, &l.merged);
  l.probabilities = Classify(l.svm, l.data.clusters, l.rows, o.threads);
  return l;
}

std::string NameOr(const std::string& name, const std::string& path) {
  return name.empty() ? path : name;
}

// The inputs every report records; "on_training_data" only when true, so
// that a held-out set's report keeps its bytes.
Provenance BaseProvenance(const DatasetReportOptions& o, const datagen::Dataset& data,
                          bool on_training_data) {
  Provenance p = {{"dataset", NameOr(o.data_name, data.path)},
                  {"dataset_content_hash", data.content_hash},
                  {"dataset_tool_version", data.tool_version},
                  {"models", NameOr(o.models_name, o.models_dir)}};
  if (on_training_data) p[kOnTrainingData] = "true";
  return p;
}

int Argmax(const double* p, int n) { return static_cast<int>(std::max_element(p, p + n) - p); }

std::vector<CalibrationSample> Samples(const Loaded& l) {
  const int n = l.svm.num_types();
  const datagen::ClusterTable& c = l.data.clusters;
  std::vector<CalibrationSample> out;
  out.reserve(l.rows.size());
  for (std::size_t i = 0; i < l.rows.size(); ++i) {
    const std::size_t r = l.rows[i];
    CalibrationSample s;
    s.true_type = c.type[r];
    s.theta_level = c.theta_level[r];
    s.occlusion_level = c.cell[r];  // the table's observation cell
    s.scene_id = c.scene_id[r];
    s.probabilities.assign(l.probabilities.begin() + static_cast<std::ptrdiff_t>(i * n),
                           l.probabilities.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

DatasetReport<ConfusionReport> MakeConfusionReportFromFiles(const DatasetReportOptions& o) {
  const Loaded l = LoadClassified(o, o.data_path, kUseHeldOutData);
  const datagen::ClusterTable& c = l.data.clusters;
  const int n = l.svm.num_types();
  std::vector<ClassifiedCluster> clusters;
  clusters.reserve(l.rows.size());
  for (std::size_t i = 0; i < l.rows.size(); ++i) {
    const std::size_t r = l.rows[i];
    clusters.push_back({c.type[r], Argmax(l.probabilities.data() + i * n, n), c.theta_level[r],
                        c.occlusion_level[r], c.visib_fract[r], c.scene_id[r]});
  }
  ConfusionOptions options;
  options.theta_levels = o.theta_levels;
  options.occlusion_levels = kOcclusionLevels;
  options.bootstrap.replicates = o.bootstrap_replicates;
  options.bootstrap.seed = o.seed;
  DatasetReport<ConfusionReport> out;
  ConfusionReport& report = out.report;
  try {
    report = MakeConfusionReport(clusters, l.provenance.type_names, options);
  } catch (const InputError& e) {
    throw InputError(l.data.path + ": " + e.what());
  }
  Provenance p = BaseProvenance(o, l.data, l.on_training_data);
  p["merged_left_out"] = std::to_string(l.merged);
  out.files = ConfusionReportFiles(report, p);
  out.summary = {l.rows.size(), l.merged,
                 "accuracy " + fmt::format("{:.3f}", report.overall.accuracy) + " [" +
                     fmt::format("{:.3f}", report.overall.accuracy_ci.lower) + ", " +
                     fmt::format("{:.3f}", report.overall.accuracy_ci.upper) + "], macro-F1 " +
                     fmt::format("{:.3f}", report.overall.macro_f1)};
  return out;
}

DatasetReport<PositionReport> MakePositionReportFromFiles(const DatasetReportOptions& o) {
  const datagen::Dataset data = datagen::ReadDataset(o.data_path);
  models::ModelProvenance provenance;
  const models::PositionRegressor regressor =
      models::PositionRegressor::Load(o.models_dir, data.clusters.spec, &provenance);
  const bool on_training_data = NotHeldOut(
      o, data, models::TrainingDataMatch(data, provenance, "position regressor"), kUseHeldOutData);
  if (!provenance.type_names.empty()) {
    CheckTypeNames(data, provenance, o.models_dir, "position_regressor");
  }
  std::size_t merged = 0;
  const std::vector<std::size_t> rows = UsableRows(data, &merged);
  const std::vector<models::PositionCm> predicted = regressor.Predict(data.clusters);
  const datagen::ClusterTable& c = data.clusters;
  std::vector<PositionSample> samples;
  samples.reserve(rows.size());
  for (std::size_t r : rows) {
    const models::PositionCm centroid = models::PositionRegressor::Centroid(c, r);
    PositionSample s;
    s.occlusion_level = c.occlusion_level[r];
    s.true_x_cm = c.x_cm[r];
    s.true_y_cm = c.y_cm[r];
    s.predicted_x_cm = predicted[r].x;
    s.predicted_y_cm = predicted[r].y;
    s.centroid_x_cm = centroid.x;
    s.centroid_y_cm = centroid.y;
    samples.push_back(s);
  }
  DatasetReport<PositionReport> out;
  PositionReport& report = out.report;
  PositionOptions options;
  options.cell_cm = o.cell_cm;
  try {
    report = MakePositionReport(samples, options);
  } catch (const InputError& e) {
    throw InputError(data.path + ": " + e.what());
  }
  Provenance p = BaseProvenance(o, data, on_training_data);
  p["merged_left_out"] = std::to_string(merged);
  out.files = PositionReportFiles(report, p);
  out.summary = {rows.size(), merged,
                 "MAE " + fmt::format("{:.2f}", report.overall.model.mae_cm) + " cm (centroid " +
                     fmt::format("{:.2f}", report.overall.centroid.mae_cm) + " cm), in cell " +
                     fmt::format("{:.3f}", report.overall.model.in_cell) + " (centroid " +
                     fmt::format("{:.3f}", report.overall.centroid.in_cell) + ")"};
  return out;
}

DatasetReport<TableCalibrationReport> MakeTablesReportFromFiles(const DatasetReportOptions& o) {
  if (o.table_path.empty()) throw InputError("--table: a table file is required");
  const planner::ObservationTable table = planner::ReadObservationTable(o.table_path);
  const Loaded l = LoadClassified(o, o.data_path, kUseHeldOutData, &table);
  const std::vector<CalibrationSample> test = Samples(l);
  std::vector<CalibrationSample> calibration;
  bool calibration_on_training_data = false;
  if (!o.calib_path.empty()) {
    const Loaded calib = LoadClassified(o, o.calib_path, kUseHeldOutCalibration);
    calibration = Samples(calib);
    calibration_on_training_data = calib.on_training_data;
  }
  DatasetReport<TableCalibrationReport> out;
  TableCalibrationReport& report = out.report;
  try {
    report = MakeTableCalibrationReport(table, test, calibration, o.folds);
  } catch (const InputError& e) {
    throw InputError(l.data.path + ": " + e.what());
  }
  Provenance p = BaseProvenance(o, l.data, l.on_training_data);
  if (l.on_calibration_data) p[kOnCalibrationData] = "true";
  p["table"] = NameOr(o.table_name, o.table_path);
  p["merged_left_out"] = std::to_string(l.merged);
  if (!o.calib_path.empty()) p["calibration"] = NameOr(o.calib_name, o.calib_path);
  if (calibration_on_training_data) p[kCalibrationOnTrainingData] = "true";
  for (const auto& [key, value] : table.provenance()) p["table." + key] = value;
  out.files = TableCalibrationFiles(report, p);
  out.summary = {l.rows.size(), l.merged,
                 "log-likelihood " + fmt::format("{:.4f}", report.table_log_likelihood) +
                     " nats (add-one " + fmt::format("{:.4f}", report.add_one_log_likelihood) +
                     "), ECE " +
                     fmt::format("{:.4f}", report.reliability.expected_calibration_error)};
  return out;
}

namespace {

template <typename Report>
DatasetReportSummary Written(const DatasetReportOptions& o,
                             DatasetReport<Report> (*make)(const DatasetReportOptions&)) {
  CheckReportDirectory(o.out_dir);
  const DatasetReport<Report> r = make(o);
  WriteReportDirectory(o.out_dir, r.files);
  return r.summary;
}

}  // namespace

DatasetReportSummary RunConfusionReport(const DatasetReportOptions& o) {
  return Written(o, &MakeConfusionReportFromFiles);
}

DatasetReportSummary RunPositionReport(const DatasetReportOptions& o) {
  return Written(o, &MakePositionReportFromFiles);
}

DatasetReportSummary RunTablesReport(const DatasetReportOptions& o) {
  return Written(o, &MakeTablesReportFromFiles);
}

}  // namespace actsee::evaluate
