// The confusable-pose latent z (docs/planner.md "Confusable poses") in the
// belief, in DESPOT's model and in the table-sampled world: the belief's
// joint over (type, z) against brute-force enumeration; the first look's
// marginal as the table row gives it; views that share a pose moving the
// posterior less than independent looks would; Step and
// SampleObservedTypes drawing from the confused row q or the clean row c;
// the world's z drawn with probability eps; Step's memo with confused
// particles; DESPOT planning with the latent and tracing it; and a table
// without confusion (or with it only where no object stands) planning to
// the byte as before, seeded episodes pinned to the planner before the
// latent; and the posterior over z calibrated over episodes of the world the
// table describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/random_scene.h"
#include "planner/belief.h"
#include "planner/episode.h"
#include "planner/observation_source.h"
#include "planner/policies.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using namespace testing;  // NOLINT: the fixtures' names

constexpr float kEpsPb = 0.2f, kEpsYb = 0.15f;

// The box behind the cylinder, and a green block aside that can move
// without changing the box's view; box_i moves the box (a new view).
SearchState HiddenBox(int green_j = 2, int box_i = 1) {
  return MakeState(
      {{kPinkBlue, {box_i, 8, 0}}, {kPinkCylinder, {9, 8, 0}}, {kGreen, {5, green_j, 0}}});
}

// `table` with its confusion removed (every group 0, every eps 0).
ObservationTable WithoutConfusion(ObservationTable table) {
  table.SetConfusion(std::vector<std::uint8_t>(table.num_types(), 0),
                     std::vector<float>(table.confusable_weights().size(), 0.0f));
  return table;
}

// The belief's joint over (type, z) after a sequence of looks at object 0
// (on two views and three, with repeats at a > 0 and "not seen")
// equals the product, per (type, z), of the prior P(t) eps or P(t) (1 - eps)
// and each look's Polya predictive around the latent row, enumerated here
// from the table alone.
TEST(ConfusablePose, TheBeliefsJointIsTheBruteForcePosterior) {
  const float a = 2.0f;
  const ObservationTable table = ConfusableBoxTable(kEpsPb, kEpsYb, a);
  const ObjectSearchModel model(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
  const std::vector<std::pair<SearchState, int>> looks = {
      {HiddenBox(2, 1), pb}, {HiddenBox(3, 1), yb}, {HiddenBox(2, 2), kNotSeen},
      {HiddenBox(2, 1), pb}, {HiddenBox(3, 2), pb}, {HiddenBox(2, 2), kNotSeen},
      {HiddenBox(2, 3), yb}, {HiddenBox(3, 3), yb}};
  ASSERT_NE(model.ViewKeyOf(looks[0].first, 0), model.ViewKeyOf(looks[2].first, 0));
  ASSERT_NE(model.ViewKeyOf(looks[2].first, 0), model.ViewKeyOf(looks[6].first, 0));
  TypeBelief belief(model, looks[0].first);
  // Brute force: per (type, z) the prior times every look's predictive.
  std::map<std::pair<int, int>, double> joint;
  for (int t : {kPinkBlue, kYellowBlue}) {
    const double eps = table.ConfusableWeight(model.TableType(t), 0);
    joint[{t, 0}] = 0.5 * (1.0 - eps);
    joint[{t, 1}] = 0.5 * eps;
  }
  std::map<ViewKey, std::map<int, int>> counts;  // per view, per reading
  std::map<ViewKey, int> looked;                 // per view, looks
  for (std::size_t l = 0; l < looks.size(); ++l) {
    const SearchState& s = looks[l].first;
    const int r = looks[l].second;
    std::vector<LookOutcome> outcomes;
    belief.Update(s, {r, kNoReading, kNoReading}, &outcomes);
    ASSERT_TRUE(outcomes[0] == LookOutcome::kFused || outcomes[0] == LookOutcome::kFusedAgain) << l;
    const ViewKey view = model.ViewKeyOf(s, 0);
    for (auto& [key, w] : joint) {
      const int t = key.first;
      const double p = table.LatentProbability(model.TableType(t), s.objects[0].k,
                                               model.ObservationCell(s, 0, t), r, key.second == 1);
      const int n = looked[view];
      w *= n == 0 ? p : (a * p + counts[view][r]) / (a + n);
    }
    ++counts[view][r];
    ++looked[view];
    double total = 0.0;
    for (const auto& [key, w] : joint) total += w;
    double confused = 0.0;
    for (const auto& [key, w] : joint) {
      EXPECT_NEAR(belief.JointProbability(0, key.first, key.second == 1), w / total, 1e-12)
          << "look " << l << " type " << key.first << " z " << key.second;
      if (key.second == 1) confused += w / total;
    }
    EXPECT_NEAR(belief.ConfusedProbability(0), confused, 1e-12) << l;
    EXPECT_NEAR(belief.TargetProbability(0),
                (joint[{kPinkBlue, 0}] + joint[{kPinkBlue, 1}]) / total, 1e-12)
        << l;
  }
  EXPECT_EQ(looked.size(), 3u);
  EXPECT_EQ(belief.views().Find(0, model.ViewKeyOf(looks[0].first, 0))->looks, 3);
  // The objects not in doubt carry no z where their eps is 0.
  EXPECT_EQ(belief.ConfusedProbability(1), 0.0);
  EXPECT_EQ(belief.Probability(1, kPinkCylinder), 1.0);
}

// (1 - eps) c + eps q = r: whatever the first reading, the posterior over
// types is the one the table row gives without the latent, while P(z = 1)
// moves by q / r (eps q(r) / r(r) for each type).
TEST(ConfusablePose, TheFirstLookReadsAsTheTableRowSays) {
  const ObservationTable table = ConfusableBoxTable(kEpsPb, kEpsYb);
  const ObjectSearchModel latent(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  const ObjectSearchModel plain(core::Catalog::Default(), core::Shelf{}, WithoutConfusion(table),
                                kPinkBlue);
  ASSERT_TRUE(latent.table().has_confusion());
  ASSERT_FALSE(plain.table().has_confusion());
  const SearchState s = HiddenBox();
  std::vector<int> readings = {kNotSeen};
  for (int r = 0; r < table.num_types(); ++r) readings.push_back(r);
  for (int r : readings) {
    TypeBelief with(latent, s), without(plain, s);
    EXPECT_NEAR(with.ConfusedProbability(0), 0.5 * (kEpsPb + kEpsYb), 1e-7);
    EXPECT_EQ(without.ConfusedProbability(0), 0.0);
    with.Update(s, {r, kNoReading, kNoReading});
    without.Update(s, {r, kNoReading, kNoReading});
    for (int t = 0; t < latent.catalog().size(); ++t) {
      EXPECT_NEAR(with.Probability(0, t), without.Probability(0, t), 1e-9) << r << " " << t;
    }
    // P(z = 1 | r) = sum_t P(t) eps_t q(r) / sum_t P(t) r_t(r).
    const int cell = latent.ObservationCell(s, 0, kPinkBlue);
    const double q = table.LatentProbability(kPinkBlue, 0, cell, r, true);
    const double r_pb = table.Probability(kPinkBlue, 0, cell, r);
    const double r_yb = table.Probability(kYellowBlue, 0, cell, r);
    EXPECT_NEAR(with.ConfusedProbability(0), (kEpsPb + kEpsYb) * q / (r_pb + r_yb), 1e-7) << r;
  }
}

// A pink_blue seen at n fresh views (a = 0: one look a view), each read as
// yellow_blue. Without the latent every view is independent evidence,
// odds (0.1 / 0.7)^n; with it the views share the object's pose, and the
// posterior is the closed form
//   P(pb) = [(1 - e1) c1^n + e1 q^n] / ([...] + [(1 - e2) c2^n + e2 q^n]),
// c1 = (0.1 - 0.4 e1) / (1 - e1) and c2 = (0.7 - 0.4 e2) / (1 - e2) the
// clean rows' yellow_blue, q = 0.4: after one view the same, after two or
// more less moved, by a ratio that grows with n.
TEST(ConfusablePose, ViewsThatShareAPoseMoveThePosteriorLessThanIndependentLooks) {
  const ObservationTable table = ConfusableBoxTable(kEpsPb, kEpsYb);
  const ObjectSearchModel latent(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  const ObjectSearchModel plain(core::Catalog::Default(), core::Shelf{}, WithoutConfusion(table),
                                kPinkBlue);
  const int yb = latent.TableType(kYellowBlue);
  TypeBelief with(latent, HiddenBox()), without(plain, HiddenBox());
  // The rows' own values (floats, near 0.1, 0.7 and 0.4).
  const int cell = latent.ObservationCell(HiddenBox(), 0, kPinkBlue);
  const double e1 = kEpsPb, e2 = kEpsYb;
  const double q = table.LatentProbability(kPinkBlue, 0, cell, yb, true);
  const double c1 = table.LatentProbability(kPinkBlue, 0, cell, yb, false);
  const double c2 = table.LatentProbability(kYellowBlue, 0, cell, yb, false);
  const double r1 = table.Probability(kPinkBlue, 0, cell, yb);
  const double r2 = table.Probability(kYellowBlue, 0, cell, yb);
  EXPECT_NEAR(c1, (0.1 - 0.4 * e1) / (1.0 - e1), 1e-6);
  EXPECT_NEAR(c2, (0.7 - 0.4 * e2) / (1.0 - e2), 1e-6);
  double last_ratio = 0.0;
  for (int n = 1; n <= kViewSlots; ++n) {
    const SearchState s = HiddenBox(2, n);  // the box at a new cell: a fresh view
    std::vector<LookOutcome> outcomes;
    with.Update(s, {yb, kNoReading, kNoReading}, &outcomes);
    ASSERT_EQ(outcomes[0], LookOutcome::kFused) << n;
    without.Update(s, {yb, kNoReading, kNoReading}, &outcomes);
    ASSERT_EQ(outcomes[0], LookOutcome::kFused) << n;
    const double pb = (1 - e1) * std::pow(c1, n) + e1 * std::pow(q, n);
    const double ybw = (1 - e2) * std::pow(c2, n) + e2 * std::pow(q, n);
    EXPECT_NEAR(with.TargetProbability(0), pb / (pb + ybw), 1e-9) << n;
    const double odds = std::pow(r1 / r2, n);
    EXPECT_NEAR(without.TargetProbability(0), odds / (1.0 + odds), 1e-9) << n;
    const double ratio = with.TargetProbability(0) / without.TargetProbability(0);
    if (n == 1) {
      EXPECT_NEAR(ratio, 1.0, 1e-9);
    } else {
      EXPECT_GT(ratio, last_ratio) << n;  // less moved, and more so with each view
      EXPECT_LT(std::abs(with.TargetProbability(0) - 0.5),
                std::abs(without.TargetProbability(0) - 0.5))
          << n;
    }
    last_ratio = ratio;
  }
  // After four views: 0.0181 against independent looks' 0.000416.
  EXPECT_GT(with.TargetProbability(0), 40.0 * without.TargetProbability(0));
}

// Step's reading of a fresh view, n draws for each z, against the latent
// row (binomial standard errors below 0.0036: 4.2 of them), and
// ObservationProbability giving the same row; then a repeat at a view
// read pink_blue twice (a = 2), drawn from (a p_z + c) / (a + 2).
TEST(ConfusablePose, StepDrawsFromTheConfusedRowOrTheCleanRow) {
  const float a = 2.0f;
  const ObjectSearchModel model = ConfusableBoxModel(kEpsPb, kEpsYb, a);
  const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
  const SearchAction nudge = MoveInside(2, 5, 3);  // the green block: the box's view unchanged
  // Fresh: q = (0.4, 0.4, 0.1 not seen); clean pink_blue (0.775, 0.025, 0.1).
  // Repeat after pb, pb: (2 p + 2) / 4 for pink_blue, 2 p / 4 for the others.
  const double expect[2][2][3] = {{{0.775, 0.025, 0.1}, {0.8875, 0.0125, 0.05}},
                                  {{0.4, 0.4, 0.1}, {0.7, 0.2, 0.05}}};
  const int n = 20000;
  for (int z = 0; z < 2; ++z) {
    for (int repeat = 0; repeat < 2; ++repeat) {
      SearchState start = HiddenBox();
      start.objects[0].confused = static_cast<std::uint8_t>(z);
      if (repeat) {
        for (int k = 0; k < 2; ++k)
          ASSERT_TRUE(start.views.Record(0, model.ViewKeyOf(start, 0), pb));
      }
      std::mt19937_64 rng(21 + z);
      int count[3] = {0, 0, 0};
      double p_seen[3] = {-1.0, -1.0, -1.0};
      for (int r = 0; r < n; ++r) {
        SearchState s = start;
        const StepResult step = model.Step(s, rng(), nudge);
        ASSERT_EQ(s.views.fresh & 1u, 1u);
        const int code = static_cast<int>(step.observation & 0xF);
        const int which = code == pb                                ? 0
                          : code == yb                              ? 1
                          : code == ObjectSearchModel::kNotSeenCode ? 2
                                                                    : -1;
        if (which < 0) continue;
        ++count[which];
        if (p_seen[which] < 0.0) {
          p_seen[which] = model.ObservationProbability(s, nudge, step.observation);
        }
      }
      for (int w = 0; w < 3; ++w) {
        EXPECT_NEAR(static_cast<double>(count[w]) / n, expect[z][repeat][w], 0.015)
            << "z " << z << " repeat " << repeat << " reading " << w;
        EXPECT_NEAR(p_seen[w], expect[z][repeat][w], 1e-6)
            << "z " << z << " repeat " << repeat << " reading " << w;
      }
    }
  }
  // SampleObservedTypes on a grid of u: the latent row to within the grid.
  const int grid = 10000;
  for (int z = 0; z < 2; ++z) {
    SearchState s = HiddenBox();
    s.objects[0].confused = static_cast<std::uint8_t>(z);
    int count[3] = {0, 0, 0};
    for (int g = 0; g < grid; ++g) {
      const double u = (g + 0.5) / grid;
      const int r = model.SampleObservedTypes(s, {u, u, u})[0];
      count[r == pb ? 0 : r == yb ? 1 : 2] += (r == pb || r == yb || r == kNotSeen) ? 1 : 0;
    }
    for (int w = 0; w < 3; ++w) {
      EXPECT_NEAR(static_cast<double>(count[w]) / grid, expect[z][0][w], 2.0 / grid) << z << w;
    }
  }
}

// The table-sampled world: each object's z is 1 with probability eps(t,
// theta) (4 000 episodes: standard errors 0.0063 and 0.0056, 3.5 of them),
// drawn at the first look and kept for the episode; the readings follow
// the drawn z; the same seed gives the same bytes.
TEST(ConfusablePose, TheTableSampledWorldDrawsZWithProbabilityEps) {
  const ObjectSearchModel model = ConfusableBoxModel(kEpsPb, kEpsYb);
  const int pb = model.TableType(kPinkBlue);
  SearchState world = HiddenBox();
  world.num_objects = 4;
  world.objects[3] = {kYellowBlue, 10, 12, 0, true};
  auto run = [&](std::uint64_t seed, int episodes) {
    TableObservationSource source;
    std::mt19937_64 rng(seed);
    std::vector<std::vector<int>> out;
    for (int e = 0; e < episodes; ++e) {
      source.BeginEpisode();
      EXPECT_TRUE(source.confused().empty());
      const StepObservation first = source.Observe(model, world, 0, rng);
      const std::vector<std::uint8_t> z = source.confused();
      const StepObservation second = source.Observe(model, HiddenBox(3), 1, rng);
      EXPECT_EQ(source.confused(), z);  // one z per episode
      EXPECT_EQ(first.confused, z);
      EXPECT_EQ(second.confused, z);
      std::vector<int> row(z.begin(), z.end());
      row.insert(row.end(), first.readings.begin(), first.readings.end());
      out.push_back(row);
    }
    return out;
  };
  const int episodes = 4000;
  const std::vector<std::vector<int>> a = run(5, episodes);
  int confused[4] = {0, 0, 0, 0};
  int read_pb[2] = {0, 0}, seen[2] = {0, 0};  // per z of the pink_blue
  for (const std::vector<int>& row : a) {
    ASSERT_EQ(row.size(), 8u);
    for (int o = 0; o < 4; ++o) confused[o] += row[o];
    ++seen[row[0]];
    read_pb[row[0]] += row[4] == pb ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(confused[0]) / episodes, kEpsPb, 0.022);
  EXPECT_NEAR(static_cast<double>(confused[3]) / episodes, kEpsYb, 0.02);
  EXPECT_EQ(confused[1], 0);  // eps 0: the cylinder and the block are never confused
  EXPECT_EQ(confused[2], 0);
  // The pink_blue reads itself with q 0.4 when confused, c 0.775 when clean.
  EXPECT_NEAR(static_cast<double>(read_pb[1]) / seen[1], 0.4, 0.05);
  EXPECT_NEAR(static_cast<double>(read_pb[0]) / seen[0], 0.775, 0.025);
  EXPECT_EQ(run(5, 300), std::vector<std::vector<int>>(a.begin(), a.begin() + 300));
  EXPECT_NE(run(6, 300), std::vector<std::vector<int>>(a.begin(), a.begin() + 300));
  // Without confusion the world draws no z and says none.
  const ObjectSearchModel plain(core::Catalog::Default(), core::Shelf{},
                                WithoutConfusion(ConfusableBoxTable(kEpsPb, kEpsYb)), kPinkBlue);
  TableObservationSource source;
  std::mt19937_64 rng(5);
  EXPECT_TRUE(source.Observe(plain, world, 0, rng).confused.empty());
}

// Step's memo (its last move) with confused particles: a model that hits
// it agrees with one that never does, the observation and its probability
// too; and z matters here (the same random number reads otherwise for a
// confused box in some steps).
TEST(ConfusablePose, StepsMemoAgreesWithConfusedParticles) {
  const ObservationTable table = ConfusableBoxTable(kEpsPb, kEpsYb, 2.0f);
  const ObjectSearchModel warm(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  const ObjectSearchModel cold(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  const SearchState other = MakeState({{kGreen, {2, 2, 0}}});
  std::mt19937_64 rng(13);
  int steps = 0, differ = 0;
  for (int scene = 0; scene < 12; ++scene) {
    const SearchState s =
        warm.FromScene(core::RandomScene(warm.catalog(), warm.shelf(), 77, scene));
    const std::vector<MoveEffect> moves = warm.UncachedFeasibleMoves(s);
    for (std::size_t m = 0; m < moves.size(); m += 1 + rng() % 5) {
      for (int particle = 0; particle < 3; ++particle) {
        SearchState x = s;
        for (int o = 0; o < x.num_objects; ++o) {
          const std::vector<int>& types = warm.ClassTypes(warm.ShapeClass(x.objects[o].type));
          x.objects[o].type = static_cast<std::int8_t>(types[rng() % types.size()]);
          x.objects[o].confused = static_cast<std::uint8_t>(rng() % 2);
          if (rng() % 2) x.views.Record(o, warm.ViewKeyOf(x, o), static_cast<int>(rng() % 3));
        }
        SearchState y = x, z = other, flipped = x;
        for (int o = 0; o < flipped.num_objects; ++o) flipped.objects[o].confused ^= 1u;
        const std::uint64_t random = rng();
        cold.Step(z, 1, MoveOutside(0));
        const StepResult rw = warm.Step(x, random, moves[m].action);
        const StepResult rc = cold.Step(y, random, moves[m].action);
        const StepResult rf = cold.Step(flipped, random, moves[m].action);
        EXPECT_EQ(rw.reward, rc.reward);
        EXPECT_EQ(rw.observation, rc.observation);
        EXPECT_EQ(std::memcmp(x.objects.data(), y.objects.data(), sizeof x.objects), 0);
        EXPECT_TRUE(x.views.slots == y.views.slots);
        EXPECT_EQ(warm.ObservationProbability(x, moves[m].action, rw.observation),
                  cold.ObservationProbability(y, moves[m].action, rc.observation));
        differ += rf.observation != rw.observation ? 1 : 0;
        ++steps;
      }
    }
  }
  EXPECT_GT(steps, 100);
  EXPECT_GT(differ, 10);
}

// The belief's Sample draws (type, z) jointly, stratified: each (type, z)
// in floor or ceil of K P(type, z) states; MostLikely takes the likelier z
// of the likeliest type.
TEST(ConfusablePose, SampleIsStratifiedOverTypeAndZ) {
  const ObjectSearchModel model = ConfusableBoxModel(kEpsPb, kEpsYb);
  const SearchState s = HiddenBox();
  TypeBelief belief(model, s);
  belief.Update(s, {model.TableType(kYellowBlue), kNoReading, kNoReading});
  belief.Update(HiddenBox(2, 2), {model.TableType(kYellowBlue), kNoReading, kNoReading});
  std::mt19937_64 rng(3);
  const int k = 1000;
  const std::vector<SearchState> states = belief.Sample(s, k, rng);
  std::map<std::pair<int, int>, int> count;
  for (const SearchState& x : states) ++count[{x.objects[0].type, x.objects[0].confused}];
  for (int t : {kPinkBlue, kYellowBlue}) {
    for (int z = 0; z < 2; ++z) {
      const double expected = k * belief.JointProbability(0, t, z == 1);
      EXPECT_GE((count[{t, z}]), std::floor(expected) - 1e-9) << t << z;
      EXPECT_LE((count[{t, z}]), std::ceil(expected) + 1e-9) << t << z;
    }
  }
  EXPECT_GT((count[{kPinkBlue, 1}]), 0);  // the pink_blue read yellow twice: mostly confused
  EXPECT_GT(belief.JointProbability(0, kPinkBlue, true),
            belief.JointProbability(0, kPinkBlue, false));
  const SearchState likely = belief.MostLikely(s);
  EXPECT_EQ(likely.objects[0].type, kYellowBlue);
  EXPECT_EQ(likely.objects[0].confused, 0);
  EXPECT_EQ(likely.objects[1].confused, 0);
}

// A seeded DESPOT episode on a table without confusion, with an all-zero
// confusion, and (with a scripted world, which draws no z) with confusion
// only at an orientation where no object stands: the same trace to the
// byte, so the latent changes nothing where it is absent.
TEST(ConfusablePose, NoConfusionPlansToTheByte) {
  const core::Catalog catalog = core::Catalog::Default();
  const ObservationTable base = WithConcentration(NoisyBoxTable(), 2.0f);
  ObservationTable elsewhere = base;
  {
    std::vector<std::uint8_t> groups(base.num_types(), 0);
    groups[kPinkBlue] = groups[kYellowBlue] = 1;
    std::vector<float> weights(static_cast<std::size_t>(base.num_types()) * base.theta_levels(),
                               0.0f);
    weights[kPinkBlue * base.theta_levels() + 5] = 0.1f;  // theta level 5: no object there
    elsewhere.SetConfusion(groups, weights);
    ASSERT_TRUE(elsewhere.has_confusion());
  }
  const SearchState truth = HiddenTarget();
  ASSERT_NE(truth.objects[0].k, 5);
  auto trace = [&](const ObservationTable& table, bool scripted) {
    const ObjectSearchModel model(catalog, core::Shelf{}, table, kPinkBlue);
    DespotPolicy despot(model, SmallBudget(), 4);
    EpisodeOptions options;
    options.record_trace = true;
    options.step_cap = 6;
    const int pb = model.TableType(kPinkBlue), yb = model.TableType(kYellowBlue);
    FixedObservationSource fixed({{yb, -1, -1}, {pb, -1, -1}, {yb, -1, -1}, {pb, -1, -1}});
    const EpisodeResult r = scripted ? RunEpisode(model, truth, despot, fixed, 9, options)
                                     : RunEpisode(model, truth, despot, 9, options);
    std::vector<double> out = {r.discounted_reward, static_cast<double>(r.steps)};
    for (const TraceStep& t : r.trace) {
      out.push_back(static_cast<double>(t.action.kind));
      out.push_back(t.action.object);
      out.push_back(t.action.i);
      out.push_back(t.action.j);
      out.insert(out.end(), t.p_target.begin(), t.p_target.end());
      for (int reading : t.observed_types) out.push_back(reading);
      for (double p : t.look.p_confused) EXPECT_EQ(p, 0.0);
    }
    return out;
  };
  const std::vector<double> plain = trace(base, false);
  EXPECT_GT(plain.size(), 6u);
  EXPECT_EQ(trace(WithoutConfusion(base), false), plain);
  EXPECT_EQ(trace(elsewhere, true), trace(base, true));
  // The table-sampled world draws z only for objects whose eps > 0: none
  // here, so its episode too is the one without confusion, to the byte.
  EXPECT_EQ(trace(elsewhere, false), plain);
}

// Seeded DESPOT episodes in the table-sampled world on random scenes, the
// look model's repeats on (a = 2): each one's discounted reward (in hex,
// to the bit), steps and actions.
std::string SeededEpisodes(const ObjectSearchModel& model) {
  std::string out;
  for (int scene = 0; scene < 6; ++scene) {
    const SearchState truth =
        model.FromScene(core::RandomScene(model.catalog(), model.shelf(), 31, scene));
    DespotOptions budget = SmallBudget();
    budget.max_trials = 60;
    DespotPolicy despot(model, budget, 5 + scene);
    EpisodeOptions options;
    options.record_trace = true;
    options.step_cap = 12;
    const EpisodeResult r = RunEpisode(model, truth, despot, 100 + scene, options);
    char reward[64];
    std::snprintf(reward, sizeof reward, "%a %d", r.discounted_reward, r.steps);
    out += reward;
    for (const TraceStep& t : r.trace) out += " " + ActionName(t.action);
    out += "\n";
  }
  return out;
}

// The same episodes on a table without confusion, as the planner before the
// latent (commit d018e61, the table's interface alone) gave them, to the bit: the
// latent's code paths, and the world's draw of z, change nothing there.
TEST(ConfusablePose, SeededEpisodesAreTheOnesBeforeTheLatent) {
  const ObservationTable table = WithConcentration(NoisyBoxTable(), 2.0f);
  const std::string before =
      "-0x1.9750bdc0b6602p+5 12 MOVE_INSIDE(5, 10, 2) MOVE_INSIDE(2, 10, 8) MOVE_INSIDE(2, 10, 7) "
      "MOVE_INSIDE(2, 10, 6) MOVE_INSIDE(5, 10, 1) MOVE_INSIDE(2, 10, 5) MOVE_INSIDE(2, 10, 8) "
      "MOVE_INSIDE(2, 10, 9) MOVE_INSIDE(5, 10, 2) MOVE_INSIDE(5, 9, 1) MOVE_INSIDE(2, 10, 8) "
      "MOVE_INSIDE(2, 10, 9)\n"
      "-0x1.7fb6410934398p+5 12 MOVE_INSIDE(2, 10, 4) MOVE_INSIDE(2, 10, 5) MOVE_INSIDE(2, 10, 4) "
      "MOVE_INSIDE(2, 10, 5) MOVE_INSIDE(2, 10, 4) MOVE_INSIDE(2, 10, 5) MOVE_INSIDE(2, 10, 4) "
      "MOVE_INSIDE(2, 10, 3) MOVE_INSIDE(2, 10, 4) MOVE_INSIDE(2, 10, 5) MOVE_INSIDE(2, 10, 4) "
      "MOVE_INSIDE(2, 10, 5)\n"
      "-0x1.13e6666666666p+4 4 MOVE_INSIDE(2, 9, 12) MOVE_INSIDE(1, 9, 6) MOVE_INSIDE(1, 9, 7) "
      "DECLARE_FIND(1)\n"
      "-0x1.50a365d3996f9p+4 7 MOVE_INSIDE(3, 10, 14) MOVE_INSIDE(4, 9, 8) MOVE_INSIDE(3, 10, 13) "
      "MOVE_INSIDE(3, 10, 14) MOVE_INSIDE(3, 10, 13) MOVE_INSIDE(3, 10, 12) DECLARE_FIND(4)\n"
      "-0x1.4cf020c49ba5ep+3 5 MOVE_INSIDE(5, 10, 11) MOVE_INSIDE(5, 10, 10) MOVE_INSIDE(5, 10, "
      "11) MOVE_INSIDE(5, 10, 12) DECLARE_FIND(5)\n"
      "-0x1.dccccccccccccp+1 3 MOVE_INSIDE(1, 10, 8) MOVE_INSIDE(0, 10, 14) DECLARE_NONE\n";
  const ObjectSearchModel model(core::Catalog::Default(), core::Shelf{}, table, kPinkBlue);
  EXPECT_EQ(SeededEpisodes(model), before);
  const ObjectSearchModel zeroed(core::Catalog::Default(), core::Shelf{}, WithoutConfusion(table),
                                 kPinkBlue);
  EXPECT_EQ(SeededEpisodes(zeroed), before);
}

// DESPOT in the table-sampled world of a table with confusion: its
// particles carry z, the trace carries P(z = 1) after each look and the
// world's own z, and the same seed gives the same episode.
TEST(ConfusablePose, DespotPlansWithTheLatentAndTracesIt) {
  const ObjectSearchModel model = ConfusableBoxModel(kEpsPb, kEpsYb, 2.0f);
  const std::string first = SeededEpisodes(model);
  EXPECT_EQ(SeededEpisodes(model), first);
  DespotPolicy despot(model, SmallBudget(), 3);
  EpisodeOptions options;
  options.record_trace = true;
  options.step_cap = 8;
  const EpisodeResult r = RunEpisode(model, HiddenTarget(), despot, 12, options);
  ASSERT_EQ(r.first_look.p_confused.size(), 3u);
  ASSERT_EQ(r.first_look.world_confused.size(), 3u);
  EXPECT_GT(r.first_look.p_confused[0], 0.0);  // the box
  EXPECT_LT(r.first_look.p_confused[0], 1.0);
  EXPECT_EQ(r.first_look.p_confused[1], 0.0);  // the cylinder: eps 0
  for (const TraceStep& t : r.trace) {
    if (t.look.outcomes.empty()) continue;
    EXPECT_EQ(t.look.world_confused, r.first_look.world_confused);  // one z per episode
    EXPECT_EQ(t.look.p_confused.size(), 3u);
  }
}

// The belief's posterior over z and over the type is the exact posterior of
// the world the table describes, so over many episodes of that world it is
// calibrated: after three looks at the box (a view, a second view, and a
// repeat of it at a = 2), with its type drawn from the belief's prior and its
// z by the table-sampled world, sum(z - P(z = 1)) lies within four standard
// deviations, sqrt(sum P (1 - P)), in each fifth of [0, 1] and overall, and
// so does sum([pink_blue] - P(pink_blue)). The posterior also knows more than
// the prior (a lower Brier score). A belief that fuses the same readings
// with the wrong eps (0.05 for both boxes) fails the same check.
TEST(ConfusablePose, TheLatentsPosteriorIsCalibratedInTheTablesWorld) {
  const ObjectSearchModel model = ConfusableBoxModel(kEpsPb, kEpsYb, 2.0f);
  const ObjectSearchModel wrong = ConfusableBoxModel(0.05f, 0.05f, 2.0f);
  const std::vector<SearchState> looks = {HiddenBox(2, 1), HiddenBox(2, 3), HiddenBox(3, 3)};
  struct Tally {
    double sum = 0.0, var = 0.0;
    void Add(int truth, double p) {
      sum += truth - p;
      var += p * (1.0 - p);
    }
    bool Calibrated() const { return std::abs(sum) <= 4.0 * std::sqrt(var) + 1e-9; }
  };
  std::array<Tally, 5> z_bins{}, wrong_bins{};
  Tally z_all, wrong_all, type_all;
  double brier_posterior = 0.0, brier_prior = 0.0;
  TableObservationSource source;
  std::mt19937_64 rng(77);
  std::bernoulli_distribution coin(0.5);  // the belief's prior over the box's two types
  const int episodes = 4000;
  std::array<int, 3> outcomes_fused{};
  for (int e = 0; e < episodes; ++e) {
    const bool is_pb = coin(rng);
    source.BeginEpisode();
    TypeBelief belief(model, looks[0]), wrong_belief(wrong, looks[0]);
    for (std::size_t k = 0; k < looks.size(); ++k) {
      SearchState world = looks[k];
      world.objects[0].type = static_cast<std::int8_t>(is_pb ? kPinkBlue : kYellowBlue);
      const StepObservation seen = source.Observe(model, world, static_cast<int>(k), rng);
      std::vector<LookOutcome> outcomes;
      belief.Update(looks[k], seen.readings, &outcomes);
      wrong_belief.Update(looks[k], seen.readings);
      if (outcomes[0] == LookOutcome::kFused || outcomes[0] == LookOutcome::kFusedAgain) {
        ++outcomes_fused[k];
      }
    }
    ASSERT_EQ(source.confused().size(), 3u);
    const int z = source.confused()[0];
    const double p = belief.ConfusedProbability(0), pw = wrong_belief.ConfusedProbability(0);
    z_bins[std::min(4, static_cast<int>(p * 5.0))].Add(z, p);
    wrong_bins[std::min(4, static_cast<int>(pw * 5.0))].Add(z, pw);
    z_all.Add(z, p);
    wrong_all.Add(z, pw);
    type_all.Add(is_pb ? 1 : 0, belief.Probability(0, kPinkBlue));
    const double prior = 0.5 * kEpsPb + 0.5 * kEpsYb;
    brier_posterior += (z - p) * (z - p);
    brier_prior += (z - prior) * (z - prior);
  }
  // Every look fused: two fresh views and a repeat the look model weighs.
  EXPECT_EQ(outcomes_fused, (std::array<int, 3>{episodes, episodes, episodes}));
  for (int b = 0; b < 5; ++b)
    EXPECT_TRUE(z_bins[b].Calibrated()) << "bin " << b << ": " << z_bins[b].sum;
  EXPECT_TRUE(z_all.Calibrated()) << z_all.sum << " against sd " << std::sqrt(z_all.var);
  EXPECT_TRUE(type_all.Calibrated()) << type_all.sum << " against sd " << std::sqrt(type_all.var);
  EXPECT_LT(brier_posterior, 0.9 * brier_prior);
  EXPECT_FALSE(wrong_all.Calibrated())
      << wrong_all.sum << " against sd " << std::sqrt(wrong_all.var);
}

}  // namespace
}  // namespace actsee::planner
