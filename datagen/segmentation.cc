// The only file of datagen that includes PCL (with features' OpenCV kept
// apart). PCL 1.13's EuclideanClusterComparator::setExcludeLabels is
// inverted (docs/design.md section 11): the set it gets holds the labels to KEEP.
#include "datagen/segmentation.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>

namespace actsee::datagen {
namespace {

constexpr std::uint32_t kKeepLabel = 0;
constexpr std::uint32_t kRemovedLabel = 1;
// The camera is calibrated to the shelf: the floor is z = 0 up to a small
// tilt, and RANSAC only refines it.
constexpr double kMaxFloorTiltRad = 2.0 * M_PI / 180.0;

// PCL prints RANSAC failures (a hidden floor: "RANSAC found no model",
// "Error segmenting the model", "isSampleGood ... collinear") to stderr with
// PCL_ERROR; the fallback below handles them, and library code must not
// print. L_ALWAYS, not L_ERROR: at L_ERROR those messages still print.
// PCL's verbosity is one unguarded process-wide variable: set it once (the
// first Segmenter, before any of them segments), never while other threads
// may be reading it to print.
void SilencePclConsole() {
  static std::once_flag once;
  std::call_once(once, [] { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); });
}

}  // namespace

struct Segmenter::Impl {
  core::Shelf shelf;
  SegmentationOptions options;
  PixelRect roi;
  int image_width = 0;
  Eigen::Vector3f origin_cm;
  std::vector<Eigen::Vector3f> rays;  // unit-depth rays of the ROI, shelf frame
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr sparse{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Label>::Ptr mask{new pcl::PointCloud<pcl::Label>};
  pcl::PointCloud<pcl::Label> labels;
  std::vector<pcl::PointIndices> label_indices;
  pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>::Ptr comparator{
      new pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>};

  // Segment's three steps, in order: the organised cloud cropped to the
  // interior (out->points_cm, cloud, mask, sparse); the floor fitted and
  // removed (out->floor_*); the Euclidean clusters (out->clusters).
  void FillCloud(const Frame& frame, Segmentation* out);
  void RemoveFloor(Segmentation* out);
  void FindClusters(Segmentation* out);
};

Segmenter::Segmenter(const core::Camera& camera, const core::Shelf& shelf,
                     const SegmentationOptions& options, const PixelRect& roi)
    : impl_(std::make_unique<Impl>()) {
  SilencePclConsole();
  Impl& m = *impl_;
  m.shelf = shelf;
  m.options = options;
  m.roi = roi;
  m.image_width = camera.width_px;
  const Eigen::Isometry3d t = camera.ShelfFromCamera();
  m.origin_cm = t.translation().cast<float>();
  m.rays.reserve(static_cast<std::size_t>(roi.width()) * roi.height());
  for (int v = roi.y0; v < roi.y1; ++v) {
    for (int u = roi.x0; u < roi.x1; ++u) {
      m.rays.push_back((t.linear() * camera.RayCamera(u, v)).cast<float>());
    }
  }
  m.cloud->width = roi.width();
  m.cloud->height = roi.height();
  m.cloud->is_dense = false;
  m.cloud->points.resize(m.rays.size());
  m.mask->width = roi.width();
  m.mask->height = roi.height();
  m.mask->points.resize(m.rays.size());
  auto keep = std::make_shared<std::set<std::uint32_t>>();
  keep->insert(kKeepLabel);  // inverted API: the labels to keep
  m.comparator->setLabels(m.mask);
  m.comparator->setExcludeLabels(keep);
  m.comparator->setDistanceThreshold(static_cast<float>(0.01 * options.cluster_tolerance_cm),
                                     false);
}

Segmenter::~Segmenter() = default;
Segmenter::Segmenter(Segmenter&&) noexcept = default;
Segmenter& Segmenter::operator=(Segmenter&&) noexcept = default;

// Step 1 of Segment.
void Segmenter::Impl::FillCloud(const Frame& frame, Segmentation* out) {
  Impl& m = *this;
  const SegmentationOptions& o = m.options;
  const PixelRect& roi = m.roi;
  const float nan = std::numeric_limits<float>::quiet_NaN();

  // 1. Organised cloud in the shelf frame (metres), cropped to the interior.
  const float margin = static_cast<float>(o.wall_margin_cm);
  const float x_lo = margin, x_hi = static_cast<float>(m.shelf.depth_cm);
  const float y_lo = margin, y_hi = static_cast<float>(m.shelf.width_cm) - margin;
  const float z_lo = -2.0f, z_hi = static_cast<float>(m.shelf.height_cm) - margin;
  m.sparse->clear();
  const int stride = o.ransac_stride;
  std::size_t idx = 0;
  for (int v = roi.y0; v < roi.y1; ++v) {
    const float* depth = frame.depth_m.data() + static_cast<std::size_t>(v) * frame.width;
    for (int u = roi.x0; u < roi.x1; ++u, ++idx) {
      const float z_m = depth[u];
      pcl::PointXYZ& pt = m.cloud->points[idx];
      if (!(z_m > 0.0f)) {
        out->points_cm[idx] = Eigen::Vector3f::Constant(nan);
        pt.x = pt.y = pt.z = nan;
        m.mask->points[idx].label = kRemovedLabel;
        continue;
      }
      const Eigen::Vector3f p = m.origin_cm + (100.0f * z_m) * m.rays[idx];
      out->points_cm[idx] = p;
      const bool inside = p.x() >= x_lo && p.x() <= x_hi && p.y() >= y_lo && p.y() <= y_hi &&
                          p.z() >= z_lo && p.z() <= z_hi;
      if (!inside) {
        pt.x = pt.y = pt.z = nan;
        m.mask->points[idx].label = kRemovedLabel;
        continue;
      }
      pt.x = 0.01f * p.x();
      pt.y = 0.01f * p.y();
      pt.z = 0.01f * p.z();
      m.mask->points[idx].label = kKeepLabel;
      if ((v - roi.y0) % stride == 0 && (u - roi.x0) % stride == 0) m.sparse->push_back(pt);
    }
  }
}

// Step 2 of Segment.
void Segmenter::Impl::RemoveFloor(Segmentation* out) {
  Impl& m = *this;
  const SegmentationOptions& o = m.options;
  const float nan = std::numeric_limits<float>::quiet_NaN();

  // 2. The floor: RANSAC plane (near-horizontal) on the sparse cloud.
  out->floor_found = false;
  out->floor_plane = Eigen::Vector4f(0, 0, 1, 0);
  if (m.sparse->size() >= 3) {
    pcl::SACSegmentation<pcl::PointXYZ> sac;  // fixed internal seed: deterministic
    sac.setOptimizeCoefficients(true);        // least squares on the inliers
    sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setAxis(Eigen::Vector3f::UnitZ());
    sac.setEpsAngle(kMaxFloorTiltRad);
    sac.setDistanceThreshold(0.01 * o.floor_ransac_threshold_cm);
    sac.setMaxIterations(o.ransac_iterations);
    sac.setInputCloud(m.sparse);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    sac.segment(inliers, coefficients);
    if (coefficients.values.size() == 4 && inliers.indices.size() >= 3) {
      Eigen::Vector4f plane(coefficients.values[0], coefficients.values[1], coefficients.values[2],
                            coefficients.values[3]);
      if (plane.z() < 0.0f) plane = -plane;
      const float norm = plane.head<3>().norm();
      // Only a plane near the calibrated shelf floor counts (not an
      // object's top, nor a plane through object faces).
      const bool level = norm > 0.0f && plane.z() / norm > std::cos(kMaxFloorTiltRad);
      if (level && std::abs(plane.w() / norm) < 0.01f) {
        out->floor_found = true;
        out->floor_plane = plane / norm;
      }
    }
  }
  const float floor_removal = static_cast<float>(0.01 * o.floor_removal_cm);
  for (std::size_t i = 0; i < m.cloud->points.size(); ++i) {
    pcl::PointXYZ& pt = m.cloud->points[i];
    if (m.mask->points[i].label != kKeepLabel) continue;
    // Within floor_removal of the fitted plane or of the nominal floor z = 0.
    const float dist = out->floor_plane.head<3>().dot(pt.getVector3fMap()) + out->floor_plane.w();
    if (dist < floor_removal || pt.z < floor_removal) {
      pt.x = pt.y = pt.z = nan;
      m.mask->points[i].label = kRemovedLabel;
    }
  }
}

// Step 3 of Segment.
void Segmenter::Impl::FindClusters(Segmentation* out) {
  Impl& m = *this;
  const SegmentationOptions& o = m.options;
  const PixelRect& roi = m.roi;

  // 3. Euclidean clusters on the organised cloud.
  m.comparator->setInputCloud(m.cloud);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> occs(m.comparator);
  occs.setInputCloud(m.cloud);
  // segment() resizes the label cloud but keeps old entries: clear it, or
  // labels of the previous frame survive and index out of range (PCL 1.13).
  m.labels.clear();
  m.label_indices.clear();
  occs.segment(m.labels, m.label_indices);
  for (const pcl::PointIndices& segment : m.label_indices) {
    if (static_cast<int>(segment.indices.size()) < o.min_cluster_points) continue;
    if (m.mask->points[segment.indices.front()].label != kKeepLabel) continue;
    Cluster c;
    c.pixels.reserve(segment.indices.size());
    for (int i : segment.indices) {
      const int u = roi.x0 + i % roi.width(), v = roi.y0 + i / roi.width();
      c.pixels.push_back(v * m.image_width + u);
    }
    std::sort(c.pixels.begin(), c.pixels.end());
    out->clusters.push_back(std::move(c));
  }
  std::sort(out->clusters.begin(), out->clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.pixels.front() < b.pixels.front(); });
}

void Segmenter::Segment(const Frame& frame, Segmentation* out) {
  Impl& m = *impl_;
  out->roi = m.roi;
  out->points_cm.resize(m.rays.size());
  out->clusters.clear();
  m.FillCloud(frame, out);
  m.RemoveFloor(out);
  m.FindClusters(out);
}

}  // namespace actsee::datagen
