// The clairvoyant bound (issue 6, item 7): the optimal discounted value of
// a scene when the true types are known. With types known the observations
// carry nothing, so the value is the best over move sequences of the
// discounted move rewards plus gamma^m * 10 for declaring a graspable
// target after m moves (or +10 at once when no target is present). No
// planner, knowing less, can beat it.
#pragma once

#include <vector>

#include "planner/object_search.h"

namespace actsee::planner {

struct ClairvoyantResult {
  double value = 0.0;
  std::vector<SearchAction> plan;  // moves, then the declaration
  bool exact = true;  // false when no plan within max_moves reveals a target
  long long nodes = 0;  // search nodes visited
};

// Branch and bound over every MOVE_INSIDE (any cell of the grid, unfiltered)
// and MOVE_OUTSIDE of graspable objects, up to max_moves moves; a branch is
// cut when even one more cheapest move and a find could not beat the best
// plan found. Exact whenever the optimum needs at most max_moves moves
// (4 covers the paper's cases; every MOVE_OUTSIDE plan is among them).
ClairvoyantResult ClairvoyantValue(const ObjectSearchModel& model, const SearchState& truth,
                                   int max_moves = 4);

}  // namespace actsee::planner
