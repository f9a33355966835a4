// Per-region occlusion: the two halves of a footprint as back-plane
// rectangles, occluded by the objects in front and by each other, as the
// camera's pinhole projects them.
#include "core/region_occlusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/collision.h"
#include "core/error.h"
#include "core/footprint.h"

namespace actsee::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Half of a box footprint: a rectangle of L x W/2 centred W/4 along the
// half's side of the local y axis.
BackPlaneRect BoxHalf(const ObjectType& type, const Eigen::Vector2d& centre, double theta,
                      double side, const Eigen::Vector2d& v) {
  const Eigen::Vector2d c = centre + side * 0.25 * type.width_cm * v;
  const double half_y = 0.5 * type.length_cm * std::abs(std::sin(theta)) +
                        0.25 * type.width_cm * std::abs(std::cos(theta));
  return {c.x(), c.y() - half_y, c.y() + half_y, type.height_cm};
}

// Half of a disc: the points p with (p - c) . (side v) >= 0; its y range
// reaches c.y +- r where the half holds that direction, otherwise the ends
// of its diameter; its depth is the centroid's, 4r / (3 pi) from c.
BackPlaneRect DiscHalf(const ObjectType& type, const Eigen::Vector2d& centre, double side,
                       const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  const double r = 0.5 * type.length_cm;
  const Eigen::Vector2d out = side * v;
  const double ends = r * std::abs(u.y());
  const double top = out.y() >= 0.0 ? r : ends;
  const double bottom = out.y() <= 0.0 ? r : ends;
  const double depth = centre.x() + out.x() * 4.0 * r / (3.0 * kPi);
  return {depth, centre.y() - bottom, centre.y() + top, type.height_cm};
}

// Total length of the union of intervals (sorted in place).
double UnionLength(std::vector<std::pair<double, double>>* spans) {
  std::sort(spans->begin(), spans->end());
  double length = 0.0, lo = 0.0, hi = 0.0;
  bool open = false;
  for (const auto& [a, b] : *spans) {
    if (open && a <= hi) {
      hi = std::max(hi, b);
      continue;
    }
    if (open) length += hi - lo;
    lo = a;
    hi = b;
    open = true;
  }
  return open ? length + (hi - lo) : 0.0;
}

// A back-plane rectangle as the camera sees it: the image rectangle of the
// plane x = x_cm over [y_min, y_max] x [0, height], in normalised image
// coordinates (x/z, y/z of the camera frame; the intrinsics scale every
// area alike, so they change no ratio). For a level camera looking along
// -x (the default) the image of such a rectangle is exactly this rectangle;
// otherwise it is the bounding rectangle of the projected corners.
struct ImageRect {
  double u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;
  double Area() const { return std::max(0.0, u1 - u0) * std::max(0.0, v1 - v0); }
};

class View {
 public:
  explicit View(const Camera& camera) : camera_from_shelf_(camera.ShelfFromCamera().inverse()) {}

  // An empty rectangle when a corner lies behind the camera.
  ImageRect Seen(const BackPlaneRect& r) const {
    ImageRect out{kInf, -kInf, kInf, -kInf};
    for (double y : {r.y_min_cm, r.y_max_cm}) {
      for (double z : {0.0, r.height_cm}) {
        const Eigen::Vector3d p = camera_from_shelf_ * Eigen::Vector3d(r.x_cm, y, z);
        if (!(p.z() > kMinDepthCm)) return {};
        const double u = p.x() / p.z(), v = p.y() / p.z();
        out = {std::min(out.u0, u), std::max(out.u1, u), std::min(out.v0, v), std::max(out.v1, v)};
      }
    }
    return out;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kMinDepthCm = 1e-6;
  Eigen::Isometry3d camera_from_shelf_;
};

// The part of `self` covered by the union of `cover`, over self's area: a
// sweep over the rectangles' u edges, the union of their v spans in each
// slab.
double CoveredFraction(const ImageRect& self, std::vector<ImageRect>* cover) {
  const double area = self.Area();
  if (!(area > 0.0)) return 0.0;
  std::vector<double> edges{self.u0, self.u1};
  std::size_t kept = 0;
  for (const ImageRect& c : *cover) {
    const ImageRect clipped{std::max(c.u0, self.u0), std::min(c.u1, self.u1),
                            std::max(c.v0, self.v0), std::min(c.v1, self.v1)};
    if (!(clipped.u1 > clipped.u0) || !(clipped.v1 > clipped.v0)) continue;
    (*cover)[kept++] = clipped;
    edges.push_back(clipped.u0);
    edges.push_back(clipped.u1);
  }
  cover->resize(kept);
  if (kept == 0) return 0.0;
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<double, double>> spans;
  double covered = 0.0;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double lo = edges[e], hi = edges[e + 1];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    spans.clear();
    for (const ImageRect& c : *cover) {
      if (c.u0 <= mid && mid <= c.u1) spans.emplace_back(c.v0, c.v1);
    }
    covered += (hi - lo) * UnionLength(&spans);
  }
  return std::clamp(covered / area, 0.0, 1.0);
}

// regions[which]'s ratio in `view`: the images of what stands in front of it.
double RegionRatioInView(const View& view, const std::vector<BackPlaneRect>& rects, int self,
                         const std::array<BackPlaneRect, 2>& regions, int which) {
  const BackPlaneRect& region = regions.at(which);
  std::vector<ImageRect> cover;
  cover.reserve(rects.size() + 1);
  const BackPlaneRect& other = regions.at(1 - which);
  // In front: nearer the open front by more than the geometry's tolerance
  // (the halves of a box side on differ in depth by rounding only).
  auto in_front = [&](const BackPlaneRect& r) { return r.x_cm > region.x_cm + kGeometryTolerance; };
  if (in_front(other)) cover.push_back(view.Seen(other));
  for (int k = 0; k < static_cast<int>(rects.size()); ++k) {
    if (k != self && in_front(rects[k])) cover.push_back(view.Seen(rects[k]));
  }
  return CoveredFraction(view.Seen(region), &cover);
}

}  // namespace

CellScheme CellSchemeOf(const ObjectType& type) {
  return type.colours.size() == 2 ? CellScheme::kRegions : CellScheme::kWhole;
}

const char* CellSchemeName(CellScheme scheme) {
  return scheme == CellScheme::kRegions ? "regions" : "whole";
}

int CellCount(CellScheme scheme, int whole_levels, int region_levels) {
  return scheme == CellScheme::kRegions ? region_levels * region_levels : whole_levels;
}

int LevelOf(double ratio, int levels) {
  const int level = static_cast<int>(std::floor(levels * ratio + 1e-9));
  return std::clamp(level, 0, levels - 1);
}

std::vector<double> RegionLevelEdges(int region_levels) {
  ACTSEE_DEMAND(region_levels >= 1 && region_levels <= 10, "region levels outside 1..10");
  std::vector<double> edges;
  for (int k = 1; k + 1 < region_levels; ++k)
    edges.push_back(static_cast<double>(k) / region_levels);
  if (region_levels > 1) edges.push_back(kHiddenRegionRatio);
  return edges;
}

int RegionLevelOf(double ratio, int region_levels) {
  // The edges as RegionLevelEdges lists them, without building the list.
  if (region_levels <= 1) return 0;
  if (ratio + 1e-9 >= kHiddenRegionRatio) return region_levels - 1;
  return std::clamp(static_cast<int>(std::floor(region_levels * ratio + 1e-9)), 0,
                    region_levels - 2);
}

int ObservationCell(CellScheme scheme, const RegionOcclusion& occlusion, int whole_levels,
                    int region_levels) {
  if (scheme == CellScheme::kWhole) return LevelOf(occlusion.whole, whole_levels);
  return region_levels * RegionLevelOf(occlusion.region[0], region_levels) +
         RegionLevelOf(occlusion.region[1], region_levels);
}

std::array<int, 2> CellLevels(CellScheme scheme, int cell, int region_levels) {
  if (scheme == CellScheme::kWhole) return {cell, cell};
  return {cell / region_levels, cell % region_levels};
}

std::string CellLabel(CellScheme scheme, int cell, int region_levels) {
  if (scheme == CellScheme::kWhole) return "o" + std::to_string(cell);
  const std::array<int, 2> levels = CellLevels(scheme, cell, region_levels);
  return "n" + std::to_string(levels[0]) + "p" + std::to_string(levels[1]);
}

std::array<BackPlaneRect, 2> RegionRects(const ObjectType& type, const Eigen::Vector2d& centre_cm,
                                         double theta_rad) {
  // Local axes in the shelf frame (core/footprint.cc): u along local x,
  // v = (-sin theta, cos theta) along local y.
  const Eigen::Vector2d u(std::cos(theta_rad), std::sin(theta_rad));
  const Eigen::Vector2d v(-u.y(), u.x());
  std::array<BackPlaneRect, 2> halves;
  for (int h = 0; h < 2; ++h) {
    const double side = h == 0 ? -1.0 : 1.0;
    halves[h] = type.shape == Shape::kCylinder ? DiscHalf(type, centre_cm, side, u, v)
                                               : BoxHalf(type, centre_cm, theta_rad, side, v);
  }
  return halves;
}

double RegionOcclusionRatio(const Camera& camera, const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which) {
  return RegionRatioInView(View(camera), rects, self, regions, which);
}

double RegionOcclusionRatio(const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which) {
  static const View kReference{Camera{}};
  return RegionRatioInView(kReference, rects, self, regions, which);
}

bool IsReferenceView(const Camera& camera) {
  const Camera reference;
  return (camera.position_cm - reference.position_cm).norm() <= 1e-9 &&
         std::abs(camera.yaw_deg - reference.yaw_deg) <= 1e-9 &&
         std::abs(camera.pitch_deg - reference.pitch_deg) <= 1e-9;
}

std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf, const Camera& camera) {
  std::vector<BackPlaneRect> rects;
  rects.reserve(scene.objects.size());
  for (const PlacedObject& o : scene.objects) {
    rects.push_back(
        ProjectToBackPlane(FootprintOf(o, catalog, shelf), catalog.type(o.type).height_cm));
  }
  const View view(camera);
  std::vector<RegionOcclusion> out(rects.size());
  for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
    const PlacedObject& o = scene.objects[i];
    const ObjectType& type = catalog.type(o.type);
    out[i].whole = OcclusionRatio(rects, i);
    out[i].region = {out[i].whole, out[i].whole};
    if (CellSchemeOf(type) != CellScheme::kRegions) continue;
    const Eigen::Vector2d centre(shelf.CellCentreXCm(o.pose.i), shelf.CellCentreYCm(o.pose.j));
    const auto regions = RegionRects(type, centre, shelf.ThetaRad(o.pose.k));
    for (int h = 0; h < 2; ++h) out[i].region[h] = RegionRatioInView(view, rects, i, regions, h);
  }
  return out;
}

std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf) {
  return RegionOcclusions(scene, catalog, shelf, Camera{});
}

}  // namespace actsee::core
