// The camera model: its pose looks into the shelf, and projection inverts
// the pixel ray.
#include "core/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/shelf.h"

namespace actsee::core {
namespace {

TEST(Camera, DefaultLooksLevelAlongMinusX) {
  // configs/camera.yaml: at (84, 17, 12), yaw 180, pitch 0 (docs/decisions-datagen.md).
  const Camera cam;
  const Eigen::Isometry3d t = cam.ShelfFromCamera();
  const Eigen::Vector3d forward = t.linear().col(2);
  EXPECT_NEAR(forward.x(), -1.0, 1e-12);
  EXPECT_NEAR(forward.y(), 0.0, 1e-12);
  EXPECT_NEAR(forward.z(), 0.0, 1e-12);
  // Image right is the shelf's +y: the left wall (y = 0) is on the left;
  // image down is the shelf's -z.
  EXPECT_NEAR(t.linear().col(0).y(), 1.0, 1e-12);
  EXPECT_NEAR(t.linear().col(1).z(), -1.0, 1e-12);
  EXPECT_TRUE(t.linear().isUnitary(1e-12));
}

TEST(Camera, PitchTiltsTheOpticalAxisDown) {
  Camera cam;
  cam.pitch_deg = 12.0;
  const Eigen::Isometry3d t = cam.ShelfFromCamera();
  const Eigen::Vector3d forward = t.linear().col(2);
  EXPECT_NEAR(forward.x(), -std::cos(12.0 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(forward.y(), 0.0, 1e-12);
  EXPECT_NEAR(forward.z(), -std::sin(12.0 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(t.linear().col(0).y(), 1.0, 1e-12);  // no roll
  EXPECT_TRUE(t.linear().isUnitary(1e-12));
}

TEST(Camera, TheHorizonRowIsTheCameraHeight) {
  // Level camera: a point at the camera's height projects onto the row
  // v = cy, whatever its distance; a point 6 cm below it at depth 70 cm
  // projects fy * 6 / 70 rows lower.
  const Camera cam;
  Eigen::Vector2d px;
  double depth = 0.0;
  ASSERT_TRUE(cam.Project({14.0, 10.0, cam.position_cm.z()}, &px, &depth));
  EXPECT_NEAR(px.y(), cam.cy, 1e-9);
  EXPECT_NEAR(depth, 70.0, 1e-9);
  ASSERT_TRUE(cam.Project({14.0, 17.0, cam.position_cm.z() - 6.0}, &px, &depth));
  EXPECT_NEAR(px.y(), cam.cy + cam.fy * 6.0 / 70.0, 1e-9);
  EXPECT_NEAR(px.x(), cam.cx, 1e-9);
}

TEST(Camera, ProjectsTheOpticalAxisToThePrincipalPoint) {
  const Camera cam;
  const Eigen::Vector3d ahead = cam.ShelfFromCamera() * Eigen::Vector3d(0, 0, 50);
  Eigen::Vector2d px;
  double depth = 0;
  ASSERT_TRUE(cam.Project(ahead, &px, &depth));
  EXPECT_NEAR(px.x(), cam.cx, 1e-9);
  EXPECT_NEAR(px.y(), cam.cy, 1e-9);
  EXPECT_NEAR(depth, 50.0, 1e-9);
}

TEST(Camera, PixelRayRoundTrip) {
  const Camera cam;
  const Eigen::Vector3d p_cam = cam.RayCamera(100.0, 400.0) * 70.0;
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.Project(cam.ShelfFromCamera() * p_cam, &px, nullptr));
  EXPECT_NEAR(px.x(), 100.0, 1e-9);
  EXPECT_NEAR(px.y(), 400.0, 1e-9);
}

TEST(Camera, SeesTheWholeShelfOpening) {
  const Camera cam;
  for (double y : {0.0, 34.0}) {
    for (double z : {0.0, 30.0}) {
      Eigen::Vector2d px;
      ASSERT_TRUE(cam.Project({24.0, y, z}, &px, nullptr));
      EXPECT_GE(px.x(), 0.0);
      EXPECT_LT(px.x(), cam.width_px);
      EXPECT_GE(px.y(), 0.0);
      EXPECT_LT(px.y(), cam.height_px);
    }
  }
}

TEST(Camera, RejectsImpossibleValues) {
  Camera cam;
  std::string why;
  EXPECT_TRUE(cam.IsValid(&why));
  cam.fx = 0;
  EXPECT_FALSE(cam.IsValid(&why));
  EXPECT_EQ(why, "fx must be > 0");
}

}  // namespace
}  // namespace actsee::core
