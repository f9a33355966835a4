// The shelf interior and its placement grid (docs/design.md section 3): the frame
// every other stage uses. x = 0 is the back wall, x = depth the open front,
// y = 0 the left wall, z up from the shelf floor; lengths in centimetres.
#pragma once

#include <string>

namespace actsee::core {

inline constexpr int kMaxObjects = 8;  // MAX in the paper (section III-B1)
inline constexpr double kPi = 3.14159265358979323846;
// The largest interior side (cm) a shelf may have: 100 m, beyond any shelf.
inline constexpr double kMaxShelfCm = 1e4;
// The most cells along x or y, and orientation levels: cells_x * cells_y
// (an int in the planner) times theta_levels stays far below 2^31, and a
// level is at least one degree.
inline constexpr int kMaxShelfCells = 1000;
inline constexpr int kMaxThetaLevels = 360;

struct Shelf {
  double depth_cm = 24.0;   // interior along x (L)
  double width_cm = 34.0;   // interior along y
  double height_cm = 30.0;  // interior along z
  double cell_cm = 2.0;     // grid resolution
  int cells_x = 12;         // cells along x
  int cells_y = 17;         // cells along y
  int theta_levels = 10;    // orientation levels about z (36 degrees each)

  // Returns false when the shelf is impossible (a size not in (0, 1e4] cm, a
  // grid count out of range, a grid that does not fit the interior); `why`
  // then opens with the field's key ("cells_x: must be in 1..1000, got 0").
  // The one set of range rules for a shelf, as Camera::IsValid for a camera.
  bool IsValid(std::string* why) const;

  // Centre of cell i along x (cm): cell_cm * (i + 0.5).
  double CellCentreXCm(int i) const { return cell_cm * (i + 0.5); }
  double CellCentreYCm(int j) const { return cell_cm * (j + 0.5); }
  bool IsCellInRange(int i, int j) const { return i >= 0 && i < cells_x && j >= 0 && j < cells_y; }
  // Orientation of level k in radians, k * 2 pi / theta_levels.
  double ThetaRad(int k) const { return 2.0 * kPi * k / theta_levels; }
  bool IsThetaInRange(int k) const { return k >= 0 && k < theta_levels; }
};

}  // namespace actsee::core
