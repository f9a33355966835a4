// Segmentation as the robot does it (docs/design.md section 4): the depth image
// becomes an organised point cloud in the shelf frame (PCL), the shelf is
// removed (crop to the interior, RANSAC plane for the floor), and the rest
// is split into Euclidean clusters (OrganizedConnectedComponentSegmentation
// with EuclideanClusterComparator). No PCL type appears here.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/camera.h"
#include "core/shelf.h"
#include "datagen/config.h"
#include "datagen/renderer.h"

namespace actsee::datagen {

struct Cluster {
  std::vector<int> pixels;  // image indices (v * width + u), increasing
};

struct Segmentation {
  PixelRect roi;
  // Shelf-frame point (cm) of each ROI pixel, row-major over the ROI; NaN
  // where the depth has no reading.
  std::vector<Eigen::Vector3f> points_cm;
  bool floor_found = false;
  Eigen::Vector4f floor_plane{0, 0, 1, 0};  // a x + b y + c z + d = 0, metres
  std::vector<Cluster> clusters;            // ordered by first pixel

  // Point of image pixel p (which must lie in the ROI).
  const Eigen::Vector3f& PointOfPixel(int p, int image_width) const {
    const int u = p % image_width, v = p / image_width;
    return points_cm[static_cast<std::size_t>(v - roi.y0) * roi.width() + (u - roi.x0)];
  }
};

// Holds the clouds it reuses from frame to frame: one per thread.
class Segmenter {
 public:
  Segmenter(const core::Camera& camera, const core::Shelf& shelf,
            const SegmentationOptions& options, const PixelRect& roi);
  ~Segmenter();
  Segmenter(Segmenter&&) noexcept;
  Segmenter& operator=(Segmenter&&) noexcept;

  // Segments the frame's depth inside the ROI. Deterministic.
  void Segment(const Frame& frame, Segmentation* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace actsee::datagen
