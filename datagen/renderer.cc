// Ray casting renderer. The shelf is the same in every scene, so its hits
// (surface and depth per pixel) are cast once at construction; a scene then
// costs one pass to shade the shelf plus, per object, a ray test over the
// object's own image rectangle only.
#include "datagen/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/footprint.h"

namespace actsee::datagen {
namespace {

enum Surface : std::uint8_t {
  kFloor = 0,
  kBackWall,
  kLeftWall,
  kRightWall,
  kCeiling,
  kFrontPanel,
  kNoSurface,
  kSurfaceCount
};

constexpr double kDegToRad = core::kPi / 180.0;

double Uniform(std::mt19937_64& rng, const Range& r) {
  return r.lo == r.hi ? r.lo : std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
}

std::uint8_t Shade(double albedo_255, double gain) {
  const double v = albedo_255 * gain;
  return static_cast<std::uint8_t>(std::clamp(v + 0.5, 0.0, 255.0));
}

}  // namespace

std::array<double, 3> ColourTemperatureRgb(double kelvin) {
  auto raw = [](double k) {
    const double t = k / 100.0;
    double r, g, b;
    if (t <= 66.0) {
      r = 255.0;
      g = 99.4708025861 * std::log(t) - 161.1195681661;
    } else {
      r = 329.698727446 * std::pow(t - 60.0, -0.1332047592);
      g = 288.1221695283 * std::pow(t - 60.0, -0.0755148492);
    }
    if (t >= 66.0) {
      b = 255.0;
    } else if (t <= 19.0) {
      b = 0.0;
    } else {
      b = 138.5177312231 * std::log(t - 10.0) - 305.0447927307;
    }
    return std::array<double, 3>{std::clamp(r, 0.0, 255.0), std::clamp(g, 0.0, 255.0),
                                 std::clamp(b, 0.0, 255.0)};
  };
  const auto c = raw(kelvin), w = raw(6500.0);
  return {c[0] / w[0], c[1] / w[1], c[2] / w[2]};
}

Lighting SampleLighting(const LightingOptions& o, std::mt19937_64& rng) {
  Lighting l;
  const double az = Uniform(rng, o.azimuth_deg) * kDegToRad;
  const double el = Uniform(rng, o.elevation_deg) * kDegToRad;
  // Azimuth 180 is the camera side (+x): the light comes from there.
  l.to_light =
      Eigen::Vector3d(-std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el))
          .normalized();
  l.intensity = Uniform(rng, o.intensity);
  l.ambient = Uniform(rng, o.ambient);
  l.colour = ColourTemperatureRgb(Uniform(rng, o.temperature_k));
  return l;
}

// One object ready for ray tests: the camera in its local frame, the light
// in its local frame, and the shaded colours of its faces.
struct Renderer::Prepared {
  bool cylinder = false;
  float c = 1.0f, s = 0.0f;  // cos, sin of theta
  Eigen::Vector3f origin;    // camera centre in the local frame (cm)
  Eigen::Vector3f lo, hi;    // local box [lo, hi]
  float radius = 0.0f;
  float height = 0.0f;
  Eigen::Vector3f light;                             // to_light in the local frame
  std::array<double, 3> albedo_neg{}, albedo_pos{};  // 0..255 per local y side
  std::array<double, 3> light_rgb{};
  double ambient = 0.0, intensity = 0.0;
  PixelRect bbox;
};

Renderer::Renderer(core::Catalog catalog, core::Shelf shelf, core::Camera camera)
    : catalog_(std::move(catalog)), shelf_(shelf), camera_(camera) {
  std::string why;
  if (!camera_.IsValid(&why)) throw InputError("camera: " + why);
  if (!shelf_.IsValid(&why)) throw InputError("shelf: " + why);
  const Eigen::Isometry3d t = camera_.ShelfFromCamera();
  origin_cm_ = t.translation();
  const int w = camera_.width_px, h = camera_.height_px;
  rays_.resize(static_cast<std::size_t>(w) * h);
  surface_.assign(rays_.size(), kNoSurface);
  shelf_depth_m_.assign(rays_.size(), 0.0f);
  const double L = shelf_.depth_cm, W = shelf_.width_cm, H = shelf_.height_cm;
  const Eigen::Vector3d o = origin_cm_;
  roi_ = {w, h, 0, 0};
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * w + u;
      const Eigen::Vector3d d = t.linear() * camera_.RayCamera(u, v);
      rays_[p] = d.cast<float>();
      // Front plane x = L: the opening, or the panel around it.
      if (!(d.x() < 0.0) || !(o.x() > L)) continue;
      const double t0 = (L - o.x()) / d.x();
      const Eigen::Vector3d q = o + t0 * d;
      if (!(q.y() >= 0.0 && q.y() <= W && q.z() >= 0.0 && q.z() <= H)) {
        surface_[p] = kFrontPanel;
        shelf_depth_m_[p] = static_cast<float>(0.01 * t0);
        continue;
      }
      double best = (0.0 - o.x()) / d.x();
      std::uint8_t s = kBackWall;
      auto consider = [&](double tt, std::uint8_t surf) {
        if (tt > t0 && tt < best) {
          best = tt;
          s = surf;
        }
      };
      if (d.y() < 0.0) consider((0.0 - o.y()) / d.y(), kLeftWall);
      if (d.y() > 0.0) consider((W - o.y()) / d.y(), kRightWall);
      if (d.z() < 0.0) consider((0.0 - o.z()) / d.z(), kFloor);
      if (d.z() > 0.0) consider((H - o.z()) / d.z(), kCeiling);
      surface_[p] = s;
      shelf_depth_m_[p] = static_cast<float>(0.01 * best);
      roi_.x0 = std::min(roi_.x0, u);
      roi_.y0 = std::min(roi_.y0, v);
      roi_.x1 = std::max(roi_.x1, u + 1);
      roi_.y1 = std::max(roi_.y1, v + 1);
    }
  }
  if (roi_.empty()) throw InputError("camera: the shelf interior is not in view");
}

Renderer::Prepared Renderer::Prepare(const core::PlacedObject& object,
                                     const Lighting& lighting) const {
  const core::ObjectType& type = catalog_.type(object.type);
  const core::Footprint f = core::MakeFootprint(type, object.pose, shelf_);
  Prepared p;
  p.cylinder = type.shape == core::Shape::kCylinder;
  const double c = std::cos(f.theta_rad), s = std::sin(f.theta_rad);
  p.c = static_cast<float>(c);
  p.s = static_cast<float>(s);
  // Local = Rz(-theta) (shelf - centre).
  auto to_local = [c, s](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z());
  };
  const Eigen::Vector3d centre(f.centre_cm.x(), f.centre_cm.y(), 0.0);
  p.origin = to_local(origin_cm_ - centre).cast<float>();
  p.light = to_local(lighting.to_light).cast<float>();
  p.lo = Eigen::Vector3f(static_cast<float>(-0.5 * type.length_cm),
                         static_cast<float>(-0.5 * type.width_cm), 0.0f);
  p.hi =
      Eigen::Vector3f(static_cast<float>(0.5 * type.length_cm),
                      static_cast<float>(0.5 * type.width_cm), static_cast<float>(type.height_cm));
  p.radius = static_cast<float>(0.5 * type.diameter_cm());
  p.height = static_cast<float>(type.height_cm);
  for (const core::ColourPart& part : type.colours) {
    const std::array<double, 3> a{double(part.rgb[0]), double(part.rgb[1]), double(part.rgb[2])};
    if (part.region != core::ColourRegion::kPositiveY) p.albedo_neg = a;
    if (part.region != core::ColourRegion::kNegativeY) p.albedo_pos = a;
  }
  p.light_rgb = lighting.colour;
  p.ambient = lighting.ambient;
  p.intensity = lighting.intensity;
  // Image rectangle of the local bounding box's corners.
  double u0 = 1e30, v0 = 1e30, u1 = -1e30, v1 = -1e30;
  bool all_in_front = true;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d local((k & 1) ? p.hi.x() : p.lo.x(), (k & 2) ? p.hi.y() : p.lo.y(),
                                (k & 4) ? p.hi.z() : 0.0);
    const Eigen::Vector3d shelf_pt(c * local.x() - s * local.y() + centre.x(),
                                   s * local.x() + c * local.y() + centre.y(), local.z());
    Eigen::Vector2d px;
    if (!camera_.Project(shelf_pt, &px, nullptr)) {
      all_in_front = false;
      break;
    }
    u0 = std::min(u0, px.x());
    v0 = std::min(v0, px.y());
    u1 = std::max(u1, px.x());
    v1 = std::max(v1, px.y());
  }
  const int w = camera_.width_px, h = camera_.height_px;
  if (!all_in_front) {
    p.bbox = {0, 0, w, h};
  } else {
    p.bbox.x0 = std::clamp(static_cast<int>(std::floor(u0)) - 1, 0, w);
    p.bbox.y0 = std::clamp(static_cast<int>(std::floor(v0)) - 1, 0, h);
    p.bbox.x1 = std::clamp(static_cast<int>(std::ceil(u1)) + 2, 0, w);
    p.bbox.y1 = std::clamp(static_cast<int>(std::ceil(v1)) + 2, 0, h);
  }
  return p;
}

namespace {

// Ray test against a prepared object; on a hit returns the depth parameter t
// (cm along the unit-depth ray), the local normal and the local y of the hit.
template <typename P>
inline bool Hit(const P& o, const Eigen::Vector3f& ray, float* t_out, Eigen::Vector3f* n,
                float* y_local) {
  const Eigen::Vector3f d(o.c * ray.x() + o.s * ray.y(), -o.s * ray.x() + o.c * ray.y(), ray.z());
  const Eigen::Vector3f& e = o.origin;
  if (!o.cylinder) {
    float tmin = 0.0f, tmax = std::numeric_limits<float>::max();
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-12f) {
        if (e[a] < o.lo[a] || e[a] > o.hi[a]) return false;
        continue;
      }
      const float inv = 1.0f / d[a];
      float t1 = (o.lo[a] - e[a]) * inv, t2 = (o.hi[a] - e[a]) * inv;
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > tmin) {
        tmin = t1;
        axis = a;
      }
      tmax = std::min(tmax, t2);
      if (tmin > tmax) return false;
    }
    if (axis < 0) return false;  // camera inside the box
    *t_out = tmin;
    *n = Eigen::Vector3f::Zero();
    (*n)[axis] = d[axis] > 0.0f ? -1.0f : 1.0f;
    *y_local = e.y() + tmin * d.y();
    return true;
  }
  float best = std::numeric_limits<float>::max();
  bool hit = false;
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12f) {
    const float b = 2.0f * (e.x() * d.x() + e.y() * d.y());
    const float cc = e.x() * e.x() + e.y() * e.y() - o.radius * o.radius;
    const float disc = b * b - 4.0f * a * cc;
    if (disc >= 0.0f) {
      const float t = (-b - std::sqrt(disc)) / (2.0f * a);
      const float z = e.z() + t * d.z();
      if (t > 0.0f && z >= 0.0f && z <= o.height) {
        best = t;
        hit = true;
        const float x = e.x() + t * d.x(), y = e.y() + t * d.y();
        *n = Eigen::Vector3f(x / o.radius, y / o.radius, 0.0f);
        *y_local = y;
      }
    }
  }
  if (std::abs(d.z()) > 1e-12f) {
    const float t = (o.height - e.z()) / d.z();
    if (t > 0.0f && t < best) {
      const float x = e.x() + t * d.x(), y = e.y() + t * d.y();
      if (x * x + y * y <= o.radius * o.radius) {
        best = t;
        hit = true;
        *n = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
        *y_local = y;
      }
    }
  }
  *t_out = best;
  return hit;
}

// f(p, t, normal, y_local) for each pixel p of o's bounding box whose ray
// hits o (t: the distance along the unit-depth ray, in cm).
template <typename P, typename F>
void ForEachHitPixel(const P& o, const std::vector<Eigen::Vector3f>& rays, int w, F&& f) {
  for (int v = o.bbox.y0; v < o.bbox.y1; ++v) {
    for (int u = o.bbox.x0; u < o.bbox.x1; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * w + u;
      float t;
      Eigen::Vector3f normal;
      float y_local;
      if (Hit(o, rays[p], &t, &normal, &y_local)) f(p, t, normal, y_local);
    }
  }
}

}  // namespace

void Renderer::Render(const core::Scene& scene, const Lighting& lighting, Frame* frame) const {
  ACTSEE_DEMAND(scene.objects.size() < 255, "at most 254 objects per frame");
  const int w = camera_.width_px, h = camera_.height_px;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  frame->width = w;
  frame->height = h;
  frame->rgb.resize(3 * n);
  frame->depth_m.resize(n);
  frame->instance.resize(n);

  // Shelf: one shaded colour per surface.
  static const Eigen::Vector3d kNormals[kSurfaceCount] = {
      {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}, {1, 0, 0}, {0, 0, 0}};
  std::uint8_t colours[kSurfaceCount][3];
  for (int s = 0; s < kSurfaceCount; ++s) {
    const double lambert = std::max(0.0, kNormals[s].dot(lighting.to_light));
    const double g = s == kNoSurface ? 0.0 : lighting.ambient + lighting.intensity * lambert;
    for (int c = 0; c < 3; ++c) {
      colours[s][c] = Shade(255.0 * kShelfAlbedo[c], g * lighting.colour[c]);
    }
  }
  std::uint8_t* rgb = frame->rgb.data();
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint8_t* c = colours[surface_[p]];
    rgb[3 * p] = c[0];
    rgb[3 * p + 1] = c[1];
    rgb[3 * p + 2] = c[2];
  }
  std::copy(shelf_depth_m_.begin(), shelf_depth_m_.end(), frame->depth_m.begin());
  std::fill(frame->instance.begin(), frame->instance.end(), kNoInstance);

  frame->objects.assign(scene.objects.size(), ObjectPixels{});
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const Prepared o = Prepare(scene.objects[k], lighting);
    const auto id = static_cast<std::uint8_t>(k + 1);
    int all = 0;
    ForEachHitPixel(
        o, rays_, w, [&](std::size_t p, float t, const Eigen::Vector3f& normal, float y_local) {
          ++all;
          const float depth = 0.01f * t;
          const float current = frame->depth_m[p];
          if (current > 0.0f && depth >= current) return;
          frame->depth_m[p] = depth;
          frame->instance[p] = id;
          const double lambert = std::max(0.0f, normal.dot(o.light));
          const double g = o.ambient + o.intensity * lambert;
          const std::array<double, 3>& albedo = y_local < 0.0f ? o.albedo_neg : o.albedo_pos;
          for (int c = 0; c < 3; ++c) rgb[3 * p + c] = Shade(albedo[c], g * o.light_rgb[c]);
        });
    frame->objects[k].px_count_all = all;
    frame->objects[k].bbox = o.bbox;
  }
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    ObjectPixels& op = frame->objects[k];
    const auto id = static_cast<std::uint8_t>(k + 1);
    int visible = 0;
    for (int v = op.bbox.y0; v < op.bbox.y1; ++v) {
      const std::uint8_t* row = frame->instance.data() + static_cast<std::size_t>(v) * w;
      for (int u = op.bbox.x0; u < op.bbox.x1; ++u) visible += row[u] == id;
    }
    op.px_count_visib = visible;
    op.visib_fract = op.px_count_all > 0 ? static_cast<double>(visible) / op.px_count_all : 0.0;
  }
}

std::vector<std::uint8_t> Renderer::AmodalMask(const core::Scene& scene, int index) const {
  const int w = camera_.width_px, h = camera_.height_px;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  const Prepared o = Prepare(scene.objects.at(index), Lighting{});
  ForEachHitPixel(o, rays_, w,
                  [&mask](std::size_t p, float, const Eigen::Vector3f&, float) { mask[p] = 1; });
  return mask;
}

}  // namespace actsee::datagen
