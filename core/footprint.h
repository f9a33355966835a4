// Poses on the shelf grid and the footprints they give (docs/design.md section 3):
// an object's L x W rectangle (a disc for cylinders) rotated by theta about
// its centre, in shelf coordinates (cm).
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/catalog.h"
#include "core/shelf.h"

namespace actsee::core {

// A grid pose: cell i along x, cell j along y, orientation level k.
struct Pose {
  int i = 0;
  int j = 0;
  int k = 0;
  friend bool operator==(const Pose& a, const Pose& b) {
    return a.i == b.i && a.j == b.j && a.k == b.k;
  }
  friend bool operator!=(const Pose& a, const Pose& b) { return !(a == b); }
};

struct Footprint {
  Shape shape = Shape::kBox;
  Eigen::Vector2d centre_cm{0.0, 0.0};
  double half_length_cm = 0.0;  // along the local x axis (radius for a disc)
  double half_width_cm = 0.0;   // along the local y axis (radius for a disc)
  double theta_rad = 0.0;       // local x axis angle from the shelf's x axis

  // Corners of the rectangle, counter-clockwise (a disc has none).
  std::array<Eigen::Vector2d, 4> Corners() const;
  // Full extent along the shelf's x and y axes (the e of eq. 2 for y).
  double ExtentXCm() const;
  double ExtentYCm() const;
};

Footprint MakeFootprint(const ObjectType& type, const Pose& pose, const Shelf& shelf);
// Footprint of a type at an arbitrary centre and angle (for continuous use).
Footprint MakeFootprint(const ObjectType& type, const Eigen::Vector2d& centre_cm, double theta_rad);

}  // namespace actsee::core
