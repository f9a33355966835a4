// DESPOT's settings as the files record them: table1.json's
// settings.despot and every shard's, which `actsee benchmark merge` reads
// back, and the "despot" object of `actsee plan --json`
// (pipeline/plan_json.h). One writer and its reader, so that the files
// cannot disagree.
#pragma once

#include <nlohmann/json.hpp>

#include "core/rewards.h"
#include "planner/despot_types.h"
#include "planner/registry.h"

namespace actsee::evaluate {

// `effective` as planner::EffectiveDespotOptions gives it (the node pools
// sized): K, depth, rollout steps, lambda, xi, the pools, and the budget
// (trials per step, or milliseconds per step with
// "budget_depends_on_the_machine").
nlohmann::json DespotSettingsJson(const planner::DespotOptions& effective);

// The policy options whose effective settings DespotSettingsJson wrote
// (the value-node pool as max_nodes; no discount: DESPOT searches with the
// model's, which the files record beside these as the problem's
// `discount`). @throws nlohmann::json::exception for a missing or
// mistyped key (the caller names the file).
planner::PolicyOptions PolicyOptionsOf(const nlohmann::json& despot);

// The problem's rewards as the files record them, every field by name
// (written only when they are not the paper's, so that the files of the
// paper's rewards are those written before rewards could change), and its
// reader: a field absent is the paper's. @throws nlohmann::json::exception
// for a mistyped value, InputError for invalid rewards.
nlohmann::json RewardsJson(const core::Rewards& rewards);
core::Rewards RewardsOfJson(const nlohmann::json& rewards);

}  // namespace actsee::evaluate
