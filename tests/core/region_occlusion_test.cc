// Per-colour-region occlusion (issue 13 part 2): worked cases, the
// self-occlusion of a turned two-tone box, the observation cells, and each
// region's ratio against a brute-force raster built from sampled footprint
// points (independent of RegionRects' closed forms).
#include "core/region_occlusion.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/footprint.h"

namespace actsee::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RegionOcclusion, OccluderOverTheNegativeHalfHidesThatRegionOnly) {
  // pink_blue (4 x 6 x 12) at y = 20, theta 0: halves y [17, 20] and
  // [20, 23]. A taller box in front covers y [14, 20].
  const Catalog catalog = Catalog::Default();
  const ObjectType& pb = catalog.type(0);
  const auto regions = RegionRects(pb, Eigen::Vector2d(10, 20), 0.0);
  EXPECT_NEAR(regions[0].y_min_cm, 17.0, 1e-12);
  EXPECT_NEAR(regions[0].y_max_cm, 20.0, 1e-12);
  EXPECT_NEAR(regions[1].y_min_cm, 20.0, 1e-12);
  const std::vector<BackPlaneRect> rects{{10, 17, 23, 12}, {20, 14, 20, 15}};
  EXPECT_DOUBLE_EQ(RegionOcclusionRatio(rects, 0, regions, 0), 1.0);
  EXPECT_DOUBLE_EQ(RegionOcclusionRatio(rects, 0, regions, 1), 0.0);
  EXPECT_DOUBLE_EQ(OcclusionRatio(rects, 0), 0.5);
}

TEST(RegionOcclusion, TurnedBoxHidesItsBackHalfBehindItsFrontHalf) {
  // Camera along -x from x > 0. At 90 degrees the local y axis points to
  // -x: the negative_y (pink) half is in front and hides the blue half.
  const ObjectType& pb = Catalog::Default().type(0);
  const std::vector<BackPlaneRect> alone{{10, 18, 22, 12}};
  const auto turned = RegionRects(pb, Eigen::Vector2d(10, 20), kPi / 2);
  EXPECT_NEAR(RegionOcclusionRatio(alone, 0, turned, 0), 0.0, 1e-12);
  EXPECT_NEAR(RegionOcclusionRatio(alone, 0, turned, 1), 1.0, 1e-12);
  const auto back = RegionRects(pb, Eigen::Vector2d(10, 20), 3 * kPi / 2);
  EXPECT_NEAR(RegionOcclusionRatio(alone, 0, back, 0), 1.0, 1e-12);
  EXPECT_NEAR(RegionOcclusionRatio(alone, 0, back, 1), 0.0, 1e-12);
  // Side on (0 and 180 degrees) the halves sit side by side: no self-occlusion.
  for (double theta : {0.0, kPi}) {
    const auto side = RegionRects(pb, Eigen::Vector2d(10, 20), theta);
    EXPECT_EQ(RegionOcclusionRatio(alone, 0, side, 0), 0.0);
    EXPECT_EQ(RegionOcclusionRatio(alone, 0, side, 1), 0.0);
  }
  // At 45 degrees the front half hides part of the back one.
  const auto oblique = RegionRects(pb, Eigen::Vector2d(10, 20), kPi / 4);
  const double r = RegionOcclusionRatio(alone, 0, oblique, 1);
  EXPECT_GT(r, 0.05);
  EXPECT_LT(r, 0.95);
  EXPECT_EQ(RegionOcclusionRatio(alone, 0, oblique, 0), 0.0);
}

TEST(ObservationCell, WholeTypesKeepTheTenLevelsAndTwoToneTypesGetARegionGrid) {
  const Catalog catalog = Catalog::Default();
  EXPECT_EQ(CellSchemeOf(catalog.type(0)), CellScheme::kRegions);   // pink_blue
  EXPECT_EQ(CellSchemeOf(catalog.type(2)), CellScheme::kWhole);     // orange_block
  EXPECT_EQ(CellCount(CellScheme::kWhole), 10);
  EXPECT_EQ(CellCount(CellScheme::kRegions), 16);
  RegionOcclusion o;
  o.whole = 0.55;
  o.region = {0.999, 0.1};
  EXPECT_EQ(ObservationCell(CellScheme::kWhole, o), 5);
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 3 + 0);
  o.region = {0.25 - 1e-12, 0.5};  // a boundary within 1e-9 counts as reached
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 1 + 2);
  EXPECT_EQ(CellLabel(CellScheme::kRegions, 6), "n1p2");
  EXPECT_EQ(CellLabel(CellScheme::kWhole, 7), "o7");
  EXPECT_EQ((CellLevels(CellScheme::kRegions, 13)), (std::array<int, 2>{3, 1}));
}

// The rectangle of one colour region found from points sampled over the
// footprint's half (local y < 0 or > 0): its y range and the mean depth.
BackPlaneRect SampledRegionRect(const ObjectType& type, const Eigen::Vector2d& centre,
                                double theta, int which) {
  const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), v(-u.y(), u.x());
  const double step = 0.02, hl = 0.5 * type.length_cm, hw = 0.5 * type.width_cm;
  double y_min = 1e9, y_max = -1e9, x_sum = 0.0;
  long n = 0;
  for (double a = -hl + step / 2; a < hl; a += step) {
    for (double b = -hw + step / 2; b < hw; b += step) {
      if ((which == 0) != (b < 0.0)) continue;
      if (type.shape == Shape::kCylinder && a * a + b * b > hl * hl) continue;
      const Eigen::Vector2d p = centre + a * u + b * v;
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
      x_sum += p.x();
      ++n;
    }
  }
  return {x_sum / n, y_min, y_max, type.height_cm};
}

// Fraction of rects[0] covered by rects[k > 0] strictly in front.
double RasterCover(const std::vector<BackPlaneRect>& rects, double step) {
  const BackPlaneRect& self = rects[0];
  long covered = 0, total = 0;
  for (double y = self.y_min_cm + step / 2; y < self.y_max_cm; y += step) {
    for (double z = step / 2; z < self.height_cm; z += step) {
      ++total;
      for (std::size_t k = 1; k < rects.size(); ++k) {
        const BackPlaneRect& r = rects[k];
        if (r.x_cm > self.x_cm + 1e-6 && y > r.y_min_cm && y < r.y_max_cm && z < r.height_cm) {
          ++covered;
          break;
        }
      }
    }
  }
  return static_cast<double>(covered) / static_cast<double>(total);
}

TEST(RegionOcclusions, MatchABruteForceRasterOfEachColourRegionOnRandomScenes) {
  // A two-tone cylinder too, so that the half-disc geometry is checked.
  Catalog base = Catalog::Default();
  std::vector<ObjectType> types = base.types();
  types.push_back({"two_tone_can", Shape::kCylinder, 6, 6, 10,
                   {{ColourRegion::kNegativeY, {200, 0, 0}}, {ColourRegion::kPositiveY, {0, 0, 200}}}});
  const Catalog catalog(types);
  const Shelf shelf;
  std::mt19937_64 rng(1313);
  std::uniform_int_distribution<int> count(1, 7), type(0, catalog.size() - 1),
      two_tone(0, 2), ci(0, shelf.cells_x - 1), cj(0, shelf.cells_y - 1),
      ck(0, shelf.theta_levels - 1);
  const double step = 0.1;
  int checked = 0, hidden = 0;
  for (int s = 0; s < 150; ++s) {
    Scene scene;
    const int n = count(rng);
    const int tt = two_tone(rng);  // one two-tone object first, then any
    scene.objects.push_back({tt == 2 ? 6 : tt, {ci(rng), cj(rng), ck(rng)}});
    for (int i = 1; i < n; ++i) scene.objects.push_back({type(rng), {ci(rng), cj(rng), ck(rng)}});
    const std::vector<RegionOcclusion> got = RegionOcclusions(scene, catalog, shelf);
    for (int i = 0; i < n; ++i) {
      const PlacedObject& o = scene.objects[i];
      const ObjectType& t = catalog.type(o.type);
      if (CellSchemeOf(t) != CellScheme::kRegions) continue;
      const Eigen::Vector2d c(shelf.CellCentreXCm(o.pose.i), shelf.CellCentreYCm(o.pose.j));
      for (int which = 0; which < 2; ++which) {
        std::vector<BackPlaneRect> rects{
            SampledRegionRect(t, c, shelf.ThetaRad(o.pose.k), which),
            SampledRegionRect(t, c, shelf.ThetaRad(o.pose.k), 1 - which)};
        for (int k = 0; k < n; ++k) {
          if (k == i) continue;
          const PlacedObject& q = scene.objects[k];
          rects.push_back(
              ProjectToBackPlane(FootprintOf(q, catalog, shelf), catalog.type(q.type).height_cm));
        }
        const BackPlaneRect& r = rects[0];
        const double bound =
            2.0 * (n + 1) * (step + 0.04) * (r.y_max_cm - r.y_min_cm + r.height_cm) / r.Area() +
            0.01;
        ASSERT_NEAR(got[i].region[which], RasterCover(rects, step), bound)
            << "scene " << s << " object " << i << " region " << which;
        ++checked;
        hidden += got[i].region[which] > 0.5;
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(hidden, 20);  // the scenes do hide regions, so the check is not vacuous
}

}  // namespace
}  // namespace actsee::core
