// Tests of evaluate/table_one.h: the harness gives, for the same seeds,
// exactly what `actsee plan` gives; its numbers do not depend on the thread
// count; the Markdown carries the paper's figures; bad input is refused.
#include "evaluate/table_one.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "core/yaml/world_files.h"
#include "evaluate/episode_ends.h"
#include "evaluate/stats.h"
#include "planner/observation_source.h"
#include "planner/registry.h"
#include "planner/synthetic_table.h"

namespace actsee::evaluate {
namespace {

std::string RunActsee(const std::string& args, int* exit_code) {
  const std::string command = std::string(ACTSEE_BINARY) + " " + args + " 2>&1";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

class TableOneTest : public ::testing::Test {
 protected:
  TableOneTest()
      : catalog_(core::Catalog::Default()),
        shelf_(),
        table_(planner::MakeSyntheticTable(catalog_, shelf_.theta_levels)) {
    for (const char* name : {"two_occluders", "no_target"}) {
      const std::string path =
          std::string(ACTSEE_SOURCE_DIR) + "/scenarios/examples/" + name + ".yaml";
      TableOneScenario scenario;
      scenario.name = name;
      scenario.path = path;
      scenario.scene = yaml::LoadScene(path, catalog_, shelf_);
      scenarios_.push_back(std::move(scenario));
    }
    options_.runs = 5;
    options_.seed = 7;
    options_.policy.despot.max_trials = 30;
    options_.policy.despot.num_scenarios = 50;
    options_.policy.despot.max_depth = 10;
    options_.threads = 2;
  }

  core::Catalog catalog_;
  core::Shelf shelf_;
  planner::ObservationTable table_;
  std::vector<TableOneScenario> scenarios_;
  TableOneOptions options_;
};

TEST_F(TableOneTest, EqualsActseePlanForTheSameSeeds) {
  const TableOneResult result = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  ASSERT_EQ(result.scenarios.size(), 2u);
  for (const ScenarioResult& s : result.scenarios) {
    for (std::size_t p = 0; p < options_.planners.size(); ++p) {
      int code = -1;
      const std::string out = RunActsee("plan --table builtin:synthetic --scenario " +
                                            scenarios_[&s - &result.scenarios[0]].path +
                                            " --planner " + options_.planners[p] +
                                            " --runs 5 --seed 7 --trials 30 --scenarios 50"
                                            " --depth 10 --json",
                                        &code);
      ASSERT_EQ(code, 0) << out;
      const auto j = nlohmann::json::parse(out);
      const CellStats& c = s.cells[p];
      EXPECT_EQ(j["mean_discounted_reward"].get<double>(), c.mean_discounted_reward)
          << s.name << " " << options_.planners[p];
      EXPECT_EQ(j["std_discounted_reward"].get<double>(), c.std_discounted_reward) << s.name;
      EXPECT_EQ(j["success_rate"].get<double>(), c.success_rate) << s.name;
      EXPECT_EQ(j["clairvoyant_value"].get<double>(), s.clairvoyant) << s.name;
      EXPECT_EQ(j["step_cap_hits"].get<int>(), c.step_cap_hits) << s.name;
      // The same runs end the same ways, and every run ends one way.
      EXPECT_EQ(j["ends"], EpisodeEndsJson(c.ends)) << s.name << " " << options_.planners[p];
      int ends = 0;
      for (int n : c.ends) ends += n;
      EXPECT_EQ(ends, c.runs);
    }
  }
}

// Hand-made runs of two cases, through the one assembly the harness and the
// merge use: the files say how each run ended, per run, per cell and the
// failures in one section.
TEST(TableOneFilesTest, SayHowEveryRunEnded) {
  using planner::EpisodeEnd;
  TableOneOptions o;
  o.planners = {"despot", "greedy"};
  o.runs = 4;
  const auto run = [](int r, EpisodeEnd end, double reward) {
    RunRecord x;
    x.run = r;
    x.seed = 100 + static_cast<std::uint64_t>(r);
    x.end = end;
    x.reward = reward;
    x.steps = 2;
    return x;
  };
  const auto all_found = [&] {
    std::vector<RunRecord> runs;
    for (int r = 0; r < 4; ++r) runs.push_back(run(r, EpisodeEnd::kFound, 9.5));
    return runs;
  };
  ScenarioRuns one, two;
  one.name = "case1";
  two.name = "case2";
  one.runs = {{run(0, EpisodeEnd::kFound, 9.5), run(1, EpisodeEnd::kFound, 9.5),
               run(2, EpisodeEnd::kNoneWrong, -237.5), run(3, EpisodeEnd::kNoneWrong, -237.5)},
              {run(0, EpisodeEnd::kFound, 9.5), run(1, EpisodeEnd::kFoundWrong, -9500.0),
               run(2, EpisodeEnd::kFound, 9.5), run(3, EpisodeEnd::kFound, 9.5)}};
  two.runs = {all_found(), all_found()};
  for (ScenarioRuns* s : {&one, &two}) s->ran.assign(2, std::vector<char>(4, 1));
  const TableOneResult result = AssembleTableOne(o, {one, two});
  std::map<std::string, std::string> by_name;
  for (const auto& f : TableOneFiles(result, "t.ptab")) by_name[f.name] = f.bytes;

  const nlohmann::json j = nlohmann::json::parse(by_name["table1.json"]);
  EXPECT_EQ(j["scenarios"][0]["planners"][0]["ends"],
            (nlohmann::json{{"found", 2}, {"none_wrong", 2}}));
  EXPECT_EQ(j["scenarios"][0]["planners"][1]["ends"],
            (nlohmann::json{{"found", 3}, {"wrong_find", 1}}));
  EXPECT_EQ(j["scenarios"][1]["planners"][0]["ends"], (nlohmann::json{{"found", 4}}));

  const std::string& md = by_name["table1.md"];
  const std::size_t section = md.find("## How the runs ended");
  ASSERT_NE(section, std::string::npos) << md;
  EXPECT_NE(md.find("| DESPOT | 2 none_wrong | - |", section), std::string::npos) << md;
  EXPECT_NE(md.find("| Greedy | 1 wrong_find | - |", section), std::string::npos) << md;

  const std::string& runs = by_name["table1_runs.csv"];
  EXPECT_EQ(runs.substr(0, runs.find('\n')),
            "scenario,planner,run,seed,reward,success,steps,step_cap_hit,memory_full_steps,end");
  const std::size_t line = runs.find("case1,despot,2,102,");
  ASSERT_NE(line, std::string::npos) << runs;
  EXPECT_EQ(runs.substr(line, runs.find('\n', line) - line),
            "case1,despot,2,102,-237.5,0,2,0,0,none_wrong");
  EXPECT_NE(runs.find("case1,greedy,1,101,-9500,0,2,0,0,wrong_find\n"), std::string::npos) << runs;
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 2 * 2 * 4);
}

TEST_F(TableOneTest, ThreadCountDoesNotChangeTheNumbers) {
  options_.runs = 3;
  options_.threads = 1;
  const TableOneResult one = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  options_.threads = 3;
  const TableOneResult three = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  for (std::size_t s = 0; s < one.scenarios.size(); ++s) {
    EXPECT_EQ(one.scenarios[s].rewards, three.scenarios[s].rewards);
  }
  // The files are the same bytes too.
  const auto a = TableOneFiles(one, "t.ptab"), b = TableOneFiles(three, "t.ptab");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name == "table1_timing.csv") continue;  // wall-clock planning time
    EXPECT_EQ(a[i].bytes, b[i].bytes) << a[i].name;
  }
}

TEST_F(TableOneTest, MarkdownShowsThePapersFigures) {
  TableOneResult fake;
  fake.options.runs = 1;
  ScenarioResult s;
  s.name = "case1";
  s.clairvoyant = -9.5;
  for (int p = 0; p < 3; ++p) {
    CellStats c;
    c.runs = 1;
    c.mean_discounted_reward = -1.25 - p;
    c.success_rate = 1.0;
    s.cells.push_back(c);
    s.rewards.push_back({c.mean_discounted_reward});
  }
  fake.scenarios.push_back(s);
  s.name = "case7";
  fake.scenarios.push_back(s);
  const auto files = TableOneFiles(fake, "t.ptab");
  ASSERT_EQ(files[0].name, "table1.md");
  const std::string& md = files[0].bytes;
  EXPECT_NE(md.find("| | (1) | (7) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| DESPOT | -1.25 (0.00) | -1.25 (0.00) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| *paper* | -11.87 (4.41) | -190.50 (0.00) |"), std::string::npos) << md;
  // The paper has no greedy figures for case 7.
  EXPECT_NE(md.find("| *paper* | -12.43 (0.00) | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Clairvoyant bound | -9.50 | -9.50 |"), std::string::npos) << md;
  EXPECT_EQ(PaperTableOne(8, "despot")->success_rate, 0.83);
  EXPECT_FALSE(PaperTableOne(8, "greedy").has_value());
  EXPECT_FALSE(PaperTableOne(9, "despot").has_value());
}

// The two modes share one loop: a source gives the same trace through the
// harness (what benchmark and the pipeline run, in either mode) as through
// the episode loop called directly with plan's seeds.
TEST_F(TableOneTest, AnySourceGivesTheSameTracesThroughTheHarnessAsThroughTheLoop) {
  options_.runs = 2;
  const TableOneScenario& sc = scenarios_[0];
  const planner::ObjectSearchModel model(catalog_, shelf_, table_, sc.scene.target_type);
  const planner::SearchState truth = model.FromScene(sc.scene);
  std::vector<int> right(truth.num_objects);
  for (int o = 0; o < truth.num_objects; ++o) right[o] = model.TableType(truth.objects[o].type);
  std::vector<int> blind(truth.num_objects, planner::kNotSeen);
  const std::vector<std::vector<int>> script = {blind, right};
  for (const bool fixed : {true, false}) {
    SourceFactory make =
        [&](const planner::ObjectSearchModel&) -> std::unique_ptr<planner::ObservationSource> {
      if (fixed) return std::make_unique<planner::FixedObservationSource>(script);
      return std::make_unique<planner::TableObservationSource>();
    };
    std::map<std::string, std::vector<planner::TraceStep>> traces;
    TracedRuns traced;
    traced.make_source = make;
    traced.on_episode = [&](const std::string& scenario, const std::string& planner,
                            const planner::ObjectSearchModel&, const planner::ObservationSource&,
                            const planner::EpisodeResult& e) {
      traces[scenario + "/" + planner] = e.trace;
    };
    const TableOneResult result =
        RunTableOne(catalog_, shelf_, table_, {sc}, options_, {}, make, traced);
    for (std::size_t p = 0; p < options_.planners.size(); ++p) {
      const std::string& name = options_.planners[p];
      auto policy = planner::MakePolicy(name, model, options_.policy);
      const planner::RunSeeds seeds = planner::SeedsOfRun(options_.seed, 0);
      policy->Reseed(seeds.policy);
      std::unique_ptr<planner::ObservationSource> source = make(model);
      planner::EpisodeOptions e;
      e.record_trace = true;
      const planner::EpisodeResult direct =
          planner::RunEpisode(model, truth, *policy, *source, seeds.episode, e);
      const std::vector<planner::TraceStep>& harness = traces.at(sc.name + "/" + name);
      ASSERT_EQ(harness.size(), direct.trace.size()) << name << (fixed ? " fixed" : " table");
      for (std::size_t k = 0; k < harness.size(); ++k) {
        EXPECT_EQ(harness[k].action, direct.trace[k].action) << name << " step " << k;
        EXPECT_EQ(harness[k].reward, direct.trace[k].reward);
        EXPECT_EQ(harness[k].observed_types, direct.trace[k].observed_types);
        EXPECT_EQ(harness[k].p_target, direct.trace[k].p_target);
      }
      EXPECT_EQ(result.scenarios[0].rewards[p][0], direct.discounted_reward) << name;
      EXPECT_EQ(result.scenarios[0].runs[p][0].seed, seeds.episode);
    }
  }
}

TEST_F(TableOneTest, FilesCarryIntervalsThePairedDifferenceAndEveryRun) {
  options_.runs = 4;
  const TableOneResult r = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  const auto files = TableOneFiles(r, "t.ptab");
  std::map<std::string, std::string> by_name;
  for (const auto& f : files) by_name[f.name] = f.bytes;
  for (const char* name : {"table1.md", "table1.json", "table1.csv", "table1_runs.csv",
                           "table1_paired.csv", "table1_timing.csv", "table1.png"}) {
    EXPECT_EQ(by_name.count(name), 1u) << name;
  }
  const nlohmann::json j = nlohmann::json::parse(by_name["table1.json"]);
  EXPECT_EQ(j["mode"], "table");
  const auto& s0 = j["scenarios"][0];
  const auto& despot = s0["planners"][0];
  EXPECT_LE(despot["mean_ci95"][0].get<double>(), despot["mean_discounted_reward"].get<double>());
  EXPECT_GE(despot["success_rate_wilson95"][1].get<double>(), despot["success_rate"].get<double>());
  EXPECT_EQ(despot["memory_full_steps"], 0);
  // The paired difference is despot's rewards minus greedy's, run by run.
  const PairedDifference d =
      PairedDifferenceOf(r.scenarios[0].rewards[0], r.scenarios[0].rewards[1]);
  EXPECT_EQ(s0["paired_difference"]["mean_difference"].get<double>(), d.difference.mean);
  EXPECT_EQ(s0["paired_difference"]["verdict"], d.verdict);
  // One line per run: 2 scenarios x 3 planners x 4 runs, and the header.
  const std::string& runs = by_name["table1_runs.csv"];
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 2 * 3 * 4);
  EXPECT_EQ(runs.rfind("scenario,planner,run,seed,reward,success,steps", 0), 0u);
  EXPECT_NE(by_name["table1.md"].find("## DESPOT - Greedy, paired"), std::string::npos);
  const std::string& paired = by_name["table1_paired.csv"];
  EXPECT_EQ(std::count(paired.begin(), paired.end(), '\n'), 1 + 2);
}

TEST_F(TableOneTest, RandomScenesArePooledIntoOneColumn) {
  options_.runs = 2;
  options_.planners = {"greedy", "out-only"};
  std::vector<TableOneScenario> all = scenarios_;
  for (auto& s : RandomScenarios(catalog_, shelf_, 3, 4)) all.push_back(std::move(s));
  const TableOneResult r = RunTableOne(catalog_, shelf_, table_, all, options_);
  ASSERT_EQ(r.scenarios.size(), 2u);
  ASSERT_EQ(r.pools.size(), 1u);
  EXPECT_EQ(r.pools[0].name, "random (4 scenes)");
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(r.pools[0].cells[p].runs, 4);  // one run per random scene
    EXPECT_EQ(r.pools[0].rewards[p].size(), 4u);
    EXPECT_EQ(r.scenarios[0].cells[p].runs, 2);
  }
  // Each pooled reward is that scene's own single run.
  std::vector<TableOneScenario> one = {RandomScenarios(catalog_, shelf_, 3, 4)[2]};
  one[0].pool.clear();
  const TableOneResult alone = RunTableOne(catalog_, shelf_, table_, one, options_);
  EXPECT_EQ(alone.scenarios[0].rewards[0][0], r.pools[0].rewards[0][2]);
  const auto files = TableOneFiles(r, "t.ptab");
  EXPECT_NE(files[0].bytes.find("| random (4 scenes) |"), std::string::npos) << files[0].bytes;
}

TEST_F(TableOneTest, TargetPriorEqualsActseePlanAndIsInTheFiles) {
  options_.target_prior = 0.8;
  options_.planners = {"despot", "greedy"};
  const TableOneResult result = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  for (std::size_t s = 0; s < result.scenarios.size(); ++s) {
    for (std::size_t p = 0; p < options_.planners.size(); ++p) {
      int code = -1;
      const std::string out = RunActsee(
          "plan --table builtin:synthetic --scenario " + scenarios_[s].path + " --planner " +
              options_.planners[p] +
              " --runs 5 --seed 7 --trials 30 --scenarios 50 --depth 10 --target-prior 0.8 --json",
          &code);
      ASSERT_EQ(code, 0) << out;
      EXPECT_EQ(nlohmann::json::parse(out)["mean_discounted_reward"].get<double>(),
                result.scenarios[s].cells[p].mean_discounted_reward)
          << scenarios_[s].name << " " << options_.planners[p];
    }
  }
  // The prior changes what DESPOT does on two_occluders (seeded: 2.655 a
  // run, uniform; 3.5 with 0.8).
  options_.target_prior.reset();
  const TableOneResult uniform = RunTableOne(catalog_, shelf_, table_, scenarios_, options_);
  EXPECT_NE(uniform.scenarios[0].cells[0].mean_discounted_reward,
            result.scenarios[0].cells[0].mean_discounted_reward);
  for (const auto& f : TableOneFiles(result, "t.ptab")) {
    if (f.name == "table1.json") {
      EXPECT_EQ(nlohmann::json::parse(f.bytes)["settings"]["target_prior"].get<double>(), 0.8);
    }
    if (f.name == "table1.md") {
      EXPECT_NE(f.bytes.find("type prior P(target type) 0.8"), std::string::npos);
    }
  }
  for (const auto& f : TableOneFiles(uniform, "t.ptab")) {
    if (f.name == "table1.json") {
      EXPECT_TRUE(nlohmann::json::parse(f.bytes)["settings"]["target_prior"].is_null());
    }
    if (f.name == "table1.md") {
      EXPECT_NE(f.bytes.find("type prior uniform over each shape class"), std::string::npos);
    }
  }
}

TEST_F(TableOneTest, BadInputIsRefused) {
  options_.planners = {"despot", "astar"};
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, scenarios_, options_), InputError);
  options_.planners = {"greedy"};
  options_.runs = 0;
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, scenarios_, options_), InputError);
  options_.runs = 1;
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, {}, options_), InputError);
  options_.target_prior = 1.0;
  EXPECT_THROW(RunTableOne(catalog_, shelf_, table_, scenarios_, options_), InputError);
  options_.target_prior.reset();
  // A table without the scene's types.
  const planner::ObservationTable other({"a", "b"}, shelf_.theta_levels, 10);
  try {
    RunTableOne(catalog_, shelf_, other, scenarios_, options_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two_occluders.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::evaluate
