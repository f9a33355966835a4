// What the observation table is conditioned on besides type and orientation
// (issue 13 part 2): eq. 2 computed per colour region of a two-colour type,
// so that "the distinguishing region is hidden" and "the common region is
// hidden" are different observation cells, and the discretisation of the
// occlusion into those cells, shared by datagen's labels, the fit and the
// planner's model (docs/decisions.md, "Observation cells").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/catalog.h"
#include "core/occlusion.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::core {

// Levels per colour region: min(R - 1, floor(R * ratio)). 4 levels put a
// boundary at a ratio of 0.5, the "at least half hidden" of the issue.
inline constexpr int kRegionLevels = 4;

// How a type's occlusion becomes a cell. kWhole: the whole object's eq. 2
// level (W = kOcclusionLevels cells, today's levels). kRegions: the levels
// of its two colour regions, cell = R * level(negative_y) + level(positive_y)
// (R * R cells).
enum class CellScheme : std::uint8_t { kWhole = 0, kRegions = 1 };

// kRegions exactly when the type has two colour parts (negative_y and
// positive_y); every other type kWhole.
CellScheme CellSchemeOf(const ObjectType& type);
const char* CellSchemeName(CellScheme scheme);
// W for kWhole, R * R for kRegions.
int CellCount(CellScheme scheme, int whole_levels = kOcclusionLevels,
              int region_levels = kRegionLevels);
// min(levels - 1, floor(levels * ratio)), boundaries within 1e-9 reached.
int LevelOf(double ratio, int levels);

// An object's occlusion as the table conditions on it: the whole object's
// eq. 2 ratio, and for a kRegions type the ratio of each colour region
// ([0] negative_y, [1] positive_y; both equal to `whole` for kWhole).
struct RegionOcclusion {
  double whole = 0.0;
  std::array<double, 2> region{0.0, 0.0};
};

int ObservationCell(CellScheme scheme, const RegionOcclusion& occlusion,
                    int whole_levels = kOcclusionLevels, int region_levels = kRegionLevels);
// The levels a cell stands for: {level} for kWhole, {level(negative_y),
// level(positive_y)} for kRegions.
std::array<int, 2> CellLevels(CellScheme scheme, int cell, int region_levels = kRegionLevels);
// "o3" (whole level 3) or "n2p0" (negative_y level 2, positive_y level 0).
std::string CellLabel(CellScheme scheme, int cell, int region_levels = kRegionLevels);

// The back-plane rectangles of a type's two colour regions at a centre and
// angle ([0] negative_y, [1] positive_y): each half of the footprint, split
// at local y = 0, projected like a whole object (its y extent, the full
// height), at the depth x of the half's centroid.
std::array<BackPlaneRect, 2> RegionRects(const ObjectType& type, const Eigen::Vector2d& centre_cm,
                                         double theta_rad);

// Occlusion ratio of regions[which] of the object rects[self]: the union of
// its intersections with the rectangles in front of it (rects[k], k !=
// self, and the object's own other region when that is in front, i.e. the
// self-occlusion of a turned object) over its own area.
double RegionOcclusionRatio(const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which);

// Every object's occlusion in the scene's order (regions computed for
// kRegions types only).
std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf);

}  // namespace actsee::core
