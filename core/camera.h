// The fixed RGB-D camera (Kinect v1 model, docs/design.md section 3): pinhole
// intrinsics and the pose in the shelf frame. The camera frame is the usual
// optical one: x right, y down, z along the viewing direction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace actsee::core {

// The largest image side (px) a camera may have: the renderer holds a ray,
// a surface and a depth per pixel (about 20 bytes), so 16384 x 16384 is
// already some 5 GiB, far past any RGB-D sensor.
inline constexpr int kMaxImageSidePx = 16384;

struct Camera {
  int width_px = 640;
  int height_px = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  Eigen::Vector3d position_cm{84.0, 17.0, 12.0};  // in the shelf frame
  double yaw_deg = 180.0;                         // viewing direction about z: 180 looks along -x
  double pitch_deg = 0.0;                         // downwards tilt (level by default)
  double min_depth_m = 0.4;
  double max_depth_m = 4.0;

  // Returns false when the camera is impossible; `why` then opens with the
  // field's key ("width_px: must be in 1..16384, got 0"), so that a reader
  // can point at the field (core/yaml, datagen::CameraFromJson). The one
  // set of range rules for a camera: every reader checks only the kind of
  // each value and leaves the range to this.
  bool IsValid(std::string* why) const;

  // Rigid transform taking camera-frame points (cm) to the shelf frame.
  Eigen::Isometry3d ShelfFromCamera() const;

  // Pixel (u, v) and depth along the optical axis (cm) of a shelf point;
  // false when it lies behind the camera.
  bool Project(const Eigen::Vector3d& shelf_point_cm, Eigen::Vector2d* pixel,
               double* depth_cm) const;
  // Unit-depth ray direction in the camera frame through pixel (u, v).
  Eigen::Vector3d RayCamera(double u, double v) const {
    return {(u - cx) / fx, (v - cy) / fy, 1.0};
  }
};

}  // namespace actsee::core
