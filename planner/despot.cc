// Validation of DespotOptions and names of search statuses.
#include "planner/despot.h"

namespace actsee::planner {

bool DespotOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (num_scenarios < 1)
    return fail("num_scenarios must be >= 1, got " + std::to_string(num_scenarios));
  if (max_depth < 1) return fail("max_depth must be >= 1, got " + std::to_string(max_depth));
  if (!(discount > 0.0 && discount <= 1.0))
    return fail("discount must be in (0, 1], got " + std::to_string(discount));
  if (!(xi >= 0.0 && xi <= 1.0)) return fail("xi must be in [0, 1], got " + std::to_string(xi));
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    return fail("lambda must be >= 0, got " + std::to_string(lambda));
  if (max_rollout_steps < 0) return fail("max_rollout_steps must be >= 0");
  if (max_trials && *max_trials < 1)
    return fail("max_trials must be >= 1, got " + std::to_string(*max_trials));
  if (!max_trials && time_per_step.count() <= 0) return fail("time_per_step must be > 0");
  if (max_value_nodes < 1 || max_action_nodes < 1 || max_particles < num_scenarios) {
    return fail("node pools must hold at least the root (max_particles >= num_scenarios)");
  }
  return true;
}

const char* SearchStatusName(SearchStatus status) {
  switch (status) {
    case SearchStatus::kBudgetSpent:
      return "budget_spent";
    case SearchStatus::kConverged:
      return "converged";
    case SearchStatus::kMemoryFull:
      return "memory_full";
    case SearchStatus::kNoActions:
      return "no_actions";
  }
  return "unknown";
}

}  // namespace actsee::planner
