// Footprint geometry: corners and axis-aligned extents of rotated shapes.
#include "core/footprint.h"

#include <cmath>

namespace actsee::core {

std::array<Eigen::Vector2d, 4> Footprint::Corners() const {
  const Eigen::Vector2d u(std::cos(theta_rad), std::sin(theta_rad));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = half_length_cm * u;
  const Eigen::Vector2d b = half_width_cm * v;
  return {centre_cm - a - b, centre_cm + a - b, centre_cm + a + b, centre_cm - a + b};
}

double Footprint::ExtentXCm() const {
  if (shape == Shape::kCylinder) return 2.0 * half_length_cm;
  return 2.0 * (half_length_cm * std::abs(std::cos(theta_rad)) +
                half_width_cm * std::abs(std::sin(theta_rad)));
}

double Footprint::ExtentYCm() const {
  if (shape == Shape::kCylinder) return 2.0 * half_length_cm;
  return 2.0 * (half_length_cm * std::abs(std::sin(theta_rad)) +
                half_width_cm * std::abs(std::cos(theta_rad)));
}

Footprint MakeFootprint(const ObjectType& type, const Eigen::Vector2d& centre_cm,
                        double theta_rad) {
  Footprint f;
  f.shape = type.shape;
  f.centre_cm = centre_cm;
  f.half_length_cm = 0.5 * type.length_cm;
  f.half_width_cm = 0.5 * type.width_cm;
  f.theta_rad = theta_rad;
  return f;
}

Footprint MakeFootprint(const ObjectType& type, const Pose& pose, const Shelf& shelf) {
  return MakeFootprint(type,
                       Eigen::Vector2d(shelf.CellCentreXCm(pose.i), shelf.CellCentreYCm(pose.j)),
                       shelf.ThetaRad(pose.k));
}

}  // namespace actsee::core
