// core::Rewards from YAML (rewards_file.h).
#include "core/yaml/rewards_file.h"

#include <vector>

namespace actsee::yaml {

core::Rewards RewardsOf(const Field& map) {
  core::Rewards rewards;
  if (map.node().IsNull()) return rewards;
  std::vector<const char*> keys;
  for (const core::RewardField& f : core::kRewardFields) keys.push_back(f.name);
  map.ExpectMap(keys);
  for (const core::RewardField& f : core::kRewardFields) {
    if (map.Has(f.name)) rewards.*f.member = map.Child(f.name).AsDouble();
  }
  std::string why;
  if (!rewards.IsValid(&why)) {
    // why starts with the field it names; fail on that key where the map
    // gives it, else on the map (a default that the given keys contradict).
    const std::string field = why.substr(0, why.find(' '));
    if (map.Has(field)) map.Child(field).Fail(why.substr(field.size() + 1));
    map.Fail(why + " (" + field + " not given: the paper's)");
  }
  return rewards;
}

core::Rewards LoadRewards(const std::string& path) { return RewardsOf(Root(path)); }

}  // namespace actsee::yaml
