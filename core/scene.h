// A scene: the objects on the shelf, each a type and a grid pose, and the
// target type. The state of the paper's POMDP (section III-B1), and what the
// scene files under scenarios/ hold.
#pragma once

#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/footprint.h"
#include "core/shelf.h"

namespace actsee::core {

// Separation margins (docs/design.md section 3): the planner's default, and the
// one the paper assumes for initial scenes so that segmentation is correct.
inline constexpr double kPlannerMarginCm = 2.0;
inline constexpr double kInitialSceneMarginCm = 3.0;

struct PlacedObject {
  int type = 0;  // index into the catalog
  Pose pose;
};

struct Scene {
  int target_type = 0;
  std::vector<PlacedObject> objects;
};

// One fault found in a scene; object is -1 for a fault of the whole scene.
struct SceneProblem {
  int object = -1;
  std::string message;  // "objects[2]: cell x = 12 out of range 0..11"
};

// Every fault of the scene against the catalog and shelf: unknown type, cell
// or orientation out of range, footprint outside the shelf, two objects
// closer than margin_cm, more than kMaxObjects objects.
std::vector<SceneProblem> FindSceneProblems(const Scene& scene, const Catalog& catalog,
                                            const Shelf& shelf, double margin_cm);

Footprint FootprintOf(const PlacedObject& object, const Catalog& catalog, const Shelf& shelf);

}  // namespace actsee::core
