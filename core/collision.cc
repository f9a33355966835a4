// Exact distances between rotated rectangles and discs.
#include "core/collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace actsee::core {
namespace {

using Vec = Eigen::Vector2d;

double PointSegmentDistance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Distance from a point to a rotated rectangle (0 inside).
double PointRectDistance(const Vec& p, const Footprint& r) {
  const Vec u(std::cos(r.theta_rad), std::sin(r.theta_rad));
  const Vec v(-u.y(), u.x());
  const Vec d = p - r.centre_cm;
  const double dx = std::max(0.0, std::abs(d.dot(u)) - r.half_length_cm);
  const double dy = std::max(0.0, std::abs(d.dot(v)) - r.half_width_cm);
  return std::hypot(dx, dy);
}

// Separating axis test for two rectangles: true when they overlap.
bool RectsOverlap(const std::array<Vec, 4>& a, const std::array<Vec, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int e = 0; e < 2; ++e) {
      const Vec edge = (*poly)[e + 1] - (*poly)[e];
      const Vec axis(-edge.y(), edge.x());
      double amin = std::numeric_limits<double>::infinity(), amax = -amin;
      double bmin = amin, bmax = -amin;
      for (const Vec& p : a) {
        amin = std::min(amin, p.dot(axis));
        amax = std::max(amax, p.dot(axis));
      }
      for (const Vec& p : b) {
        bmin = std::min(bmin, p.dot(axis));
        bmax = std::max(bmax, p.dot(axis));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double RectRectDistance(const Footprint& a, const Footprint& b) {
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  if (RectsOverlap(ca, cb)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 4; ++e) {
    for (int p = 0; p < 4; ++p) {
      best = std::min(best, PointSegmentDistance(ca[p], cb[e], cb[(e + 1) % 4]));
      best = std::min(best, PointSegmentDistance(cb[p], ca[e], ca[(e + 1) % 4]));
    }
  }
  return best;
}

}  // namespace

double Distance(const Footprint& a, const Footprint& b) {
  const bool disc_a = a.shape == Shape::kCylinder;
  const bool disc_b = b.shape == Shape::kCylinder;
  if (disc_a && disc_b) {
    return std::max(0.0, (a.centre_cm - b.centre_cm).norm() - a.half_length_cm - b.half_length_cm);
  }
  if (disc_a) return std::max(0.0, PointRectDistance(a.centre_cm, b) - a.half_length_cm);
  if (disc_b) return std::max(0.0, PointRectDistance(b.centre_cm, a) - b.half_length_cm);
  return RectRectDistance(a, b);
}

bool Collide(const Footprint& a, const Footprint& b, double margin_cm) {
  const double d = Distance(a, b);
  return d <= 0.0 || d < margin_cm - kGeometryTolerance;
}

bool InsideShelf(const Footprint& f, const Shelf& shelf) {
  const double tol = kGeometryTolerance;
  const double hx = 0.5 * f.ExtentXCm();
  const double hy = 0.5 * f.ExtentYCm();
  return f.centre_cm.x() - hx >= -tol && f.centre_cm.x() + hx <= shelf.depth_cm + tol &&
         f.centre_cm.y() - hy >= -tol && f.centre_cm.y() + hy <= shelf.width_cm + tol;
}

}  // namespace actsee::core
