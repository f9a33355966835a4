// What the observation table is conditioned on besides type and orientation:
// the occlusion of each colour region of a two-colour
// type as the camera sees it, so that "the distinguishing region is hidden"
// and "the common region is hidden" are different observation cells, and
// the discretisation of the occlusion into those cells, shared by datagen's
// labels, the fit and the planner's model (docs/decisions.md "Observation
// cells"; docs/decisions-tables.md "Region cells through the camera").
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/occlusion.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::core {

// Levels per colour region, R. Levels 0..R-2 are steps of 1/R of the
// region's ratio (4 levels put a boundary at 0.5, the "at least half
// hidden" of the two-tone story); the top level R-1 starts at kHiddenRegionRatio: the
// camera sees (almost) none of the region, the only view in which a
// two-tone box shows one colour (docs/decisions-tables.md "Region levels").
inline constexpr int kRegionLevels = 4;
inline constexpr double kHiddenRegionRatio = 0.95;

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
// min(levels - 1, floor(levels * ratio)), boundaries within 1e-9 reached:
// the whole object's eq. 2 level.
int LevelOf(double ratio, int levels);
// The upper edges of a colour region's levels 0..R-2 (R - 1 ratios,
// increasing): k / R for k = 1..R-2, then kHiddenRegionRatio. Empty for
// R = 1. R must lie in 1..10 (ACTSEE_DEMAND).
std::vector<double> RegionLevelEdges(int region_levels = kRegionLevels);
// A colour region's level: the number of edges its ratio reaches (within
// 1e-9).
int RegionLevelOf(double ratio, int region_levels = kRegionLevels);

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

// Occlusion ratio of regions[which] of the object rects[self] as `camera`
// sees it: every rectangle (the region's, the object's other region's, each
// other object's) stands for a plane facing the camera at its depth x; each
// is projected through the camera's pinhole (for a level camera looking
// along -x, as the default, its image is a rectangle; otherwise the
// bounding rectangle of its projected corners is used), and the ratio is the
// part of the region's image covered by the images of the rectangles in
// front of it (rects[k], k != self, and the object's own other region when
// that is in front: the self-occlusion of a turned object), over the
// region's image. Unlike eq. 2's orthographic back plane, the camera sees
// past an occluder's edge and over a shorter one, and sees the side of a
// turned box's back half from off its axis. A region with a corner behind
// the camera counts as not occluded (0).
double RegionOcclusionRatio(const Camera& camera, const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which);
// The same through the reference camera, core::Camera{} (configs/camera.yaml):
// the planner's model, which has no camera of its own yet, computes its
// region cells with it, so a table whose region cells are to mean the same
// to the planner must be fitted on data rendered by that camera
// (IsReferenceView; `tables fit` checks it).
double RegionOcclusionRatio(const std::vector<BackPlaneRect>& rects, int self,
                            const std::array<BackPlaneRect, 2>& regions, int which);

// True when `camera` has the reference camera's pose (position, yaw and
// pitch within 1e-9): the intrinsics change no ratio.
bool IsReferenceView(const Camera& camera);

// Every object's occlusion in the scene's order: the whole object's eq. 2
// ratio (the back plane, as the paper), and for kRegions types each colour
// region's ratio through `camera` (RegionOcclusionRatio).
std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf, const Camera& camera);
// Through the reference camera.
std::vector<RegionOcclusion> RegionOcclusions(const Scene& scene, const Catalog& catalog,
                                              const Shelf& shelf);

}  // namespace actsee::core
