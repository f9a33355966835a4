// The renderer against analytic geometry: depths of known faces, silhouette
// areas of lone objects, and BOP visibility of unoccluded and half-hidden
// objects.
#include "datagen/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace actsee::datagen {
namespace {

core::Scene OneObject(int type, core::Pose pose) {
  core::Scene s;
  s.objects.push_back({type, pose});
  return s;
}

Lighting FrontLight() {
  Lighting l;
  l.to_light = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  return l;
}

// Area of the convex hull of 2-D points (Andrew's monotone chain).
double HullArea(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  double area = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(area);
}

class RendererTest : public ::testing::Test {
 protected:
  core::Catalog catalog_ = core::Catalog::Default();
  core::Shelf shelf_;
  core::Camera camera_;
  Renderer renderer_{catalog_, shelf_, camera_};
};

TEST_F(RendererTest, DepthOfABoxFrontFaceIsTheAnalyticDistance) {
  // orange_block (6 x 10 x 10) at theta 0: its front face is the plane x = xc + 3.
  const core::Pose pose{5, 8, 0};
  const double x_face = shelf_.CellCentreXCm(5) + 3.0, yc = shelf_.CellCentreYCm(8);
  Frame f;
  renderer_.Render(OneObject(2, pose), FrontLight(), &f);
  Eigen::Vector2d px;
  double depth_cm = 0.0;
  ASSERT_TRUE(camera_.Project({x_face, yc, 5.0}, &px, &depth_cm));
  const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
  const int p = v * f.width + u;
  ASSERT_EQ(f.instance[p], 1);
  // Analytic: the pixel's ray meets x = x_face at depth t (unit-depth ray).
  const Eigen::Isometry3d t = camera_.ShelfFromCamera();
  const Eigen::Vector3d d = t.linear() * camera_.RayCamera(u, v);
  const double t_face = (x_face - t.translation().x()) / d.x();
  EXPECT_NEAR(f.depth_m[p], 0.01 * t_face, 2e-6);
  EXPECT_NEAR(f.depth_m[p], 0.01 * depth_cm, 2e-3);  // near the face centre's depth
}

TEST_F(RendererTest, EveryFloorAndBackWallPixelLiesOnItsPlane) {
  Frame f;
  renderer_.Render(core::Scene{}, FrontLight(), &f);
  const Eigen::Isometry3d t = camera_.ShelfFromCamera();
  int floor = 0, back = 0;
  for (int v = renderer_.roi().y0; v < renderer_.roi().y1; v += 7) {
    for (int u = renderer_.roi().x0; u < renderer_.roi().x1; u += 7) {
      const float z = f.depth_m[v * f.width + u];
      ASSERT_GT(z, 0.0f);
      const Eigen::Vector3d q =
          t.translation() + 100.0 * z * (t.linear() * camera_.RayCamera(u, v));
      if (std::abs(q.z()) < 1e-3) ++floor;
      if (std::abs(q.x()) < 1e-3) ++back;
      // Every interior hit lies on one of the shelf's planes.
      const double on_plane = std::min({std::abs(q.x()), std::abs(q.x() - shelf_.depth_cm),
                                        std::abs(q.y()), std::abs(q.y() - shelf_.width_cm),
                                        std::abs(q.z()), std::abs(q.z() - shelf_.height_cm)});
      EXPECT_LT(on_plane, 2e-3) << u << "," << v;
    }
  }
  EXPECT_GT(floor, 50);
  EXPECT_GT(back, 200);
}

TEST_F(RendererTest, LoneBoxMaskAreaMatchesItsProjectedHull) {
  for (int k : {0, 2, 7}) {
    const core::Pose pose{6, 8, k};
    const core::Scene scene = OneObject(2, pose);
    Frame f;
    renderer_.Render(scene, FrontLight(), &f);
    const core::Footprint fp = core::FootprintOf(scene.objects[0], catalog_, shelf_);
    std::vector<Eigen::Vector2d> pts;
    for (const Eigen::Vector2d& c : fp.Corners()) {
      for (double z : {0.0, 10.0}) {
        Eigen::Vector2d px;
        ASSERT_TRUE(camera_.Project({c.x(), c.y(), z}, &px, nullptr));
        pts.push_back(px);
      }
    }
    const double area = HullArea(pts);
    EXPECT_NEAR(f.objects[0].px_count_all, area, 0.02 * area) << "theta level " << k;
    EXPECT_EQ(f.objects[0].px_count_all, f.objects[0].px_count_visib);
    EXPECT_DOUBLE_EQ(f.objects[0].visib_fract, 1.0);
  }
}

TEST_F(RendererTest, LoneCylinderMaskAreaMatchesItsProjectedHull) {
  const core::Scene scene = OneObject(5, core::Pose{4, 5, 0});  // purple_cup d 6, h 9
  Frame f;
  renderer_.Render(scene, FrontLight(), &f);
  const double xc = shelf_.CellCentreXCm(4), yc = shelf_.CellCentreYCm(5);
  std::vector<Eigen::Vector2d> pts;
  for (int a = 0; a < 720; ++a) {
    const double phi = a * core::kPi / 360.0;
    for (double z : {0.0, 9.0}) {
      Eigen::Vector2d px;
      ASSERT_TRUE(
          camera_.Project({xc + 3 * std::cos(phi), yc + 3 * std::sin(phi), z}, &px, nullptr));
      pts.push_back(px);
    }
  }
  const double area = HullArea(pts);
  EXPECT_NEAR(f.objects[0].px_count_all, area, 0.02 * area);
}

TEST_F(RendererTest, HalfHiddenBehindATallerObjectIsHalfVisible) {
  // A tall, wide occluder whose left edge is the plane y = 17 through the
  // camera: it hides exactly the right half (in y) of a box centred on y = 17.
  std::vector<core::ObjectType> types = catalog_.types();
  types.push_back(
      {"wall", core::Shape::kBox, 2, 12, 20, {{core::ColourRegion::kAll, {90, 90, 90}}}});
  const core::Catalog catalog(types);
  const Renderer renderer(catalog, shelf_, camera_);
  core::Scene scene;
  scene.objects.push_back({4, core::Pose{2, 8, 0}});    // green_block 4 x 8 x 8, y in [13, 21]
  scene.objects.push_back({6, core::Pose{10, 11, 0}});  // wall: x = 21, y in [17, 29]
  Frame f;
  renderer.Render(scene, FrontLight(), &f);
  EXPECT_NEAR(f.objects[0].visib_fract, 0.5, 0.02);
  EXPECT_DOUBLE_EQ(f.objects[1].visib_fract, 1.0);
  // The amodal mask does not depend on the occluder.
  const std::vector<std::uint8_t> mask = renderer.AmodalMask(scene, 0);
  EXPECT_EQ(std::accumulate(mask.begin(), mask.end(), 0), f.objects[0].px_count_all);
}

TEST_F(RendererTest, TwoToneBoxShowsBothColoursAtThetaZero) {
  Frame f;
  Lighting l = FrontLight();
  renderer_.Render(OneObject(0, core::Pose{6, 8, 0}), l, &f);
  int pinkish = 0, blueish = 0;
  for (std::size_t p = 0; p < f.instance.size(); ++p) {
    if (f.instance[p] != 1) continue;
    const int r = f.rgb[3 * p], b = f.rgb[3 * p + 2];
    pinkish += r > b;
    blueish += b > r;
  }
  EXPECT_GT(pinkish, 300);
  EXPECT_GT(blueish, 300);
  // Turned 90 degrees (level 2.5 is not on the grid; level 3 is 108 degrees)
  // the camera sees mostly one half.
  renderer_.Render(OneObject(0, core::Pose{6, 8, 3}), l, &f);
  pinkish = blueish = 0;
  for (std::size_t p = 0; p < f.instance.size(); ++p) {
    if (f.instance[p] != 1) continue;
    pinkish += f.rgb[3 * p] > f.rgb[3 * p + 2];
    blueish += f.rgb[3 * p + 2] > f.rgb[3 * p];
  }
  EXPECT_GT(std::max(pinkish, blueish), 4 * std::min(pinkish, blueish));
}

TEST_F(RendererTest, NearerObjectWinsAndCountsAddUp) {
  core::Scene scene;
  scene.objects.push_back({0, core::Pose{1, 8, 0}});
  scene.objects.push_back({2, core::Pose{9, 8, 0}});  // in front, wider, a bit lower
  Frame f;
  renderer_.Render(scene, FrontLight(), &f);
  const int visible_total = static_cast<int>(std::count(f.instance.begin(), f.instance.end(), 1) +
                                             std::count(f.instance.begin(), f.instance.end(), 2));
  EXPECT_EQ(visible_total, f.objects[0].px_count_visib + f.objects[1].px_count_visib);
  EXPECT_LT(f.objects[0].visib_fract, 0.6);
  EXPECT_GT(f.objects[0].visib_fract, 0.0);
  EXPECT_DOUBLE_EQ(f.objects[1].visib_fract, 1.0);
}

TEST_F(RendererTest, SameInputsSameBytes) {
  core::Scene scene;
  scene.objects.push_back({3, core::Pose{3, 4, 1}});
  scene.objects.push_back({1, core::Pose{8, 10, 6}});
  Frame a, b;
  renderer_.Render(scene, FrontLight(), &a);
  renderer_.Render(OneObject(2, core::Pose{5, 5, 5}), FrontLight(), &b);  // reuse buffers
  renderer_.Render(scene, FrontLight(), &b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_EQ(a.instance, b.instance);
}

TEST(Lighting, ColourTemperatureIsNeutralAt6500KAndWarmerBelow) {
  const auto n = ColourTemperatureRgb(6500);
  EXPECT_NEAR(n[0], 1.0, 1e-9);
  EXPECT_NEAR(n[2], 1.0, 1e-9);
  const auto warm = ColourTemperatureRgb(3500);
  EXPECT_GT(warm[0], warm[2]);
  const auto cold = ColourTemperatureRgb(9000);
  EXPECT_LT(cold[0], cold[2]);
}

}  // namespace
}  // namespace actsee::datagen
