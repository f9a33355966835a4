// The sampler's scenes are valid, reproducible, and spread over occlusion
// levels; its occluder templates and pairs do what they claim.
#include "datagen/scene_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "core/collision.h"
#include "core/occlusion.h"
#include "core/region_occlusion.h"
#include "datagen/coverage.h"

namespace actsee::datagen {
namespace {

TEST(SceneSampler, ScenesAreValidAtTheMarginAndWithinTheObjectRange) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SamplerOptions options;
  const SceneSampler sampler(catalog, shelf, options);
  std::array<int, 9> by_count{};
  for (std::int64_t s = 0; s < 300; ++s) {
    std::mt19937_64 rng(SceneSeed(11, s));
    const core::Scene scene = sampler.Sample(rng);
    const auto problems = core::FindSceneProblems(scene, catalog, shelf, options.margin_cm);
    ASSERT_TRUE(problems.empty()) << "scene " << s << ": " << problems.front().message;
    ASSERT_GE(scene.objects.size(), 1u);
    ASSERT_LE(scene.objects.size(), 8u);
    ++by_count[scene.objects.size()];
  }
  // Every count occurs; scenes asked for 8 often stop at 6 or 7, when the
  // shelf has no room left at the 3 cm margin.
  for (int n = 1; n <= 7; ++n) EXPECT_GT(by_count[n], 10) << n << " objects";
  EXPECT_GE(by_count[8], 3);
}

TEST(SceneSampler, SameSeedSameSceneAndDifferentSeedsDiffer) {
  const SceneSampler sampler(core::Catalog::Default(), core::Shelf{}, SamplerOptions{});
  std::mt19937_64 a(SceneSeed(5, 3)), b(SceneSeed(5, 3)), c(SceneSeed(5, 4));
  const core::Scene sa = sampler.Sample(a), sb = sampler.Sample(b), sc = sampler.Sample(c);
  ASSERT_EQ(sa.objects.size(), sb.objects.size());
  for (std::size_t i = 0; i < sa.objects.size(); ++i) {
    EXPECT_EQ(sa.objects[i].type, sb.objects[i].type);
    EXPECT_EQ(sa.objects[i].pose, sb.objects[i].pose);
  }
  bool differ = sa.objects.size() != sc.objects.size();
  for (std::size_t i = 0; !differ && i < sa.objects.size(); ++i) {
    differ = sa.objects[i].pose != sc.objects[i].pose || sa.objects[i].type != sc.objects[i].type;
  }
  EXPECT_TRUE(differ);
}

TEST(SceneSampler, StratificationSpreadsObjectsOverEveryOcclusionLevel) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SceneSampler sampler(catalog, shelf, SamplerOptions{});
  SamplerOptions plain;
  plain.stratified_fraction = 0.0;
  const SceneSampler unstratified(catalog, shelf, plain);
  std::array<int, 10> levels{}, plain_levels{};
  int total = 0;
  for (std::int64_t s = 0; s < 400; ++s) {
    std::mt19937_64 rng(SceneSeed(2, s)), rng2(SceneSeed(2, s));
    const core::Scene scene = sampler.Sample(rng);
    for (double r : core::OcclusionRatios(scene, catalog, shelf)) ++levels[core::OcclusionLevel(r)];
    total += static_cast<int>(scene.objects.size());
    const core::Scene p = unstratified.Sample(rng2);
    for (double r : core::OcclusionRatios(p, catalog, shelf))
      ++plain_levels[core::OcclusionLevel(r)];
  }
  int occluded = 0, plain_occluded = 0;
  for (int l = 1; l < 10; ++l) {
    EXPECT_GE(levels[l], total / 100) << "level " << l;
    occluded += levels[l];
    plain_occluded += plain_levels[l];
  }
  EXPECT_GT(occluded, plain_occluded);  // stratifying makes occlusion more common
}

// Places the focus of (type, theta) at `cell` and the templates' occluders
// relative to it.
core::Scene Placed(int type, int theta, int i, int j, std::initializer_list<OccluderTemplate> occ) {
  core::Scene s;
  s.objects.push_back({type, core::Pose{i, j, theta}});
  for (const OccluderTemplate& o : occ)
    s.objects.push_back({o.type, core::Pose{i + o.di, j + o.dj, o.k}});
  return s;
}

int FocusLevel(const core::Scene& s, const core::Catalog& catalog, const core::Shelf& shelf) {
  return core::OcclusionLevel(core::OcclusionRatios(s, catalog, shelf)[0]);
}

TEST(OccluderTemplates, EachGivesAValidSceneAtItsLevelWhereverItsFocusCellsAllow) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  std::mt19937_64 rng(4);
  for (const auto& [type, theta] : {std::pair{2, 1}, {0, 7}, {5, 3}, {4, 0}}) {
    const FocusTemplates ft = MakeFocusTemplates(catalog, shelf, 3.0, type, theta);
    ASSERT_GT(ft.all.size(), 100u);
    ASSERT_EQ(ft.level_begin.back(), static_cast<int>(ft.all.size()));
    for (std::size_t n = 0; n < ft.all.size(); n += 7) {
      const OccluderTemplate& o = ft.all[n];
      ASSERT_FALSE(o.focus_cells.empty());
      ASSERT_GE(o.di, 1);
      const int i = std::uniform_int_distribution<int>(o.focus_cells.i_lo, o.focus_cells.i_hi)(rng);
      const int j = std::uniform_int_distribution<int>(o.focus_cells.j_lo, o.focus_cells.j_hi)(rng);
      const core::Scene s = Placed(type, theta, i, j, {o});
      const auto problems = core::FindSceneProblems(s, catalog, shelf, 3.0);
      ASSERT_TRUE(problems.empty()) << problems.front().message;
      EXPECT_EQ(FocusLevel(s, catalog, shelf), o.level) << "template " << n;
      EXPECT_GT(o.b - o.a, 0.0);
    }
    // Sorted by level.
    for (std::size_t n = 1; n < ft.all.size(); ++n) ASSERT_LE(ft.all[n - 1].level, ft.all[n].level);
  }
}

TEST(OccluderTemplates, WideBlockTurnedAwayReachesLevelNineOnlyWithTwoOccluders) {
  // orange_block (6 x 10 x 10) at theta level 1 is 11.6 cm wide on the back
  // plane and 10.7 cm deep: the shelf leaves one row in front of it, and no
  // single type and pose there covers 90% of it; two side by side do.
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const FocusTemplates ft = MakeFocusTemplates(catalog, shelf, 3.0, 2, 1);
  EXPECT_EQ(ft.level_begin[10] - ft.level_begin[9], 0);
  const auto pairs = MakeOccluderPairs(ft, catalog, shelf, 3.0, 9, 100000);
  ASSERT_FALSE(pairs.empty());
  std::mt19937_64 rng(5);
  for (const auto& [x, y] : pairs) {
    const OccluderTemplate &a = ft.all[x], &b = ft.all[y];
    EXPECT_LT(a.level, 9);
    EXPECT_LT(b.level, 9);
    const CellRange cells = a.focus_cells.Intersect(b.focus_cells);
    ASSERT_FALSE(cells.empty());
    const int i = std::uniform_int_distribution<int>(cells.i_lo, cells.i_hi)(rng);
    const int j = std::uniform_int_distribution<int>(cells.j_lo, cells.j_hi)(rng);
    const core::Scene s = Placed(2, 1, i, j, {a, b});
    const auto problems = core::FindSceneProblems(s, catalog, shelf, 3.0);
    ASSERT_TRUE(problems.empty()) << problems.front().message;
    ASSERT_EQ(FocusLevel(s, catalog, shelf), 9);
  }
}

TEST(SceneSampler, AimsAtTheCellsFewPosesReachMoreOften) {
  const SceneSampler sampler(core::Catalog::Default(), core::Shelf{}, SamplerOptions{});
  EXPECT_DOUBLE_EQ(sampler.AimWeight(3, 0, 4), 1.0);  // pink_cylinder, level 4: many poses
  // orange_block at theta 2 is hidden to level 9 by an orange_block straight
  // in front of it, and by nothing else.
  EXPECT_EQ(sampler.Options(2, 2, 9).singles.size(), 4u);
  EXPECT_DOUBLE_EQ(sampler.AimWeight(2, 2, 9),
                   SceneSampler::kMaxFewWeight * SceneSampler::kTopLevelWeight);
  EXPECT_TRUE(sampler.Options(3, 0, 4).pairs.empty());  // enough single poses
  EXPECT_FALSE(sampler.Options(2, 1, 9).pairs.empty());
}

TEST(SceneSampler, AimsAtTheTwoToneBoxesRegionCellsThroughTheCamera) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SceneSampler sampler(catalog, shelf, SamplerOptions{});
  constexpr int kPinkBlue = 0;
  const int n3p0 = 4 * 3 + 0;
  EXPECT_EQ(sampler.AimWeight(kPinkBlue, 0, 0), 0.0);  // n0p0: random placements fill it
  // Turned towards 90 degrees, a box's back half hides behind its front
  // half wherever it stands: the cells that show it less hidden are ruled
  // out at that orientation, and get no aims; every other cell gets some.
  bool ruled_out = false;
  for (int k = 0; k < shelf.theta_levels; ++k) {
    const std::array<int, 2> least =
        LeastSelfOcclusionLevels(catalog.type(kPinkBlue), shelf, core::Camera{}, k);
    for (int c = 1; c < 16; ++c) {
      const std::array<int, 2> lv = core::CellLevels(core::CellScheme::kRegions, c);
      const bool impossible = lv[0] < least[0] || lv[1] < least[1];
      ruled_out = ruled_out || impossible;
      EXPECT_EQ(sampler.AimWeight(kPinkBlue, k, c) == 0.0, impossible) << k << " " << c;
    }
  }
  EXPECT_TRUE(ruled_out);
  // Every single occluder listed for a cell puts the focus there from the
  // middle of its focus cells.
  const FocusTemplates& ft = sampler.Templates(kPinkBlue, 0);
  const std::vector<int>& singles = sampler.RegionOptions(kPinkBlue, 0, n3p0);
  ASSERT_FALSE(singles.empty());
  for (int i : singles) {
    const OccluderTemplate& t = ft.all[i];
    const int fi = (t.focus_cells.i_lo + t.focus_cells.i_hi) / 2;
    const int fj = (t.focus_cells.j_lo + t.focus_cells.j_hi) / 2;
    core::Scene s;
    s.objects = {{kPinkBlue, core::Pose{fi, fj, 0}},
                 {t.type, core::Pose{fi + t.di, fj + t.dj, t.k}}};
    EXPECT_EQ(core::ObservationCell(core::CellScheme::kRegions,
                                    core::RegionOcclusions(s, catalog, shelf)[0]),
              n3p0);
  }
  // In a few hundred scenes the aims reach most of the boxes' reachable
  // region rows (type, theta, cell), and more than random placements do
  // (196 against 149 of seed 3's 600 scenes).
  SamplerOptions plain;
  plain.stratified_fraction = 0.0;
  const SceneSampler unstratified(catalog, shelf, plain);
  std::set<int> aimed, random;
  int reachable = 0;
  for (int t = 0; t < 2; ++t) {
    for (int k = 0; k < shelf.theta_levels; ++k) {
      for (int c = 0; c < 16; ++c) reachable += c == 0 || sampler.AimWeight(t, k, c) > 0.0;
    }
  }
  for (std::int64_t id = 0; id < 600; ++id) {
    for (const SceneSampler* which : {&sampler, &unstratified}) {
      std::mt19937_64 rng(SceneSeed(3, id));
      const core::Scene scene = which->Sample(rng, SceneStratum(3, id));
      const auto occlusion = core::RegionOcclusions(scene, catalog, shelf);
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const core::PlacedObject& o = scene.objects[k];
        if (core::CellSchemeOf(catalog.type(o.type)) != core::CellScheme::kRegions) continue;
        const int c = core::ObservationCell(core::CellScheme::kRegions, occlusion[k]);
        (which == &sampler ? aimed : random)
            .insert((o.type * shelf.theta_levels + o.pose.k) * 16 + c);
      }
    }
  }
  EXPECT_GE(4 * aimed.size(), 3u * reachable) << aimed.size() << " of " << reachable;
  EXPECT_GT(aimed.size(), random.size() + 20)
      << aimed.size() << " aimed, " << random.size() << " random";
}

TEST(SceneStratum, SpreadsConsecutiveScenesEvenlyOverTheUnitInterval) {
  std::array<int, 20> bins{};
  for (std::int64_t s = 1000; s < 3000; ++s) {
    const double u = SceneStratum(7, s);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++bins[static_cast<int>(20 * u)];
  }
  // A golden-ratio sequence: every twentieth holds 100 +- 2 of 2000.
  for (int b : bins) EXPECT_NEAR(b, 100, 2);
  EXPECT_NE(SceneStratum(7, 5), SceneStratum(8, 5));
}

TEST(SceneSeed, DependsOnSeedAndScene) {
  EXPECT_EQ(SceneSeed(1, 2), SceneSeed(1, 2));
  EXPECT_NE(SceneSeed(1, 2), SceneSeed(1, 3));
  EXPECT_NE(SceneSeed(1, 2), SceneSeed(2, 2));
}

}  // namespace
}  // namespace actsee::datagen
