// Allocation-free back-plane geometry shared by the object-search model's
// files (object_search*.cc): the occlusion ratio of
// core/occlusion.h on a fixed array of rectangles, and whether one
// rectangle hides part of another. Internal to planner/.
#pragma once

#include <algorithm>
#include <array>

#include "core/collision.h"
#include "core/occlusion.h"
#include "core/shelf.h"

namespace actsee::planner::internal {

using RectArray = std::array<core::BackPlaneRect, core::kMaxObjects>;

// core::OcclusionRatio on a fixed array (no allocation): the union of the
// intersections with the rectangles strictly in front, over the own area.
inline double RatioOf(const RectArray& rects, int n, int index) {
  const core::BackPlaneRect& self = rects[index];
  const double own_area = self.Area();
  if (!(own_area > 0.0)) return 0.0;
  double a[core::kMaxObjects], b[core::kMaxObjects], h[core::kMaxObjects];
  double edges[2 * core::kMaxObjects + 2];
  int spans = 0, num_edges = 0;
  edges[num_edges++] = self.y_min_cm;
  edges[num_edges++] = self.y_max_cm;
  for (int k = 0; k < n; ++k) {
    const core::BackPlaneRect& r = rects[k];
    if (k == index || !(r.x_cm > self.x_cm)) continue;
    const double lo = std::max(self.y_min_cm, r.y_min_cm);
    const double hi = std::min(self.y_max_cm, r.y_max_cm);
    const double height = std::min(self.height_cm, r.height_cm);
    if (hi - lo <= core::kGeometryTolerance || height <= 0.0) continue;
    a[spans] = lo;
    b[spans] = hi;
    h[spans] = height;
    ++spans;
    edges[num_edges++] = lo;
    edges[num_edges++] = hi;
  }
  if (spans == 0) return 0.0;
  std::sort(edges, edges + num_edges);
  double area = 0.0;
  for (int e = 0; e + 1 < num_edges; ++e) {
    const double lo = edges[e], hi = edges[e + 1];
    if (hi <= lo) continue;
    const double mid = 0.5 * (lo + hi);
    double tallest = 0.0;
    for (int s = 0; s < spans; ++s) {
      if (a[s] <= mid && mid <= b[s]) tallest = std::max(tallest, h[s]);
    }
    area += (hi - lo) * tallest;
  }
  return std::clamp(area / own_area, 0.0, 1.0);
}

// Whether rectangle `front` hides part of `back` (in front and overlapping).
inline bool Occludes(const core::BackPlaneRect& front, const core::BackPlaneRect& back) {
  if (!(front.x_cm > back.x_cm) || front.height_cm <= 0.0 || back.height_cm <= 0.0) return false;
  return std::min(front.y_max_cm, back.y_max_cm) - std::max(front.y_min_cm, back.y_min_cm) >
         core::kGeometryTolerance;
}

}  // namespace actsee::planner::internal
