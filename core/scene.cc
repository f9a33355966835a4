// Validation of scenes against the catalog and the shelf.
#include "core/scene.h"

#include <sstream>

#include "core/collision.h"

namespace actsee::core {

Footprint FootprintOf(const PlacedObject& object, const Catalog& catalog, const Shelf& shelf) {
  return MakeFootprint(catalog.type(object.type), object.pose, shelf);
}

std::vector<SceneProblem> FindSceneProblems(const Scene& scene, const Catalog& catalog,
                                            const Shelf& shelf, double margin_cm) {
  std::vector<SceneProblem> problems;
  auto add = [&problems](int object, const std::string& message) {
    std::ostringstream s;
    if (object >= 0) s << "objects[" << object << "]: ";
    s << message;
    problems.push_back({object, s.str()});
  };
  if (scene.target_type < 0 || scene.target_type >= catalog.size()) {
    add(-1, "target: type index " + std::to_string(scene.target_type) + " is not in the catalog");
  }
  const int n = static_cast<int>(scene.objects.size());
  if (n > kMaxObjects) {
    add(-1, "objects: " + std::to_string(n) + " objects, at most " + std::to_string(kMaxObjects) +
                " fit the model");
  }
  std::vector<bool> placeable(n, false);
  for (int i = 0; i < n; ++i) {
    const PlacedObject& o = scene.objects[i];
    if (o.type < 0 || o.type >= catalog.size()) {
      add(i, "type index " + std::to_string(o.type) + " is not in the catalog");
      continue;
    }
    bool ok = true;
    if (o.pose.i < 0 || o.pose.i >= shelf.cells_x) {
      add(i, "x = " + std::to_string(o.pose.i) + " out of range 0.." +
                 std::to_string(shelf.cells_x - 1));
      ok = false;
    }
    if (o.pose.j < 0 || o.pose.j >= shelf.cells_y) {
      add(i, "y = " + std::to_string(o.pose.j) + " out of range 0.." +
                 std::to_string(shelf.cells_y - 1));
      ok = false;
    }
    if (!shelf.IsThetaInRange(o.pose.k)) {
      add(i, "theta = " + std::to_string(o.pose.k) + " out of range 0.." +
                 std::to_string(shelf.theta_levels - 1));
      ok = false;
    }
    if (!ok) continue;
    if (!InsideShelf(FootprintOf(o, catalog, shelf), shelf)) {
      add(i, catalog.type(o.type).name + " at (x " + std::to_string(o.pose.i) + ", y " +
                 std::to_string(o.pose.j) + ", theta " + std::to_string(o.pose.k) +
                 ") leaves the shelf");
      continue;
    }
    placeable[i] = true;
  }
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (!placeable[a] || !placeable[b]) continue;
      const Footprint fa = FootprintOf(scene.objects[a], catalog, shelf);
      const Footprint fb = FootprintOf(scene.objects[b], catalog, shelf);
      if (Collide(fa, fb, margin_cm)) {
        std::ostringstream s;
        s << "collides with objects[" << b << "] (gap " << Distance(fa, fb) << " cm, margin "
          << margin_cm << " cm)";
        add(a, s.str());
      }
    }
  }
  return problems;
}

}  // namespace actsee::core
