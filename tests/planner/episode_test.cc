// planner/episode.h's EpisodeEnd: an episode ending each way says so, set
// where the loop ends it (a scripted policy on the test worlds: a find of
// the target and of another object, none with and without the target, the
// step cap, the source's end), and the ends' names are one list that reads
// back; the discounted reward of a hand-worked episode at the model's
// discount.
#include "planner/episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

// Acts the same action every step.
class Scripted : public SearchPolicy {
 public:
  explicit Scripted(SearchAction action) : action_(action) {}
  std::string name() const override { return "scripted"; }
  SearchAction Act(const TypeBelief&, const SearchState&, int) override { return action_; }

 private:
  SearchAction action_;
};

// The table's readings, and the end of the episode at look `end_at`.
class EndingSource : public ObservationSource {
 public:
  explicit EndingSource(int end_at) : end_at_(end_at) {}
  void BeginEpisode() override { table_.BeginEpisode(); }
  StepObservation Observe(const ObjectSearchModel& model, const SearchState& world, int look,
                          std::mt19937_64& rng) override {
    StepObservation seen = table_.Observe(model, world, look, rng);
    seen.end_episode = look == end_at_;
    return seen;
  }

 private:
  TableObservationSource table_;
  int end_at_;
};

// The pink_blue (the target) in the open, the cylinder aside, the green
// block to the left: every object movable, so each declaration is valued.
SearchState OpenWorld() {
  return MakeState({{kPinkBlue, {1, 8, 0}}, {kPinkCylinder, {10, 12, 0}}, {kGreen, {5, 2, 0}}});
}

EpisodeResult RunScripted(const SearchState& world, SearchAction action, int step_cap = 30,
                          const core::Rewards& rewards = {}) {
  ObjectSearchOptions model_options;
  model_options.rewards = rewards;
  const ObjectSearchModel model = MakeModel(model_options);
  Scripted policy(action);
  EpisodeOptions options;
  options.step_cap = step_cap;
  return RunEpisode(model, world, policy, 3, options);
}

TEST(EpisodeEnd, EachDeclarationEndsItsOwnWay) {
  const ObjectSearchModel model = MakeModel();
  const SearchState open = OpenWorld();
  for (int o = 0; o < 3; ++o) ASSERT_TRUE(model.IsMovable(open, o)) << o;
  const EpisodeResult found = RunScripted(open, DeclareFind(0));
  EXPECT_EQ(found.end, EpisodeEnd::kFound);
  EXPECT_TRUE(found.success());
  EXPECT_EQ(found.discounted_reward, core::kRewardFindCorrect);
  const EpisodeResult wrong = RunScripted(open, DeclareFind(2));
  EXPECT_EQ(wrong.end, EpisodeEnd::kFoundWrong);
  EXPECT_FALSE(wrong.success());
  EXPECT_EQ(wrong.discounted_reward, core::kRewardFindWrong);
  const EpisodeResult none_wrong = RunScripted(open, DeclareNone());
  EXPECT_EQ(none_wrong.end, EpisodeEnd::kNoneWrong);
  EXPECT_FALSE(none_wrong.success());
  EXPECT_EQ(none_wrong.discounted_reward, core::kRewardNoneWrong);
  // No pink_blue on the shelf: none is right.
  const SearchState absent = MakeState({{kYellowBlue, {1, 8, 0}}, {kGreen, {5, 2, 0}}});
  const EpisodeResult none_right = RunScripted(absent, DeclareNone());
  EXPECT_EQ(none_right.end, EpisodeEnd::kNoneRight);
  EXPECT_TRUE(none_right.success());
  EXPECT_EQ(none_right.discounted_reward, core::kRewardNoneCorrect);
  // A find of an object that cannot be declared (out of range) is a wrong find too.
  EXPECT_EQ(RunScripted(open, DeclareFind(5)).end, EpisodeEnd::kFoundWrong);
  for (const EpisodeResult* r : {&found, &wrong, &none_wrong, &none_right}) {
    EXPECT_EQ(r->steps, 1);
    EXPECT_FALSE(r->step_cap_hit());
    EXPECT_FALSE(r->ended_by_source());
  }
}

TEST(EpisodeEnd, DeclarationsEndByTheWorldUnderOtherRewards) {
  // The end is the action's and the world's, not its reward's: with every
  // declaration's reward changed (none_correct equal to the paper's
  // find_correct, find_correct to 30), each still ends its own way and
  // collects the model's reward.
  core::Rewards r;
  r.find_correct = 30.0;
  r.find_wrong = -500.0;
  r.none_wrong = -1000.0;
  r.none_correct = 10.0;
  ASSERT_TRUE(r.IsValid());
  const SearchState open = OpenWorld();
  const SearchState absent = MakeState({{kYellowBlue, {1, 8, 0}}, {kGreen, {5, 2, 0}}});
  const EpisodeResult found = RunScripted(open, DeclareFind(0), 30, r);
  EXPECT_EQ(found.end, EpisodeEnd::kFound);
  EXPECT_EQ(found.discounted_reward, 30.0);
  const EpisodeResult wrong = RunScripted(open, DeclareFind(2), 30, r);
  EXPECT_EQ(wrong.end, EpisodeEnd::kFoundWrong);
  EXPECT_EQ(wrong.discounted_reward, -500.0);
  const EpisodeResult none_wrong = RunScripted(open, DeclareNone(), 30, r);
  EXPECT_EQ(none_wrong.end, EpisodeEnd::kNoneWrong);
  EXPECT_EQ(none_wrong.discounted_reward, -1000.0);
  const EpisodeResult none_right = RunScripted(absent, DeclareNone(), 30, r);
  EXPECT_EQ(none_right.end, EpisodeEnd::kNoneRight);
  EXPECT_EQ(none_right.discounted_reward, 10.0);
  // A find of an object that does not exist is wrong whatever invalid is.
  EXPECT_EQ(RunScripted(open, DeclareFind(5), 30, r).end, EpisodeEnd::kFoundWrong);
  // find_correct equal to none_correct: a reward comparison could not tell them apart.
  core::Rewards same;
  same.none_correct = same.find_correct = 10.0;
  same.find_wrong = same.none_wrong = -250.0;
  ASSERT_TRUE(same.IsValid());
  EXPECT_EQ(RunScripted(open, DeclareFind(2), 30, same).end, EpisodeEnd::kFoundWrong);
  EXPECT_EQ(RunScripted(open, DeclareNone(), 30, same).end, EpisodeEnd::kNoneWrong);
  EXPECT_EQ(RunScripted(absent, DeclareNone(), 30, same).end, EpisodeEnd::kNoneRight);
}

TEST(EpisodeEnd, TheStepCapAndTheSourceEndARunWithoutADeclaration) {
  const SearchState open = OpenWorld();
  // Moving the green block to its own place never ends the run (-20 a step).
  const EpisodeResult capped = RunScripted(open, MoveInside(2, 5, 2), 4);
  EXPECT_EQ(capped.end, EpisodeEnd::kStepCap);
  EXPECT_TRUE(capped.step_cap_hit());
  EXPECT_FALSE(capped.success());
  EXPECT_EQ(capped.steps, 4);

  const ObjectSearchModel model = MakeModel();
  Scripted policy(MoveInside(2, 5, 2));
  EndingSource source(2);  // after the second move
  const EpisodeResult ended = RunEpisode(model, open, policy, source, 3);
  EXPECT_EQ(ended.end, EpisodeEnd::kSourceEnded);
  EXPECT_TRUE(ended.ended_by_source());
  EXPECT_FALSE(ended.step_cap_hit());
  EXPECT_FALSE(ended.success());
  EXPECT_EQ(ended.steps, 2);
  // The cap wins where both would end the run at the same look, as before.
  EndingSource at_cap(4);
  EpisodeOptions options;
  options.step_cap = 4;
  EXPECT_EQ(RunEpisode(model, open, policy, at_cap, 3, options).end, EpisodeEnd::kStepCap);
}

// Acts the actions in turn, then the last one for ever.
class Sequence : public SearchPolicy {
 public:
  explicit Sequence(std::vector<SearchAction> actions) : actions_(std::move(actions)) {}
  std::string name() const override { return "sequence"; }
  SearchAction Act(const TypeBelief&, const SearchState&, int step) override {
    return actions_[std::min<std::size_t>(static_cast<std::size_t>(step), actions_.size() - 1)];
  }

 private:
  std::vector<SearchAction> actions_;
};

TEST(EpisodeReward, IsDiscountedByTheModelsDiscount) {
  // Two moves of the green block to its own place (-20 each), then the find
  // of the target in the open (+10): -20 - 20 gamma + 10 gamma^2.
  for (const double gamma : {0.95, 0.5}) {
    ObjectSearchOptions options;
    options.discount = gamma;
    const ObjectSearchModel model = MakeModel(options);
    Sequence policy({MoveInside(2, 5, 2), MoveInside(2, 5, 2), DeclareFind(0)});
    const EpisodeResult r = RunEpisode(model, OpenWorld(), policy, 3);
    EXPECT_EQ(r.end, EpisodeEnd::kFound) << gamma;
    EXPECT_EQ(r.steps, 3) << gamma;
    EXPECT_NEAR(r.discounted_reward, -20.0 - 20.0 * gamma + 10.0 * gamma * gamma, 1e-12) << gamma;
  }
  // By hand, and the default model's discount is the paper's 0.95:
  // -20 - 19 + 9.025 at 0.95, -20 - 10 + 2.5 at 0.5.
  Sequence paper({MoveInside(2, 5, 2), MoveInside(2, 5, 2), DeclareFind(0)});
  EXPECT_NEAR(RunEpisode(MakeModel(), OpenWorld(), paper, 3).discounted_reward, -29.975, 1e-12);
  ObjectSearchOptions half;
  half.discount = 0.5;
  Sequence policy({MoveInside(2, 5, 2), MoveInside(2, 5, 2), DeclareFind(0)});
  EXPECT_NEAR(RunEpisode(MakeModel(half), OpenWorld(), policy, 3).discounted_reward, -27.5, 1e-12);
}

TEST(EpisodeEnd, NamesAreDistinctAndReadBack) {
  std::set<std::string> names;
  for (int k = 0; k < kEpisodeEndCount; ++k) {
    const auto end = static_cast<EpisodeEnd>(k);
    const std::string name = EpisodeEndName(end);
    names.insert(name);
    EXPECT_EQ(EpisodeEndOf(name), end) << name;
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kEpisodeEndCount));
  EXPECT_EQ(std::string(EpisodeEndName(EpisodeEnd::kNoneWrong)), "none_wrong");
  EXPECT_EQ(std::string(EpisodeEndName(EpisodeEnd::kFoundWrong)), "wrong_find");
  EXPECT_FALSE(EpisodeEndOf("Found").has_value());
  EXPECT_FALSE(EpisodeEndOf("").has_value());
  EXPECT_TRUE(IsSuccess(EpisodeEnd::kFound));
  EXPECT_TRUE(IsSuccess(EpisodeEnd::kNoneRight));
  EXPECT_FALSE(IsSuccess(EpisodeEnd::kSourceEnded));
}

}  // namespace
}  // namespace actsee::planner
