// The fixed RGB-D camera (Kinect v1 model, docs/design.md section 3): pinhole
// intrinsics and the pose in the shelf frame. The camera frame is the usual
// optical one: x right, y down, z along the viewing direction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace actsee::core {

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

  // Returns false and names the field when the camera is impossible.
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
