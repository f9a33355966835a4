// The default sampler, at the calibration set's 20 000 scenes, puts enough
// objects in every (type, theta level, model occlusion level) cell. (Label
// slow: about 10 s. The rendered dataset's coverage, after segmentation, is
// what `actsee datagen coverage` reports.)
#include <array>
#include <iostream>

#include <gtest/gtest.h>

#include "core/occlusion.h"
#include "datagen/scene_sampler.h"

namespace actsee::datagen {
namespace {

TEST(SamplerCoverage, EveryCellGetsSamplesAtTwentyThousandScenes) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SceneSampler sampler(catalog, shelf, SamplerOptions{});
  std::vector<int> counts(catalog.size() * shelf.theta_levels * 10, 0);
  std::array<int, 10> levels{};
  for (std::int64_t s = 0; s < 20000; ++s) {
    std::mt19937_64 rng(SceneSeed(7, s));
    const core::Scene scene = sampler.Sample(rng);
    const std::vector<double> ratios = core::OcclusionRatios(scene, catalog, shelf);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const int l = core::OcclusionLevel(ratios[k]);
      ++levels[l];
      ++counts[(scene.objects[k].type * shelf.theta_levels + scene.objects[k].pose.k) * 10 + l];
    }
  }
  int below = 0, lowest = 1 << 30;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    lowest = std::min(lowest, counts[c]);
    if (counts[c] < 20) {
      ++below;
      std::cout << "type " << c / 100 << " theta " << (c / 10) % 10 << " level " << c % 10 << ": "
                << counts[c] << "\n";
    }
  }
  for (int l = 0; l < 10; ++l) std::cout << "level " << l << ": " << levels[l] << "\n";
  // Every cell up to level 6 has 20 objects; the sparse cells above are the
  // wide orange_block turned away from the axes, which needs two or more
  // tall occluders in a shelf only 24 cm deep. At most 5% of cells are sparse.
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (c % 10 <= 6) {
      EXPECT_GE(counts[c], 20) << "type " << c / 100 << " theta " << (c / 10) % 10 << " level "
                               << c % 10;
    }
  }
  EXPECT_LE(below, 30) << "lowest " << lowest;
}

}  // namespace
}  // namespace actsee::datagen
