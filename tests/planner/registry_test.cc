// Tests of planner/registry.h and the one episode loop (planner/episode.h):
// every registered name makes its planner and nothing else is accepted; the
// node pools follow the budget; the loop fuses exactly what its source
// gives, counts the searches that filled a pool and stops when the source
// says so.
#include "planner/registry.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "planner/episode.h"
#include "planner/observation_source.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

TEST(Registry, MakesEveryRegisteredPlannerAndRefusesOthers) {
  const ObjectSearchModel model = MakeModel();
  PolicyOptions options;
  options.despot.max_trials = 10;
  ASSERT_EQ(PlannerNames(), (std::vector<std::string>{"despot", "greedy", "out-only"}));
  for (const std::string& name : PlannerNames()) {
    EXPECT_TRUE(IsPlannerName(name));
    EXPECT_EQ(MakePolicy(name, model, options)->name(), name);
  }
  for (const char* bad : {"astar", "", "DESPOT", "greedy "}) {
    EXPECT_FALSE(IsPlannerName(bad));
    EXPECT_THROW(MakePolicy(bad, model, options), InputError) << bad;
  }
  options.despot.num_scenarios = 0;
  EXPECT_THROW(MakePolicy("despot", model, options), InputError);
  EXPECT_NO_THROW(MakePolicy("greedy", model, options));  // DESPOT's options do not concern Greedy
  EXPECT_EQ(PlannerNameList(), "despot, greedy, out-only");
}

TEST(Registry, DespotSearchesWithTheModelsDiscount) {
  // The problem's discount is the model's; DESPOT's options cannot make it
  // another: a model at 0.99 gives a search at 0.99, whatever the options say.
  ObjectSearchOptions far;
  far.discount = 0.99;
  const ObjectSearchModel model = MakeModel(far);
  PolicyOptions options;
  options.despot.max_trials = 10;
  for (const double asked : {0.95, 0.5}) {
    options.despot.discount = asked;
    const auto policy = MakePolicy("despot", model, options);
    const auto* despot = dynamic_cast<const DespotPolicy*>(policy.get());
    ASSERT_NE(despot, nullptr);
    EXPECT_EQ(despot->options().discount, 0.99) << asked;
    EXPECT_EQ(DespotPolicy(model, options.despot, 1).options().discount, 0.99) << asked;
  }
  EXPECT_EQ(DespotPolicy(MakeModel(), options.despot, 1).options().discount, 0.95);
  // The search itself differs: the root's bounds on case 2's hidden target
  // are discounted by the model's gamma (an upper bound of -6 + gamma 10).
  const SearchState s = HiddenTarget();
  const ObjectSearchModel paper = MakeModel();
  DespotPolicy near(paper, options.despot, 1), distant(model, options.despot, 1);
  TypeBelief belief_near(paper, s), belief_far(model, s);
  near.Act(belief_near, belief_near.MostLikely(s), 0);
  distant.Act(belief_far, belief_far.MostLikely(s), 0);
  EXPECT_NE(near.last_result().root_upper, distant.last_result().root_upper);
}

TEST(Registry, NodePoolsFollowTheBudgetUnlessGiven) {
  PolicyOptions options;
  options.despot.max_trials = 300;
  EXPECT_EQ(EffectiveDespotOptions(options).max_value_nodes, 8000 * 300);
  EXPECT_EQ(EffectiveDespotOptions(options).max_action_nodes, 8000 * 300);
  options.despot.max_trials = 1;
  EXPECT_EQ(EffectiveDespotOptions(options).max_value_nodes, 100000);  // at least
  options.max_nodes = 1234;
  EXPECT_EQ(EffectiveDespotOptions(options).max_value_nodes, 1234);
  options.max_nodes = kMaxNodePool + 1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_nodes"), std::string::npos) << why;
  // The defaults: a time budget (which depends on the machine), K 100, depth 20, rollouts of 3.
  const DespotOptions d = DefaultDespotOptions();
  EXPECT_FALSE(d.max_trials.has_value());
  EXPECT_EQ(d.num_scenarios, 100);
  EXPECT_EQ(d.max_depth, 20);
  EXPECT_EQ(d.max_rollout_steps, 3);
}

TEST(Registry, RunSeedsAreTheDocumentedScheme) {
  const RunSeeds s = SeedsOfRun(7, 3);
  EXPECT_EQ(s.episode, internal::SplitMix64(7 * 1000003ULL + 3));
  EXPECT_EQ(s.policy, internal::SplitMix64(s.episode));
  EXPECT_NE(SeedsOfRun(7, 4).episode, s.episode);
}

TEST(EpisodeLoop, FusesExactlyWhatAFixedSourceGives) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  const SearchState truth = HiddenTarget();
  const int pb = model.TableType(kPinkBlue), cyl = model.TableType(kPinkCylinder),
            green = model.TableType(kGreen);
  FixedObservationSource source({{kNotSeen, cyl, green}, {pb, cyl, green}});
  GreedyPolicy greedy(model);
  EpisodeOptions options;
  options.record_trace = true;
  const EpisodeResult a = RunEpisode(model, truth, greedy, source, 1, options);
  const EpisodeResult b =
      RunEpisode(model, truth, greedy, source, 99, options);  // the seed feeds no source here
  ASSERT_FALSE(a.trace.empty());
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].action, b.trace[k].action);
    EXPECT_EQ(a.trace[k].p_target, b.trace[k].p_target);
    if (k + 1 < a.trace.size()) {
      EXPECT_EQ(a.trace[k].observed_types, (std::vector<int>{pb, cyl, green}));
    }
  }
  // Step 0 acted on the first look (no reading of the target).
  TypeBelief first(model, truth);
  first.Update(truth, {kNotSeen, cyl, green});
  EXPECT_DOUBLE_EQ(a.trace[0].p_target_before[0], first.TargetProbability(0));
  EXPECT_EQ(a.trace[0].world_before.objects[0].i, truth.objects[0].i);
}

// Ends the episode at its second look.
class StopAtSecondLook : public ObservationSource {
 public:
  StepObservation Observe(const ObjectSearchModel& model, const SearchState& world, int look,
                          std::mt19937_64& rng) override {
    StepObservation out = table_.Observe(model, world, look, rng);
    out.counts = {{"looks", 1}};
    out.end_episode = look == 1;
    return out;
  }

 private:
  TableObservationSource table_;
};

TEST(EpisodeLoop, TheSourceCanEndTheEpisodeAndCountsAreSummed) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  GreedyPolicy greedy(model);
  StopAtSecondLook source;
  const EpisodeResult r = RunEpisode(model, HiddenTarget(), greedy, source, 3);
  EXPECT_TRUE(r.ended_by_source());
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.steps, 1);
  ASSERT_EQ(r.source_counts.size(), 1u);
  EXPECT_EQ(r.source_counts[0], (std::pair<std::string, long long>("looks", 2)));
}

TEST(EpisodeLoop, CountsTheStepsWhoseSearchFilledAPool) {
  const ObjectSearchModel model = MakeNoisyBoxModel();
  PolicyOptions options;
  options.despot = SmallBudget();
  options.max_nodes = 50;  // far too few for 100 trials
  const auto despot = MakePolicy("despot", model, options);
  despot->Reseed(5);
  EpisodeOptions episode;
  episode.record_trace = true;
  const EpisodeResult r = RunEpisode(model, HiddenTarget(), *despot, 5, episode);
  int full = 0, searched = 0;
  for (const TraceStep& t : r.trace) {
    full += t.search_status == "memory_full" ? 1 : 0;
    searched += t.search_status.empty() ? 0 : 1;
  }
  EXPECT_GT(r.memory_full_steps, 0);
  EXPECT_EQ(r.memory_full_steps, full);
  EXPECT_EQ(r.memory_full_steps,
            r.search_status_steps[static_cast<int>(SearchStatus::kMemoryFull)]);
  EXPECT_EQ(searched, r.steps);
  // Greedy does not search.
  GreedyPolicy greedy(model);
  const EpisodeResult g = RunEpisode(model, HiddenTarget(), greedy, 5, episode);
  EXPECT_EQ(g.memory_full_steps, 0);
  for (const TraceStep& t : g.trace) EXPECT_TRUE(t.search_status.empty());
}

}  // namespace
}  // namespace actsee::planner
