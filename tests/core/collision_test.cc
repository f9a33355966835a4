// Footprints and collision: hand-built cases at and around the margin, and
// the exact distance against brute-force sampling of the two outlines.
#include "core/collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace actsee::core {
namespace {

const Catalog& TheCatalog() {
  static const Catalog catalog = Catalog::Default();
  return catalog;
}

Footprint At(const std::string& type, int i, int j, int k) {
  return MakeFootprint(TheCatalog().type(*TheCatalog().Find(type)), Pose{i, j, k}, Shelf{});
}

TEST(Footprint, ExtentsOfRotatedBoxes) {
  // pink_blue: 4 along local x, 6 along local y.
  EXPECT_NEAR(At("pink_blue", 5, 8, 0).ExtentYCm(), 6.0, 1e-12);
  EXPECT_NEAR(At("pink_blue", 5, 8, 0).ExtentXCm(), 4.0, 1e-12);
  EXPECT_NEAR(At("pink_blue", 5, 8, 5).ExtentYCm(), 6.0, 1e-12);  // 180 degrees
  // 36 degrees: 4 sin 36 + 6 cos 36.
  const double t = 36.0 * kPi / 180.0;
  EXPECT_NEAR(At("pink_blue", 5, 8, 1).ExtentYCm(), 4 * std::sin(t) + 6 * std::cos(t), 1e-12);
  EXPECT_NEAR(At("pink_blue", 5, 8, 1).ExtentXCm(), 4 * std::cos(t) + 6 * std::sin(t), 1e-12);
  EXPECT_NEAR(At("purple_cup", 5, 8, 3).ExtentYCm(), 6.0, 1e-12);
}

TEST(Collision, AxisAlignedBoxesAtAndAroundTheMargin) {
  // pink_blue, 4 cm along x: centres 6 cm apart leave a 2 cm gap.
  const Footprint a = At("pink_blue", 2, 8, 0);
  const Footprint b = At("pink_blue", 5, 8, 0);
  EXPECT_NEAR(Distance(a, b), 2.0, 1e-12);
  EXPECT_FALSE(Collide(a, b, 2.0));  // exactly the margin: allowed
  EXPECT_TRUE(Collide(a, b, 3.0));
  // 4 cm apart: the boxes touch.
  const Footprint c = At("pink_blue", 4, 8, 0);
  EXPECT_NEAR(Distance(a, c), 0.0, 1e-12);
  EXPECT_TRUE(Collide(a, c, 0.0));
  EXPECT_TRUE(Collide(a, At("pink_blue", 3, 8, 0), 0.0));  // overlap
}

TEST(Collision, CornerToCornerDistanceIsEuclidean) {
  // Boxes diagonal to each other: gap 2 in x and 2 in y between corners.
  const Footprint a = At("pink_blue", 2, 4, 0);  // x [3, 7], y [6, 12]
  const Footprint b = At("pink_blue", 5, 8, 0);  // x [9, 13], y [14, 20]
  EXPECT_NEAR(Distance(a, b), std::hypot(2.0, 2.0), 1e-12);
  EXPECT_TRUE(Collide(a, b, 3.0));
  EXPECT_FALSE(Collide(a, b, 2.8));
}

TEST(Collision, DiscsAndDiscBoxPairs) {
  // Two purple cups (d 6) with centres 8 cm apart: gap 2.
  EXPECT_NEAR(Distance(At("purple_cup", 3, 5, 0), At("purple_cup", 3, 9, 0)), 2.0, 1e-12);
  // A cup beside a box face: centre 10 cm from the box centre along y, box
  // half-width 3, cup radius 3: gap 4.
  EXPECT_NEAR(Distance(At("purple_cup", 3, 10, 0), At("pink_blue", 3, 5, 0)), 4.0, 1e-12);
}

TEST(InsideShelf, BoundaryCells) {
  const Shelf shelf;
  EXPECT_FALSE(InsideShelf(At("pink_blue", 0, 8, 0), shelf));    // x from -1
  EXPECT_TRUE(InsideShelf(At("pink_blue", 1, 8, 0), shelf));     // x from 1
  EXPECT_TRUE(InsideShelf(At("pink_blue", 1, 1, 0), shelf));     // y from 0
  EXPECT_FALSE(InsideShelf(At("pink_blue", 1, 0, 0), shelf));    // y from -2
  EXPECT_TRUE(InsideShelf(At("pink_blue", 10, 15, 0), shelf));   // y to 34
  EXPECT_FALSE(InsideShelf(At("pink_blue", 11, 15, 0), shelf));  // x to 25
  EXPECT_FALSE(InsideShelf(At("orange_block", 5, 16, 0), shelf));
}

// Points along the outline of a footprint, spaced about `step` apart.
std::vector<Eigen::Vector2d> Outline(const Footprint& f, double step) {
  std::vector<Eigen::Vector2d> points;
  if (f.shape == Shape::kCylinder) {
    const int n = static_cast<int>(std::ceil(2 * kPi * f.half_length_cm / step));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      points.push_back(f.centre_cm + f.half_length_cm * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return points;
  }
  const auto c = f.Corners();
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d a = c[e], b = c[(e + 1) % 4];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int i = 0; i < n; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return points;
}

bool Contains(const Footprint& f, const Eigen::Vector2d& p) {
  if (f.shape == Shape::kCylinder) return (p - f.centre_cm).norm() <= f.half_length_cm;
  const Eigen::Vector2d u(std::cos(f.theta_rad), std::sin(f.theta_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d d = p - f.centre_cm;
  return std::abs(d.dot(u)) <= f.half_length_cm && std::abs(d.dot(v)) <= f.half_width_cm;
}

TEST(Collision, DistanceMatchesBruteForceSampling) {
  const Catalog& catalog = TheCatalog();
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<int> type(0, catalog.size() - 1), ci(0, 11), cj(0, 16), ck(0, 9);
  const double step = 0.1;
  int overlapping = 0, separate = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Footprint a =
        MakeFootprint(catalog.type(type(rng)), Pose{ci(rng), cj(rng), ck(rng)}, Shelf{});
    const Footprint b =
        MakeFootprint(catalog.type(type(rng)), Pose{ci(rng), cj(rng), ck(rng)}, Shelf{});
    const auto pa = Outline(a, step), pb = Outline(b, step);
    bool overlap = Contains(b, a.centre_cm) || Contains(a, b.centre_cm);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& p : pa) {
      overlap = overlap || Contains(b, p);
      for (const auto& q : pb) brute = std::min(brute, (p - q).norm());
    }
    const double exact = Distance(a, b);
    if (overlap) {
      ++overlapping;
      ASSERT_EQ(exact, 0.0) << "trial " << trial;
    } else {
      ++separate;
      // Sampled outlines overestimate the gap by at most one step.
      ASSERT_LE(exact, brute + 1e-9) << "trial " << trial;
      ASSERT_GE(exact, brute - step) << "trial " << trial;
    }
    for (double margin : {2.0, 3.0}) {
      if (std::abs(brute - margin) > step) {
        ASSERT_EQ(Collide(a, b, margin), overlap || brute < margin) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(overlapping, 50);
  EXPECT_GT(separate, 500);
}

}  // namespace
}  // namespace actsee::core
