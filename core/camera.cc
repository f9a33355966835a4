// Camera pose and pinhole projection.
#include "core/camera.h"

#include <cmath>
#include <utility>

#include "core/shelf.h"
#include "core/shown_number.h"

namespace actsee::core {
namespace {

std::string Shown(double v) { return ShownNumber(v); }

// A focal length (px) and a depth limit (m) beyond these is no camera's:
// 1e6 px is a 1 m lens on 1 um pixels, 1e3 m a kilometre of depth range;
// both keep the float copies the sensor model makes of them finite.
constexpr double kMaxFocalPx = 1e6;
constexpr double kMaxDepthM = 1e3;

}  // namespace

// The bounds, field by field, and why:
// * width_px, height_px in 1..kMaxImageSidePx: the renderer casts one ray a
//   pixel, so a side is at least one pixel and bounded by its memory.
// * fx, fy in (0, kMaxFocalPx]: rays are (u - cx) / fx; zero, negative or
//   infinite focal lengths make no ray or a mirrored one.
// * cx in [0, width_px], cy in [0, height_px]: the optical axis meets the
//   sensor. The renderer would cast rays for any finite principal point
//   (and refuses a camera that does not see the shelf), but one off the
//   image is a value in the wrong unit, not a camera.
// * position_cm, yaw_deg finite; pitch_deg in (-90, 90): at +-90 the viewing
//   direction is vertical and ShelfFromCamera's right axis (forward x up)
//   vanishes.
// * 0 < min_depth_m < max_depth_m <= kMaxDepthM: the sensor model keeps
//   depths in [min, max] and drops the rest.
bool Camera::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  for (const auto& [key, side] : {std::pair<const char*, int>{"width_px", width_px},
                                  std::pair<const char*, int>{"height_px", height_px}}) {
    if (side < 1 || side > kMaxImageSidePx) {
      return fail(std::string(key) + ": must be in 1.." + std::to_string(kMaxImageSidePx) +
                  ", got " + std::to_string(side));
    }
  }
  for (const auto& [key, f] :
       {std::pair<const char*, double>{"fx", fx}, std::pair<const char*, double>{"fy", fy}}) {
    if (!(f > 0.0 && f <= kMaxFocalPx)) {
      return fail(std::string(key) + ": must be in (0, " + Shown(kMaxFocalPx) + "], got " +
                  Shown(f));
    }
  }
  if (!(cx >= 0.0 && cx <= width_px)) {
    return fail("cx: must be in [0, width_px = " + std::to_string(width_px) + "], got " +
                Shown(cx));
  }
  if (!(cy >= 0.0 && cy <= height_px)) {
    return fail("cy: must be in [0, height_px = " + std::to_string(height_px) + "], got " +
                Shown(cy));
  }
  if (!position_cm.allFinite()) return fail("position_cm: must be finite");
  if (!std::isfinite(yaw_deg)) return fail("yaw_deg: must be finite, got " + Shown(yaw_deg));
  if (!(std::abs(pitch_deg) < 90.0)) {
    return fail("pitch_deg: must lie in (-90, 90), got " + Shown(pitch_deg));
  }
  if (!(min_depth_m > 0.0 && min_depth_m < kMaxDepthM)) {
    return fail("min_depth_m: must be in (0, " + Shown(kMaxDepthM) + "), got " +
                Shown(min_depth_m));
  }
  if (!(max_depth_m > min_depth_m && max_depth_m <= kMaxDepthM)) {
    return fail("max_depth_m: must be in (min_depth_m = " + Shown(min_depth_m) + ", " +
                Shown(kMaxDepthM) + "], got " + Shown(max_depth_m));
  }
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
