// The occlusion ratio of the paper's eq. 2, as the planner models it: each
// object's 3D bounding box projected onto the back plane (y-z) gives the
// rectangle [y - e/2, y + e/2] x [0, h]; an object's ratio is the area of the
// union of its intersections with the rectangles of the objects in front of
// it (larger x), over its own area.
//
// The paper's formula, read literally, takes the union over all other
// objects, behind ones included. That is physically wrong (an object behind
// cannot hide one in front), so only objects strictly in front count;
// objects at the same depth do not occlude each other. docs/decisions.md.
#pragma once

#include <vector>

#include "core/scene.h"

namespace actsee::core {

inline constexpr int kOcclusionLevels = 10;

// A back-plane rectangle [y_min, y_max] x [0, height] at depth x (cm).
struct BackPlaneRect {
  double x_cm = 0.0;
  double y_min_cm = 0.0;
  double y_max_cm = 0.0;
  double height_cm = 0.0;
  double Area() const { return (y_max_cm - y_min_cm) * height_cm; }
};

BackPlaneRect ProjectToBackPlane(const Footprint& footprint, double height_cm);

// Occlusion ratio in [0, 1] of rects[index] by the rectangles in front of it.
double OcclusionRatio(const std::vector<BackPlaneRect>& rects, int index);

// Ratios of every object of the scene, in the scene's order.
std::vector<double> OcclusionRatios(const Scene& scene, const Catalog& catalog, const Shelf& shelf);

// Level = min(9, floor(10 * ratio)); ratios within 1e-9 of a level boundary
// count as reaching it.
int OcclusionLevel(double ratio);

// Movable (graspable) exactly when nothing occludes it: ratio 0 (an overlap
// thinner than kGeometryTolerance counts as none).
bool IsMovable(double ratio);

}  // namespace actsee::core
