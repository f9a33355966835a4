// Table differences against values worked out by hand.
#include "tables/table_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"

namespace actsee::tables {
namespace {

TEST(TableCompareTest, IdenticalTablesDifferByNothing) {
  const ObservationTable a({"x", "y"}, 2, 2);
  const TableDifference d = CompareTables(a, a);
  EXPECT_EQ(d.overall.max_abs, 0.0);
  EXPECT_EQ(d.overall.mean_abs, 0.0);
  EXPECT_EQ(d.overall.mean_kl, 0.0);
  ASSERT_EQ(d.per_type.size(), 2u);
  EXPECT_EQ(d.per_type[1].type_name, "y");
}

TEST(TableCompareTest, OneChangedRowGivesTheHandComputedNumbers) {
  const ObservationTable a({"x", "y"}, 1, 2);
  ObservationTable b = a;
  b.SetRow(1, 0, 1, {0.25f, 0.75f, 0.0f});
  const TableDifference d = CompareTables(a, b);
  EXPECT_DOUBLE_EQ(d.per_type[0].max_abs, 0.0);
  EXPECT_DOUBLE_EQ(d.per_type[1].max_abs, 0.25);
  // Type y: 2 rows x 3 outcomes (x, y, not seen), two of them off by 0.25.
  EXPECT_DOUBLE_EQ(d.per_type[1].mean_abs, 0.5 / 6);
  const double kl = 0.5 * std::log(0.5 / 0.25) + 0.5 * std::log(0.5 / 0.75);
  EXPECT_NEAR(d.per_type[1].mean_kl, kl / 2.0, 1e-7);
  EXPECT_NEAR(d.overall.mean_kl, kl / 4.0, 1e-7);
  EXPECT_DOUBLE_EQ(d.overall.mean_abs, 0.5 / 12);
  // "Not seen" is an outcome like the others.
  ObservationTable c = a;
  c.SetRow(0, 0, 0, {0.25f, 0.25f, 0.5f});
  EXPECT_DOUBLE_EQ(CompareTables(a, c).per_type[0].max_abs, 0.5);
}

TEST(TableCompareTest, RefusesTablesOfDifferentShapeOrTypes) {
  using T = ObservationTable;
  using core::CellScheme;
  EXPECT_THROW(CompareTables(T({"x", "y"}, 1, 2), T({"x", "y"}, 2, 2)), InputError);
  EXPECT_THROW(CompareTables(T({"x", "y"}, 1, 2), T({"x", "z"}, 1, 2)), InputError);
  EXPECT_THROW(CompareTables(T({"x", "y"}, 1, 4),
                             T({"x", "y"}, {CellScheme::kWhole, CellScheme::kRegions}, 1, 4, 2)),
               InputError);
}

// The refusal names the two tables, and which one holds what.
TEST(TableCompareTest, RefusalNamesBothTables) {
  using T = ObservationTable;
  using core::CellScheme;
  const auto message = [](const T& a, const T& b) {
    try {
      CompareTables(a, b, "a.ptab", "b.ptab");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(T({"x", "y"}, 1, 2), T({"x", "z"}, 1, 2)),
            "compare: type 1 is 'y' in a.ptab and 'z' in b.ptab");
  EXPECT_EQ(
      message(T({"x", "y"}, 1, 4), T({"x", "y"}, {CellScheme::kWhole, CellScheme::kRegions}, 1, 4)),
      "compare: type 1 ('y') has whole cells in a.ptab and regions cells in b.ptab");
  EXPECT_NE(message(T({"x", "y"}, 1, 2), T({"x", "y"}, 2, 2))
                .find("a.ptab and b.ptab have different dimensions"),
            std::string::npos);
}

}  // namespace
}  // namespace actsee::tables
