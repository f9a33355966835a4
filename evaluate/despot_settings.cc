// The one writer of DESPOT's settings (Table I's files, `actsee plan --json`),
// and its reader.
#include "evaluate/despot_settings.h"

#include <chrono>
#include <cmath>
#include <string>

#include "core/error.h"

namespace actsee::evaluate {

nlohmann::json DespotSettingsJson(const planner::DespotOptions& d) {
  nlohmann::json j = {{"scenarios_k", d.num_scenarios},
                      {"depth", d.max_depth},
                      {"rollout_steps", d.max_rollout_steps},
                      {"lambda", d.lambda},
                      {"xi", d.xi},
                      {"max_value_nodes", d.max_value_nodes},
                      {"max_action_nodes", d.max_action_nodes},
                      {"max_particles", d.max_particles}};
  if (d.max_trials) {
    j["trials_per_step"] = *d.max_trials;
  } else {
    j["ms_per_step"] = std::chrono::duration<double, std::milli>(d.time_per_step).count();
    j["budget_depends_on_the_machine"] = true;
  }
  return j;
}

planner::PolicyOptions PolicyOptionsOf(const nlohmann::json& j) {
  planner::PolicyOptions o;
  planner::DespotOptions& d = o.despot;
  d.num_scenarios = j.at("scenarios_k").get<int>();
  d.max_depth = j.at("depth").get<int>();
  d.max_rollout_steps = j.at("rollout_steps").get<int>();
  d.lambda = j.at("lambda").get<double>();
  d.xi = j.at("xi").get<double>();
  d.max_particles = j.at("max_particles").get<int>();
  o.max_nodes = j.at("max_value_nodes").get<int>();
  if (j.contains("trials_per_step")) {
    d.max_trials = j.at("trials_per_step").get<int>();
  } else {
    d.max_trials.reset();
    // Whole microseconds written as milliseconds: the rounding gives them back.
    d.time_per_step =
        std::chrono::microseconds(std::llround(j.at("ms_per_step").get<double>() * 1000.0));
  }
  return o;
}

nlohmann::json RewardsJson(const core::Rewards& rewards) {
  nlohmann::json j = nlohmann::json::object();
  for (const core::RewardField& f : core::kRewardFields) j[f.name] = rewards.*f.member;
  return j;
}

core::Rewards RewardsOfJson(const nlohmann::json& j) {
  core::Rewards rewards;
  for (const core::RewardField& f : core::kRewardFields) {
    if (j.contains(f.name)) rewards.*f.member = j.at(f.name).get<double>();
  }
  std::string why;
  if (!rewards.IsValid(&why)) throw InputError("rewards: " + why);
  return rewards;
}

}  // namespace actsee::evaluate
