// Seeded random scenes for the "random scenes" column of Table I (issue
// 7.4): the planner branch has no scene generator, so the harness draws its
// own. Object count uniform in [min_objects, max_objects], types uniform with
// replacement (so the target is sometimes absent), poses uniform over the
// grid and the orientation levels, rejected until the scene keeps the
// initial-scene margin of 3 cm (DESIGN.md section 3).
#pragma once

#include <cstdint>
#include <vector>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::evaluate {

struct RandomSceneOptions {
  int min_objects = 2;
  int max_objects = 8;
  int target_type = 0;  // catalog index (pink_blue in the default catalog)
  double margin_cm = core::kInitialSceneMarginCm;
  int tries_per_object = 500;  // an object that finds no free pose is dropped
};

// Scene `index` of the stream `seed`: depends on (seed, index) only.
// Always a valid scene (FindSceneProblems is empty) with at least one object.
core::Scene RandomScene(const core::Catalog& catalog, const core::Shelf& shelf,
                        std::uint64_t seed, int index, const RandomSceneOptions& options = {});

}  // namespace actsee::evaluate
