// Depth-first branch and bound over move sequences, cheapest moves first.
#include "planner/clairvoyant.h"

#include <algorithm>
#include <limits>

namespace actsee::planner {
namespace {

struct Search {
  const ObjectSearchModel& model;
  int max_moves;
  double min_cost;
  ClairvoyantResult best;
  std::vector<SearchAction> path;

  int GraspableTarget(const SearchState& s) const {
    for (int o = 0; o < s.num_objects; ++o) {
      if (s.objects[o].present && s.objects[o].type == model.target_type() && model.IsMovable(s, o)) return o;
    }
    return -1;
  }

  void Visit(const SearchState& s, int depth, double value, double discount) {
    ++best.nodes;
    const int target = GraspableTarget(s);
    if (target >= 0) {
      const double v = value + discount * core::kRewardFindCorrect;
      if (v > best.value) {
        best.value = v;
        best.plan = path;
        best.plan.push_back(DeclareFind(target));
        best.exact = true;
      }
      return;  // declaring now beats any further move
    }
    if (depth >= max_moves) return;
    const double gamma = core::kDiscount;
    if (value + discount * (-min_cost + gamma * core::kRewardFindCorrect) <= best.value) return;
    struct Move {
      double cost;
      SearchAction action;
    };
    std::vector<Move> moves;
    const core::Shelf& shelf = model.shelf();
    for (int o = 0; o < s.num_objects; ++o) {
      const TrackedObject& m = s.objects[o];
      if (!m.present || !model.IsMovable(s, o)) continue;
      for (int i = 0; i < shelf.cells_x; ++i) {
        for (int j = 0; j < shelf.cells_y; ++j) {
          if (i == m.i && j == m.j) continue;
          const double cost = core::MoveInsideCostCells({m.i, m.j, m.k}, {i, j, m.k}, shelf.cells_x);
          if (value + discount * (-cost + gamma * core::kRewardFindCorrect) <= best.value) continue;
          if (model.Collides(s, o, i, j)) continue;
          moves.push_back({cost, MoveInside(o, i, j)});
        }
      }
      const double out_cost = -core::kRewardMoveOutside;
      if (value + discount * (-out_cost + gamma * core::kRewardFindCorrect) > best.value) {
        moves.push_back({out_cost, MoveOutside(o)});
      }
    }
    std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) { return a.cost < b.cost; });
    for (const Move& move : moves) {
      if (value + discount * (-move.cost + gamma * core::kRewardFindCorrect) <= best.value) break;
      SearchState next = s;
      double reward = 0.0;
      model.Apply(next, move.action, &reward);
      path.push_back(move.action);
      Visit(next, depth + 1, value + discount * reward, discount * gamma);
      path.pop_back();
    }
  }
};

}  // namespace

ClairvoyantResult ClairvoyantValue(const ObjectSearchModel& model, const SearchState& truth, int max_moves) {
  if (!model.HasTarget(truth)) {
    ClairvoyantResult r;
    r.value = core::kRewardNoneCorrect;
    r.plan = {DeclareNone()};
    r.nodes = 1;
    return r;
  }
  Search search{model, max_moves, 3.0, {}, {}};
  search.best.value = -std::numeric_limits<double>::infinity();
  search.best.exact = false;
  search.Visit(truth, 0, 0.0, 1.0);
  if (search.best.plan.empty()) {
    // Nothing within max_moves reveals a target: declaring none at once is
    // a lower estimate, and the result says it is not exact.
    search.best.value = core::kRewardNoneWrong;
    search.best.plan = {DeclareNone()};
    search.best.exact = false;
  }
  return search.best;
}

}  // namespace actsee::planner
