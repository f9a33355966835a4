// CheckOutputApart: an output that is, lies inside or contains an input is
// refused, seen through links and "..", and only then.
#include "core/output_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;
using testing::ErrorOf;

class OutputPathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = dir_.Write("c.h5", "dataset");
    models_ = dir_.File("models");
    fs::create_directories(models_);
    dir_.Write("models/manifest.json", "{}");
  }
  std::string Refusal(const std::string& out) const {
    return ErrorOf([&] {
      CheckOutputApart({"--out", out}, {{"--data", data_}, {"--models", models_}});
    });
  }
  testing::TempDir dir_;
  std::string data_, models_;
};

TEST_F(OutputPathsTest, TheInputItselfIsRefusedNamingBothOptions) {
  const std::string e = Refusal(data_);
  EXPECT_EQ(e, data_ + ": --out is the same file as the input --data " + data_ +
                   " (writing it would destroy the input; choose another output)");
  EXPECT_NE(Refusal(models_).find("--out is the same file as the input --models"),
            std::string::npos);
}

TEST_F(OutputPathsTest, IdentityIsSeenThroughLinksAndDotDot) {
  const std::string sym = dir_.File("sym.h5");
  fs::create_symlink(data_, sym);
  EXPECT_NE(Refusal(sym).find("same file as the input --data"), std::string::npos) << Refusal(sym);
  const std::string hard = dir_.File("hard.h5");
  fs::create_hard_link(data_, hard);
  EXPECT_NE(Refusal(hard).find("same file as the input --data"), std::string::npos)
      << Refusal(hard);
  const std::string dotted = models_ + "/../c.h5";
  EXPECT_NE(Refusal(dotted).find("same file as the input --data"), std::string::npos);
}

TEST_F(OutputPathsTest, AnOutputInsideOrAroundAnInputIsRefused) {
  EXPECT_NE(Refusal(models_ + "/report").find("lies inside the input --models"), std::string::npos)
      << Refusal(models_ + "/report");
  EXPECT_NE(Refusal(models_ + "/new/deeper.json").find("lies inside the input --models"),
            std::string::npos);
  EXPECT_NE(Refusal(dir_.path().string()).find("contains the input --data"), std::string::npos)
      << Refusal(dir_.path().string());
}

TEST_F(OutputPathsTest, SeparateOutputsPass) {
  EXPECT_EQ(Refusal(dir_.File("table.ptab")), "(no InputError)");
  EXPECT_EQ(Refusal(dir_.File("reports/confusion")), "(no InputError)");
  const std::string other = dir_.Write("other.h5", "x");
  EXPECT_EQ(Refusal(other), "(no InputError)");  // an existing, unrelated file
  // Inputs that do not exist are the reader's business, not a clash.
  EXPECT_EQ(ErrorOf([&] {
              CheckOutputApart({"--out", other}, {{"--data", dir_.File("nope")}});
            }),
            "(no InputError)");
}

TEST(SameFile, ComparesIdentityNotSpelling) {
  testing::TempDir dir;
  const std::string a = dir.Write("a", "1");
  const std::string b = dir.Write("b", "1");
  EXPECT_TRUE(SameFile(a, dir.path().string() + "/./a"));
  EXPECT_FALSE(SameFile(a, b));
  EXPECT_FALSE(SameFile(a, dir.File("missing")));
}

}  // namespace
}  // namespace actsee
