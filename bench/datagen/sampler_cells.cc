// How many objects the scene sampler alone (no rendering) puts in each
// observation cell of the table: the eq. 2 level of a single-colour type, the
// colour-region cell through the camera of a two-colour one (the cells a
// dataset's clusters and missed objects are counted in, before segmentation
// loses or merges any). Seconds for what datagen takes minutes; for sizing
// the calibration set and tuning the sampler's aims (docs/pipeline.md).
// Prints the thinnest cells and a JSON summary line.
// Usage: sampler_cells [scenes=20000] [seed=2202] [min=20]
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/region_occlusion.h"
#include "datagen/coverage.h"
#include "datagen/generator.h"
#include "datagen/scene_sampler.h"

int main(int argc, char** argv) {
  namespace core = actsee::core;
  namespace dg = actsee::datagen;
  const long scenes = argc > 1 ? std::atol(argv[1]) : 20000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2202;
  const int min_count = argc > 3 ? std::atoi(argv[3]) : 20;
  const dg::World world;
  const dg::DatagenConfig config = dg::ParseDatagenConfig(dg::DefaultConfigYaml(), "defaults");
  const dg::SceneSampler sampler(world.catalog, world.shelf, config.sampler, world.camera);
  const int types = world.catalog.size(), thetas = world.shelf.theta_levels;
  std::vector<int> cells(types), first(types);
  int rows = 0;
  for (int t = 0; t < types; ++t) {
    cells[t] = core::CellCount(core::CellSchemeOf(world.catalog.type(t)));
    first[t] = rows;
    rows += thetas * cells[t];
  }
  std::vector<long> count(rows, 0);
  long objects = 0;
  for (long s = 0; s < scenes; ++s) {
    std::mt19937_64 rng(dg::SceneSeed(seed, s));
    const core::Scene scene = sampler.Sample(rng, dg::SceneStratum(seed, s));
    const auto occ = core::RegionOcclusions(scene, world.catalog, world.shelf, world.camera);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const int t = scene.objects[k].type;
      const int c = core::ObservationCell(core::CellSchemeOf(world.catalog.type(t)), occ[k]);
      ++count[first[t] + scene.objects[k].pose.k * cells[t] + c];
      ++objects;
    }
  }
  int under = 0, ruled_out = 0;
  long fewest = -1;
  for (int t = 0; t < types; ++t) {
    const core::ObjectType& type = world.catalog.type(t);
    const bool regions = core::CellSchemeOf(type) == core::CellScheme::kRegions;
    for (int k = 0; k < thetas; ++k) {
      const std::array<int, 2> least =
          regions ? dg::LeastSelfOcclusionLevels(type, world.shelf, world.camera, k)
                  : std::array<int, 2>{0, 0};
      for (int c = 0; c < cells[t]; ++c) {
        const std::array<int, 2> lv = core::CellLevels(core::CellSchemeOf(type), c);
        if (regions && (lv[0] < least[0] || lv[1] < least[1])) {
          ++ruled_out;
          continue;
        }
        const long n = count[first[t] + k * cells[t] + c];
        fewest = fewest < 0 ? n : std::min(fewest, n);
        if (n < min_count) {
          ++under;
          std::cout << type.name << " theta " << k << " "
                    << core::CellLabel(core::CellSchemeOf(type), c) << ": " << n << " (aim weight "
                    << (c == 0 ? 0.0 : sampler.AimWeight(t, k, c)) << ", single occluders "
                    << (regions ? sampler.RegionOptions(t, k, c).size()
                                : sampler.Options(t, k, c).singles.size())
                    << ")\n";
        }
      }
    }
  }
  nlohmann::ordered_json out{{"scenes", scenes},       {"seed", seed},
                             {"objects", objects},     {"cells", rows},
                             {"ruled_out", ruled_out}, {"fewest_reachable", fewest},
                             {"under_min", under},     {"min", min_count}};
  std::cout << out.dump() << "\n";
  return 0;
}
