// How the runs ended (planner::EpisodeEnd) as the files record them:
// table1.json's "ends" per cell and the "ends" of `actsee plan --json`
// (pipeline/plan_json.h). One writer, so that the two cannot disagree.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/episode.h"

namespace actsee::evaluate {

// {"found": 98, "none_wrong": 2}: the runs of each end that happened, by
// planner::EpisodeEndName; an end no run had is left out.
nlohmann::json EpisodeEndsJson(const planner::EpisodeEndCounts& ends);

// The failed runs by end, "2 none_wrong, 1 step_cap" in EpisodeEnd order;
// "-" when every run succeeded (or there was none).
std::string FailedEndsText(const planner::EpisodeEndCounts& ends);

}  // namespace actsee::evaluate
