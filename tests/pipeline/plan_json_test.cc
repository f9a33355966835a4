// pipeline/plan_json.h: the "despot" object of `actsee plan --json` is the one
// writer's (evaluate/despot_settings.h), the object table1.json holds, and it
// reads back to the options DESPOT searched with; other planners write none;
// the trace's looks carry P(confusable pose) and the world's z.
#include "pipeline/plan_json.h"

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/shelf.h"
#include "evaluate/despot_settings.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"

namespace actsee::pipeline {
namespace {

planner::PlanRunsSummary DespotSummary(const planner::PolicyOptions& policy) {
  planner::PlanRunsSummary s;
  s.is_despot = true;
  s.despot = planner::EffectiveDespotOptions(policy);
  return s;
}

TEST(PlanJsonTest, DespotSettingsAreTheOneWritersAndReadBack) {
  planner::PolicyOptions trials;
  trials.despot.max_trials = 25;
  trials.despot.num_scenarios = 60;
  planner::PolicyOptions timed;
  timed.despot.time_per_step = std::chrono::microseconds(250500);
  timed.max_nodes = 4000;
  for (const planner::PolicyOptions& policy : {trials, timed}) {
    const planner::PlanRunsSummary s = DespotSummary(policy);
    const nlohmann::json doc = nlohmann::json::parse(PlanJson("despot", "case.yaml", 0, s));
    const nlohmann::json& despot = doc.at("despot");
    EXPECT_EQ(despot, evaluate::DespotSettingsJson(s.despot)) << despot;
    EXPECT_EQ(doc.at("max_nodes"), s.despot.max_value_nodes);
    for (const char* key : {"scenarios_k", "depth", "rollout_steps", "lambda", "xi",
                            "max_value_nodes", "max_action_nodes", "max_particles"}) {
      EXPECT_TRUE(despot.contains(key)) << key << " in " << despot;
    }
    const planner::PolicyOptions back = evaluate::PolicyOptionsOf(despot);
    EXPECT_EQ(back.despot.num_scenarios, s.despot.num_scenarios);
    EXPECT_EQ(back.despot.max_depth, s.despot.max_depth);
    EXPECT_EQ(back.despot.max_rollout_steps, s.despot.max_rollout_steps);
    EXPECT_EQ(back.despot.lambda, s.despot.lambda);
    EXPECT_EQ(back.despot.xi, s.despot.xi);
    EXPECT_EQ(back.despot.max_particles, s.despot.max_particles);
    EXPECT_EQ(back.max_nodes, s.despot.max_value_nodes);
    EXPECT_EQ(back.despot.max_trials, s.despot.max_trials);
    if (!s.despot.max_trials) {
      EXPECT_EQ(back.despot.time_per_step, s.despot.time_per_step);
    }
  }
  const nlohmann::json by_trials =
      nlohmann::json::parse(PlanJson("despot", "case.yaml", 0, DespotSummary(trials)));
  EXPECT_EQ(by_trials.at("despot").at("trials_per_step"), 25);
  EXPECT_EQ(by_trials.at("despot").at("scenarios_k"), 60);
  EXPECT_FALSE(by_trials.at("despot").contains("ms_per_step"));
  const nlohmann::json by_time =
      nlohmann::json::parse(PlanJson("despot", "case.yaml", 0, DespotSummary(timed)));
  EXPECT_EQ(by_time.at("despot").at("ms_per_step"), 250.5);  // not rounded to whole ms
  EXPECT_EQ(by_time.at("despot").at("budget_depends_on_the_machine"), true);
  EXPECT_EQ(by_time.at("despot").at("max_value_nodes"), 4000);
  EXPECT_FALSE(by_time.at("despot").contains("trials_per_step"));
}

TEST(PlanJsonTest, OtherPlannersWriteNoDespotSettings) {
  const planner::PlanRunsSummary s;  // is_despot false
  const nlohmann::json doc = nlohmann::json::parse(PlanJson("greedy", "case.yaml", 0, s));
  EXPECT_FALSE(doc.contains("despot"));
  EXPECT_EQ(doc.at("max_nodes"), 0);
  EXPECT_EQ(doc.at("planner"), "greedy");
}

// The trace's look entries: beside the posterior, P(confusable pose) per
// object, and the world's own z where the source had one (the
// table-sampled world of a table with confusion), absent otherwise.
TEST(PlanJsonTest, TheTraceCarriesPConfusableAndTheWorldsZ) {
  const core::Catalog catalog = core::Catalog::Default();
  const planner::ObservationTable table =
      planner::MakeSyntheticTable(catalog, core::Shelf{}.theta_levels);
  planner::PlanRunsSummary s;
  planner::EpisodeResult run;
  run.prior = {0.5, 0.0};
  planner::LookRecord& look = run.first_look;
  look.readings = {0, planner::kNotSeen};
  look.view_keys = {7, 9};
  look.cells = {3, 0};
  look.outcomes = {planner::LookOutcome::kFused, planner::LookOutcome::kNotInDoubt};
  look.posterior = {std::vector<double>(catalog.size(), 0.0),
                    std::vector<double>(catalog.size(), 0.0)};
  look.posterior[0][0] = 0.75;
  look.posterior[0][1] = 0.25;
  look.posterior[1][3] = 1.0;
  look.p_confused = {0.125, 0.0};
  s.episodes.push_back(run);
  look.world_confused = {1, 0};
  s.episodes.push_back(run);
  const std::string lines = PlanTraceJsonLines(s, catalog, table);
  const std::size_t end = lines.find('\n');
  ASSERT_NE(end, std::string::npos);
  const nlohmann::json without = nlohmann::json::parse(lines.substr(0, end));
  const nlohmann::json with = nlohmann::json::parse(lines.substr(end + 1));
  EXPECT_EQ(without.at("look").at(0).at("p_confusable"), 0.125);
  EXPECT_EQ(without.at("look").at(1).at("p_confusable"), 0.0);
  EXPECT_EQ(without.at("look").at(0).at("posterior").at(catalog.type(0).name), 0.75);
  EXPECT_FALSE(without.at("look").at(0).contains("world_confusable"));
  EXPECT_EQ(with.at("look").at(0).at("world_confusable"), true);
  EXPECT_EQ(with.at("look").at(1).at("world_confusable"), false);
}

}  // namespace
}  // namespace actsee::pipeline
