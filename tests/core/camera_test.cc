// The camera model: its pose looks into the shelf, and projection inverts
// the pixel ray; the camera's and the shelf's range rules (IsValid).
#include "core/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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
  EXPECT_EQ(why, "fx: must be in (0, 1000000], got 0");
  cam = Camera{};
  cam.fy = std::nan("");
  EXPECT_FALSE(cam.IsValid(&why));
  EXPECT_EQ(why, "fy: must be in (0, 1000000], got nan");
  cam = Camera{};
  cam.position_cm.z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(cam.IsValid(&why));
  EXPECT_EQ(why, "position_cm: must be finite");
  cam = Camera{};
  cam.cx = 641;
  EXPECT_FALSE(cam.IsValid(&why));
  EXPECT_EQ(why, "cx: must be in [0, width_px = 640], got 641");
}

TEST(Shelf, RejectsImpossibleValues) {
  Shelf shelf;
  std::string why;
  EXPECT_TRUE(shelf.IsValid(&why));
  shelf.cell_cm = std::nan("");
  EXPECT_FALSE(shelf.IsValid(&why));
  EXPECT_EQ(why, "cell_cm: must be in (0, 10000], got nan");
  shelf = Shelf{};
  shelf.theta_levels = 361;
  EXPECT_FALSE(shelf.IsValid(&why));
  EXPECT_EQ(why, "theta_levels: must be in 1..360, got 361");
  shelf = Shelf{};
  shelf.cells_x = 13;
  EXPECT_FALSE(shelf.IsValid(&why));
  EXPECT_EQ(why, "cells_x: cells_x * cell_cm = 26 exceeds depth_cm = 24");
}

}  // namespace
}  // namespace actsee::core
