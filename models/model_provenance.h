// What a saved model records about where it came from (docs/design.md section 5):
// the feature spec it expects, the catalog's type names, the training
// dataset's identity and the figures its training reported. Stored in the
// model directory's manifest.json beside each model.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datagen/dataset.h"

namespace actsee::models {

// Identity of a dataset: where it was read from (as the user gave it, or
// the pipeline's run-relative name), how many rows were used, and its
// content hash (datagen's Dataset::content_hash).
struct DatasetIdentity {
  std::string path;
  std::uint64_t rows = 0;
  std::string content_hash;
};

struct ModelProvenance {
  datagen::FeatureSpec feature_spec;
  std::vector<std::string> type_names;  // index = type id of PredictProba
  DatasetIdentity training_data;
  // Figures of the training run that its inputs fix, e.g. {"cv_accuracy",
  // 0.97}; never a wall time (tables fit records the manifest's hash).
  std::vector<std::pair<std::string, double>> metrics;
  std::string tool_version;  // filled by Save; read back by Load
};

// The first field in which a model's feature spec differs from the data's,
// as "feature_spec.hue_bins: model has 16, data has 8"; empty when equal.
std::string FeatureSpecDifference(const datagen::FeatureSpec& model,
                                  const datagen::FeatureSpec& data);

// @throws InputError "<where>: feature spec does not match the data:
// feature_spec.hue_bins: model has 16, data has 8" when they differ.
void CheckFeatureSpec(const datagen::FeatureSpec& model, const datagen::FeatureSpec& data,
                      const std::string& where);

// How a recorded dataset was used, for the messages of DatasetMatch:
// `fitted_on` ends "this is the file ..." ("the SVM was trained on"),
// `path_field` names the recorded path ("training_data.path") and
// `recorded_set` ends "content hash H equals ..." ("the SVM's training data").
struct DatasetUse {
  std::string fitted_on, path_field, recorded_set;
};

// How `data` is the dataset `recorded` identifies (a model's training data,
// a table's calibration data), as the middle of a message: "this is the file
// <fitted_on> (<path_field> /abs/train.h5)" when `recorded` has an absolute
// path that resolves to data.path, or "content hash H equals <recorded_set>
// (train.h5)"; empty when it is neither. Only an absolute recorded path names
// one file: a relative one (the pipeline records run-relative names,
// `data/train/train.h5`) was relative to a directory that is not kept, so
// the content hash decides. The one matching rule of every held-out guard.
std::string DatasetMatch(const datagen::Dataset& data, const DatasetIdentity& recorded,
                         const DatasetUse& use);

// DatasetMatch of `model`'s training data, the model named `model_name`
// ("SVM", "position regressor"): "this is the file the SVM was trained on
// (training_data.path /abs/train.h5)" or "content hash H equals the SVM's
// training data (train.h5)"; empty when it is neither.
std::string TrainingDataMatch(const datagen::Dataset& data, const ModelProvenance& model,
                              const std::string& model_name);

// @throws InputError "<data.path>: <match>; <what_to_do>" when `match` (a
// DatasetMatch) is not empty.
void CheckNoMatch(const datagen::Dataset& data, const std::string& match,
                  const std::string& what_to_do);

// The one guard of a model's training set (tables fit's calibration set,
// evaluate's test set): CheckNoMatch of TrainingDataMatch.
void CheckNotTrainingData(const datagen::Dataset& data, const ModelProvenance& model,
                          const std::string& model_name, const std::string& what_to_do);

// Before training into `directory`: @throws InputError when it holds a
// manifest.json that is not a readable actsee model manifest (training would
// otherwise write its model file and then refuse to update the manifest).
void CheckModelDirectory(const std::string& directory);

}  // namespace actsee::models
