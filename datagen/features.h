// Features of one cluster (docs/design.md section 4): the HSV colour histogram
// (OpenCV calcHist under the cluster's mask, L1-normalised), the occupancy
// grid of its points (the paper's octomap feature) and a geometric summary.
#pragma once

#include "datagen/dataset.h"
#include "datagen/renderer.h"
#include "datagen/segmentation.h"

namespace actsee::datagen {

// Geometry columns (spec.geometry_dims = kGeometryDims), shelf frame, cm.
enum GeometryColumn {
  kCentroidX = 0,
  kCentroidY,
  kCentroidZ,
  kExtentX,
  kExtentY,
  kExtentZ,
  kBoxCentreX,  // centre of the points' bounding box: the occupancy grid's centre
  kBoxCentreY,
  kFrontX,  // largest x: the face that looks at the camera
  kPointCount,
  kGeometryDims
};

// The occupancy grid: nx x ny x nz voxels of voxel_cm, centred in x and y
// on the cluster's bounding box, from the shelf floor (z = 0) up; 1 where a
// point falls, 0 elsewhere; index (ix * ny + iy) * nz + iz.
//
// Writes spec.histogram_size() + spec.occupancy_size() + spec.geometry_dims
// floats to the three outputs. Histogram layout: (h * s_bins + s) * v_bins + v,
// OpenCV's 8-bit HSV (hue 0..180). @throws InputError when the spec's
// geometry_dims is not kGeometryDims or its colour space is not HSV.
class FeatureExtractor {
 public:
  explicit FeatureExtractor(FeatureSpec spec);
  void Compute(const Frame& frame, const Segmentation& segmentation, const Cluster& cluster,
               float* histogram, float* occupancy, float* geometry) const;
  const FeatureSpec& spec() const { return spec_; }

 private:
  FeatureSpec spec_;
};

}  // namespace actsee::datagen
