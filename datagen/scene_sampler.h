// Random scenes for the dataset (DESIGN.md section 4): 1-8 objects of types
// drawn with replacement, on grid poses that keep the 3 cm margin. Stratified
// so that occlusion is common: a share of placements are pairs, an object
// and one or two occluders placed in front of it, chosen so that the
// object's model occlusion level (eq. 2) is a level drawn uniformly from 1-9
// (level 0 comes plentifully from the random placements).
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
  // An object and one or two occluders (at most `room` objects in all).
  bool PlacePair(std::mt19937_64& rng, int room, std::vector<core::PlacedObject>* placed) const;
  // A random pose in front of focus (larger x) that overlaps it in y.
  // Only types at least min_height_cm tall, when the catalog has any.
  core::PlacedObject CandidateInFront(std::mt19937_64& rng, const core::PlacedObject& focus,
                                      double min_height_cm) const;
  static constexpr int kFocusTries = 3;  // focus places tried per aimed cell
  static constexpr int kMaxFailures = 12;  // failed placements before a scene stops short

  core::Catalog catalog_;
  core::Shelf shelf_;
  SamplerOptions options_;
};

// A seed for scene `scene_id` of a run seeded with `seed` (SplitMix64): the
// scene's rows depend on these two numbers only, never on threads or shards.
std::uint64_t SceneSeed(std::uint64_t seed, std::int64_t scene_id);

}  // namespace actsee::datagen
