// Random scenes for the dataset (DESIGN.md section 4): 1-8 objects of types
// drawn with replacement, on grid poses that keep the 3 cm margin. Stratified
// so that occlusion is common: a share of placements are pairs, an object
// and an occluder placed in front of it, chosen so that the object's model
// occlusion level (eq. 2) is a level drawn uniformly from 0-9.
#pragma once

#include <random>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "datagen/config.h"

namespace actsee::datagen {

class SceneSampler {
 public:
  SceneSampler(core::Catalog catalog, core::Shelf shelf, SamplerOptions options);

  // A valid scene (FindSceneProblems finds nothing at options.margin_cm) with
  // between min_objects and max_objects objects; fewer only when the shelf
  // is too full to place more. Same generator state -> same scene.
  core::Scene Sample(std::mt19937_64& rng) const;

 private:
  bool Fits(const std::vector<core::PlacedObject>& placed, const core::PlacedObject& o) const;
  bool PlaceRandom(std::mt19937_64& rng, std::vector<core::PlacedObject>* placed) const;
  bool PlacePair(std::mt19937_64& rng, std::vector<core::PlacedObject>* placed) const;

  core::Catalog catalog_;
  core::Shelf shelf_;
  SamplerOptions options_;
};

// A seed for scene `scene_id` of a run seeded with `seed` (SplitMix64): the
// scene's rows depend on these two numbers only, never on threads or shards.
std::uint64_t SceneSeed(std::uint64_t seed, std::int64_t scene_id);

}  // namespace actsee::datagen
