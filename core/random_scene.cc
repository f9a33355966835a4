// Rejection sampling of collision-free scenes on the shelf grid.
#include "core/random_scene.h"

#include <algorithm>
#include <random>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/splitmix64.h"

namespace actsee::core {
namespace {

std::uint64_t Mix(std::uint64_t x) { return SplitMix64(x); }

}  // namespace

int DefaultTarget(const Catalog& catalog) {
  const std::vector<TwoTonePair> pairs = catalog.TwoTonePairs();
  return pairs.empty() ? 0 : pairs.front().first;
}

Scene RandomScene(const Catalog& catalog, const Shelf& shelf, std::uint64_t seed, int index,
                  const RandomSceneOptions& options) {
  ACTSEE_DEMAND(options.min_objects >= 1 && options.min_objects <= options.max_objects,
                "bad object count range");
  ACTSEE_DEMAND(catalog.size() > 0, "empty catalog");
  std::mt19937_64 rng(Mix(seed ^ Mix(static_cast<std::uint64_t>(index) + 1)));
  std::uniform_int_distribution<int> count(options.min_objects, options.max_objects);
  std::uniform_int_distribution<int> type(0, catalog.size() - 1);
  std::uniform_int_distribution<int> ci(0, shelf.cells_x - 1), cj(0, shelf.cells_y - 1),
      ck(0, shelf.theta_levels - 1);
  Scene scene;
  scene.target_type = options.target_type;
  const int wanted = std::min(count(rng), static_cast<int>(kMaxObjects));
  for (int n = 0; n < wanted; ++n) {
    PlacedObject object;
    object.type = type(rng);
    for (int attempt = 0; attempt < options.tries_per_object; ++attempt) {
      object.pose = Pose{ci(rng), cj(rng), ck(rng)};
      scene.objects.push_back(object);
      if (FindSceneProblems(scene, catalog, shelf, options.margin_cm).empty()) break;
      scene.objects.pop_back();
    }
  }
  if (scene.objects.empty()) {
    // A lone object always fits somewhere; search the grid in order.
    PlacedObject object;
    object.type = type(rng);
    for (int i = 0; i < shelf.cells_x && scene.objects.empty(); ++i) {
      for (int j = 0; j < shelf.cells_y && scene.objects.empty(); ++j) {
        object.pose = Pose{i, j, 0};
        scene.objects.push_back(object);
        if (!FindSceneProblems(scene, catalog, shelf, options.margin_cm).empty()) {
          scene.objects.pop_back();
        }
      }
    }
  }
  return scene;
}

Scene RandomSceneWithCount(const Catalog& catalog, const Shelf& shelf, std::uint64_t seed,
                           int objects, RandomSceneOptions options, int max_attempts) {
  if (objects < 1 || objects > kMaxObjects) {
    throw InputError("--objects: must be between 1 and " + std::to_string(kMaxObjects) + ", got " +
                     std::to_string(objects));
  }
  options.min_objects = objects;
  options.max_objects = objects;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    Scene scene = RandomScene(catalog, shelf, seed, attempt, options);
    if (static_cast<int>(scene.objects.size()) == objects) return scene;
  }
  std::ostringstream why;
  why << "random scene: found no placement of " << objects << " objects " << options.margin_cm
      << " cm apart in " << max_attempts << " attempts";
  throw InputError(why.str());
}

}  // namespace actsee::core
