// The perception observer on rendered scenes: visible objects are seen,
// classified and associated with the right tracked object; the observation
// is deterministic for a seed; a seeded perception episode on case 2 ends
// in a correct declaration; the episode picture is a strip of its steps.
#include "perception/observer.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "perception/episode_picture.h"
#include "perception/perception_source.h"
#include "perception_fixture.h"
#include "planner/policies.h"

namespace actsee::perception {
namespace {

using testing::CopyPosition;
using testing::CopySvm;
using testing::Models;
using testing::SyntheticModel;

PerceptionObserver MakeObserver(const planner::ObjectSearchModel& model,
                                PerceptionOptions options = {}) {
  return PerceptionObserver(model, Models().world.camera, Models().config, CopySvm(),
                            CopyPosition(), options);
}

// Two distinctly coloured objects side by side, both in full view.
core::Scene TwoApart() {
  core::Scene scene;
  scene.target_type = 0;
  scene.objects.push_back({2, core::Pose{5, 3, 0}});   // orange_block
  scene.objects.push_back({4, core::Pose{5, 12, 0}});  // green_block
  return scene;
}

TEST(PerceptionObserverTest, SeesClassifiesAndAssociatesVisibleObjects) {
  auto model = SyntheticModel(0);
  PerceptionObserver observer = MakeObserver(*model);
  const planner::SearchState world = model->FromScene(TwoApart());
  int correct = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const Perception p = observer.Observe(world, rng);
    ASSERT_EQ(p.clusters.size(), 2u) << "seed " << seed;
    EXPECT_FALSE(p.counts.any_failure());
    EXPECT_EQ(p.counts.association_errors, 0);
    for (const PerceivedCluster& c : p.clusters) {
      ASSERT_GE(c.tracked, 0);
      EXPECT_EQ(c.tracked, c.true_object);
      EXPECT_FALSE(c.suspected_merge);
      // The regressed centre, snapped, lies within a cell of the truth.
      EXPECT_LE(std::abs(c.i - world.objects[c.tracked].i), 1);
      EXPECT_LE(std::abs(c.j - world.objects[c.tracked].j), 1);
      const int best =
          static_cast<int>(std::max_element(c.p_type.begin(), c.p_type.end()) - c.p_type.begin());
      correct += best == world.objects[c.tracked].type ? 1 : 0;
      ++total;
    }
    for (int o = 0; o < 2; ++o) EXPECT_GE(p.observed_table_types[o], 0);
  }
  EXPECT_GE(correct, total - 1);
}

TEST(PerceptionObserverTest, SameSeedSameObservation) {
  auto model = SyntheticModel(0);
  PerceptionObserver a = MakeObserver(*model);
  PerceptionObserver b = MakeObserver(*model);
  const planner::SearchState world = model->FromScene(TwoApart());
  for (std::uint64_t seed = 3; seed < 6; ++seed) {
    std::mt19937_64 ra(seed), rb(seed);
    const Perception pa = a.Observe(world, ra), pb = b.Observe(world, rb);
    ASSERT_EQ(pa.clusters.size(), pb.clusters.size());
    EXPECT_EQ(pa.observed_table_types, pb.observed_table_types);
    for (std::size_t c = 0; c < pa.clusters.size(); ++c)
      EXPECT_EQ(pa.clusters[c].p_type, pb.clusters[c].p_type);
  }
}

TEST(PerceptionObserverTest, ObjectsMovedOutsideGiveNoReading) {
  auto model = SyntheticModel(0);
  PerceptionObserver observer = MakeObserver(*model);
  planner::SearchState world = model->FromScene(TwoApart());
  world.objects[1].present = false;
  std::mt19937_64 rng(9);
  const Perception p = observer.Observe(world, rng);
  ASSERT_EQ(p.clusters.size(), 1u);
  EXPECT_EQ(p.clusters[0].tracked, 0);
  EXPECT_EQ(p.observed_table_types[1], planner::kNoReading);
}

TEST(PerceptionObserverTest, AnObjectOnTheShelfWithNoClusterIsNotSeen) {
  // The green block (8 wide, 8 high) straight behind the orange block (10
  // wide, 10 high): no pixel of it reaches the camera, so no cluster shows it.
  auto model = SyntheticModel(0);
  PerceptionObserver observer = MakeObserver(*model);
  core::Scene scene;
  scene.objects.push_back({4, core::Pose{1, 8, 0}});  // green_block
  scene.objects.push_back({2, core::Pose{9, 8, 0}});  // orange_block
  const planner::SearchState world = model->FromScene(scene);
  double ratios[core::kMaxObjects] = {};
  model->OcclusionRatios(world, ratios);
  ASSERT_EQ(ratios[0], 1.0);
  std::mt19937_64 rng(3);
  const Perception p = observer.Observe(world, rng);
  bool box_cluster = false;
  for (const PerceivedCluster& c : p.clusters) box_cluster = box_cluster || c.tracked == 0;
  ASSERT_FALSE(box_cluster) << "a cluster was matched to the hidden block";
  EXPECT_GE(p.observed_table_types[1], 0);
  EXPECT_EQ(p.observed_table_types[0], planner::kNotSeen);
}

TEST(PerceptionObserverTest, RefusesBadOptions) {
  auto model = SyntheticModel(0);
  PerceptionOptions bad;
  bad.association_gate_cm = 0;
  EXPECT_THROW(MakeObserver(*model, bad), InputError);
}

TEST(PerceptionEpisodeTest, SeededEpisodeOnCase2EndsInACorrectDeclaration) {
  const datagen::World& w = Models().world;
  const core::Scene scene =
      yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case2.yaml", w.catalog, w.shelf);
  auto model = SyntheticModel(scene.target_type);
  PerceptionOptions options;
  options.keep_frame = true;
  PerceptionObserver observer = MakeObserver(*model, options);
  planner::DespotOptions despot;
  despot.num_scenarios = 100;
  despot.max_depth = 10;
  despot.max_trials = 100;
  planner::DespotPolicy policy(*model, despot, 5);
  planner::EpisodeOptions episode_options;
  episode_options.record_trace = true;
  PerceptionSource source(observer, true);
  const PerceptionEpisodeResult r = PerceptionEpisode(
      planner::RunEpisode(*model, model->FromScene(scene), policy, source, 2024, episode_options),
      source);
  EXPECT_TRUE(r.episode.success());
  EXPECT_FALSE(r.episode.step_cap_hit());
  EXPECT_FALSE(r.ended_by_failure());
  ASSERT_EQ(static_cast<int>(r.trace.size()), r.episode.steps);
  const planner::SearchAction last = r.trace.back().step.action;
  ASSERT_EQ(last.kind, planner::ActionKind::kDeclareFind);
  EXPECT_EQ(model->FromScene(scene).objects[last.object].type, scene.target_type);

  // The picture: one panel per step, decodable.
  EpisodePictureOptions picture;
  picture.panel_width = 300;
  const std::string png = EpisodePicturePng(*model, observer.camera(), r, picture);
  const cv::Mat decoded =
      cv::imdecode(std::vector<std::uint8_t>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(decoded.empty());
  EXPECT_EQ(decoded.cols, r.episode.steps * (300 + 6));
}

}  // namespace
}  // namespace actsee::perception
