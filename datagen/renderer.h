// Exact RGB-D rendering of a scene (docs/design.md section 4): per-pixel ray
// casting of the shelf (floor, walls, ceiling, front panel) and of every
// object (boxes and cylinders with their colour parts), Lambertian shading
// under a per-scene light, and the BOP visibility counts of each object.
// Depth is along the optical axis, as a Kinect reports it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "datagen/config.h"

namespace actsee::datagen {

// Pixels [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct Lighting {
  Eigen::Vector3d to_light{1.0, 0.0, 1.0};  // unit, shelf frame
  double intensity = 0.7;
  double ambient = 0.3;
  std::array<double, 3> colour{1.0, 1.0, 1.0};  // RGB gains of the light
};

// Draws a light from the ranges of the config.
Lighting SampleLighting(const LightingOptions& options, std::mt19937_64& rng);
// RGB gains of a black body at `kelvin`, 1 at about 6500 K (Tanner Helland's
// fit to the CIE tables).
std::array<double, 3> ColourTemperatureRgb(double kelvin);

// BOP visibility of one object (bop_toolkit calc_gt_info): its silhouette
// alone (amodal) and the part of it visible in the scene.
struct ObjectPixels {
  int px_count_all = 0;
  int px_count_visib = 0;
  double visib_fract = 0.0;  // px_count_visib / px_count_all, 0 when unseen
  PixelRect bbox;            // image rectangle that holds the silhouette
};

inline constexpr std::uint8_t kNoInstance = 0;  // shelf, or nothing

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;       // row-major, R G B per pixel
  std::vector<float> depth_m;          // along the optical axis; 0 = no reading
  std::vector<std::uint8_t> instance;  // kNoInstance, or object index + 1
  std::vector<ObjectPixels> objects;   // in the scene's order
};

class Renderer {
 public:
  // @throws InputError when the camera or shelf is invalid.
  Renderer(core::Catalog catalog, core::Shelf shelf, core::Camera camera);

  // Renders into frame, reusing its buffers (no allocation after the first
  // frame of a given size). Deterministic: same inputs, same bytes.
  void Render(const core::Scene& scene, const Lighting& lighting, Frame* frame) const;

  // The amodal mask of object `index` rendered alone (1 where it covers).
  std::vector<std::uint8_t> AmodalMask(const core::Scene& scene, int index) const;

  // Bounding rectangle of the pixels that see the shelf's interior: the only
  // part of the image segmentation needs.
  const PixelRect& roi() const { return roi_; }
  const core::Camera& camera() const { return camera_; }
  const core::Shelf& shelf() const { return shelf_; }
  const core::Catalog& catalog() const { return catalog_; }

  // The shelf's colour (walls, floor, ceiling, front panel are alike).
  static constexpr std::array<double, 3> kShelfAlbedo{0.80, 0.78, 0.74};

 private:
  struct Prepared;
  Prepared Prepare(const core::PlacedObject& object, const Lighting& lighting) const;

  core::Catalog catalog_;
  core::Shelf shelf_;
  core::Camera camera_;
  Eigen::Vector3d origin_cm_;
  std::vector<Eigen::Vector3f> rays_;  // unit-depth rays, shelf frame
  std::vector<std::uint8_t> surface_;  // shelf surface hit by each pixel
  std::vector<float> shelf_depth_m_;
  PixelRect roi_;
};

}  // namespace actsee::datagen
