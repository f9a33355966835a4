// Feature computation; the only datagen file besides the image writer that
// includes OpenCV.
#include "datagen/features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace actsee::datagen {

FeatureExtractor::FeatureExtractor(FeatureSpec spec) : spec_(std::move(spec)) {
  if (spec_.geometry_dims != kGeometryDims) {
    throw InputError("features: geometry_dims must be " + std::to_string(kGeometryDims) + ", got " +
                     std::to_string(spec_.geometry_dims));
  }
  if (spec_.colour_space != "HSV") {
    throw InputError("features: colour_space must be HSV, got '" + spec_.colour_space + "'");
  }
}

void FeatureExtractor::Compute(const Frame& frame, const Segmentation& seg, const Cluster& cluster,
                               float* histogram, float* occupancy, float* geometry) const {
  const int w = frame.width;
  // Image rectangle of the cluster.
  int u0 = w, v0 = frame.height, u1 = 0, v1 = 0;
  for (int p : cluster.pixels) {
    const int u = p % w, v = p / w;
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u + 1);
    v1 = std::max(v1, v + 1);
  }
  // Colour histogram under the cluster's mask.
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb.data()));
  const cv::Rect box(u0, v0, u1 - u0, v1 - v0);
  cv::Mat hsv;
  cv::cvtColor(rgb(box), hsv, cv::COLOR_RGB2HSV);
  cv::Mat mask = cv::Mat::zeros(box.height, box.width, CV_8U);
  for (int p : cluster.pixels) mask.at<std::uint8_t>(p / w - v0, p % w - u0) = 255;
  const int channels[3] = {0, 1, 2};
  const int sizes[3] = {spec_.hue_bins, spec_.saturation_bins, spec_.value_bins};
  const float h_range[2] = {0.0f, 180.0f}, sv_range[2] = {0.0f, 256.0f};
  const float* ranges[3] = {h_range, sv_range, sv_range};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, channels, mask, hist, 3, sizes, ranges, true, false);
  const int n_hist = spec_.histogram_size();
  const float* h = hist.ptr<float>();
  double total = 0.0;
  for (int i = 0; i < n_hist; ++i) total += h[i];
  for (int i = 0; i < n_hist; ++i) {
    histogram[i] = total > 0.0 ? static_cast<float>(h[i] / total) : 0.0f;
  }

  // Geometry of the points.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  int count = 0;
  for (int p : cluster.pixels) {
    const Eigen::Vector3f& q = seg.PointOfPixel(p, w);
    if (!q.allFinite()) continue;
    sum += q.cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    ++count;
  }
  std::fill(occupancy, occupancy + spec_.occupancy_size(), 0.0f);
  if (count == 0) {
    std::fill(geometry, geometry + kGeometryDims, 0.0f);
    return;
  }
  const Eigen::Vector3d centroid = sum / count;
  geometry[kCentroidX] = static_cast<float>(centroid.x());
  geometry[kCentroidY] = static_cast<float>(centroid.y());
  geometry[kCentroidZ] = static_cast<float>(centroid.z());
  geometry[kExtentX] = hi.x() - lo.x();
  geometry[kExtentY] = hi.y() - lo.y();
  geometry[kExtentZ] = hi.z() - lo.z();
  const float cx = 0.5f * (lo.x() + hi.x()), cy = 0.5f * (lo.y() + hi.y());
  geometry[kBoxCentreX] = cx;
  geometry[kBoxCentreY] = cy;
  geometry[kFrontX] = hi.x();
  geometry[kPointCount] = static_cast<float>(count);

  // Occupancy grid around the cluster.
  const auto voxel = static_cast<float>(spec_.occupancy_voxel_cm);
  const float ox = cx - 0.5f * voxel * spec_.occupancy_nx;
  const float oy = cy - 0.5f * voxel * spec_.occupancy_ny;
  for (int p : cluster.pixels) {
    const Eigen::Vector3f& q = seg.PointOfPixel(p, w);
    if (!q.allFinite()) continue;
    const int ix = static_cast<int>(std::floor((q.x() - ox) / voxel));
    const int iy = static_cast<int>(std::floor((q.y() - oy) / voxel));
    const int iz = static_cast<int>(std::floor(q.z() / voxel));
    if (ix < 0 || ix >= spec_.occupancy_nx || iy < 0 || iy >= spec_.occupancy_ny || iz < 0 ||
        iz >= spec_.occupancy_nz) {
      continue;
    }
    occupancy[(ix * spec_.occupancy_ny + iy) * spec_.occupancy_nz + iz] = 1.0f;
  }
}

}  // namespace actsee::datagen
