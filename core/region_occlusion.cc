// Per-region occlusion: the two halves of a footprint as back-plane
// rectangles, occluded by the objects in front and by each other.
#include "core/region_occlusion.h"

#include <algorithm>
#include <cmath>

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

int ObservationCell(CellScheme scheme, const RegionOcclusion& occlusion, int whole_levels,
                    int region_levels) {
  if (scheme == CellScheme::kWhole) return LevelOf(occlusion.whole, whole_levels);
  return region_levels * LevelOf(occlusion.region[0], region_levels) +
         LevelOf(occlusion.region[1], region_levels);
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

double RegionOcclusionRatio(const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which) {
  std::vector<BackPlaneRect> scene;
  scene.reserve(rects.size() + 1);
  scene.push_back(regions.at(which));
  scene.push_back(regions.at(1 - which));
  for (int k = 0; k < static_cast<int>(rects.size()); ++k) {
    if (k != self) scene.push_back(rects[k]);
  }
  return OcclusionRatio(scene, 0);
}

std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf) {
  std::vector<BackPlaneRect> rects;
  rects.reserve(scene.objects.size());
  for (const PlacedObject& o : scene.objects) {
    rects.push_back(ProjectToBackPlane(FootprintOf(o, catalog, shelf),
                                       catalog.type(o.type).height_cm));
  }
  std::vector<RegionOcclusion> out(rects.size());
  for (int i = 0; i < static_cast<int>(rects.size()); ++i) {
    const PlacedObject& o = scene.objects[i];
    const ObjectType& type = catalog.type(o.type);
    out[i].whole = OcclusionRatio(rects, i);
    out[i].region = {out[i].whole, out[i].whole};
    if (CellSchemeOf(type) != CellScheme::kRegions) continue;
    const Eigen::Vector2d centre(shelf.CellCentreXCm(o.pose.i), shelf.CellCentreYCm(o.pose.j));
    const auto regions = RegionRects(type, centre, shelf.ThetaRad(o.pose.k));
    for (int h = 0; h < 2; ++h) out[i].region[h] = RegionOcclusionRatio(rects, i, regions, h);
  }
  return out;
}

}  // namespace actsee::core
