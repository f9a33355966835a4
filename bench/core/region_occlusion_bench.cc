// Cost of the occlusion the table is conditioned on, per scene: eq. 2 for
// every object (the whole-object cells) and each two-tone object's colour
// regions through the camera (core::RegionOcclusions), which the planner's
// model evaluates once per geometry it meets and datagen once per scene.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <vector>

#include "core/catalog.h"
#include "core/occlusion.h"
#include "core/random_scene.h"
#include "core/region_occlusion.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace {

using namespace actsee::core;

// 64 seeded scenes of `objects` objects, at least one of them two-tone.
std::vector<Scene> Scenes(int objects) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  std::vector<Scene> scenes;
  for (std::uint64_t seed = 1; scenes.size() < 64; ++seed) {
    Scene s = RandomSceneWithCount(catalog, shelf, seed, objects);
    for (const PlacedObject& o : s.objects) {
      if (CellSchemeOf(catalog.type(o.type)) == CellScheme::kRegions) {
        scenes.push_back(s);
        break;
      }
    }
  }
  return scenes;
}

void BM_WholeRatios(benchmark::State& state) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  const std::vector<Scene> scenes = Scenes(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(OcclusionRatios(scenes[i++ % scenes.size()], catalog, shelf));
  }
}
BENCHMARK(BM_WholeRatios)->Arg(4)->Arg(8);

void BM_RegionOcclusionsThroughTheCamera(benchmark::State& state) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  const Camera camera;
  const std::vector<Scene> scenes = Scenes(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(RegionOcclusions(scenes[i++ % scenes.size()], catalog, shelf, camera));
  }
}
BENCHMARK(BM_RegionOcclusionsThroughTheCamera)->Arg(4)->Arg(8);

// One region's ratio as the planner's model asks for it (the reference
// camera, the scene's back-plane rectangles given).
void BM_OneRegionRatio(benchmark::State& state) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  const int objects = static_cast<int>(state.range(0));
  const std::vector<Scene> scenes = Scenes(objects);
  struct Case {
    std::vector<BackPlaneRect> rects;
    int self;
    std::array<BackPlaneRect, 2> regions;
  };
  std::vector<Case> cases;
  for (const Scene& s : scenes) {
    Case c;
    for (const PlacedObject& o : s.objects) {
      c.rects.push_back(
          ProjectToBackPlane(FootprintOf(o, catalog, shelf), catalog.type(o.type).height_cm));
    }
    for (int k = 0; k < objects; ++k) {
      const PlacedObject& o = s.objects[k];
      if (CellSchemeOf(catalog.type(o.type)) != CellScheme::kRegions) continue;
      c.self = k;
      c.regions = RegionRects(catalog.type(o.type),
                              {shelf.CellCentreXCm(o.pose.i), shelf.CellCentreYCm(o.pose.j)},
                              shelf.ThetaRad(o.pose.k));
      break;
    }
    cases.push_back(c);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(RegionOcclusionRatio(c.rects, c.self, c.regions, 0));
  }
}
BENCHMARK(BM_OneRegionRatio)->Arg(4)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
