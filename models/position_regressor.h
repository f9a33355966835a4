// The position half of the perception model (docs/design.md section 5): from a
// cluster's occupancy grid and geometric summary to the object's true centre
// (x, y) in the shelf frame, in cm. Two OpenCV regression trees, one per
// coordinate, each predicting the offset of the true centre from the
// cluster's visible centroid (the baseline a regressor must beat), so the
// trees learn the camera's bias (a camera sees the front and the unoccluded
// side of an object) rather than the whole shelf. No OpenCV type here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "datagen/dataset.h"
#include "models/model_provenance.h"

namespace actsee::models {

// Where the visible centroid sits in the geometry block of a cluster's
// features (datagen: centroid x, y, z first, in the shelf frame, cm).
inline constexpr int kCentroidXGeometryColumn = 0;
inline constexpr int kCentroidYGeometryColumn = 1;

struct PositionCm {
  double x = 0.0;
  double y = 0.0;
};

struct PositionRegressorOptions {
  int max_depth = 12;        // [1, 25]: OpenCV 4.6 caps tree depth at 25
  int min_sample_count = 5;  // a node with fewer rows is not split, >= 1
  bool IsValid(std::string* why) const;
};

class PositionRegressor {
 public:
  PositionRegressor();
  ~PositionRegressor();
  PositionRegressor(PositionRegressor&&) noexcept;
  PositionRegressor& operator=(PositionRegressor&&) noexcept;
  PositionRegressor(const PositionRegressor&) = delete;
  PositionRegressor& operator=(const PositionRegressor&) = delete;

  // The regressor's input row of a cluster: occupancy, then geometry.
  static int FeatureWidth(const datagen::FeatureSpec& spec);
  // Row-major [table.rows()][FeatureWidth]. @throws InputError when the
  // table's occupancy or geometry columns do not match its spec.
  static std::vector<float> Features(const datagen::ClusterTable& table);
  // The centroid baseline of row r: (geometry[0], geometry[1]).
  static PositionCm Centroid(const datagen::ClusterTable& table, std::size_t row);

  // Fits on rows `rows` of the table (all rows when empty).
  // @throws InputError on too few rows, non-finite values, a spec whose
  // geometry has no centroid, or invalid options (naming the field).
  static PositionRegressor Fit(const datagen::ClusterTable& table,
                               const std::vector<std::size_t>& rows,
                               const PositionRegressorOptions& options);

  bool trained() const;
  const PositionRegressorOptions& options() const;
  const datagen::FeatureSpec& spec() const;
  // `features` points at FeatureWidth(spec()) floats. Read-only: safe to
  // call from several threads.
  PositionCm Predict(const float* features) const;
  // One prediction per table row. @throws InputError on a spec mismatch.
  std::vector<PositionCm> Predict(const datagen::ClusterTable& table) const;

  // Both trees as one OpenCV YAML document, and back.
  // @throws InputError naming `file` when the text is not two valid trees.
  std::string TreesText() const;
  static PositionRegressor FromTreesText(const std::string& text, const std::string& file,
                                         const datagen::FeatureSpec& spec,
                                         const PositionRegressorOptions& options);

  // The model directory: position_trees.yml plus the "position_regressor"
  // section of manifest.json, each written atomically.
  void Save(const std::string& directory, const ModelProvenance& provenance) const;
  // @throws InputError naming the file and field of a missing, corrupt or
  // inconsistent model.
  static PositionRegressor Load(const std::string& directory,
                                ModelProvenance* provenance = nullptr);
  // As Load, and checks the feature spec against the data's.
  static PositionRegressor Load(const std::string& directory, const datagen::FeatureSpec& data_spec,
                                ModelProvenance* provenance = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace actsee::models
