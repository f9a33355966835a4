// Shared fixtures of the planner tests: the default world, the synthetic
// table, hand-built scenes and a small DESPOT budget for object search.
#pragma once

#include <cstdint>
#include <vector>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/despot.h"
#include "planner/object_search.h"
#include "planner/synthetic_table.h"

namespace actsee::planner::testing {

inline constexpr int kPinkBlue = 0, kYellowBlue = 1, kOrange = 2, kPinkCylinder = 3, kGreen = 4,
                     kPurple = 5;

inline ObjectSearchModel MakeModel(ObjectSearchOptions options = {}) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  return ObjectSearchModel(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels),
                           kPinkBlue, options);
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

// The synthetic table except that the two-tone boxes are read right with
// probability 0.8 at every level, and as each other with 0.1: no single
// look settles their type (as in a fitted table).
inline ObservationTable NoisyBoxTable() {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  for (int t : {kPinkBlue, kYellowBlue}) {
    std::vector<float> row(catalog.size() + 1, 0.025f);
    row.back() = 0.0f;  // never "not seen"
    row[t] = 0.8f;
    row[t == kPinkBlue ? kYellowBlue : kPinkBlue] = 0.1f;
    for (int k = 0; k < shelf.theta_levels; ++k) {
      for (int occl = 0; occl < core::kOcclusionLevels; ++occl) table.SetRow(t, k, occl, row);
    }
  }
  return table;
}

inline ObjectSearchModel MakeNoisyBoxModel() {
  return ObjectSearchModel(core::Catalog::Default(), core::Shelf{}, NoisyBoxTable(), kPinkBlue);
}

// `table` with the look concentration of every row set to a.
inline ObservationTable WithConcentration(ObservationTable table, float a) {
  for (int t = 0; t < table.num_types(); ++t) {
    for (int k = 0; k < table.theta_levels(); ++k) {
      for (int c = 0; c < table.cells(t); ++c) table.SetConcentration(t, k, c, a);
    }
  }
  return table;
}

// The confusable-pose fixture: every row of the two-tone boxes, at every
// level and orientation, reads the box right with 0.7, its partner with
// 0.1, "not seen" with 0.1 and the other types with the rest; the boxes
// one confusion group with eps(pink_blue) = eps_pb and eps(yellow_blue) =
// eps_yb at every orientation (both at most 0.25, where the clean row's
// partner entry (0.1 - 0.4 eps) / (1 - eps) reaches 0); every row's
// concentration a. The confused row q is the boxes' mean: 0.4 each, 0.1
// not seen.
inline ObservationTable ConfusableBoxTable(float eps_pb, float eps_yb, float a = 0.0f) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  ObservationTable table = MakeSyntheticTable(catalog, shelf.theta_levels);
  const int n = catalog.size();
  for (int t : {kPinkBlue, kYellowBlue}) {
    std::vector<float> row(n + 1, 0.1f / static_cast<float>(n - 2));
    row.back() = 0.1f;
    row[t] = 0.7f;
    row[t == kPinkBlue ? kYellowBlue : kPinkBlue] = 0.1f;
    for (int k = 0; k < shelf.theta_levels; ++k) {
      for (int c = 0; c < table.cells(t); ++c) table.SetRow(t, k, c, row);
    }
  }
  table = WithConcentration(table, a);
  std::vector<std::uint8_t> groups(n, 0);
  groups[kPinkBlue] = groups[kYellowBlue] = 1;
  std::vector<float> weights(static_cast<std::size_t>(n) * shelf.theta_levels, 0.0f);
  for (int k = 0; k < shelf.theta_levels; ++k) {
    weights[kPinkBlue * shelf.theta_levels + k] = eps_pb;
    weights[kYellowBlue * shelf.theta_levels + k] = eps_yb;
  }
  table.SetConfusion(groups, weights);
  return table;
}

inline ObjectSearchModel ConfusableBoxModel(float eps_pb, float eps_yb, float a = 0.0f) {
  return ObjectSearchModel(core::Catalog::Default(), core::Shelf{},
                           ConfusableBoxTable(eps_pb, eps_yb, a), kPinkBlue);
}

// A pink_blue at the back, hidden for the most part by a pink_cylinder in
// front of it, and a green block to the left (scenarios/case2.yaml), as a
// scene (the target pink_blue) and as the model's state.
inline core::Scene HiddenTargetScene() {
  core::Scene scene;
  scene.target_type = kPinkBlue;
  scene.objects = {{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, 2, 0}}};
  return scene;
}
inline SearchState HiddenTarget() { return MakeState(HiddenTargetScene().objects); }

// A DESPOT budget small enough for a test (100 scenarios, 100 trials a
// step) that still finds the plans the object-search tests look for.
inline DespotOptions SmallBudget() {
  DespotOptions o;
  o.num_scenarios = 100;
  o.max_depth = 20;
  o.max_rollout_steps = 3;
  o.max_trials = 100;
  o.max_particles = 1000000;
  return o;
}

}  // namespace actsee::planner::testing
