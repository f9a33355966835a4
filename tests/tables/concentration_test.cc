// The look concentration fit (tables/concentration.h): it recovers the a of
// vectors drawn from Dirichlet(a m), shrinks a row of few samples toward
// its type's pool, clamps to [0, max], gives rows of identical vectors the
// documented values, leaves merged clusters out, and EstimateTable stores
// it in the table with its settings in the provenance; and the estimate
// from repeated looks at one view (EstimateConcentrationFromPairs) recovers
// the views' a where the across-view fit, which counts each look's own
// noise as the views' spread, is biased low.
#include "tables/concentration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "planner/synthetic_table.h"
#include "tables/estimate_table.h"
#include "tables/synthetic_table.h"

namespace actsee::tables {
namespace {

// A draw from Dirichlet(a m) over the types (m sums to 1, no "not seen").
std::vector<double> DrawDirichlet(double a, const std::vector<double>& m, std::mt19937_64& rng) {
  std::vector<double> x(m.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < m.size(); ++j) {
    std::gamma_distribution<double> gamma(a * m[j], 1.0);
    sum += x[j] = gamma(rng);
  }
  for (double& v : x) v /= sum;
  return x;
}

CalibrationCluster Cluster(int type, int cell, std::vector<double> probabilities) {
  CalibrationCluster c;
  c.true_type = type;
  c.cell = cell;
  c.probabilities = std::move(probabilities);
  return c;
}

CalibrationCluster Missed(int type, int cell) {
  CalibrationCluster c;
  c.true_type = type;
  c.cell = cell;
  c.missed = true;
  return c;
}

void AddDirichlet(std::vector<CalibrationCluster>* clusters, int type, int cell, int n, double a,
                  const std::vector<double>& m, std::mt19937_64& rng) {
  for (int i = 0; i < n; ++i) clusters->push_back(Cluster(type, cell, DrawDirichlet(a, m, rng)));
}

// a of a row from its own moments alone: 1/(a + 1) = S / Q.
double OwnConcentration(const RowSpread& s) { return s.room / s.spread - 1.0; }

TEST(ConcentrationTest, RecoversTheConcentrationOfDirichletVectors) {
  // Two types of one row each (one theta level, one cell), 4000 vectors
  // each, a = 5 and a = 50. Over 400 seeded repetitions the estimate's
  // standard deviation was 2.1% of a (a = 5) and 1.7% (a = 50) at 4000
  // samples: 10% is about 5 standard deviations.
  const TableShape shape(3, 1, 1);
  std::mt19937_64 rng(20261224);
  std::vector<CalibrationCluster> clusters;
  AddDirichlet(&clusters, 0, 0, 4000, 5.0, {0.7, 0.2, 0.1}, rng);
  AddDirichlet(&clusters, 1, 0, 4000, 50.0, {0.1, 0.6, 0.3}, rng);
  ValidateClusters(clusters, shape);
  const ConcentrationFit fit = FitConcentrations(clusters, shape, {});
  EXPECT_NEAR(fit.concentrations[0], 5.0, 0.5);
  EXPECT_NEAR(fit.concentrations[1], 50.0, 5.0);
  // One row per type: the pool is the row, so shrinking leaves it.
  EXPECT_NEAR(fit.pooled[0], fit.concentrations[0], 1e-9 * fit.pooled[0]);
  EXPECT_NEAR(fit.pooled[1], fit.concentrations[1], 1e-9 * fit.pooled[1]);
  EXPECT_EQ(fit.rows[0].samples, 4000u);
  // A type without samples has no spread information: the default.
  EXPECT_FALSE(fit.informed[2]);
  EXPECT_EQ(fit.concentrations[2], 0.0);
  ConcentrationOptions other;
  other.default_value = 7.0;
  EXPECT_EQ(FitConcentrations(clusters, shape, other).concentrations[2], 7.0);
  // The same samples give the same numbers, bit for bit.
  EXPECT_EQ(FitConcentrations(clusters, shape, {}).concentrations, fit.concentrations);
}

TEST(ConcentrationTest, ARowOfFewSamplesIsShrunkTowardItsTypesPool) {
  // One type, three cells: cell 0 of 4000 vectors at a = 5 (the pool), cell
  // 1 of 4 vectors at a = 200, cell 2 of one vector.
  const TableShape shape(2, 1, 4);
  std::mt19937_64 rng(5);
  const std::vector<double> m = {0.6, 0.4};
  std::vector<CalibrationCluster> clusters;
  AddDirichlet(&clusters, 0, 0, 4000, 5.0, m, rng);
  AddDirichlet(&clusters, 0, 1, 4, 200.0, m, rng);
  AddDirichlet(&clusters, 0, 2, 1, 200.0, m, rng);
  const ConcentrationFit fit = FitConcentrations(clusters, shape, {});
  const double own = OwnConcentration(fit.rows[1]);
  const double pooled = fit.pooled[0];
  ASSERT_GT(own, 2.0 * pooled) << "the 4 vectors should spread much less than the pool";
  EXPECT_NEAR(pooled, 5.0, 0.5);
  // 3 degrees of freedom against the prior's 5: between the two, nearer
  // the pool.
  EXPECT_GT(fit.concentrations[1], pooled);
  EXPECT_LT(fit.concentrations[1], own);
  EXPECT_LT(fit.concentrations[1] - pooled, own - fit.concentrations[1]);
  // The large row hardly moves: 3999 degrees of freedom against 5.
  EXPECT_NEAR(fit.concentrations[0], OwnConcentration(fit.rows[0]), 0.01 * pooled);
  // Fewer than 2 samples (cell 2), or none (cell 3): the pool's a.
  EXPECT_EQ(fit.concentrations[2], pooled);
  EXPECT_EQ(fit.concentrations[3], pooled);
  // No prior: the row's own (here above the default max); a prior of a
  // million samples: the pool's.
  ConcentrationOptions none;
  none.prior_samples = 0.0;
  none.max = 1e6;
  EXPECT_NEAR(FitConcentrations(clusters, shape, none).concentrations[1], own, 1e-9 * own);
  ConcentrationOptions strong;
  strong.prior_samples = 1e6;
  EXPECT_NEAR(FitConcentrations(clusters, shape, strong).concentrations[1], pooled, 0.01 * pooled);
}

TEST(ConcentrationTest, IsClampedToZeroAndMax) {
  const TableShape shape(2, 1, 3);
  std::vector<CalibrationCluster> clusters;
  // Cell 0: one-hot readings and missed objects, the simplex's vertices:
  // as spread as a vector can be, a = 0.
  for (int i = 0; i < 30; ++i) {
    clusters.push_back(i % 3 == 0   ? Missed(0, 0)
                       : i % 3 == 1 ? Cluster(0, 0, {1.0, 0.0})
                                    : Cluster(0, 0, {0.0, 1.0}));
  }
  // Cell 1: vectors spread as Dirichlet(1e5 m): a far above the max.
  std::mt19937_64 rng(9);
  AddDirichlet(&clusters, 0, 1, 4000, 1e5, {0.5, 0.5}, rng);
  ConcentrationOptions none;
  none.prior_samples = 0.0;
  const ConcentrationFit fit = FitConcentrations(clusters, shape, none);
  EXPECT_EQ(fit.concentrations[0], 0.0);
  EXPECT_GT(OwnConcentration(fit.rows[1]), 2000.0);
  EXPECT_EQ(fit.concentrations[1], 1000.0);
  none.max = 300.0;
  EXPECT_EQ(FitConcentrations(clusters, shape, none).concentrations[1], 300.0);
  // One-hot simulated calibration (tables/synthetic_table.h) is a = 0 in
  // every row that has two samples.
  const ObservationTable truth =
      planner::MakeSyntheticTable(core::Catalog::Default(), core::Shelf{}.theta_levels);
  std::mt19937_64 rng2(3);
  const std::vector<CalibrationCluster> one_hot = SimulateCalibration(truth, 20, false, 10, rng2);
  const TableShape truth_shape(truth.schemes(), truth.theta_levels(), truth.whole_levels(),
                               truth.region_levels());
  const ConcentrationFit vertices = FitConcentrations(one_hot, truth_shape, {});
  for (std::size_t r = 0; r < truth.num_rows(); ++r) {
    if (vertices.rows[r].room > 0.0) {
      EXPECT_EQ(vertices.concentrations[r], 0.0) << r;
    }
  }
}

TEST(ConcentrationTest, RowsOfIdenticalVectors) {
  const TableShape shape(2, 1, 3);
  std::vector<CalibrationCluster> clusters;
  // Type 0, cell 0: the same vector 50 times: no spread, every look an
  // independent reading: a = max, and so is the type's pool.
  for (int i = 0; i < 50; ++i) clusters.push_back(Cluster(0, 0, {0.7, 0.3}));
  // Type 1, cell 0: 50 missed objects, the same vertex: no room to spread,
  // no information; the type has nothing else: the default.
  for (int i = 0; i < 50; ++i) clusters.push_back(Missed(1, 0));
  ConcentrationFit fit = FitConcentrations(clusters, shape, {});
  EXPECT_LT(fit.rows[0].spread, 1e-20);  // 0 but for the rounding of the mean
  EXPECT_EQ(fit.concentrations[0], 1000.0);
  EXPECT_EQ(fit.pooled[0], 1000.0);
  EXPECT_TRUE(fit.informed[0]);
  EXPECT_FALSE(fit.informed[1]);
  EXPECT_EQ(fit.concentrations[shape.RowIndex(1, 0, 0)], 0.0);
  // Once another row of type 1 spreads, the vertex row takes the pool.
  std::mt19937_64 rng(2);
  AddDirichlet(&clusters, 1, 1, 2000, 8.0, {0.5, 0.5}, rng);
  fit = FitConcentrations(clusters, shape, {});
  EXPECT_TRUE(fit.informed[1]);
  EXPECT_NEAR(fit.pooled[1], 8.0, 0.8);
  EXPECT_NEAR(fit.concentrations[shape.RowIndex(1, 0, 0)], fit.pooled[1], 1e-9 * fit.pooled[1]);
}

TEST(ConcentrationTest, MergedClustersAreLeftOutAndOptionsAreChecked) {
  const TableShape shape(2, 1, 1);
  std::mt19937_64 rng(4);
  std::vector<CalibrationCluster> clusters;
  AddDirichlet(&clusters, 0, 0, 500, 5.0, {0.5, 0.5}, rng);
  const ConcentrationFit before = FitConcentrations(clusters, shape, {});
  CalibrationCluster merged = Cluster(0, 0, {1.0, 0.0});
  merged.merged = true;
  clusters.push_back(merged);
  const ConcentrationFit after = FitConcentrations(clusters, shape, {});
  EXPECT_EQ(after.concentrations, before.concentrations);
  EXPECT_EQ(after.rows[0].samples, 500u);

  auto message = [&](const ConcentrationOptions& o) {
    try {
      FitConcentrations(clusters, shape, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ConcentrationOptions o;
  o.prior_samples = -1.0;
  EXPECT_NE(message(o).find("prior_samples: -1"), std::string::npos) << message(o);
  o = ConcentrationOptions();
  o.max = std::nan("");
  EXPECT_NE(message(o).find("max: nan"), std::string::npos) << message(o);
  o = ConcentrationOptions();
  o.default_value = 2000.0;
  EXPECT_NE(message(o).find("default_value: 2000"), std::string::npos) << message(o);
}

TEST(ConcentrationTest, EstimateTableStoresItAndRecordsItsSettings) {
  const TableShape shape(2, 2, 2);
  std::mt19937_64 rng(8);
  std::vector<CalibrationCluster> clusters;
  for (int h = 0; h < 2; ++h) {
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 300; ++i) {
        CalibrationCluster x = Cluster(0, c, DrawDirichlet(3.0 + 20.0 * c, {0.8, 0.2}, rng));
        x.theta_level = h;
        x.scene_id = i % 7;
        clusters.push_back(x);
        CalibrationCluster y = i % 10 == 0 ? Missed(1, c) : Cluster(1, c, {0.1, 0.9});
        y.theta_level = h;
        y.scene_id = i % 7;
        clusters.push_back(y);
      }
    }
  }
  EstimateOptions options;
  options.cross_validate = false;
  options.concentration.prior_samples = 3.0;
  EstimateReport report;
  const ObservationTable table = EstimateTable(clusters, {"a", "b"}, shape, options, &report);
  const ConcentrationFit fit = FitConcentrations(clusters, shape, options.concentration);
  ASSERT_EQ(table.concentrations().size(), fit.concentrations.size());
  for (std::size_t r = 0; r < fit.concentrations.size(); ++r) {
    EXPECT_EQ(table.concentrations()[r], static_cast<float>(fit.concentrations[r])) << r;
  }
  EXPECT_EQ(report.concentration.concentrations, fit.concentrations);
  EXPECT_GT(table.Concentration(0, 1, 1), table.Concentration(0, 1, 0));  // 23 against 3
  EXPECT_EQ(table.provenance().at("fit.concentration_prior_samples"), "3");
  EXPECT_EQ(table.provenance().at("fit.concentration_max"), "1000");
  EXPECT_EQ(table.provenance().at("fit.concentration_default"), "0");
  const std::string pooled = table.provenance().at("fit.concentration_pooled");
  EXPECT_EQ(pooled.rfind("a=", 0), 0u) << pooled;
  EXPECT_NE(pooled.find(",b="), std::string::npos) << pooled;
}

// Repeated views of one row: each view's vector p ~ Dirichlet(a m) over the
// types, and `looks` looks at it, each Dirichlet(noise p) around it (a
// fresh render's sensor noise). Look 1 of each view also as a calibration
// sample (one render per scene, as the calibration set holds them).
void AddRepeated(std::vector<RepeatedView>* views, std::vector<CalibrationCluster>* look1, int type,
                 int cell, int n, int looks, double a, double noise, const std::vector<double>& m,
                 std::mt19937_64& rng) {
  for (int i = 0; i < n; ++i) {
    const std::vector<double> p = DrawDirichlet(a, m, rng);
    RepeatedView v;
    v.true_type = type;
    v.cell = cell;
    for (int l = 0; l < looks; ++l) {
      const std::vector<double> x = DrawDirichlet(noise, p, rng);
      if (l == 0 && look1 != nullptr) look1->push_back(Cluster(type, cell, x));
      v.looks.insert(v.looks.end(), x.begin(), x.end());
      v.looks.push_back(0.0);  // "not seen"
    }
    views->push_back(std::move(v));
  }
}

TEST(PairConcentrationTest, RecoversTheViewsConcentrationWhereTheAcrossViewFitIsBiasedLow) {
  // a = 4 between views, each look Dirichlet(8 p) around its view: the
  // across-view spread of single looks is 1/(a_x + 1) = (8/(a + 1) + 1)/9,
  // a_x = 2.46; two looks share only the view, E[x . x'] = E||p||^2, so the
  // pairs give a. Over 60 seeded repetitions at 4000 views the pair
  // estimate's standard deviation was 0.096, the across-view one's 0.044:
  // the tolerances are about 5 of them.
  const TableShape shape(3, 1, 1);
  const std::vector<double> m = {0.6, 0.3, 0.1};
  std::mt19937_64 rng(20261224);
  std::vector<RepeatedView> views;
  std::vector<CalibrationCluster> look1;
  AddRepeated(&views, &look1, 0, 0, 4000, 2, 4.0, 8.0, m, rng);
  const ConcentrationFit pairs = EstimateConcentrationFromPairs(views, shape, {});
  const ConcentrationFit across = FitConcentrations(look1, shape, {});
  EXPECT_NEAR(pairs.concentrations[0], 4.0, 0.5);
  EXPECT_NEAR(pairs.pooled[0], pairs.concentrations[0], 1e-9);
  EXPECT_NEAR(across.concentrations[0], 2.4615, 0.25);
  EXPECT_EQ(pairs.rows[0].samples, 4000u);
  // ||m||^2 = 0.46: room = 1 - M within a few standard errors.
  EXPECT_NEAR(pairs.rows[0].room, 1.0 - 0.46, 0.01);
  // Other types have no views: no information, the default.
  EXPECT_FALSE(pairs.informed[1]);
  EXPECT_EQ(pairs.concentrations[shape.RowIndex(1, 0, 0)], 0.0);
  // Three looks a view (all three pairs) estimate the same a.
  std::vector<RepeatedView> three;
  AddRepeated(&three, nullptr, 0, 0, 4000, 3, 4.0, 8.0, m, rng);
  EXPECT_NEAR(EstimateConcentrationFromPairs(three, shape, {}).concentrations[0], 4.0, 0.5);
  // The same views give the same numbers, bit for bit.
  EXPECT_EQ(EstimateConcentrationFromPairs(views, shape, {}).concentrations, pairs.concentrations);
}

TEST(PairConcentrationTest, NoiseAloneIsNoCorrelationAndSharedReadingsAreFull) {
  const TableShape shape(2, 1, 2);
  std::mt19937_64 rng(7);
  std::vector<RepeatedView> views;
  std::vector<CalibrationCluster> look1;
  // Cell 0: every view the same (a = infinity), the looks spread by noise
  // alone (Dirichlet(6 m)): the across-view fit reads the noise as a = 6;
  // the pairs see no correlation: a far above the clamp (1000).
  AddRepeated(&views, &look1, 0, 0, 3000, 2, 1e12, 6.0, {0.5, 0.5}, rng);
  // Cell 1: one-hot views, both looks the view's vertex: every second look
  // repeats the first, a = 0.
  for (int i = 0; i < 40; ++i) {
    RepeatedView v;
    v.cell = 1;
    v.looks = i % 2 == 0 ? std::vector<double>{1, 0, 0, 1, 0, 0}
                         : std::vector<double>{0, 0, 1, 0, 0, 1};  // "not seen" twice
    views.push_back(v);
  }
  ConcentrationOptions none;
  none.prior_samples = 0.0;
  const ConcentrationFit pairs = EstimateConcentrationFromPairs(views, shape, none);
  const ConcentrationFit across = FitConcentrations(look1, shape, none);
  EXPECT_NEAR(across.concentrations[0], 6.0, 0.6);
  EXPECT_LT(std::abs(pairs.rows[0].spread), 0.01 * pairs.rows[0].room);
  EXPECT_GT(pairs.concentrations[0], 100.0);
  EXPECT_NEAR(pairs.concentrations[1], 0.0, 1e-9);
}

TEST(PairConcentrationTest, MomentsByHandAndBadViews) {
  // Two views of one row: looks (.5, .5, 0), (1, 0, 0) and (0, 1, 0),
  // (0, .5, .5). P = (0.5 + 0.5) / 2; the look means (.75, .25, 0) and
  // (0, .75, .25), M = their dot product 0.1875: spread 0.3125, room 0.8125.
  const TableShape shape(2, 1, 1);
  std::vector<RepeatedView> views(2);
  views[0].looks = {0.5, 0.5, 0.0, 1.0, 0.0, 0.0};
  views[1].looks = {0.0, 1.0, 0.0, 0.0, 0.5, 0.5};
  const std::vector<RowSpread> rows = RowPairSpreads(views, shape);
  EXPECT_EQ(rows[0].samples, 2u);
  EXPECT_NEAR(rows[0].spread, 0.3125, 1e-12);
  EXPECT_NEAR(rows[0].room, 0.8125, 1e-12);
  ConcentrationOptions none;
  none.prior_samples = 0.0;
  EXPECT_NEAR(EstimateConcentrationFromPairs(views, shape, none).concentrations[0],
              0.8125 / 0.3125 - 1.0, 1e-9);

  auto message = [&](const std::vector<RepeatedView>& v) {
    try {
      EstimateConcentrationFromPairs(v, shape, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::vector<RepeatedView> bad = views;
  bad[1].looks.resize(3);  // one look
  EXPECT_NE(message(bad).find("view 1: looks: 3 values"), std::string::npos) << message(bad);
  bad = views;
  bad[0].looks.push_back(0.0);
  EXPECT_NE(message(bad).find("view 0: looks: 7 values"), std::string::npos) << message(bad);
  bad = views;
  bad[1].cell = 1;
  EXPECT_NE(message(bad).find("view 1: cell 1 out of range"), std::string::npos) << message(bad);
  bad = views;
  bad[0].looks[2] = std::nan("");
  EXPECT_NE(message(bad).find("view 0: looks: value nan"), std::string::npos) << message(bad);
  ConcentrationOptions o;
  o.max = -1.0;
  EXPECT_THROW(EstimateConcentrationFromPairs(views, shape, o), InputError);
}

}  // namespace
}  // namespace actsee::tables
