// The reward constants of the paper's POMDP (section III-B4, docs/design.md
// section 7) in one place, and the U-shaped move cost of MOVE_INSIDE.
#pragma once

#include "core/footprint.h"

namespace actsee::core {

inline constexpr double kDiscount = 0.95;  // gamma

// Moving or declaring an object that does not exist or is not movable, and
// MOVE_INSIDE into collision.
inline constexpr double kRewardInvalid = -10000.0;
// MOVE_INSIDE to the object's own place.
inline constexpr double kRewardSamePlace = -20.0;
inline constexpr double kRewardMoveOutside = -200.0;
inline constexpr double kRewardFindCorrect = 10.0;
inline constexpr double kRewardFindWrong = -10000.0;
// DECLARE_NONE while a target is present / absent.
inline constexpr double kRewardNoneWrong = -250.0;
inline constexpr double kRewardNoneCorrect = 10.0;

// Cost in grid cells of moving from cell (i, j) to (i', j') the U-shaped
// way: out to the front, across, and back in. |j - j'| + |2L - i - i'| with
// L = cells_x (12 by default). The reward of the move is its negative.
inline int MoveInsideCostCells(const Pose& from, const Pose& to, int cells_x = 12) {
  const int dy = from.j > to.j ? from.j - to.j : to.j - from.j;
  const int dx = 2 * cells_x - from.i - to.i;
  return dy + (dx < 0 ? -dx : dx);
}

}  // namespace actsee::core
