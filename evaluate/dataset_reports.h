// The three evaluation reports made from files (docs/design.md section 8,
// `actsee evaluate confusion|position|tables`): read the test dataset and
// the model directory, check they belong together, run the models over the
// test clusters and write the report directory whole. Merged clusters (one
// cluster over two objects) are left out and counted, as tables/ does.
#pragma once

#include <cstdint>
#include <string>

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
};

// What a run did, for the command line's one-line summary.
struct DatasetReportSummary {
  std::size_t clusters = 0;  // clusters evaluated
  std::size_t merged_left_out = 0;
  std::string headline;  // "accuracy 0.912 [0.908, 0.916], macro-F1 0.90"
};

// Each @throws InputError (one line, naming the file and field) when a file
// is missing or malformed, the dataset's feature spec or type names differ
// from the models', the table's type names differ from the models', the
// test set has no (unmerged) clusters, or the output cannot be written. No
// report directory is left behind on failure.
DatasetReportSummary RunConfusionReport(const DatasetReportOptions& options);
DatasetReportSummary RunPositionReport(const DatasetReportOptions& options);
DatasetReportSummary RunTablesReport(const DatasetReportOptions& options);

}  // namespace actsee::evaluate
