// Seeded synthetic cluster tables for the models and train tests: colour
// histograms that are separable by type but noisy, and occupancy/geometry
// features whose visible-surface centroid is biased away from the true
// centre in a way the occupancy pattern reveals (as a camera's view is).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "datagen/dataset.h"

namespace actsee::testing {

struct SyntheticOptions {
  int rows = 300;
  int num_types = 6;
  double noise = 0.25;  // colour noise relative to the prototype
  double position_noise_cm = 0.15;
  std::vector<int> types;  // types to draw from; empty: 0..num_types-1
  std::uint64_t seed = 1;
};

inline datagen::FeatureSpec SmallSpec() {
  datagen::FeatureSpec spec;
  spec.hue_bins = 8;
  spec.saturation_bins = 2;
  spec.value_bins = 2;
  spec.occupancy_nx = 4;
  spec.occupancy_ny = 4;
  spec.occupancy_nz = 2;
  spec.geometry_dims = 4;  // centroid x, y, z, point count
  return spec;
}

inline datagen::ClusterTable MakeSyntheticTable(const SyntheticOptions& o,
                                                const datagen::FeatureSpec& spec = SmallSpec()) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<int> pool = o.types;
  if (pool.empty()) {
    for (int t = 0; t < o.num_types; ++t) pool.push_back(t);
  }
  const int hw = spec.histogram_size();
  const int ow = spec.occupancy_size();
  const int gw = spec.geometry_dims;
  datagen::ClusterTable table;
  table.spec = spec;
  for (int r = 0; r < o.rows; ++r) {
    const int t = pool[static_cast<std::size_t>(unit(rng) * pool.size()) % pool.size()];
    const int theta = static_cast<int>(unit(rng) * 10) % 10;
    const int occl = static_cast<int>(unit(rng) * 4) % 4;
    table.type.push_back(t);
    table.theta_level.push_back(theta);
    table.occlusion_level.push_back(occl);
    table.occlusion_ratio.push_back(static_cast<float>(occl / 10.0 + 0.05));
    // As a whole-object level for a type of one colour; for a two-colour
    // type cell occl is n0p<occl>, and its region ratios make that cell
    // (region levels 0.25, 0.5, 0.95: `tables fit` checks the labels).
    table.cell.push_back(occl);
    constexpr float kPositiveY[4] = {0.05f, 0.3f, 0.55f, 0.97f};
    table.region_ratio.push_back(0.05f);
    table.region_ratio.push_back(kPositiveY[occl]);
    table.visib_fract.push_back(static_cast<float>(1.0 - occl / 10.0));
    table.px_count_all.push_back(1000);
    table.px_count_visib.push_back(1000 - 100 * occl);
    table.scene_id.push_back(r / 3);
    table.merged.push_back(0);
    // Colour: two type-specific peaks over a noisy floor, L1-normalised.
    std::vector<double> h(hw);
    for (int b = 0; b < hw; ++b) h[b] = unit(rng) < 0.1 ? 0.05 * unit(rng) : 0.0;  // sparse floor
    h[(3 * t) % hw] += 1.0 + o.noise * gauss(rng);
    h[(3 * t + 1) % hw] += 0.6 + o.noise * gauss(rng);
    h[(5 * t + 7) % hw] += 0.3 * unit(rng);
    double sum = 0;
    for (double& v : h) {
      v = std::max(0.0, v);
      sum += v;
    }
    for (double v : h) table.histogram.push_back(static_cast<float>(v / sum));
    // Geometry: the true centre, and a visible centroid biased towards the
    // camera (+x) by a type-dependent half depth and sideways (y) by the
    // occluded side, both of which the occupancy pattern encodes.
    const double x = 3.0 + 18.0 * unit(rng);
    const double y = 3.0 + 28.0 * unit(rng);
    const double half_depth = 1.0 + 0.5 * (t % spec.occupancy_nx);
    const int side = static_cast<int>(unit(rng) * 3) % 3 - 1;  // -1, 0, 1
    table.x_cm.push_back(static_cast<float>(x));
    table.y_cm.push_back(static_cast<float>(y));
    for (int k = 0; k < ow; ++k) {
      const int ix = k % spec.occupancy_nx;
      const int iy = (k / spec.occupancy_nx) % spec.occupancy_ny;
      double v = (ix < 1 + t % spec.occupancy_nx) ? 1.0 : 0.0;
      if ((side < 0 && iy == 0) || (side > 0 && iy == spec.occupancy_ny - 1)) v *= 0.2;
      // Noise towards the middle, so that values stay in the schema's [0, 1].
      table.occupancy.push_back(static_cast<float>(std::abs(v - 0.05 * unit(rng))));
    }
    std::vector<float> g(gw, 0.0f);
    g[0] = static_cast<float>(x + 0.7 * half_depth + o.position_noise_cm * gauss(rng));
    if (gw > 1) g[1] = static_cast<float>(y - 1.2 * side + o.position_noise_cm * gauss(rng));
    if (gw > 2) g[2] = static_cast<float>(5.0 + unit(rng));
    if (gw > 3) g[3] = static_cast<float>(1000 + 100 * unit(rng));
    table.geometry.insert(table.geometry.end(), g.begin(), g.end());
  }
  return table;
}

inline datagen::ClusterTable Synthetic(int rows, std::uint64_t seed, double noise = 0.25,
                                       std::vector<int> types = {}) {
  SyntheticOptions o;
  o.rows = rows;
  o.seed = seed;
  o.noise = noise;
  o.types = std::move(types);
  return MakeSyntheticTable(o);
}

}  // namespace actsee::testing
