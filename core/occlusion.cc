// Exact union area of back-plane rectangles that all stand on the floor:
// the union of rectangles [a, b] x [0, h] is the integral over y of the
// tallest one covering y, found by a sweep over the rectangles' y edges.
#include "core/occlusion.h"

#include <algorithm>
#include <cmath>

#include "core/collision.h"

namespace actsee::core {

BackPlaneRect ProjectToBackPlane(const Footprint& footprint, double height_cm) {
  const double half = 0.5 * footprint.ExtentYCm();
  return {footprint.centre_cm.x(), footprint.centre_cm.y() - half, footprint.centre_cm.y() + half,
          height_cm};
}

double OcclusionRatio(const std::vector<BackPlaneRect>& rects, int index) {
  const BackPlaneRect& self = rects.at(index);
  const double own_area = self.Area();
  if (!(own_area > 0.0)) return 0.0;
  // Intersections with the occluders, clipped to self: [a, b] x [0, h].
  struct Span {
    double a, b, h;
  };
  std::vector<Span> spans;
  std::vector<double> edges{self.y_min_cm, self.y_max_cm};
  for (int k = 0; k < static_cast<int>(rects.size()); ++k) {
    const BackPlaneRect& r = rects[k];
    if (k == index || !(r.x_cm > self.x_cm)) continue;
    const double a = std::max(self.y_min_cm, r.y_min_cm);
    const double b = std::min(self.y_max_cm, r.y_max_cm);
    const double h = std::min(self.height_cm, r.height_cm);
    if (b - a <= kGeometryTolerance || h <= 0.0) continue;
    spans.push_back({a, b, h});
    edges.push_back(a);
    edges.push_back(b);
  }
  if (spans.empty()) return 0.0;
  std::sort(edges.begin(), edges.end());
  double area = 0.0;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double lo = edges[e], hi = edges[e + 1];
    if (hi <= lo) continue;
    const double mid = 0.5 * (lo + hi);
    double tallest = 0.0;
    for (const Span& s : spans) {
      if (s.a <= mid && mid <= s.b) tallest = std::max(tallest, s.h);
    }
    area += (hi - lo) * tallest;
  }
  return std::clamp(area / own_area, 0.0, 1.0);
}

std::vector<double> OcclusionRatios(const Scene& scene, const Catalog& catalog,
                                    const Shelf& shelf) {
  std::vector<BackPlaneRect> rects;
  rects.reserve(scene.objects.size());
  for (const PlacedObject& o : scene.objects) {
    rects.push_back(
        ProjectToBackPlane(FootprintOf(o, catalog, shelf), catalog.type(o.type).height_cm));
  }
  std::vector<double> ratios(rects.size());
  for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
    ratios[i] = OcclusionRatio(rects, i);
  }
  return ratios;
}

int OcclusionLevel(double ratio) {
  const int level = static_cast<int>(std::floor(10.0 * ratio + 1e-9));
  return std::clamp(level, 0, kOcclusionLevels - 1);
}

bool IsMovable(double ratio) { return ratio <= 0.0; }

}  // namespace actsee::core
