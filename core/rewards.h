// The rewards of the paper's POMDP (section III-B4, docs/design.md section
// 7): the paper's values as constants, core::Rewards (every reward as a
// field, the paper's values the default, so that other rewards can be run
// as an experiment: ObjectSearchOptions::rewards), and the U-shaped move
// cost of MOVE_INSIDE.
#pragma once

#include <string>
#include <vector>

#include "core/footprint.h"

namespace actsee::core {

inline constexpr double kDiscount = 0.95;  // gamma

// The paper's rewards. Moving or declaring an object that does not exist
// or is not movable, and MOVE_INSIDE into collision.
inline constexpr double kRewardInvalid = -10000.0;
// MOVE_INSIDE to the object's own place.
inline constexpr double kRewardSamePlace = -20.0;
inline constexpr double kRewardMoveOutside = -200.0;
inline constexpr double kRewardFindCorrect = 10.0;
inline constexpr double kRewardFindWrong = -10000.0;
// DECLARE_NONE while a target is present / absent.
inline constexpr double kRewardNoneWrong = -250.0;
inline constexpr double kRewardNoneCorrect = 10.0;
// MOVE_INSIDE, per grid cell of its U-shaped path (MoveInsideCostCells).
inline constexpr double kRewardMoveInsidePerCell = -1.0;

// The problem's rewards, one field per reward; the defaults are the
// paper's. IsValid says which relations the planner's bounds and the
// episode's ends rely on (docs/planner.md, "Rewards").
struct Rewards {
  double invalid = kRewardInvalid;
  double same_place = kRewardSamePlace;
  double move_outside = kRewardMoveOutside;
  double move_inside_per_cell = kRewardMoveInsidePerCell;
  double find_correct = kRewardFindCorrect;
  double find_wrong = kRewardFindWrong;
  double none_wrong = kRewardNoneWrong;
  double none_correct = kRewardNoneCorrect;

  static Rewards Paper() { return {}; }

  // The reward of a MOVE_INSIDE of `cells` cells (MoveInsideCostCells).
  double MoveInside(int cells) const { return move_inside_per_cell * cells; }

  // True when every field is finite and the relations hold; else false,
  // with `why` (when given) one line naming the field.
  bool IsValid(std::string* why = nullptr) const;
  // The fields that differ from the paper's, "name value" each, in the
  // order of the struct (empty for the paper's rewards).
  std::vector<std::string> ChangedFields() const;
  // "paper's rewards", or the changed fields joined by ", ".
  std::string Describe() const;

  bool operator==(const Rewards& o) const;
  bool operator!=(const Rewards& o) const { return !(*this == o); }
};

// A field of Rewards by its name (the YAML key, as the struct spells it).
struct RewardField {
  const char* name;
  double Rewards::*member;
};
inline constexpr RewardField kRewardFields[] = {
    {"invalid", &Rewards::invalid},
    {"same_place", &Rewards::same_place},
    {"move_outside", &Rewards::move_outside},
    {"move_inside_per_cell", &Rewards::move_inside_per_cell},
    {"find_correct", &Rewards::find_correct},
    {"find_wrong", &Rewards::find_wrong},
    {"none_wrong", &Rewards::none_wrong},
    {"none_correct", &Rewards::none_correct},
};

// Cost in grid cells of moving from cell (i, j) to (i', j') the U-shaped
// way: out to the front, across, and back in. |j - j'| + |2L - i - i'| with
// L = cells_x (12 by default). The reward of the move is
// Rewards::MoveInside of it (its negative with the paper's rewards).
inline int MoveInsideCostCells(const Pose& from, const Pose& to, int cells_x = 12) {
  const int dy = from.j > to.j ? from.j - to.j : to.j - from.j;
  const int dx = 2 * cells_x - from.i - to.i;
  return dy + (dx < 0 ? -dx : dx);
}

}  // namespace actsee::core
