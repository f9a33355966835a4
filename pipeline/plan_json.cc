// `actsee plan --json`'s document from the runs' summary, and `--trace`'s
// lines from the runs' traces.
#include "pipeline/plan_json.h"

#include <nlohmann/json.hpp>

#include "evaluate/despot_settings.h"
#include "evaluate/episode_ends.h"

namespace actsee::pipeline {
namespace {

nlohmann::ordered_json PerceptionJson(const PlanPerceptionJson& p) {
  const PerceptionRunCounts& c = p.counts;
  return {{"models", p.models},
          {"on_segmentation_failure", p.on_segmentation_failure},
          {"segmentation_failure_runs", c.segmentation_failure_runs},
          {"failed_runs_with_segmentation_failure", c.failed_runs_with_segmentation_failure},
          {"runs_ended_by_segmentation_failure", c.runs_ended_by_segmentation_failure},
          {"merges", c.merges},
          {"splits", c.splits},
          {"misses", c.misses},
          {"association_errors", c.association_errors},
          {"detected_merges", c.detected_merges}};
}

// A reading in a trace: the table type's name, "not_seen", or null (no reading).
nlohmann::ordered_json ReadingJson(int reading, const planner::ObservationTable& table) {
  if (reading >= 0) return table.type_names()[reading];
  if (reading == planner::kNotSeen) return "not_seen";
  return nullptr;
}

// What a look was and did, per object: the reading, the
// view key and observation cell, whether the belief fused it, the
// classifier's probabilities (perception), the posterior after it with
// P(confusable pose) beside it, and the table-sampled world's own z where
// the source has one.
nlohmann::ordered_json LookJson(const planner::LookRecord& look, const core::Catalog& catalog,
                                const planner::ObservationTable& table) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (std::size_t o = 0; o < look.readings.size() && o < look.outcomes.size(); ++o) {
    nlohmann::ordered_json entry = {{"reading", ReadingJson(look.readings[o], table)},
                                    {"view_key", look.view_keys[o]},
                                    {"cell", look.cells[o]},
                                    {"look", planner::LookOutcomeName(look.outcomes[o])}};
    if (o < look.p_type.size() && !look.p_type[o].empty()) {
      nlohmann::ordered_json svm = nlohmann::ordered_json::object();
      for (std::size_t t = 0; t < look.p_type[o].size() && static_cast<int>(t) < catalog.size();
           ++t) {
        svm[catalog.type(static_cast<int>(t)).name] = look.p_type[o][t];
      }
      entry["svm_p"] = std::move(svm);
    }
    nlohmann::ordered_json posterior = nlohmann::ordered_json::object();
    for (std::size_t t = 0; t < look.posterior[o].size(); ++t) {
      if (look.posterior[o][t] > 0.0)
        posterior[catalog.type(static_cast<int>(t)).name] = look.posterior[o][t];
    }
    entry["posterior"] = std::move(posterior);
    if (o < look.p_confused.size()) entry["p_confusable"] = look.p_confused[o];
    if (o < look.world_confused.size()) entry["world_confusable"] = look.world_confused[o] != 0;
    objects.push_back(std::move(entry));
  }
  return objects;
}

// The run's first line: the prior and the first look, before any action.
nlohmann::ordered_json InitialTraceLine(int run, const planner::EpisodeResult& r,
                                        const core::Catalog& catalog,
                                        const planner::ObservationTable& table) {
  return {{"run", run},
          {"step", nullptr},
          {"prior", r.prior},
          {"look", LookJson(r.first_look, catalog, table)}};
}

nlohmann::ordered_json TraceLine(int run, const planner::TraceStep& t, const core::Catalog& catalog,
                                 const planner::ObservationTable& table) {
  nlohmann::ordered_json observed = nlohmann::ordered_json::array();
  for (int o : t.observed_types) observed.push_back(ReadingJson(o, table));
  nlohmann::ordered_json line = {{"run", run},
                                 {"step", t.step},
                                 {"action", planner::ActionName(t.action)},
                                 {"reward", t.reward},
                                 {"observed", observed},
                                 {"p_target", t.p_target},
                                 {"planning_ms", t.planning_ms}};
  if (!t.search_status.empty()) line["search_status"] = t.search_status;
  if (!t.look.outcomes.empty()) line["look"] = LookJson(t.look, catalog, table);
  return line;
}

}  // namespace

std::string PlanJson(const std::string& planner_name, const std::string& scenario, int runs,
                     const planner::PlanRunsSummary& s, const PlanPerceptionJson* perception) {
  nlohmann::ordered_json out = {
      {"planner", planner_name},
      {"scenario", scenario},
      {"runs", runs},
      {"mean_discounted_reward", s.mean_discounted_reward},
      {"std_discounted_reward", s.std_discounted_reward},
      {"success_rate", s.success_rate},
      {"mean_steps", s.mean_steps},
      {"mean_planning_ms_per_step", s.mean_planning_ms_per_step},
      {"clairvoyant_value", s.clairvoyant.value},
      {"step_cap_hits", s.step_cap_hits},
      {"ends", evaluate::EpisodeEndsJson(s.ends)},
      {"clairvoyant_exact", s.clairvoyant.exact},
      {"clairvoyant_plan", planner::PlanText(s.clairvoyant)},
      {"clairvoyant_unfiltered_value", s.clairvoyant_unfiltered.value},
      {"clairvoyant_unfiltered_exact", s.clairvoyant_unfiltered.exact},
      {"clairvoyant_unfiltered_plan", planner::PlanText(s.clairvoyant_unfiltered)},
      {"memory_full_steps", s.memory_full_steps},
      {"max_nodes", s.is_despot ? s.despot.max_value_nodes : 0},
      {"target_prior",
       s.target_prior ? nlohmann::ordered_json(*s.target_prior) : nlohmann::ordered_json()},
      {"discount", s.discount}};
  if (s.rewards != core::Rewards::Paper()) out["rewards"] = evaluate::RewardsJson(s.rewards);
  if (s.episode_seed) out["episode_seed"] = *s.episode_seed;
  if (s.is_despot) out["despot"] = evaluate::DespotSettingsJson(s.despot);
  if (perception != nullptr) out["perception"] = PerceptionJson(*perception);
  return out.dump();
}

std::string PlanTraceJsonLines(const planner::PlanRunsSummary& s, const core::Catalog& catalog,
                               const planner::ObservationTable& table) {
  std::string out;
  for (std::size_t run = 0; run < s.episodes.size(); ++run) {
    const int r = static_cast<int>(run);
    out += InitialTraceLine(r, s.episodes[run], catalog, table).dump() + "\n";
    for (const planner::TraceStep& t : s.episodes[run].trace) {
      out += TraceLine(r, t, catalog, table).dump() + "\n";
    }
  }
  return out;
}

}  // namespace actsee::pipeline
