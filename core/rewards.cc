// core::Rewards: the relations the planner relies on (rewards.h).
#include "core/rewards.h"

#include <cmath>

#include "core/shown_number.h"

namespace actsee::core {
namespace {

// "field must be <relation>, got <value>", into *why.
bool Refuse(std::string* why, const char* field, double value, const std::string& relation) {
  if (why) *why = std::string(field) + " must be " + relation + ", got " + ShownNumber(value);
  return false;
}

}  // namespace

// Each relation names the bound or the rule that needs it (the why of each
// is at the bound: planner/object_search_bounds.cc, planner/clairvoyant.cc).
bool Rewards::IsValid(std::string* why) const {
  for (const RewardField& f : kRewardFields) {
    if (!std::isfinite(this->*f.member)) return Refuse(why, f.name, this->*f.member, "finite");
  }
  // Costs: a move never pays (the bound on moving forever, the clairvoyant
  // search's "declaring now beats the same declaration later").
  if (same_place > 0.0) return Refuse(why, "same_place", same_place, "<= 0");
  if (move_outside > 0.0) return Refuse(why, "move_outside", move_outside, "<= 0");
  if (move_inside_per_cell > 0.0)
    return Refuse(why, "move_inside_per_cell", move_inside_per_cell, "<= 0");
  // Declaring the truth now is worth at least declaring it after moves
  // (gamma^k r <= r), so find_correct and none_correct are >= 0.
  if (find_correct < 0.0) return Refuse(why, "find_correct", find_correct, ">= 0");
  if (none_correct < 0.0) return Refuse(why, "none_correct", none_correct, ">= 0");
  // The right declaration beats the wrong one.
  if (!(find_wrong < find_correct))
    return Refuse(why, "find_wrong", find_wrong,
                  "< find_correct (" + ShownNumber(find_correct) + ")");
  if (!(none_wrong < none_correct))
    return Refuse(why, "none_wrong", none_wrong,
                  "< none_correct (" + ShownNumber(none_correct) + ")");
  // With a graspable target, find_correct is the best of every reward a
  // plan can end with (the bounds return it there); with no target,
  // none_correct is.
  if (none_wrong > find_correct)
    return Refuse(why, "none_wrong", none_wrong,
                  "<= find_correct (" + ShownNumber(find_correct) + ")");
  if (find_wrong > none_correct)
    return Refuse(why, "find_wrong", find_wrong,
                  "<= none_correct (" + ShownNumber(none_correct) + ")");
  // The paper's upper bound relaxes every MOVE_INSIDE worth more than
  // same_place to one cell's reward: same place and invalid moves stay.
  if (same_place > move_inside_per_cell)
    return Refuse(why, "same_place", same_place,
                  "<= move_inside_per_cell (" + ShownNumber(move_inside_per_cell) + ")");
  // invalid is the worst reward.
  const RewardField worse[] = {{"same_place", &Rewards::same_place},
                               {"move_outside", &Rewards::move_outside},
                               {"find_wrong", &Rewards::find_wrong},
                               {"none_wrong", &Rewards::none_wrong}};
  for (const RewardField& f : worse) {
    if (invalid > this->*f.member)
      return Refuse(why, "invalid", invalid,
                    std::string("<= ") + f.name + " (" + ShownNumber(this->*f.member) + ")");
  }
  return true;
}

std::vector<std::string> Rewards::ChangedFields() const {
  const Rewards paper;
  std::vector<std::string> changed;
  for (const RewardField& f : kRewardFields) {
    if (this->*f.member != paper.*f.member)
      changed.push_back(std::string(f.name) + " " + ShownNumber(this->*f.member));
  }
  return changed;
}

std::string Rewards::Describe() const {
  const std::vector<std::string> changed = ChangedFields();
  if (changed.empty()) return "paper's rewards";
  std::string out;
  for (const std::string& c : changed) out += (out.empty() ? "" : ", ") + c;
  return out;
}

bool Rewards::operator==(const Rewards& o) const {
  for (const RewardField& f : kRewardFields) {
    if (this->*f.member != o.*f.member) return false;
  }
  return true;
}

}  // namespace actsee::core
