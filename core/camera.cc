// Camera pose and pinhole projection.
#include "core/camera.h"

#include <cmath>

#include "core/shelf.h"

namespace actsee::core {

bool Camera::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (width_px <= 0) return fail("width_px must be > 0");
  if (height_px <= 0) return fail("height_px must be > 0");
  if (!(fx > 0.0)) return fail("fx must be > 0");
  if (!(fy > 0.0)) return fail("fy must be > 0");
  if (!std::isfinite(cx) || !std::isfinite(cy)) return fail("cx, cy must be finite");
  if (!position_cm.allFinite()) return fail("position_cm must be finite");
  if (!std::isfinite(yaw_deg)) return fail("yaw_deg must be finite");
  if (!(std::abs(pitch_deg) < 90.0)) return fail("pitch_deg must lie in (-90, 90)");
  if (!(min_depth_m > 0.0)) return fail("min_depth_m must be > 0");
  if (!(max_depth_m > min_depth_m)) return fail("max_depth_m must be > min_depth_m");
  return true;
}

Eigen::Isometry3d Camera::ShelfFromCamera() const {
  const double yaw = yaw_deg * kPi / 180.0;
  const double pitch = pitch_deg * kPi / 180.0;
  // Viewing direction (optical z), pitched down from the horizontal.
  const Eigen::Vector3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                -std::sin(pitch));
  const Eigen::Vector3d up_world(0.0, 0.0, 1.0);
  const Eigen::Vector3d right = forward.cross(up_world).normalized();  // optical x
  const Eigen::Vector3d down = forward.cross(right);                   // optical y
  Eigen::Matrix3d rotation;
  rotation.col(0) = right;
  rotation.col(1) = down;
  rotation.col(2) = forward;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation;
  t.translation() = position_cm;
  return t;
}

bool Camera::Project(const Eigen::Vector3d& shelf_point_cm, Eigen::Vector2d* pixel,
                     double* depth_cm) const {
  const Eigen::Vector3d p = ShelfFromCamera().inverse() * shelf_point_cm;
  if (p.z() <= 0.0) return false;
  if (pixel != nullptr) *pixel = {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  if (depth_cm != nullptr) *depth_cm = p.z();
  return true;
}

}  // namespace actsee::core
