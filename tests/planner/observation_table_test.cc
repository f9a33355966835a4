// The observation table's cell axis and "not seen" column, and
// the object-search model's lookup through them: the model's observation
// cell is the one core computes for datagen's labels, its likelihoods and
// draws read the cell's row, "not seen" included.
#include "planner/observation_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/random_scene.h"
#include "core/region_occlusion.h"
#include "planner/object_search.h"
#include "tests/planner/test_world.h"

namespace actsee::planner {
namespace {

using core::CellScheme;
using namespace testing;  // NOLINT: the fixtures' names

// The default catalog's schemes: two-colour types get region cells.
ObservationTable RegionTable() {
  const core::Catalog catalog = core::Catalog::Default();
  std::vector<CellScheme> schemes;
  for (const core::ObjectType& t : catalog.types()) schemes.push_back(core::CellSchemeOf(t));
  return ObservationTable(catalog.Names(), schemes, core::Shelf{}.theta_levels);
}

TEST(ObservationTable, EachTypeHasTheCellsOfItsSchemeAndRowsEndWithNotSeen) {
  const ObservationTable table = RegionTable();
  EXPECT_EQ(table.cells(kPinkBlue), 16);
  EXPECT_EQ(table.cells(kOrange), 10);
  EXPECT_EQ(table.row_size(), 7);
  EXPECT_EQ(table.num_rows(), 10u * (2 * 16 + 4 * 10));
  // Rows follow one another per type, theta, cell (the file's order).
  EXPECT_EQ(table.RowIndex(kYellowBlue, 0, 0), 160u);
  EXPECT_EQ(table.RowIndex(kOrange, 1, 3), 320u + 13u);
  EXPECT_NEAR(table.Probability(kOrange, 0, 9, kGreen), 1.0 / 6, 1e-7);
  EXPECT_EQ(table.NotSeenProbability(kOrange, 0, 9), 0.0);
}

TEST(ObservationTable, SetRowNeedsTheNotSeenEntryAndSampleCanReturnNotSeen) {
  ObservationTable table = RegionTable();
  EXPECT_THROW(table.SetRow(kPinkBlue, 2, 15, std::vector<float>(6, 1.0f / 6)), InputError);
  EXPECT_THROW(table.SetRow(kPinkBlue, 2, 15, {0.5f, 0.5f, 0, 0, 0, 0, 0.5f}), InputError);
  table.SetRow(kPinkBlue, 2, 15, {0.25f, 0.25f, 0, 0, 0, 0, 0.5f});
  EXPECT_EQ(table.NotSeenProbability(kPinkBlue, 2, 15), 0.5);
  EXPECT_EQ(table.Probability(kPinkBlue, 2, 15, kNotSeen), 0.5);
  EXPECT_EQ(table.Sample(kPinkBlue, 2, 15, 0.1), kPinkBlue);
  EXPECT_EQ(table.Sample(kPinkBlue, 2, 15, 0.3), kYellowBlue);
  EXPECT_EQ(table.Sample(kPinkBlue, 2, 15, 0.75), kNotSeen);
  EXPECT_EQ(table.Sample(kPinkBlue, 2, 15, 0.9999999), kNotSeen);
}

// The two boxes as one confusion group, with clear rows at theta 3 cell 0.
ObservationTable ConfusableBoxes(float eps) {
  ObservationTable table = RegionTable();
  table.SetRow(kPinkBlue, 3, 0, {0.85f, 0.05f, 0, 0, 0, 0, 0.1f});
  table.SetRow(kYellowBlue, 3, 0, {0.15f, 0.75f, 0, 0, 0, 0, 0.1f});
  std::vector<std::uint8_t> groups(table.num_types(), 0);
  groups[kPinkBlue] = groups[kYellowBlue] = 1;
  std::vector<float> weights(static_cast<std::size_t>(table.num_types()) * table.theta_levels(),
                             0.0f);
  weights[kPinkBlue * table.theta_levels() + 3] = eps;
  table.SetConfusion(groups, weights);
  return table;
}

TEST(ObservationTable, TheConfusablePoseMixesBackToTheRowAndTheConfusedRowIsTheGroupMean) {
  const float eps = 0.1f;
  const ObservationTable table = ConfusableBoxes(eps);
  EXPECT_TRUE(table.has_confusion());
  EXPECT_EQ(table.ConfusionGroup(kPinkBlue), 1);
  EXPECT_EQ(table.ConfusionGroup(kOrange), 0);
  EXPECT_FLOAT_EQ(table.ConfusableWeight(kPinkBlue, 3), eps);
  for (int u : {kPinkBlue, kYellowBlue, kNotSeen}) {
    const double q = table.LatentProbability(kPinkBlue, 3, 0, u, true);
    const double c = table.LatentProbability(kPinkBlue, 3, 0, u, false);
    EXPECT_NEAR((1 - eps) * c + eps * q, table.Probability(kPinkBlue, 3, 0, u), 1e-7) << u;
    EXPECT_NEAR(
        q, 0.5 * (table.Probability(kPinkBlue, 3, 0, u) + table.Probability(kYellowBlue, 3, 0, u)),
        1e-7)
        << u;
  }
  // The clean pink_blue reads yellow_blue less often than the row says.
  EXPECT_NEAR(table.LatentProbability(kPinkBlue, 3, 0, kYellowBlue, false),
              (0.05 - 0.1 * 0.4) / 0.9, 1e-7);
  // Where eps is 0 (yellow_blue, and pink_blue at other levels) both poses
  // read the row itself, as Sample does.
  EXPECT_EQ(table.LatentProbability(kYellowBlue, 3, 0, kPinkBlue, true),
            table.Probability(kYellowBlue, 3, 0, kPinkBlue));
  EXPECT_EQ(table.LatentProbability(kPinkBlue, 4, 0, kPinkBlue, true),
            table.Probability(kPinkBlue, 4, 0, kPinkBlue));
  for (double u = 0.0; u < 1.0; u += 0.01) {
    EXPECT_EQ(table.SampleLatent(kYellowBlue, 3, 0, true, u), table.Sample(kYellowBlue, 3, 0, u));
  }
  // The confused pink_blue draws pink_blue below q 0.5, then yellow_blue (0.4).
  EXPECT_EQ(table.SampleLatent(kPinkBlue, 3, 0, true, 0.49), kPinkBlue);
  EXPECT_EQ(table.SampleLatent(kPinkBlue, 3, 0, true, 0.51), kYellowBlue);
  EXPECT_EQ(table.SampleLatent(kPinkBlue, 3, 0, false, 0.95), kNotSeen);
}

TEST(ObservationTable, WhereTheRowIsTooClearTheConfusedRowLeansTowardIt) {
  // eps 0.2: the full group mean would need c(yellow_blue) = (0.05 - 0.2 *
  // 0.4) / 0.8 < 0. lambda = 0.8 * 0.05 / (0.2 * 0.35) = 4/7 brings the
  // clean row's yellow_blue to 0; the mixture is still r.
  const float eps = 0.2f;
  const ObservationTable table = ConfusableBoxes(eps);
  const double lambda = (1 - eps) * 0.05 / (eps * (0.4 - 0.05));
  EXPECT_NEAR(table.LatentProbability(kPinkBlue, 3, 0, kYellowBlue, false), 0.0, 1e-7);
  EXPECT_NEAR(table.LatentProbability(kPinkBlue, 3, 0, kYellowBlue, true),
              lambda * 0.4 + (1 - lambda) * 0.05, 1e-7);
  EXPECT_NEAR(table.LatentProbability(kPinkBlue, 3, 0, kPinkBlue, true),
              lambda * 0.5 + (1 - lambda) * 0.85, 1e-7);
  for (int u : {kPinkBlue, kYellowBlue, kNotSeen}) {
    EXPECT_NEAR((1 - eps) * table.LatentProbability(kPinkBlue, 3, 0, u, false) +
                    eps * table.LatentProbability(kPinkBlue, 3, 0, u, true),
                table.Probability(kPinkBlue, 3, 0, u), 1e-7)
        << u;
    EXPECT_GE(table.LatentProbability(kPinkBlue, 3, 0, u, false), 0.0) << u;
  }
  const float row[3] = {0.9f, 0.1f, 0.0f};
  const double mean[3] = {0.5, 0.5, 0.0};
  EXPECT_EQ(ObservationTable::ConfusedShare(row, mean, 3, 0.0), 1.0);
  EXPECT_EQ(ObservationTable::ConfusedShare(row, mean, 3, 0.1), 1.0);  // 0.1 * 0.4 < 0.9 * 0.1
  EXPECT_NEAR(ObservationTable::ConfusedShare(row, mean, 3, 0.5), 0.5 * 0.1 / (0.5 * 0.4), 1e-7);
}

TEST(ObservationTable, SetConfusionRefusesWeightsOutOfRangeAndGroupsThatCannotHoldThem) {
  EXPECT_THROW(ConfusableBoxes(1.0f), InputError);
  EXPECT_THROW(ConfusableBoxes(-0.01f), InputError);
  EXPECT_THROW(ConfusableBoxes(std::nanf("")), InputError);
  ObservationTable table = RegionTable();
  std::vector<std::uint8_t> groups(table.num_types(), 0);
  std::vector<float> weights(static_cast<std::size_t>(table.num_types()) * table.theta_levels(),
                             0.0f);
  weights[kOrange * table.theta_levels()] = 0.01f;
  EXPECT_THROW(table.SetConfusion(groups, weights), InputError);  // orange has no group
  groups[kOrange] = 2;
  EXPECT_THROW(table.SetConfusion(groups, weights), InputError);  // a group of one
  groups[kPinkBlue] = 2;
  EXPECT_THROW(table.SetConfusion(groups, weights), InputError);  // schemes differ
  EXPECT_THROW(table.SetConfusion(groups, {}), InputError);
  groups.assign(table.num_types(), 0);
  weights.assign(weights.size(), 0.0f);
  table.SetConfusion(groups, weights);
  EXPECT_FALSE(table.has_confusion());
}

TEST(ObjectSearchModel, ObservationCellIsTheCellCoreComputesForDatagensLabels) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const ObjectSearchModel model(catalog, shelf, RegionTable(), kPinkBlue);
  int region_cells = 0, nonzero = 0;
  for (int index = 0; index < 300; ++index) {
    const core::Scene scene = core::RandomScene(catalog, shelf, 77, index);
    const SearchState s = model.FromScene(scene);
    const auto truth = core::RegionOcclusions(scene, catalog, shelf);
    for (int o = 0; o < s.num_objects; ++o) {
      const int type = scene.objects[o].type;
      const CellScheme scheme = core::CellSchemeOf(catalog.type(type));
      ASSERT_EQ(model.ObservationCell(s, o, type), core::ObservationCell(scheme, truth[o]))
          << "scene " << index << " object " << o;
      region_cells += scheme == CellScheme::kRegions;
      nonzero += model.ObservationCell(s, o, type) != 0;
    }
  }
  EXPECT_GT(region_cells, 100);
  EXPECT_GT(nonzero, 100);
}

TEST(ObjectSearchModel, LikelihoodAndDrawsReadTheCellsRowWithNotSeen) {
  const core::Catalog catalog = core::Catalog::Default();
  ObservationTable table = RegionTable();
  // A pink_blue turned a quarter (theta level 3, 108 degrees) alone: its
  // pink half in front, its blue half mostly hidden behind it.
  const SearchState s = MakeState({{kPinkBlue, {4, 10, 3}}});
  const ObjectSearchModel probe(catalog, core::Shelf{}, table, kPinkBlue);
  const int cell = probe.ObservationCell(s, 0, kPinkBlue);
  EXPECT_EQ(core::CellLevels(CellScheme::kRegions, cell)[0], 0);  // pink: visible
  EXPECT_GE(core::CellLevels(CellScheme::kRegions, cell)[1], 2);  // blue: self-occluded
  table.SetRow(kPinkBlue, 3, cell, {0.0f, 0.0f, 0, 0, 0, 0, 1.0f});
  table.SetRow(kYellowBlue, 3, cell, {0.0f, 0.75f, 0, 0, 0, 0, 0.25f});
  const ObjectSearchModel model(catalog, core::Shelf{}, table, kPinkBlue);
  EXPECT_EQ(model.TypeLikelihood(s, 0, kPinkBlue, kNotSeen), 1.0);
  EXPECT_EQ(model.TypeLikelihood(s, 0, kYellowBlue, kNotSeen), 0.25);
  EXPECT_EQ(model.TypeLikelihood(s, 0, kYellowBlue, kYellowBlue), 0.75);
  EXPECT_EQ(model.SampleObservedTypes(s, {0.5}), std::vector<int>{kNotSeen});
  // DESPOT's generative model draws it too, and weighs what it drew.
  SearchState next = s;
  const StepResult r = model.Step(next, 12345, MoveInside(0, 4, 12));
  EXPECT_GT(model.ObservationProbability(next, MoveInside(0, 4, 12), r.observation), 0.0);
}

TEST(ObjectSearchModel, RefusesATableWithMoreTypesThanAReadingCodeHolds) {
  core::Catalog base = core::Catalog::Default();
  std::vector<core::ObjectType> types = base.types();
  for (int i = 0; types.size() < 15; ++i) {
    core::ObjectType extra = types[2];
    extra.name = "block_" + std::to_string(i);
    types.push_back(extra);
  }
  const core::Catalog catalog(types);
  const core::Shelf shelf;
  EXPECT_THROW(
      ObjectSearchModel(catalog, shelf, MakeSyntheticTable(catalog, shelf.theta_levels), 0),
      InputError);
}

}  // namespace
}  // namespace actsee::planner
