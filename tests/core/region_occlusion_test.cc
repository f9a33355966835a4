// Per-colour-region occlusion through the camera: worked
// cases (the back plane as the limit of a far camera, what the reference
// camera sees past an occluder's edge and of a turned box's back half), the
// observation cells, and each region's ratio against a brute-force ray cast
// of rectangles built from sampled footprint points (independent of
// RegionRects' closed forms and of the projection and sweep).
#include "core/region_occlusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/footprint.h"

namespace actsee::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A camera so far in front that its view is the back plane's (orthographic).
Camera FarCamera() {
  Camera far;
  far.position_cm = {1e7, 20.0, 6.0};
  return far;
}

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
  // Seen from far away (the back plane): the negative half only.
  EXPECT_NEAR(RegionOcclusionRatio(FarCamera(), rects, 0, regions, 0), 1.0, 1e-6);
  EXPECT_NEAR(RegionOcclusionRatio(FarCamera(), rects, 0, regions, 1), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(OcclusionRatio(rects, 0), 0.5);
  // Through the reference camera (x 84, y 17, z 12) the nearer occluder's
  // edge at y = 20 (64 cm away) reaches past the far region's y = 20 (74 cm
  // away): it covers the positive half's image from 3/74 to 3/64, of its
  // 3/74 .. 6/74, over the whole height (the occluder is taller).
  EXPECT_NEAR(RegionOcclusionRatio(rects, 0, regions, 0), 1.0, 1e-12);
  EXPECT_NEAR(RegionOcclusionRatio(rects, 0, regions, 1), (3.0 / 64 - 3.0 / 74) / (3.0 / 74),
              1e-12);
}

TEST(RegionOcclusion, TurnedBoxHidesItsBackHalfBehindItsFrontHalfSeenFromFarAway) {
  // Camera along -x from x > 0. At 90 degrees the local y axis points to
  // -x: the negative_y (pink) half is in front and hides the blue half.
  const Catalog catalog = Catalog::Default();
  const ObjectType& pb = catalog.type(0);
  const Camera far = FarCamera();
  const std::vector<BackPlaneRect> alone{{10, 18, 22, 12}};
  const auto turned = RegionRects(pb, Eigen::Vector2d(10, 20), kPi / 2);
  EXPECT_NEAR(RegionOcclusionRatio(far, alone, 0, turned, 0), 0.0, 1e-12);
  EXPECT_NEAR(RegionOcclusionRatio(far, alone, 0, turned, 1), 1.0, 1e-5);
  const auto back = RegionRects(pb, Eigen::Vector2d(10, 20), 3 * kPi / 2);
  EXPECT_NEAR(RegionOcclusionRatio(far, alone, 0, back, 0), 1.0, 1e-5);
  EXPECT_NEAR(RegionOcclusionRatio(far, alone, 0, back, 1), 0.0, 1e-12);
  // Side on (0 and 180 degrees) the halves sit side by side: no
  // self-occlusion, from any camera.
  for (double theta : {0.0, kPi}) {
    const auto side = RegionRects(pb, Eigen::Vector2d(10, 20), theta);
    for (const Camera& camera : {far, Camera{}}) {
      EXPECT_EQ(RegionOcclusionRatio(camera, alone, 0, side, 0), 0.0);
      EXPECT_EQ(RegionOcclusionRatio(camera, alone, 0, side, 1), 0.0);
    }
  }
  // At 45 degrees the front half hides part of the back one.
  const auto oblique = RegionRects(pb, Eigen::Vector2d(10, 20), kPi / 4);
  const double r = RegionOcclusionRatio(far, alone, 0, oblique, 1);
  EXPECT_GT(r, 0.05);
  EXPECT_LT(r, 0.95);
  EXPECT_EQ(RegionOcclusionRatio(far, alone, 0, oblique, 0), 0.0);
}

TEST(RegionOcclusion, TheCameraSeesTheSideOfATurnedBoxsBackHalfFromOffItsAxis) {
  // pink_blue turned 90 degrees at x = 12: its halves are planes at x 13.5
  // (front) and 10.5 (back), both over y [1, 5] and z [0, 12]. The camera
  // (x 84, y 17, z 12) looks from 12 cm beside them at the top's height: the
  // back half's image, u in [-16, -12] / 73.5, is covered by the front's up
  // to -12 / 70.5 (the heights match in the image's v); what is left is the
  // strip the camera sees of the back half's side: 3 (73.5 / 70.5 - 1).
  const Catalog catalog = Catalog::Default();
  const ObjectType& pb = catalog.type(0);
  const auto turned = RegionRects(pb, Eigen::Vector2d(12, 3), kPi / 2);
  ASSERT_NEAR(turned[0].x_cm, 13.5, 1e-12);
  ASSERT_NEAR(turned[1].x_cm, 10.5, 1e-12);
  const std::vector<BackPlaneRect> alone{{12, 1, 5, 12}};
  EXPECT_NEAR(RegionOcclusionRatio(alone, 0, turned, 1), 1.0 - 3.0 * (73.5 / 70.5 - 1.0), 1e-9);
  EXPECT_EQ(RegionOcclusionRatio(alone, 0, turned, 0), 0.0);
  // In line with the camera (y = 17) the front half hides the back one whole.
  const auto in_line = RegionRects(pb, Eigen::Vector2d(12, 17), kPi / 2);
  EXPECT_NEAR(RegionOcclusionRatio({{12, 15, 19, 12}}, 0, in_line, 1), 1.0, 1e-12);
}

TEST(RegionOcclusion, TheReferenceViewIsTheDefaultCameraPose) {
  Camera c;
  EXPECT_TRUE(IsReferenceView(c));
  c.fx = 600;  // intrinsics change no ratio
  EXPECT_TRUE(IsReferenceView(c));
  c.position_cm.y() += 1.0;
  EXPECT_FALSE(IsReferenceView(c));
  c = Camera{};
  c.pitch_deg = 10;
  EXPECT_FALSE(IsReferenceView(c));
}

TEST(ObservationCell, WholeTypesKeepTheTenLevelsAndTwoToneTypesGetARegionGrid) {
  const Catalog catalog = Catalog::Default();
  EXPECT_EQ(CellSchemeOf(catalog.type(0)), CellScheme::kRegions);  // pink_blue
  EXPECT_EQ(CellSchemeOf(catalog.type(2)), CellScheme::kWhole);    // orange_block
  EXPECT_EQ(CellCount(CellScheme::kWhole), 10);
  EXPECT_EQ(CellCount(CellScheme::kRegions), 16);
  RegionOcclusion o;
  o.whole = 0.55;
  o.region = {0.999, 0.1};
  EXPECT_EQ(ObservationCell(CellScheme::kWhole, o), 5);
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 3 + 0);
  o.region = {0.25 - 1e-12, 0.5};  // a boundary within 1e-9 counts as reached
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 1 + 2);
  o.region = {0.8, 0.95 - 1e-12};  // 80% hidden is level 2; the top level starts at 0.95
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 2 + 3);
  o.region = {0.95 - 1e-6, 1.0};
  EXPECT_EQ(ObservationCell(CellScheme::kRegions, o), 4 * 2 + 3);
  EXPECT_EQ(CellLabel(CellScheme::kRegions, 6), "n1p2");
  EXPECT_EQ(CellLabel(CellScheme::kWhole, 7), "o7");
  EXPECT_EQ((CellLevels(CellScheme::kRegions, 13)), (std::array<int, 2>{3, 1}));
}

TEST(RegionLevels, StepsOfOneOverRThenATopLevelForHiddenToTheCamera) {
  EXPECT_EQ(RegionLevelEdges(), (std::vector<double>{0.25, 0.5, kHiddenRegionRatio}));
  EXPECT_EQ(RegionLevelEdges(2), (std::vector<double>{kHiddenRegionRatio}));
  EXPECT_TRUE(RegionLevelEdges(1).empty());
  EXPECT_EQ(RegionLevelEdges(5), (std::vector<double>{0.2, 0.4, 0.6, kHiddenRegionRatio}));
  // The level is the number of edges reached, for every R and ratio.
  for (int r = 1; r <= 10; ++r) {
    const std::vector<double> edges = RegionLevelEdges(r);
    ASSERT_EQ(static_cast<int>(edges.size()), r - 1);
    for (double ratio = 0.0; ratio <= 1.0; ratio += 0.001) {
      int reached = 0;
      for (double e : edges) reached += ratio + 1e-9 >= e;
      EXPECT_EQ(RegionLevelOf(ratio, r), reached) << "R " << r << " ratio " << ratio;
    }
  }
  EXPECT_EQ(RegionLevelOf(0.75), 2);  // 3/4 hidden still shows the region
  EXPECT_EQ(RegionLevelOf(kHiddenRegionRatio), 3);
  EXPECT_EQ(RegionLevelOf(1.0), 3);
}

// The rectangle of one colour region found from points sampled over the
// footprint's half (local y < 0 or > 0): its y range and the mean depth.
BackPlaneRect SampledRegionRect(const ObjectType& type, const Eigen::Vector2d& centre, double theta,
                                int which) {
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

// Fraction of rects[0]'s image covered by the rects[k > 0] strictly in front
// of it, by brute force: rays from the camera through a fine grid of image
// points over rects[0]'s projected corners, each intersected with every
// rectangle's plane x = x_cm; a ray that meets rects[0] counts, and is
// covered when it meets one in front.
double RayCastCover(const Camera& camera, const std::vector<BackPlaneRect>& rects, int grid) {
  const BackPlaneRect& self = rects[0];
  double u0 = 1e18, u1 = -1e18, v0 = 1e18, v1 = -1e18;
  for (double y : {self.y_min_cm, self.y_max_cm}) {
    for (double z : {0.0, self.height_cm}) {
      Eigen::Vector2d px;
      EXPECT_TRUE(camera.Project(Eigen::Vector3d(self.x_cm, y, z), &px, nullptr));
      u0 = std::min(u0, px.x()), u1 = std::max(u1, px.x());
      v0 = std::min(v0, px.y()), v1 = std::max(v1, px.y());
    }
  }
  const Eigen::Isometry3d shelf_from_camera = camera.ShelfFromCamera();
  auto hits = [&](const Eigen::Vector3d& dir, const BackPlaneRect& r) {
    const double t = (r.x_cm - camera.position_cm.x()) / dir.x();
    const Eigen::Vector3d p = camera.position_cm + t * dir;
    return t > 0 && p.y() >= r.y_min_cm && p.y() <= r.y_max_cm && p.z() >= 0.0 &&
           p.z() <= r.height_cm;
  };
  long covered = 0, total = 0;
  const double margin = 2.0;  // pixels around the corners' box
  for (int a = 0; a < grid; ++a) {
    for (int b = 0; b < grid; ++b) {
      const double u = u0 - margin + (u1 - u0 + 2 * margin) * (a + 0.5) / grid;
      const double v = v0 - margin + (v1 - v0 + 2 * margin) * (b + 0.5) / grid;
      const Eigen::Vector3d dir = shelf_from_camera.linear() * camera.RayCamera(u, v);
      if (!hits(dir, self)) continue;
      ++total;
      for (std::size_t k = 1; k < rects.size(); ++k) {
        if (rects[k].x_cm > self.x_cm + 1e-6 && hits(dir, rects[k])) {
          ++covered;
          break;
        }
      }
    }
  }
  return total == 0 ? 0.0 : static_cast<double>(covered) / static_cast<double>(total);
}

TEST(RegionOcclusions, MatchABruteForceRayCastOfEachColourRegionOnRandomScenes) {
  // A two-tone cylinder too, so that the half-disc geometry is checked; two
  // level cameras: the reference and one moved up, aside and back.
  Catalog base = Catalog::Default();
  std::vector<ObjectType> types = base.types();
  types.push_back(
      {"two_tone_can",
       Shape::kCylinder,
       6,
       6,
       10,
       {{ColourRegion::kNegativeY, {200, 0, 0}}, {ColourRegion::kPositiveY, {0, 0, 200}}}});
  const Catalog catalog(types);
  const Shelf shelf;
  Camera moved;
  moved.position_cm = {110.0, 4.0, 20.0};
  std::mt19937_64 rng(1313);
  std::uniform_int_distribution<int> count(1, 7), type(0, catalog.size() - 1), two_tone(0, 2),
      ci(0, shelf.cells_x - 1), cj(0, shelf.cells_y - 1), ck(0, shelf.theta_levels - 1);
  const int grid = 200;
  int checked = 0, hidden = 0, partly = 0;
  for (int s = 0; s < 120; ++s) {
    Scene scene;
    const int n = count(rng);
    const int tt = two_tone(rng);  // one two-tone object first, then any
    scene.objects.push_back({tt == 2 ? 6 : tt, {ci(rng), cj(rng), ck(rng)}});
    for (int i = 1; i < n; ++i) scene.objects.push_back({type(rng), {ci(rng), cj(rng), ck(rng)}});
    const Camera& camera = s % 2 == 0 ? Camera{} : moved;
    const std::vector<RegionOcclusion> got = RegionOcclusions(scene, catalog, shelf, camera);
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
        // Grid cells along the edges, and the sampled rectangles' 0.02 cm
        // (about 0.15 px) from the closed forms.
        const double bound = 2.0 * (n + 1) * 4.0 / grid + 0.01;
        ASSERT_NEAR(got[i].region[which], RayCastCover(camera, rects, grid), bound)
            << "scene " << s << " object " << i << " region " << which;
        ++checked;
        hidden += got[i].region[which] > 0.5;
        partly += got[i].region[which] > 0.02 && got[i].region[which] < 0.98;
      }
    }
  }
  EXPECT_GT(checked, 150);
  EXPECT_GT(hidden, 20);  // the scenes do hide regions, so the check is not vacuous
  EXPECT_GT(partly, 20);
}

}  // namespace
}  // namespace actsee::core
