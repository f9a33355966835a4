// Seeded random scenes (docs/design.md section 7, "a seeded random-scene
// generator"): `actsee scene random` and the "random scenes" column of
// Table I (evaluate/table_one.h) draw them here, in core/ because they need
// the world model only (the catalog, the shelf grid and core/'s collision
// test). Object count uniform in [min_objects, max_objects], types uniform
// with replacement (so the target is sometimes absent), poses uniform over
// the grid and the orientation levels, rejected until the scene keeps the
// initial-scene margin of 3 cm (docs/design.md section 3).
#pragma once

#include <cstdint>
#include <vector>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::core {

// The target a run takes when none is named. The paper's target is one of a
// two-tone pair (pink_blue, which a view of its blue half confuses with
// yellow_blue): the first type of the catalog's first two-tone pair
// (Catalog::TwoTonePairs), or type 0 when it has none.
int DefaultTarget(const Catalog& catalog);

struct RandomSceneOptions {
  int min_objects = 2;
  int max_objects = 8;
  int target_type = 0;  // catalog index (pink_blue in the default catalog)
  double margin_cm = kInitialSceneMarginCm;
  int tries_per_object = 500;  // an object that finds no free pose is dropped
};

// Scene `index` of the stream `seed`: depends on (seed, index) only.
// Always a valid scene (FindSceneProblems is empty) with at least one object;
// it may hold fewer than the drawn count when the shelf is too full.
Scene RandomScene(const Catalog& catalog, const Shelf& shelf, std::uint64_t seed, int index,
                  const RandomSceneOptions& options = {});

// A scene of exactly `objects` objects (1..kMaxObjects) of the stream `seed`:
// RandomScene(seed, attempt) with the count fixed, for attempt = 0, 1, ...
// until one holds them all. @throws InputError when none of max_attempts
// does (the shelf cannot hold that many at the margin).
Scene RandomSceneWithCount(const Catalog& catalog, const Shelf& shelf, std::uint64_t seed,
                           int objects, RandomSceneOptions options = {}, int max_attempts = 1000);

}  // namespace actsee::core
