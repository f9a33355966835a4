// The confusable-pose fit (tables/confusable.h) on calibration sets drawn
// here, where the answer is known: each view of type 0 is, with
// probability eps, drawn from the look Dirichlet around the group's mean
// row q, else from the one around its clean row c; the table's row is the
// mixture r = (1 - eps) c + eps q, as a fit of the rows would find it.
#include "tables/confusable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "tables/estimate_table.h"

namespace actsee::tables {
namespace {

constexpr float kA = 30.0f;  // every row's look concentration

// x ~ Dirichlet(a p) over the outcomes (types, then "not seen").
std::vector<double> DrawDirichlet(std::mt19937_64& rng, const std::vector<double>& p, double a) {
  std::vector<double> x(p.size());
  double sum = 0.0;
  for (std::size_t e = 0; e < p.size(); ++e) {
    std::gamma_distribution<double> gamma(a * p[e], 1.0);
    sum += x[e] = p[e] > 0.0 ? gamma(rng) : 0.0;
  }
  for (double& v : x) v /= sum;
  return x;
}

struct World {
  planner::ObservationTable table;
  std::vector<CalibrationCluster> clusters;
};

// Types a and b (one group), 2 theta levels, 2 whole cells. b's rows are
// `b_row` everywhere; a's clean row is `clean` and its weight eps[theta];
// `views` views of each type per (theta, cell 0); cell 1 of a holds
// `a_cell1` (no views; empty: the same row as cell 0). A view whose x sums to 1 on the types is a
// cluster (renormalised as the SVM's output is); one that lands on "not seen" is kept as a cluster
// too, its types' share renormalised.
World MakeWorld(std::uint64_t seed, const std::vector<double>& eps, int views,
                const std::vector<double>& a_cell1 = {}) {
  const std::vector<double> clean = {0.97, 0.02, 0.01}, b_row = {0.02, 0.97, 0.01};
  World w{planner::ObservationTable({"a", "b"}, 2, 2), {}};
  std::vector<std::vector<double>> a_rows(2), q_rows(2);
  for (int h = 0; h < 2; ++h) {
    // r = (1 - e) c + e (r + b) / 2, solved for r.
    const double e = eps[h];
    std::vector<double> r(3), q(3);
    for (int k = 0; k < 3; ++k)
      r[k] = ((1.0 - e) * clean[k] + 0.5 * e * b_row[k]) / (1.0 - 0.5 * e);
    for (int k = 0; k < 3; ++k) q[k] = 0.5 * (r[k] + b_row[k]);
    a_rows[h] = r;
    q_rows[h] = q;
    for (int c = 0; c < 2; ++c) {
      const std::vector<double>& row = c == 0 || a_cell1.empty() ? r : a_cell1;
      w.table.SetRow(
          0, h, c,
          {static_cast<float>(row[0]), static_cast<float>(row[1]),
           static_cast<float>(1.0 - static_cast<float>(row[0]) - static_cast<float>(row[1]))});
      w.table.SetRow(1, h, c, {0.02f, 0.97f, 0.01f});
      w.table.SetConcentration(0, h, c, kA);
      w.table.SetConcentration(1, h, c, kA);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::int64_t scene = 0;
  for (int h = 0; h < 2; ++h) {
    for (int t = 0; t < 2; ++t) {
      for (int i = 0; i < views; ++i) {
        const bool confused = t == 0 && unit(rng) < eps[h];
        const std::vector<double> x = DrawDirichlet(rng,
                                                    t == 1     ? b_row
                                                    : confused ? q_rows[h]
                                                               : clean,
                                                    kA);
        CalibrationCluster c;
        c.true_type = t;
        c.theta_level = h;
        c.cell = 0;
        c.scene_id = scene++;
        c.probabilities = {x[0] / (x[0] + x[1]), x[1] / (x[0] + x[1])};
        w.clusters.push_back(c);
      }
    }
  }
  return w;
}

const std::vector<std::uint8_t> kGroups = {1, 1};

// The standard error of eps at theta 0 is at most sqrt(n eps) / (n hit)
// with n = 4000 views and hit ~ 0.99 (a confused view is far almost
// surely): 0.0035 at eps = 0.05; over seeds 100..129 the estimates' mean is
// 0.0495 and their sd 0.0023, so the tolerance 0.008 is 3.5 sd. A theta of
// eps 0 reads the prior's pull alone, m0 eps_pool / (H + m0) ~ 0.025 * 20 /
// 4000 = 0.000125 (0.00038 at most over those seeds): tolerance 0.002.
TEST(ConfusableFit, RecoversTheWeightOfTheConfusedViews) {
  const World w = MakeWorld(11, {0.05, 0.0}, 4000);
  const ConfusableFit fit = FitConfusableWeights(w.clusters, w.table, kGroups, {});
  EXPECT_NEAR(fit.weights[0], 0.05, 0.008) << "a at theta 0";
  EXPECT_NEAR(fit.weights[1], 0.0, 0.002) << "a at theta 1";
  EXPECT_NEAR(fit.weights[2], 0.0, 0.002) << "b at theta 0";
  EXPECT_NEAR(fit.weights[3], 0.0, 0.002) << "b at theta 1";
  EXPECT_NEAR(fit.pooled[0], 0.025, 0.006);
  EXPECT_EQ(fit.samples[0], 4000u);
  EXPECT_GT(fit.hit[0], 0.9 * 4000);  // the confused row reads b half the time: far
  EXPECT_LT(fit.expected[0], 1.0);    // the row's own Dirichlet: (almost) never far
  EXPECT_EQ(fit.capped, 0);
  // Without the prior, theta 1 is its own: its few far views only.
  ConfusableOptions alone;
  alone.prior = 0.0;
  const ConfusableFit own = FitConfusableWeights(w.clusters, w.table, kGroups, alone);
  EXPECT_LT(own.weights[1], 0.001);
  EXPECT_NEAR(own.weights[0], 0.05, 0.008);
  // The table takes them: SetConfusion's checks pass.
  planner::ObservationTable table = w.table;
  table.SetConfusion(kGroups, fit.weights);
  EXPECT_TRUE(table.has_confusion());
}

TEST(ConfusableFit, PoissonUpperTailAgainstClosedForms) {
  EXPECT_EQ(PoissonUpperTail(0, 3.0), 1.0);
  EXPECT_NEAR(PoissonUpperTail(1, 2.0), 1.0 - std::exp(-2.0), 1e-12);
  EXPECT_NEAR(PoissonUpperTail(3, 0.5), 1.0 - std::exp(-0.5) * (1 + 0.5 + 0.125), 1e-12);
  EXPECT_EQ(PoissonUpperTail(2, 0.0), 0.0);
  EXPECT_LT(PoissonUpperTail(40, 2.0), 1e-30);
  EXPECT_GT(PoissonUpperTail(40, 2.0), 0.0);
  EXPECT_NEAR(PoissonUpperTail(4, 1.0) / PoissonUpperTail(5, 1.0),
              1 + (1.0 / 24) / PoissonUpperTail(5, 1.0) * std::exp(-1.0), 1e-9);
}

// A weight whose far views are not significant is 0. eps 0.003 at theta 0
// over 500 views gives a few far views where the row expects almost none:
// p 0.0045, below 0.05 / 4 (the (t, theta) tested) but not below 0.01 / 4;
// eps 0.05 is significant at either level. alpha = 1 tests nothing.
TEST(ConfusableFit, OnlySignificantFarViewsGiveAWeight) {
  const World w = MakeWorld(16, {0.003, 0.05}, 500);
  const ConfusableFit fit = FitConfusableWeights(w.clusters, w.table, kGroups, {});
  EXPECT_NEAR(fit.p_values[0], PoissonUpperTail(fit.far[0], fit.expected[0]), 1e-15);
  EXPECT_EQ(fit.significant[0], 1) << fit.p_values[0];
  EXPECT_GT(fit.weights[0], 0.0f);
  ConfusableOptions strict;
  strict.alpha = 0.01;
  const ConfusableFit gated = FitConfusableWeights(w.clusters, w.table, kGroups, strict);
  EXPECT_EQ(gated.significant[0], 0) << gated.p_values[0];
  EXPECT_EQ(gated.weights[0], 0.0f);
  EXPECT_EQ(gated.significant[1], 1) << gated.p_values[1];
  EXPECT_NEAR(gated.weights[1], 0.05, 0.02);
  EXPECT_EQ(gated.weights[2], 0.0f);  // b: no far views beyond its row's
  ConfusableOptions untested;
  untested.alpha = 1.0;
  const ConfusableFit all = FitConfusableWeights(w.clusters, w.table, kGroups, untested);
  EXPECT_EQ(all.weights[0], fit.weights[0]);
  ConfusableOptions bad;
  bad.alpha = 0.0;
  EXPECT_FALSE(bad.IsValid(nullptr));
}

TEST(ConfusableFit, DataWithoutConfusionGiveWeightsNearZero) {
  const World w = MakeWorld(12, {0.0, 0.0}, 4000);
  const ConfusableFit fit = FitConfusableWeights(w.clusters, w.table, kGroups, {});
  for (float eps : fit.weights) EXPECT_LT(eps, 0.002);
  // A type in no group gets none, whatever its views.
  const ConfusableFit none = FitConfusableWeights(w.clusters, w.table, {0, 0}, {});
  EXPECT_EQ(none.weights, std::vector<float>(4, 0.0f));
  EXPECT_EQ(none.samples, std::vector<std::uint32_t>(4, 0u));
}

// Cell 1 of a reads b a thousandth of the time, too clear for the group's
// full mean at eps 0.05: its confused row leans toward the row
// (ObservationTable::ConfusedShare), so cell 1 no longer caps eps and cell
// 0's far views still say 0.05; every clean row stays >= 0.
TEST(ConfusableFit, ARowTooClearForTheGroupMeanDoesNotCapTheWeight) {
  const World w = MakeWorld(13, {0.05, 0.0}, 2000, {0.989, 0.001, 0.01});
  const ConfusableFit fit = FitConfusableWeights(w.clusters, w.table, kGroups, {});
  EXPECT_NEAR(fit.weights[0], 0.05, 0.012);
  EXPECT_EQ(fit.capped, 0);
  EXPECT_EQ(fit.caps[0], kMaxConfusableWeight);
  planner::ObservationTable table = w.table;
  table.SetConfusion(kGroups, fit.weights);
  for (int e = 0; e < 3; ++e) {
    const int u = e == 2 ? planner::kNotSeen : e;
    EXPECT_GE(table.LatentProbability(0, 0, 1, u, false), 0.0);
    EXPECT_NEAR((1 - fit.weights[0]) * table.LatentProbability(0, 0, 1, u, false) +
                    fit.weights[0] * table.LatentProbability(0, 0, 1, u, true),
                table.Probability(0, 0, 1, u), 1e-6);
  }
  // Cell 1's confused row reads b at most r(b) / eps, far below the mean's.
  EXPECT_LE(table.LatentProbability(0, 0, 1, 1, true),
            table.Row(0, 0, 1)[1] / fit.weights[0] + 1e-6);
}

// Only clear cells count: with clear_max below a's mass on b (0.044 at
// theta 0), no view does, and eps is 0.
TEST(ConfusableFit, OnlyClearCellsCount) {
  const World w = MakeWorld(14, {0.05, 0.0}, 500);
  ConfusableOptions strict;
  strict.clear_max = 0.03;
  const ConfusableFit fit = FitConfusableWeights(w.clusters, w.table, kGroups, strict);
  EXPECT_EQ(fit.samples[0], 0u);
  EXPECT_EQ(fit.samples[1], 500u);  // a at theta 1 reads b 0.02 of the time: clear
  EXPECT_EQ(fit.weights[0], 0.0f);
}

TEST(ConfusableFit, OptionsOutOfRangeAreRefusedNamingTheField) {
  const World w = MakeWorld(15, {0.0, 0.0}, 10);
  auto message = [&](const ConfusableOptions& o) {
    try {
      FitConfusableWeights(w.clusters, w.table, kGroups, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ConfusableOptions o;
  o.tau = 1.0;
  EXPECT_NE(message(o).find("tau: 1, expected in (0, 1)"), std::string::npos) << message(o);
  o = {};
  o.clear_max = 0.0;
  EXPECT_NE(message(o).find("clear_max: 0, expected in (0, 1]"), std::string::npos);
  o = {};
  o.prior = -1.0;
  EXPECT_NE(message(o).find("prior: -1, expected finite and >= 0"), std::string::npos);
  o = {};
  o.prior = std::nan("");
  EXPECT_NE(message(o).find("prior"), std::string::npos);
  EXPECT_THROW(FitConfusableWeights(w.clusters, w.table, {1}, {}), InputError);
}

TEST(ConfusableFit, GroupsAreTheShapeClassesOfTwoOrMoreTypes) {
  EXPECT_EQ(ConfusionGroupsOf({0, 0, 1, 2, 3, 4}), (std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(ConfusionGroupsOf({0, 1, 2, 1, 0, 3}), (std::vector<std::uint8_t>{1, 2, 0, 2, 1, 0}));
  EXPECT_TRUE(ConfusionGroupsOf({}).empty());
}

// EstimateTable carries the groups and the fitted weights into the table
// (or none with the fit off) and the settings into the provenance.
TEST(ConfusableFit, EstimateTableSetsTheWeightsAndTheirProvenance) {
  const World w = MakeWorld(16, {0.05, 0.0}, 400);
  EstimateOptions options;
  options.cross_validate = false;
  options.confusion_groups = kGroups;
  const TableShape shape(2, 2, 2);
  EstimateReport report;
  const planner::ObservationTable table =
      EstimateTable(w.clusters, {"a", "b"}, shape, options, &report);
  EXPECT_EQ(table.confusion_groups(), kGroups);
  EXPECT_EQ(table.confusable_weights(), report.confusable.weights);
  EXPECT_EQ(table.provenance().at("fit.confusable_method"), "fit");
  EXPECT_EQ(table.provenance().at("fit.confusable_tau"), "0.3");
  EXPECT_EQ(table.provenance().at("fit.confusable_prior"), "20");
  EXPECT_EQ(table.provenance().at("fit.confusable_pooled").rfind("a=", 0), 0u);
  options.confusable.fit = false;
  const planner::ObservationTable off =
      EstimateTable(w.clusters, {"a", "b"}, shape, options, nullptr);
  EXPECT_EQ(off.confusion_groups(), kGroups);
  EXPECT_FALSE(off.has_confusion());
  EXPECT_EQ(off.provenance().at("fit.confusable_method"), "off");
  EXPECT_EQ(off.probabilities(), table.probabilities());
  options.confusion_groups = {1};
  EXPECT_THROW(EstimateTable(w.clusters, {"a", "b"}, shape, options, nullptr), InputError);
}

// The one eps table (tables show, the pipeline's tables-fit summary): a row
// per grouped type with eps at each theta and the pooled eps, both read from
// the table, the capped count from the provenance; "-" where it is absent.
TEST(ConfusableFit, TableTextShowsEachGroupedTypeAndThePooledWeight) {
  planner::ObservationTable table({"a", "b", "c"}, 2, 2);
  EXPECT_EQ(ConfusableTableText(table),
            "confusable poses: no confusion groups (every eps 0: every view is independent "
            "evidence)\n");
  table.SetConfusion({1, 1, 0}, {0.05f, 0.125f, 0.0f, 0.0f, 0.0f, 0.0f});
  const std::string bare = ConfusableTableText(table);
  EXPECT_NE(bare.find("\na                    1  0.0500  0.1250       -\n"), std::string::npos)
      << bare;
  EXPECT_NE(bare.find("\nb                    1  0.0000  0.0000       -\n"), std::string::npos)
      << bare;
  EXPECT_EQ(bare.find("\nc "), std::string::npos) << bare;  // in no group
  EXPECT_EQ(bare.find("capped"), std::string::npos) << bare;
  table.provenance()["fit.confusable_method"] = "fit";
  table.provenance()["fit.confusable_pooled"] = "a=0.0875,b=0";
  table.provenance()["fit.confusable_capped"] = "1";
  const std::string fitted = ConfusableTableText(table);
  EXPECT_NE(fitted.find("th1  pooled\n"), std::string::npos) << fitted;
  EXPECT_NE(fitted.find("\na                    1  0.0500  0.1250  0.0875\n"), std::string::npos)
      << fitted;
  EXPECT_NE(fitted.find("\nb                    1  0.0000  0.0000  0.0000\n"), std::string::npos)
      << fitted;
  EXPECT_NE(fitted.find("\n1 of (type, theta) capped at eps = 0.5\n"), std::string::npos) << fitted;
  table.provenance()["fit.confusable_method"] = "off";
  EXPECT_EQ(ConfusableTableText(table).rfind("confusable poses: fitted with --confusable off", 0),
            0u);
}

}  // namespace
}  // namespace actsee::tables
