// The default scale's calibration set (30 000 scenes of seed 2202, the
// pipeline's) fills every observation cell of the table: the sampler alone
// puts at least 25 objects in every reachable (type, theta level, cell) row,
// and the rendered, segmented dataset of those scenes holds at least 20
// samples (clusters and missed objects) in every reachable row, which is
// what `actsee datagen coverage` and the pipeline's report say
// (docs/pipeline.md). The only impossible rows are region levels below what
// a two-tone box's own other half hides. Label slow: the dataset is several
// minutes of CPU time.
#include <gtest/gtest.h>

#include <iostream>

#include "core/region_occlusion.h"
#include "datagen/coverage.h"
#include "datagen/generator.h"
#include "datagen/scene_sampler.h"

namespace actsee::datagen {
namespace {

constexpr std::uint64_t kSeed = 2202;  // configs/pipeline.yaml seeds.calibration
constexpr std::int64_t kScenes = 30000;

TEST(SamplerCoverage, EveryReachableCellGetsTwentyFiveObjectsAtTheDefaultScale) {
  const World world;
  const DatagenConfig config = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  const SceneSampler sampler(world.catalog, world.shelf, config.sampler, world.camera);
  Dataset counts;  // the objects as missed rows: Coverage counts them per cell
  counts.path = "sampler";
  counts.type_names = world.catalog.Names();
  for (std::int64_t s = 0; s < kScenes; ++s) {
    std::mt19937_64 rng(SceneSeed(kSeed, s));
    const core::Scene scene = sampler.Sample(rng, SceneStratum(kSeed, s));
    const auto occlusion = core::RegionOcclusions(scene, world.catalog, world.shelf, world.camera);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const core::PlacedObject& o = scene.objects[k];
      counts.missed.type.push_back(o.type);
      counts.missed.theta_level.push_back(o.pose.k);
      counts.missed.cell.push_back(
          core::ObservationCell(core::CellSchemeOf(world.catalog.type(o.type)), occlusion[k]));
    }
  }
  const CoverageReport r = Coverage(counts, world.catalog, world.shelf, world.camera);
  EXPECT_EQ(r.CellsBelow(25), 0) << CoverageText(r, 25);
  EXPECT_GE(r.MinReachableCount(), 25);
  std::cout << "fewest objects in a reachable cell: " << r.MinReachableCount() << "\n";
}

TEST(DatasetCoverage, EveryReachableCellHoldsTwentySamplesAtTheDefaultScale) {
  const World world;
  const DatagenConfig config = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  RunSpec run;
  run.seed = kSeed;
  run.total_scenes = kScenes;
  run.threads = 2;
  Dataset d = GenerateDataset(world, config, run);
  d.path = "seed 2202";
  const CoverageReport r = Coverage(d, world.catalog, world.shelf, world.camera);
  std::cout << CoverageText(r, 20);
  EXPECT_EQ(r.CellsBelow(20), 0);
  for (int t = 0; t < static_cast<int>(r.type_names.size()); ++t) {
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int c = 0; c < r.cells[t]; ++c) {
        const int i = r.Index(t, k, c);
        if (r.impossible[i].empty()) {
          EXPECT_GE(r.Samples(i), 20)
              << r.type_names[t] << " theta " << k << " cell " << core::CellLabel(r.schemes[t], c);
        } else {
          EXPECT_EQ(r.schemes[t], core::CellScheme::kRegions) << r.impossible[i];
          EXPECT_NE(r.impossible[i].find("own other half"), std::string::npos) << r.impossible[i];
        }
      }
    }
  }
}

}  // namespace
}  // namespace actsee::datagen
