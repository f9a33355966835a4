// The one writer of how the runs ended (episode_ends.h).
#include "evaluate/episode_ends.h"

namespace actsee::evaluate {

nlohmann::json EpisodeEndsJson(const planner::EpisodeEndCounts& ends) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < planner::kEpisodeEndCount; ++k) {
    if (ends[k] > 0) j[planner::EpisodeEndName(static_cast<planner::EpisodeEnd>(k))] = ends[k];
  }
  return j;
}

std::string FailedEndsText(const planner::EpisodeEndCounts& ends) {
  std::string text;
  for (int k = 0; k < planner::kEpisodeEndCount; ++k) {
    const auto end = static_cast<planner::EpisodeEnd>(k);
    if (planner::IsSuccess(end) || ends[k] == 0) continue;
    if (!text.empty()) text += ", ";
    text += std::to_string(ends[k]) + " " + planner::EpisodeEndName(end);
  }
  return text.empty() ? "-" : text;
}

}  // namespace actsee::evaluate
