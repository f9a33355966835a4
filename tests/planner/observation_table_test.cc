// The observation table's cell axis and "not seen" column, and
// the object-search model's lookup through them: the model's observation
// cell is the one core computes for datagen's labels, its likelihoods and
// draws read the cell's row, "not seen" included.
#include "planner/observation_table.h"

#include <gtest/gtest.h>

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
