// Per-pixel noise uses a xoshiro256** stream and an Irwin-Hall (sum of four
// uniform bytes) approximation of the unit Gaussian: a 64-bit draw gives two
// normals, which keeps the model under a millisecond per frame.
#include "datagen/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/splitmix64.h"

namespace actsee::datagen {
namespace {

class FastNoise {
 public:
  explicit FastNoise(std::uint64_t seed) {
    for (auto& s : s_) {  // xoshiro's recommended seeding: a SplitMix64 stream
      s = SplitMix64(seed);
      seed += kSplitMix64Gamma;
    }
  }
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  // Two approximately unit-normal values.
  void Normals(float* a, float* b) {
    const std::uint64_t r = Next();
    constexpr float kScale = 1.0f / 147.8005f;  // sd of a sum of four bytes
    const auto sum4 = [](std::uint64_t x) {
      return static_cast<float>((x & 0xff) + ((x >> 8) & 0xff) + ((x >> 16) & 0xff) +
                                ((x >> 24) & 0xff)) -
             510.0f;
    };
    *a = sum4(r) * kScale;
    *b = sum4(r >> 32) * kScale;
  }
  float Uniform() { return static_cast<float>(Next() >> 40) * (1.0f / 16777216.0f); }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace

double DepthSigmaM(const SensorOptions& o, double z_m) {
  const double dz = z_m - 0.4;
  return 1e-3 * (o.depth_sigma_mm + o.depth_sigma_quadratic_mm * dz * dz);
}

double QuantiseDepthM(const SensorOptions& o, double fx, double z_m) {
  if (!(z_m > 0.0)) return 0.0;
  const double fb = fx * o.baseline_cm * 0.01;  // px * m
  const double disparity = fb / z_m;
  const double q = std::round(disparity * o.disparity_subpixel) / o.disparity_subpixel;
  if (!(q > 0.0)) return 0.0;
  return std::round(1000.0 * fb / q) / 1000.0;
}

void ApplySensorModel(const SensorOptions& o, const core::Camera& camera, const PixelRect& region,
                      std::mt19937_64& rng, Frame* frame) {
  if (!o.enabled || region.empty()) return;
  FastNoise noise(rng());
  std::normal_distribution<double> wb(1.0, o.white_balance_sigma);
  const double exposure = o.exposure.lo == o.exposure.hi ? o.exposure.lo
                                                         : std::uniform_real_distribution<double>(
                                                               o.exposure.lo, o.exposure.hi)(rng);
  float gain[3];
  for (float& g : gain) g = static_cast<float>(std::max(0.0, wb(rng)) * exposure);
  const float colour_sigma = static_cast<float>(o.colour_sigma);
  const auto min_z = static_cast<float>(camera.min_depth_m);
  const auto max_z = static_cast<float>(camera.max_depth_m);
  const auto edge = static_cast<float>(0.01 * o.edge_threshold_cm);
  const auto dropout = static_cast<float>(o.edge_dropout);
  const int w = frame->width;
  const int rw = region.width();
  const auto sigma_a = static_cast<float>(1e-3 * o.depth_sigma_mm);
  const auto sigma_b = static_cast<float>(1e-3 * o.depth_sigma_quadratic_mm);
  const double fb = camera.fx * o.baseline_cm * 0.01;  // px * m
  const auto fb_sub = static_cast<float>(fb * o.disparity_subpixel);
  const auto fb_mm_sub = static_cast<float>(1000.0 * fb * o.disparity_subpixel);
  // Original depth of the previous row and of the current row (for the
  // edge test, which compares with unmodified neighbours).
  std::vector<float> prev(rw), cur(rw);
  for (int v = region.y0; v < region.y1; ++v) {
    float* depth = frame->depth_m.data() + static_cast<std::size_t>(v) * w;
    std::copy(depth + region.x0, depth + region.x1, cur.begin());
    const float* next = v + 1 < region.y1 ? depth + w : nullptr;
    std::uint8_t* rgb = frame->rgb.data() + 3 * static_cast<std::size_t>(v) * w;
    for (int x = 0; x < rw; ++x) {
      const int u = region.x0 + x;
      float n0, n1, n2, n3;
      noise.Normals(&n0, &n1);
      noise.Normals(&n2, &n3);
      const float ns[3] = {n0, n1, n2};
      for (int c = 0; c < 3; ++c) {
        const float value = rgb[3 * u + c] * gain[c] + colour_sigma * ns[c];
        rgb[3 * u + c] = static_cast<std::uint8_t>(std::clamp(value + 0.5f, 0.0f, 255.0f));
      }
      const float z = cur[x];
      if (!(z > 0.0f)) continue;
      // A pixel on the far side of a depth jump is a shadow edge.
      bool at_edge = false;
      if (x > 0 && cur[x - 1] > 0.0f && z - cur[x - 1] > edge) at_edge = true;
      if (x + 1 < rw && cur[x + 1] > 0.0f && z - cur[x + 1] > edge) at_edge = true;
      if (v > region.y0 && prev[x] > 0.0f && z - prev[x] > edge) at_edge = true;
      if (next != nullptr && next[u] > 0.0f && z - next[u] > edge) at_edge = true;
      if (at_edge && noise.Uniform() < dropout) {
        depth[u] = 0.0f;
        continue;
      }
      // Axial noise, then disparity quantisation and 1 mm steps (as
      // QuantiseDepthM, in float with the constants hoisted).
      const float dz = z - 0.4f;
      const float noisy = z + (sigma_a + sigma_b * dz * dz) * n3;
      float q = 0.0f;
      if (noisy > 0.0f) {
        const float steps = static_cast<float>(static_cast<int>(fb_sub / noisy + 0.5f));
        q = steps > 0.0f ? static_cast<float>(static_cast<int>(fb_mm_sub / steps + 0.5f)) * 1e-3f
                         : 0.0f;
      }
      depth[u] = (q < min_z || q > max_z) ? 0.0f : q;
    }
    std::swap(prev, cur);
  }
}

}  // namespace actsee::datagen
