// The camera model: its pose looks into the shelf, and projection inverts
// the pixel ray.
#include "core/camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/shelf.h"

namespace actsee::core {
namespace {

TEST(Camera, DefaultLooksAlongMinusXPitchedDown) {
  const Camera cam;
  const Eigen::Isometry3d t = cam.ShelfFromCamera();
  const Eigen::Vector3d forward = t.linear().col(2);
  EXPECT_LT(forward.x(), -0.97);
  EXPECT_NEAR(forward.y(), 0.0, 1e-12);
  EXPECT_NEAR(forward.z(), -std::sin(12.0 * kPi / 180.0), 1e-12);
  // Image right is the shelf's +y: the left wall (y = 0) is on the left.
  EXPECT_NEAR(t.linear().col(0).y(), 1.0, 1e-12);
  EXPECT_TRUE(t.linear().isUnitary(1e-12));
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
