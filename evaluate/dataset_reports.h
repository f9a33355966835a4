// The three evaluation reports made from files (docs/design.md section 8,
// `actsee evaluate confusion|position|tables`): read the test dataset and
// the model directory, check they belong together, run the models over the
// test clusters and write the report directory whole. Merged clusters (one
// cluster over two objects) are left out and counted, as tables/ does.
// The pipeline's evaluate stages run the same drivers (the Make* forms,
// which write nothing), so that their reports are these commands' bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evaluate/confusion_report.h"
#include "evaluate/position_report.h"
#include "evaluate/report_directory.h"
#include "evaluate/table_calibration.h"

namespace actsee::evaluate {

struct DatasetReportOptions {
  std::string data_path;   // TEST.h5
  std::string models_dir;  // models/
  std::string table_path;  // T.ptab (tables report only)
  std::string calib_path;  // CALIB.h5 (tables report, optional: add-one baseline)
  std::string out_dir;     // reports/X
  int bootstrap_replicates = 1000;
  std::uint64_t seed = 1;  // bootstrap seed
  int threads = 0;         // classifier threads; 0: all cores
  int folds = 5;           // add-one cross-validation without --calib
  // --allow-training-data: a set that is not held out is evaluated, and the
  // report's provenance records which; without it such a set is refused. By
  // models::DatasetMatch: a test set that is the models' own training set
  // (the SVM's for confusion and tables, the position regressor's for
  // position; "on_training_data": true), the tables test set that is the
  // table's calibration set (its provenance's calibration.path and
  // calibration.content_hash; "on_calibration_data": true), a --calib set
  // that is the SVM's training set ("calibration_on_training_data": true).
  // A held-out set's report is the same bytes either way.
  bool allow_training_data = false;
  // The names the provenance records for the inputs; empty: the paths
  // above (the pipeline names its run directory's files relative to it).
  std::string data_name, models_name, table_name, calib_name;
  // The shelf grid the reports bin by: orientation levels (confusion) and
  // the cell size of "in the right cell" (position). One default each,
  // core::Shelf's, which the command line uses; the pipeline passes its
  // configured shelf's (docs/evaluate.md).
  int theta_levels = 10;
  double cell_cm = 2.0;
};

// What a run did, for the command line's one-line summary.
struct DatasetReportSummary {
  std::size_t clusters = 0;  // clusters evaluated
  std::size_t merged_left_out = 0;
  std::string headline;  // "accuracy 0.912 [0.908, 0.916], macro-F1 0.90"
};

// A report made and not yet written: the report, its files and the summary.
template <typename Report>
struct DatasetReport {
  Report report;
  std::vector<ReportFile> files;
  DatasetReportSummary summary;
};

// Each @throws InputError (one line, naming the file and field) when a file
// is missing or malformed, the test set is the model's training set, the
// tables test set the table's calibration set or --calib the SVM's training
// set (unless allow_training_data), the dataset's feature spec or type names differ
// from the models', the table's type names differ from the models', the
// test set has no (unmerged) clusters, or the output cannot be written. No
// report directory is left behind on failure.
// The Make* forms read, check and compute but write nothing (out_dir is
// not used); the Run* forms check out_dir first and write the report
// directory whole.
DatasetReport<ConfusionReport> MakeConfusionReportFromFiles(const DatasetReportOptions& options);
DatasetReport<PositionReport> MakePositionReportFromFiles(const DatasetReportOptions& options);
DatasetReport<TableCalibrationReport> MakeTablesReportFromFiles(
    const DatasetReportOptions& options);
DatasetReportSummary RunConfusionReport(const DatasetReportOptions& options);
DatasetReportSummary RunPositionReport(const DatasetReportOptions& options);
DatasetReportSummary RunTablesReport(const DatasetReportOptions& options);

}  // namespace actsee::evaluate
