// Collision between footprints with a separation margin, and the
// inside-the-shelf test (docs/design.md section 3). Exact: the Euclidean distance
// between the two convex shapes (separating axes for overlap of rectangles,
// point-to-segment distances otherwise, disc tests for cylinders).
#pragma once

#include "core/footprint.h"
#include "core/shelf.h"

namespace actsee::core {

// Tolerance (cm) under which two distances count as equal: a gap of exactly
// the margin is not a collision, whatever the rounding of sin and cos.
inline constexpr double kGeometryTolerance = 1e-9;

// Smallest Euclidean distance between the two shapes; 0 when they overlap.
double Distance(const Footprint& a, const Footprint& b);

// True when the shapes are closer than margin_cm; shapes that overlap or
// touch always collide. A gap of exactly margin_cm is not a collision.
bool Collide(const Footprint& a, const Footprint& b, double margin_cm);

// True when the whole footprint lies within the shelf's floor rectangle
// [0, depth] x [0, width].
bool InsideShelf(const Footprint& f, const Shelf& shelf);

}  // namespace actsee::core
