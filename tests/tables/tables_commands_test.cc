// The `actsee tables` commands end to end: the synthetic table written by
// the CLI is shown as JSON with every cell (and the file's own format
// version), compared, drawn, and a corrupt file gives one line and exit
// code 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/catalog.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "tables/table_file.h"
#include "tests/support/run_actsee.h"
#include "tests/support/table_versions.h"
#include "tests/support/temp_dir.h"

namespace {

using Result = ::actsee::testing::CommandResult;
Result RunActsee(const std::string& args) { return ::actsee::testing::RunActseeMerged(args); }

// A file in this test process's own temporary directory (removed at exit).
std::string Temp(const std::string& name) {
  static const ::actsee::testing::TempDir dir;
  return dir.File(name);
}

TEST(TablesCommandsTest, SyntheticShowJsonCompareAndPng) {
  const std::string a = Temp("a.ptab"), b = Temp("b.ptab"), png = Temp("a.png");
  ASSERT_EQ(RunActsee("tables synthetic --out " + a).exit_code, 0);
  ASSERT_EQ(RunActsee("tables synthetic --floor 0.1 --out " + b).exit_code, 0);
  const actsee::planner::ObservationTable table = actsee::planner::ReadObservationTable(a);
  EXPECT_EQ(table.provenance().at("kind"), "synthetic");

  const Result shown = RunActsee("tables show --json " + a);
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  const nlohmann::json j = nlohmann::json::parse(shown.out);
  EXPECT_EQ(j["num_types"], 6);
  EXPECT_EQ(j["type_names"][1], "yellow_blue");
  EXPECT_EQ(j["provenance"]["kind"], "synthetic");
  EXPECT_EQ(j["format_version"], "3.2");
  // The synthetic table has no confusion groups and every eps 0.
  EXPECT_EQ(j["confusion_groups"], nlohmann::json::parse("[0, 0, 0, 0, 0, 0]"));
  ASSERT_EQ(j["confusable_weights"].size(), 6u);
  EXPECT_EQ(j["confusable_weights"][1], nlohmann::json(std::vector<double>(10, 0.0)));
  EXPECT_EQ(j["region_level_edges"], nlohmann::json::parse("[0.25, 0.5, 0.95]"));
  ASSERT_EQ(j["types"].size(), 6u);
  EXPECT_EQ(j["types"][0]["cell_scheme"], "whole");  // the synthetic table's cells
  ASSERT_EQ(j["types"][0]["cell_labels"].size(), 10u);
  EXPECT_EQ(j["types"][0]["cell_labels"][3], "o3");
  ASSERT_EQ(j["probabilities"][0].size(), 10u);
  ASSERT_EQ(j["probabilities"][0][7].size(), 10u);
  const nlohmann::json& row = j["probabilities"][0][7][3];
  ASSERT_EQ(row.size(), 6u);
  // Every entry equals the file's float: pink_blue at level 3.
  for (int u = 0; u < 6; ++u) EXPECT_EQ(row[u].get<double>(), table.Probability(0, 7, 3, u));
  EXPECT_EQ(j["not_seen"][0][7][3].get<double>(), table.NotSeenProbability(0, 7, 3));
  EXPECT_EQ(j["counts"][5][9][9], 0);
  // The synthetic table keeps today's rule, a = 0 in every row, shown per
  // row beside the counts.
  ASSERT_EQ(j["concentrations"].size(), 6u);
  for (int t = 0; t < 6; ++t) {
    ASSERT_EQ(j["concentrations"][t].size(), 10u);
    for (const auto& theta : j["concentrations"][t]) {
      ASSERT_EQ(theta.size(), j["types"][t]["cells"].get<std::size_t>());
      for (const auto& a : theta) EXPECT_EQ(a.get<double>(), 0.0);
    }
  }
  // The file is the table --table builtin:synthetic builds, row for row.
  const actsee::planner::ObservationTable builtin =
      actsee::planner::MakeSyntheticTable(actsee::core::Catalog::Default(), 10);
  ASSERT_EQ(builtin.num_rows(), table.num_rows());
  for (int t = 0; t < 6; ++t) {
    ASSERT_EQ(builtin.cells(t), table.cells(t));
    for (int k = 0; k < 10; ++k) {
      for (int c = 0; c < table.cells(t); ++c) {
        for (int u = 0; u <= 6; ++u) {
          EXPECT_EQ(builtin.Row(t, k, c)[u], table.Row(t, k, c)[u]) << t << " " << k << " " << c;
        }
      }
    }
  }

  const Result same = RunActsee("tables compare --json " + a + " " + a);
  ASSERT_EQ(same.exit_code, 0) << same.out;
  EXPECT_EQ(nlohmann::json::parse(same.out)["overall"]["max_abs"].get<double>(), 0.0);
  EXPECT_EQ(nlohmann::json::parse(same.out)["overall"]["max_abs_concentration"].get<double>(), 0.0);
  const Result differ = RunActsee("tables compare --json " + a + " " + b);
  ASSERT_EQ(differ.exit_code, 0) << differ.out;
  EXPECT_GT(nlohmann::json::parse(differ.out)["overall"]["mean_kl"].get<double>(), 0.0);

  ASSERT_EQ(RunActsee("tables show --png " + png + " " + a).exit_code, 0);
  std::ifstream in(png, std::ios::binary);
  std::string magic(8, '\0');
  in.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  for (const std::string& f : {a, b, png}) std::remove(f.c_str());
}

// format_version is the version the file declares, not the one this actsee
// writes: a 3.0 file (which the reader still reads) shows as 3.0, a 3.1 one
// as 3.1 and a 3.2 one as 3.2, with the same table in all, in the JSON and
// in the text.
TEST(TablesCommandsTest, ShowJsonReportsTheFilesOwnFormatVersion) {
  const std::string now = Temp("v32.ptab"), old = Temp("v30.ptab"), v31 = Temp("v31.ptab");
  ASSERT_EQ(RunActsee("tables synthetic --out " + now).exit_code, 0);
  const std::string bytes = ::actsee::testing::ReadFile(now);
  ASSERT_EQ(static_cast<unsigned char>(bytes[8]), 3);  // this actsee writes 3.2
  ASSERT_EQ(static_cast<unsigned char>(bytes[10]), 2);
  const actsee::planner::ObservationTable table = actsee::planner::ReadObservationTable(now);
  {
    std::ofstream out(old, std::ios::binary);
    out << ::actsee::testing::AsTableVersion30(bytes, table.num_rows());
    std::ofstream out31(v31, std::ios::binary);
    out31 << ::actsee::testing::AsTableVersion3(bytes, table.num_rows(), 1);
  }
  auto show = [](const std::string& path) {
    const Result r = RunActsee("tables show --json " + path);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return nlohmann::json::parse(r.out);
  };
  const nlohmann::json j_now = show(now), j_old = show(old);
  EXPECT_EQ(j_now["format_version"], "3.2");
  EXPECT_EQ(j_old["format_version"], "3.0");
  EXPECT_EQ(show(v31)["format_version"], "3.1");
  EXPECT_EQ(show(v31)["confusable_weights"], j_now["confusable_weights"]);
  EXPECT_EQ(j_old["file"], old);
  EXPECT_EQ(j_old["probabilities"], j_now["probabilities"]);
  EXPECT_EQ(j_old["concentrations"], j_now["concentrations"]);  // the synthetic a = 0
  // The text summary and compare read the old file as well.
  // The text names the version too, the 3.0 one with its note.
  const Result text = RunActsee("tables show " + old), text_now = RunActsee("tables show " + now);
  EXPECT_EQ(text.exit_code, 0) << text.out;
  EXPECT_EQ(text.out.rfind(old + ": 6 types x 10 theta levels", 0), 0u) << text.out;
  const std::string second = text.out.substr(text.out.find('\n') + 1);
  EXPECT_EQ(second.substr(0, second.find('\n')),
            "format version 3.0: no look concentrations (they came with 3.1), so every row's "
            "a = 0 and repeated looks of a view carry no evidence; regenerate it with `actsee "
            "tables fit` to get them")
      << text.out;
  EXPECT_EQ(text_now.exit_code, 0) << text_now.out;
  EXPECT_NE(text_now.out.find("\nformat version 3.2\n"), std::string::npos) << text_now.out;
  EXPECT_EQ(text_now.out.find("no look concentrations"), std::string::npos) << text_now.out;
  const Result text31 = RunActsee("tables show " + v31);
  EXPECT_NE(text31.out.find("\nformat version 3.1: no confusable weights (they came with 3.2), "
                            "so every eps = 0"),
            std::string::npos)
      << text31.out;
  const Result compared = RunActsee("tables compare --json " + old + " " + now);
  ASSERT_EQ(compared.exit_code, 0) << compared.out;
  EXPECT_EQ(nlohmann::json::parse(compared.out)["overall"]["max_abs"].get<double>(), 0.0);
  std::remove(now.c_str());
  std::remove(old.c_str());
  std::remove(v31.c_str());
}

// The text summary's columns line up under its header for both cell
// schemes ("16 regions" is the widest "cells" entry).
TEST(TablesCommandsTest, ShowColumnsLineUpForBothCellSchemes) {
  using actsee::core::CellScheme;
  const std::string path = Temp("schemes.ptab");
  actsee::tables::WriteTableFile(
      path, actsee::planner::ObservationTable({"pink_blue", "green_block"},
                                              {CellScheme::kRegions, CellScheme::kWhole}, 10));
  const Result shown = RunActsee("tables show " + path);
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  std::istringstream lines(shown.out);
  std::string line;
  std::size_t end = std::string::npos;  // where the header's "clusters" ends
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("true type ", 0) == 0 && line.find("clusters") != std::string::npos) {
      end = line.find("clusters") + std::string("clusters").size();
    } else if (end != std::string::npos &&
               (line.rfind("pink_blue ", 0) == 0 || line.rfind("green_block ", 0) == 0)) {
      ASSERT_GT(line.size(), end) << line;
      EXPECT_EQ(line[end - 1], '0') << shown.out;  // the row's count, 0, ends there
      EXPECT_EQ(line[end], ' ') << shown.out;
      EXPECT_NE(line.find(line.rfind("pink_blue", 0) == 0 ? "16 regions" : "10 whole"),
                std::string::npos)
          << line;
      if (++rows == 2) break;
    }
  }
  EXPECT_EQ(rows, 2) << shown.out;
  std::remove(path.c_str());
}

// A table with confusion: show prints its groups and eps (JSON: per type
// and theta, the file's floats), compare the largest eps difference and
// where it is.
TEST(TablesCommandsTest, ShowAndCompareCarryTheConfusableWeights) {
  const std::string a = Temp("conf_a.ptab"), b = Temp("conf_b.ptab");
  actsee::planner::ObservationTable table({"pink_blue", "yellow_blue", "green_block"}, 2, 2);
  table.SetConfusion({1, 1, 0}, {0.25f, 0.0f, 0.0f, 0.125f, 0.0f, 0.0f});
  actsee::tables::WriteTableFile(a, table);
  table.SetConfusion({1, 1, 0}, {0.25f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f});
  actsee::tables::WriteTableFile(b, table);
  const Result shown = RunActsee("tables show --json " + a);
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  const nlohmann::json j = nlohmann::json::parse(shown.out);
  EXPECT_EQ(j["confusion_groups"], nlohmann::json::parse("[1, 1, 0]"));
  EXPECT_EQ(j["confusable_weights"],
            nlohmann::json::parse("[[0.25, 0.0], [0.0, 0.125], [0.0, 0.0]]"));
  const Result text = RunActsee("tables show " + a);
  // No fit wrote this table, so its provenance has no pooled eps ("-").
  EXPECT_NE(text.out.find("yellow_blue          1  0.0000  0.1250       -\n"), std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("green_block          0"), std::string::npos) << text.out;
  const Result compared = RunActsee("tables compare --json " + a + " " + b);
  ASSERT_EQ(compared.exit_code, 0) << compared.out;
  const nlohmann::json c = nlohmann::json::parse(compared.out);
  EXPECT_EQ(c["overall"]["max_abs_confusable"].get<double>(), 0.375);
  EXPECT_EQ(c["confusable_where"], "yellow_blue theta 1");
  EXPECT_EQ(c["per_type"][0]["max_abs_confusable"].get<double>(), 0.0);
  EXPECT_EQ(c["same_confusion_groups"], true);
  const Result compared_text = RunActsee("tables compare " + a + " " + b);
  EXPECT_NE(compared_text.out.find("largest |eps_A-eps_B|: 0.375 (yellow_blue theta 1)"),
            std::string::npos)
      << compared_text.out;
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(TablesCommandsTest, CorruptTableGivesOneLineAndExitOne) {
  const std::string a = Temp("c.ptab");
  ASSERT_EQ(RunActsee("tables synthetic --out " + a).exit_code, 0);
  std::string bytes;
  {
    std::ifstream in(a, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    bytes = s.str();
  }
  bytes[200] = static_cast<char>(bytes[200] ^ 0x10);
  {
    std::ofstream out(a, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const Result r = RunActsee("tables show " + a);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("CRC mismatch"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const std::string good = Temp("good.ptab");
  ASSERT_EQ(RunActsee("tables synthetic --out " + good).exit_code, 0);
  const Result missing = RunActsee("tables compare " + good + " " + Temp("none.ptab"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("cannot be opened"), std::string::npos) << missing.out;
  // Tables that cannot be compared: the line names both files.
  const std::string catalog = Temp("one_type.yaml");
  std::ofstream(catalog) << "types:\n  - name: lime_block\n    shape: box\n    length_cm: 6\n"
                            "    width_cm: 10\n    height_cm: 10\n    colours:\n"
                            "      - {region: all, rgb: [100, 200, 30]}\n";
  const std::string one = Temp("one_type.ptab");
  ASSERT_EQ(RunActsee("tables synthetic --catalog " + catalog + " --out " + one).exit_code, 0);
  const Result apart = RunActsee("tables compare " + good + " " + one);
  EXPECT_EQ(apart.exit_code, 1) << apart.out;
  EXPECT_NE(apart.out.find(good + " and " + one + " have different dimensions"), std::string::npos)
      << apart.out;
  EXPECT_EQ(std::count(apart.out.begin(), apart.out.end(), '\n'), 1) << apart.out;
  std::remove(a.c_str());
  std::remove(good.c_str());
}

}  // namespace
