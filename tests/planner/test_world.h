// Shared fixtures of the planner tests: the default world, the synthetic
// table and hand-built scenes.
#pragma once

#include <vector>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/object_search.h"
#include "planner/synthetic_table.h"

namespace actsee::planner::testing {

inline constexpr int kPinkBlue = 0, kYellowBlue = 1, kOrange = 2, kPinkCylinder = 3, kGreen = 4, kPurple = 5;

inline ObjectSearchModel MakeModel(ObjectSearchOptions options = {}) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  return ObjectSearchModel(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels), kPinkBlue,
                           options);
}

inline SearchState MakeState(const std::vector<core::PlacedObject>& objects) {
  SearchState s;
  s.num_objects = static_cast<int>(objects.size());
  for (int o = 0; o < s.num_objects; ++o) {
    const auto& p = objects[o];
    s.objects[o] = {static_cast<std::int8_t>(p.type), static_cast<std::int8_t>(p.pose.i),
                    static_cast<std::int8_t>(p.pose.j), static_cast<std::int8_t>(p.pose.k), true};
  }
  return s;
}

// A pink_blue at the back, hidden for the most part by a pink_cylinder in
// front of it, and a green block to the left.
inline SearchState HiddenTarget() {
  return MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, 2, 0}}});
}

}  // namespace actsee::planner::testing
