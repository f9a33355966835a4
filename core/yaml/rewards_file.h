// Reading core::Rewards from YAML: a mapping of any subset of its fields
// (core::kRewardFields: invalid, same_place, move_outside,
// move_inside_per_cell, find_correct, find_wrong, none_wrong,
// none_correct), the rest the paper's. The file of `--rewards` (actsee plan,
// actsee benchmark) and the pipeline config's per-scale `rewards:` key.
#pragma once

#include <string>

#include "core/rewards.h"
#include "core/yaml/yaml_fields.h"

namespace actsee::yaml {

// The rewards of `map` (null: the paper's). @throws InputError naming the
// file, the line and the key: an unknown key, a value that is not a finite
// number, or rewards that core::Rewards::IsValid refuses (the key it names).
core::Rewards RewardsOf(const Field& map);
// RewardsOf the whole file at `path`.
core::Rewards LoadRewards(const std::string& path);

}  // namespace actsee::yaml
