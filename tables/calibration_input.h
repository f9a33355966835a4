// The bridge from a calibration dataset and the colour SVM to the plain
// clusters the estimation takes (tables/soft_counts.h), with the guards that
// keep the SVM's own training data (LoadCalibrationSvm) and a dataset of
// another camera's region cells out of the table.
#pragma once

#include <string>
#include <vector>

#include "core/catalog.h"
#include "datagen/dataset.h"
#include "models/colour_svm.h"
#include "models/model_provenance.h"
#include "tables/soft_counts.h"

namespace actsee::tables {

// The colour SVM of `models_dir` that classifies the calibration set `data`
// (tables fit, bench/tables/bearing_probe), its provenance in `model`:
// ColourSvm::Load with the data's feature spec, then the checks that the two
// belong together. @throws InputError naming data.path when `data` is the
// SVM's training set (models::CheckNotTrainingData: the same file, or an
// equal content hash) or when the dataset's type names (where it records
// any) differ from the model's; naming `models_dir` when the SVM has no
// probability estimates.
models::ColourSvm LoadCalibrationSvm(const std::string& models_dir, const datagen::Dataset& data,
                                     models::ModelProvenance* model);

// @throws InputError naming the file and /@camera_json when the catalog has
// a two-colour type and the dataset was rendered by a camera whose pose is
// not the reference camera's (core::IsReferenceView): its region cells
// would mean another view to the planner's model, which computes them
// through the reference camera. The camera is read by the one reader of a
// dataset's camera_json, datagen::CameraFromJson, which requires every key:
// a camera_json that is not JSON, not an object, lacks a key or holds a key
// of the wrong kind is refused in one line naming the file, /@camera_json
// and the key. Single-colour catalogs pass without reading it (their cells
// are eq. 2's, camera-free).
// Also when a two-colour type's row (/clusters or /missed) has a cell that
// its region ratios do not make under this build's region levels
// (core::RegionLevelEdges): a dataset labelled with other levels, refused
// with a message to regenerate it (ratios within 1e-6 of an edge pass: the
// file rounds them to float32).
void CheckRegionCellsCamera(const datagen::Dataset& calibration, const core::Catalog& catalog);

// One sample per cluster row, with the SVM's probabilities of that row
// (row-major [rows][num_types], as ColourSvm::PredictProba returns them) and
// its observation cell, then one per missed-object row ("not seen").
// @throws InputError when the sizes disagree.
std::vector<CalibrationCluster> ClustersFromDataset(const datagen::ClusterTable& table,
                                                    const std::vector<double>& probabilities,
                                                    int num_types,
                                                    const datagen::MissedTable& missed = {});

// The table's shape for a catalog: each type's cell scheme (core::CellSchemeOf).
TableShape ShapeForCatalog(const core::Catalog& catalog, int theta_levels);

// "fnv1a64:<16 hex digits>" of the bytes of a file (the model manifest's
// identity in a table's provenance). @throws InputError if unreadable.
std::string FileHash(const std::string& path);

}  // namespace actsee::tables
