// Occlusion ratio of eq. 2: values worked out by hand, and the exact union
// area against a brute-force raster of the back plane.
#include "core/occlusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace actsee::core {
namespace {

BackPlaneRect Rect(double x, double y_min, double y_max, double h) { return {x, y_min, y_max, h}; }

TEST(OcclusionRatio, LoneObjectIsUnoccluded) {
  EXPECT_EQ(OcclusionRatio({Rect(5, 10, 16, 12)}, 0), 0.0);
}

TEST(OcclusionRatio, TallerObjectInFrontCoveringHalfTheWidth) {
  // Back: [10, 16] x [0, 12]; front: [13, 19] x [0, 12] hides 3 x 12 of 72.
  const std::vector<BackPlaneRect> rects{Rect(5, 10, 16, 12), Rect(9, 13, 19, 12)};
  EXPECT_DOUBLE_EQ(OcclusionRatio(rects, 0), 0.5);
  EXPECT_EQ(OcclusionRatio(rects, 1), 0.0);  // the one behind hides nothing
}

TEST(OcclusionRatio, ShorterOccluderHidesOnlyItsHeight) {
  // Back pink_blue 6 x 12; green_block in front, 8 wide, 8 high, covering it
  // all along y: 6 x 8 of 6 x 12.
  const std::vector<BackPlaneRect> rects{Rect(3, 14, 20, 12), Rect(11, 13, 21, 8)};
  EXPECT_DOUBLE_EQ(OcclusionRatio(rects, 0), 48.0 / 72.0);
}

TEST(OcclusionRatio, TwoOverlappingOccludersCountTheirUnionOnce) {
  // Back orange_block [12, 22] x [0, 10] (area 100).
  // Occluder A [12, 18] x [0, 12] -> [12, 18] x [0, 10]: 60.
  // Occluder B [15, 23] x [0, 8]  -> [15, 22] x [0, 8]: 56, of which
  // [15, 18] x [0, 8] = 24 is already under A. Union: 60 + 4 x 8 = 92.
  const std::vector<BackPlaneRect> rects{Rect(5, 12, 22, 10), Rect(11, 12, 18, 12),
                                         Rect(19, 15, 23, 8)};
  EXPECT_NEAR(OcclusionRatio(rects, 0), 0.92, 1e-12);
  EXPECT_EQ(OcclusionLevel(OcclusionRatio(rects, 0)), 9);
  // A is behind B: B covers [15, 18] x [0, 8] of A's 6 x 12.
  EXPECT_NEAR(OcclusionRatio(rects, 1), 24.0 / 72.0, 1e-12);
}

TEST(OcclusionRatio, ObjectBehindDoesNotOcclude) {
  // A big object behind a small one: the small one stays unoccluded.
  const std::vector<BackPlaneRect> rects{Rect(15, 10, 16, 12), Rect(3, 5, 25, 20)};
  EXPECT_EQ(OcclusionRatio(rects, 0), 0.0);
  EXPECT_DOUBLE_EQ(OcclusionRatio(rects, 1), 6.0 * 12.0 / (20.0 * 20.0));
}

TEST(OcclusionRatio, ObjectsAtTheSameDepthDoNotOccludeEachOther) {
  const std::vector<BackPlaneRect> rects{Rect(7, 10, 16, 12), Rect(7, 12, 18, 12)};
  EXPECT_EQ(OcclusionRatio(rects, 0), 0.0);
  EXPECT_EQ(OcclusionRatio(rects, 1), 0.0);
}

TEST(OcclusionRatio, TouchingRectanglesLeaveTheObjectMovable) {
  const std::vector<BackPlaneRect> rects{Rect(3, 10, 16, 12), Rect(9, 16, 22, 12)};
  EXPECT_EQ(OcclusionRatio(rects, 0), 0.0);
  EXPECT_TRUE(IsMovable(OcclusionRatio(rects, 0)));
}

TEST(OcclusionLevel, DiscretisesIntoTenLevels) {
  EXPECT_EQ(OcclusionLevel(0.0), 0);
  EXPECT_EQ(OcclusionLevel(0.0999), 0);
  EXPECT_EQ(OcclusionLevel(0.1), 1);
  EXPECT_EQ(OcclusionLevel(0.3), 3);  // 10 * 0.3 rounds below 3 in binary
  EXPECT_EQ(OcclusionLevel(0.95), 9);
  EXPECT_EQ(OcclusionLevel(1.0), 9);
  EXPECT_FALSE(IsMovable(1e-6));
  EXPECT_TRUE(IsMovable(0.0));
}

TEST(OcclusionRatios, SceneWithRotatedObjectsAndCylinders) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  // pink_blue (0) at cell (1, 8) theta 0: y in [14, 20], h 12.
  // pink_cylinder (3) at cell (6, 7): diameter 5, y in [12.5, 17.5], h 11.
  // green_block (4) at cell (10, 10) theta 5 (180 deg): extent 8,
  //   y in [17, 25], h 8.
  Scene scene;
  scene.target_type = 0;
  scene.objects = {{0, {1, 8, 0}}, {3, {6, 7, 0}}, {4, {10, 10, 5}}};
  const std::vector<double> r = OcclusionRatios(scene, catalog, shelf);
  // pink_blue: cylinder [14, 17.5] x 11 = 38.5; green [17, 20] x 8 = 24,
  // overlap [17, 17.5] x 8 = 4 -> union 58.5 of 72.
  EXPECT_NEAR(r[0], 58.5 / 72.0, 1e-9);
  // cylinder: green [17, 17.5] x 8 = 4 of 5 x 11 = 55.
  EXPECT_NEAR(r[1], 4.0 / 55.0, 1e-9);
  EXPECT_EQ(r[2], 0.0);
  EXPECT_EQ(OcclusionLevel(r[0]), 8);
  EXPECT_EQ(OcclusionLevel(r[1]), 0);
  EXPECT_FALSE(IsMovable(r[1]));
}

// Fraction of rects[index] covered by rectangles in front, by sampling the
// centres of a fine raster of cells over it.
double RasterRatio(const std::vector<BackPlaneRect>& rects, int index, double step) {
  const BackPlaneRect& self = rects[index];
  long covered = 0, total = 0;
  for (double y = self.y_min_cm + step / 2; y < self.y_max_cm; y += step) {
    for (double z = step / 2; z < self.height_cm; z += step) {
      ++total;
      for (int k = 0; k < static_cast<int>(rects.size()); ++k) {
        const BackPlaneRect& r = rects[k];
        if (k != index && r.x_cm > self.x_cm && y > r.y_min_cm && y < r.y_max_cm &&
            z < r.height_cm) {
          ++covered;
          break;
        }
      }
    }
  }
  return static_cast<double>(covered) / static_cast<double>(total);
}

TEST(OcclusionRatio, MatchesBruteForceRasterOnRandomHalfCentimetreScenes) {
  // Edges on a 0.5 cm lattice, raster cells of 0.25 cm: the raster is exact.
  std::mt19937_64 rng(20261213);
  std::uniform_int_distribution<int> count(1, 8), x(0, 11), y0(0, 56), w(2, 20), h(4, 24);
  for (int scene = 0; scene < 1000; ++scene) {
    std::vector<BackPlaneRect> rects;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const double y_min = 0.5 * y0(rng);
      rects.push_back(Rect(2.0 * x(rng) + 1.0, y_min, y_min + 0.5 * w(rng), 0.5 * h(rng)));
    }
    for (int i = 0; i < n; ++i) {
      ASSERT_NEAR(OcclusionRatio(rects, i), RasterRatio(rects, i, 0.25), 1e-9)
          << "scene " << scene << " object " << i;
    }
  }
}

TEST(OcclusionRatios, MatchBruteForceRasterOnRandomGridScenes) {
  // Real footprints (rotated boxes, cylinders): edges fall anywhere, so the
  // raster's error is bounded by its perimeter cells.
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> count(1, 8), type(0, catalog.size() - 1),
      ci(0, shelf.cells_x - 1), cj(0, shelf.cells_y - 1), ck(0, shelf.theta_levels - 1);
  const double step = 0.1;
  for (int s = 0; s < 1000; ++s) {
    Scene scene;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) scene.objects.push_back({type(rng), {ci(rng), cj(rng), ck(rng)}});
    const std::vector<double> ratios = OcclusionRatios(scene, catalog, shelf);
    std::vector<BackPlaneRect> rects;
    for (const auto& o : scene.objects) {
      rects.push_back(
          ProjectToBackPlane(FootprintOf(o, catalog, shelf), catalog.type(o.type).height_cm));
    }
    for (int i = 0; i < n; ++i) {
      const BackPlaneRect& r = rects[i];
      const double width = r.y_max_cm - r.y_min_cm;
      // Each occluder edge mis-assigns at most one column or row of cells.
      const double bound = 2.0 * n * step * (width + r.height_cm) / r.Area() + 1e-9;
      ASSERT_NEAR(ratios[i], RasterRatio(rects, i, step), bound)
          << "scene " << s << " object " << i;
    }
  }
}

}  // namespace
}  // namespace actsee::core
