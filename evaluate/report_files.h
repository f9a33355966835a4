// The files of each report: JSON (everything, machine-readable), CSV (one
// table per breakdown) and PNG (what a person would rather look at).
// docs/evaluate.md lists every file and column.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "evaluate/confusion_report.h"
#include "evaluate/position_report.h"
#include "evaluate/report_directory.h"
#include "evaluate/table_calibration.h"

namespace actsee::evaluate {

// Free-form provenance recorded in each JSON (dataset path and hash, model
// directory, table, tool version).
using Provenance = std::map<std::string, std::string>;

// The keys written as JSON booleans (their value "true" or "false"), the
// marks of figures that are not held out, let through by `evaluate
// --allow-training-data`: the test set is the models' own training set, the
// tables test set is the table's calibration set, the tables report's --calib
// set (its add-one baseline's) is the SVM's training set. A report on held-out
// data has none of them.
inline constexpr const char* kOnTrainingData = "on_training_data";
inline constexpr const char* kOnCalibrationData = "on_calibration_data";
inline constexpr const char* kCalibrationOnTrainingData = "calibration_on_training_data";

// confusion.json, confusion_by_occlusion.csv, confusion_by_visibility.csv,
// accuracy_by_group.csv, accuracy_by_type_theta.csv,
// accuracy_by_type_occlusion.csv, confusion_by_occlusion.png,
// confusion_by_visibility.png, accuracy_by_occlusion.png,
// accuracy_by_visibility.png, accuracy_by_type_theta.png.
std::vector<ReportFile> ConfusionReportFiles(const ConfusionReport& report,
                                             const Provenance& provenance);

// position.json, position.csv, position_error.png, position_in_cell.png.
std::vector<ReportFile> PositionReportFiles(const PositionReport& report,
                                            const Provenance& provenance);

// tables.json, reliability.csv, disagreement.csv, reliability.png,
// disagreement.png.
std::vector<ReportFile> TableCalibrationFiles(const TableCalibrationReport& report,
                                              const Provenance& provenance,
                                              std::size_t top_cells = 20);

// CSV field: quoted when it holds a comma, quote or newline.
std::string CsvField(const std::string& value);
// Shortest round-trip text of a double ("nan" never appears: NaN -> "").
std::string CsvNumber(double value);

}  // namespace actsee::evaluate
