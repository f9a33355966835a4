// Tests of evaluate/report_directory.h: a report appears whole, replaces an
// old one whole, and a failure leaves nothing behind.
#include "evaluate/report_directory.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

namespace fs = std::filesystem;

std::size_t Entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(ReportDirectoryTest, WritesAndReplacesWhole) {
  actsee::testing::TempDir tmp;
  const std::string out = tmp.File("report");
  WriteReportDirectory(out, {{"a.json", "{}"}, {"b.csv", "x\n"}});
  EXPECT_EQ(actsee::testing::ReadFile(out + "/a.json"), "{}");
  EXPECT_EQ(Entries(out), 2u);
  WriteReportDirectory(out + "/", {{"c.csv", "y\n"}});
  EXPECT_EQ(Entries(out), 1u);  // the old files are gone with the old report
  EXPECT_EQ(actsee::testing::ReadFile(out + "/c.csv"), "y\n");
  EXPECT_EQ(Entries(tmp.path()), 1u);  // no temporary or old directory left
}

TEST(ReportDirectoryTest, MissingParentsAreCreatedOnlyWhenWriting) {
  actsee::testing::TempDir tmp;
  // The early check accepts the missing parents and creates nothing.
  CheckReportDirectory(tmp.File("reports/x/report"));
  EXPECT_FALSE(fs::exists(tmp.File("reports")));
  WriteReportDirectory(tmp.File("reports/x/report"), {{"a.json", "{}"}});
  EXPECT_EQ(actsee::testing::ReadFile(tmp.File("reports/x/report/a.json")), "{}");
  EXPECT_EQ(Entries(tmp.File("reports/x")), 1u);  // no temporary left beside it
}

TEST(ReportDirectoryTest, AParentThatIsAFileIsNamed) {
  actsee::testing::TempDir tmp;
  const std::string file = tmp.Write("file", "x");
  for (const std::string& out : {file + "/report", file + "/no/such/report"}) {
    try {
      CheckReportDirectory(out);
      FAIL() << out;
    } catch (const InputError& e) {
      // The message names the file that is in the way, not a missing folder.
      EXPECT_NE(std::string(e.what()).find(file + " is not a directory"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(WriteReportDirectory(out, {{"a", "b"}}), InputError) << out;
  }
  EXPECT_EQ(Entries(tmp.path()), 1u);  // only the file
}

TEST(ReportDirectoryTest, FailuresLeaveNothing) {
  actsee::testing::TempDir tmp;
  EXPECT_THROW(WriteReportDirectory(tmp.File("r"), {{"../escape", "b"}}), InputError);
  EXPECT_FALSE(fs::exists(tmp.File("r")));
  tmp.Write("file", "x");
  try {
    WriteReportDirectory(tmp.File("file"), {{"a", "b"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(tmp.path()), 1u);
}

TEST(ReportDirectoryTest, UnwritableParentIsRefusedUpFront) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  actsee::testing::TempDir tmp;
  fs::create_directory(tmp.File("locked"));
  ::chmod(tmp.File("locked").c_str(), 0500);
  EXPECT_THROW(CheckReportDirectory(tmp.File("locked/report")), InputError);
  ::chmod(tmp.File("locked").c_str(), 0700);
}

}  // namespace
}  // namespace actsee::evaluate
