// The clairvoyant bound: the optimal discounted value of
// a scene when the true types are known. With the types known the
// observations carry nothing, so the problem is a deterministic one: the
// best, over every sequence of moves, of the discounted move rewards plus
// the declaration's (gamma^m * 10 for declaring a graspable target after m
// moves, or -250 for DECLARE_NONE with a target present), or of moving
// forever without declaring.
//
// Two action spaces (docs/planner.md, "Clairvoyant bound"):
//  * kFiltered (the default, `clairvoyant_value`): the planners' own action
//    space, the moves of ObjectSearchModel::FeasibleMoves (the paper's action
//    filter: no move leaving the moved object hidden, no move along x only,
//    ...) and every MOVE_OUTSIDE of a graspable object. All of them, not the
//    top 10 by utility that a DESPOT node expands. No planner of this
//    project, knowing less, can beat this value.
//  * kUnfiltered (`clairvoyant_unfiltered_value`): every collision-free
//    MOVE_INSIDE of a graspable object to any other cell, as the paper's
//    model allows before its filter; a bound on the model, not on any
//    filtered planner.
#pragma once

#include <vector>

#include "planner/object_search.h"

namespace actsee::planner {

enum class ClairvoyantMoves { kFiltered, kUnfiltered };

struct ClairvoyantOptions {
  ClairvoyantMoves moves = ClairvoyantMoves::kFiltered;
  // Moves along one branch before the search gives up on it; a branch cut
  // here makes the result inexact. The bounds (clairvoyant.cc) cut every
  // branch long before this on the eight cases.
  int max_moves = 24;  // (iterative deepening: the passes grow to this)
  // Search nodes before the search stops; stopping makes it inexact. About
  // 20 microseconds a node on the 2-core VM: 500 000 is some 10 s at worst;
  // the eight cases need at most a few thousand.
  long long max_nodes = 500000;
};

struct ClairvoyantResult {
  double value = 0.0;
  // The optimal plan: moves, then the declaration; when `stalls`, moves
  // whose last two repeat forever (back and forth, never declaring).
  std::vector<SearchAction> plan;
  bool stalls = false;
  // True when the search is complete: every branch was cut by a bound no
  // plan in it can beat, so `value` is the optimum. False when the node or
  // move limit stopped it; `value` is then the best plan found, and the
  // optimum lies in [value, upper].
  bool exact = true;
  double upper = 0.0;
  long long nodes = 0;  // search nodes visited
};

// Depth-first branch and bound, children best bound first. A branch is cut
// when an admissible bound on everything below it (every object that hides
// the target, or hides one of those and is itself hidden, has to move at
// least once, each at no less than its cheapest conceivable move cost, before
// the +10; moving forever costs at least 3 a step) cannot beat the best plan
// found so far.
ClairvoyantResult ClairvoyantValue(const ObjectSearchModel& model, const SearchState& truth,
                                   const ClairvoyantOptions& options = {});

}  // namespace actsee::planner
