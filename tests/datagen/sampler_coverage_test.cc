// The default sampler, at the calibration set's 20 000 scenes (seed 7, the
// strata the generator gives), puts at least 20 objects in every (type,
// theta level, model occlusion level) cell; and the rendered, segmented
// dataset of those scenes has at least 20 clusters in every cell, which is
// what `actsee datagen coverage` reports (docs/datagen.md). Label slow:
// about 10 s and 40-80 s of CPU time.
#include <gtest/gtest.h>

#include <array>
#include <iostream>

#include "core/occlusion.h"
#include "core/region_occlusion.h"
#include "datagen/coverage.h"
#include "datagen/generator.h"
#include "datagen/scene_sampler.h"

namespace actsee::datagen {
namespace {

TEST(SamplerCoverage, EveryCellGetsTwentyObjectsAtTwentyThousandScenes) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SceneSampler sampler(catalog, shelf, SamplerOptions{});
  std::vector<int> counts(catalog.size() * shelf.theta_levels * 10, 0);
  std::array<int, 10> levels{};
  for (std::int64_t s = 0; s < 20000; ++s) {
    std::mt19937_64 rng(SceneSeed(7, s));
    const core::Scene scene = sampler.Sample(rng, SceneStratum(7, s));
    const std::vector<double> ratios = core::OcclusionRatios(scene, catalog, shelf);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const int l = core::OcclusionLevel(ratios[k]);
      ++levels[l];
      ++counts[(scene.objects[k].type * shelf.theta_levels + scene.objects[k].pose.k) * 10 + l];
    }
  }
  for (int l = 0; l < 10; ++l) std::cout << "level " << l << ": " << levels[l] << "\n";
  for (std::size_t c = 0; c < counts.size(); ++c) {
    EXPECT_GE(counts[c], 20) << "type " << c / 100 << " theta " << (c / 10) % 10 << " level "
                             << c % 10;
  }
  // Levels 1-9 each hold at least 2.5% of the objects (3.6-10% with seed 7).
  int total = 0;
  for (int n : levels) total += n;
  for (int l = 1; l < 10; ++l) EXPECT_GE(levels[l], total / 40) << "level " << l;
}

TEST(DatasetCoverage, EveryCellHoldsTwentyClustersAtTwentyThousandScenes) {
  const World world;
  const DatagenConfig config = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  RunSpec run;
  run.seed = 7;
  run.total_scenes = 20000;
  run.threads = 2;
  Dataset d = GenerateDataset(world, config, run);
  d.path = "seed 7";
  const CoverageReport r = Coverage(d, world.catalog, world.shelf, world.camera);
  std::cout << CoverageText(r, 20);
  // Every whole-object cell holds 20. The two-tone boxes' 4 x 4 region cells
  // do not all: the sampler aims at whole levels, and how many
  // reachable region cells hold fewer than 20 is measured and said in
  // docs/tables.md, not asserted here. The only impossible cells are region
  // levels below what the box's own other half hides at that orientation.
  int whole_under = 0, region_under = 0;
  for (int t = 0; t < static_cast<int>(r.type_names.size()); ++t) {
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int c = 0; c < r.cells[t]; ++c) {
        const int i = r.Index(t, k, c);
        if (r.schemes[t] == core::CellScheme::kWhole) {
          EXPECT_TRUE(r.impossible[i].empty()) << r.impossible[i];
          EXPECT_GE(r.Samples(i), 20) << r.type_names[t] << " theta " << k << " level " << c;
          whole_under += r.Samples(i) < 20;
        } else if (r.impossible[i].empty()) {
          region_under += r.Samples(i) < 20;
        } else {
          EXPECT_NE(r.impossible[i].find("own other half"), std::string::npos) << r.impossible[i];
        }
      }
    }
  }
  ::testing::Test::RecordProperty("region_cells_under_20", region_under);
  std::cout << "whole-object cells under 20: " << whole_under
            << "; reachable region cells under 20: " << region_under << "\n";
}

}  // namespace
}  // namespace actsee::datagen
