// `actsee datagen`, `datagen merge`, `datagen coverage` and `actsee render`
// as a user runs them: outputs that read back, and every bad input answered
// by one line naming the file and field, exit 1, and no output left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "datagen/dataset.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class DatagenCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = ::actsee::testing::MakeTempDirectory("actsee_datagen_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  Result Run(const std::string& args) {
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const std::string cmd = std::string(ACTSEE_BINARY) + " " + args + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
  }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(P(name)) << text;
    return P(name);
  }
  static std::string Config() { return std::string(ACTSEE_SOURCE_DIR) + "/configs/datagen.yaml"; }
  // One line on stderr that contains every needle; exit 1.
  static void ExpectInputError(const Result& r, std::initializer_list<std::string> needles) {
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const std::string& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
  }
  fs::path dir_;
};

TEST_F(DatagenCli, GeneratesShardsMergesAndReportsCoverage) {
  const Result a = Run("datagen --config " + Config() +
                       " --scenes 8 --seed 4 --shard 0/2 --threads 2 --out " + P("s0.h5"));
  ASSERT_EQ(a.code, 0) << a.err;
  const Result b = Run("datagen --config " + Config() + " --scenes 8 --seed 4 --shard 1/2 --out " +
                       P("s1.h5") + " --previews " + P("prev") + " --preview-count 1");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_TRUE(fs::exists(P("prev/scene_000004_colour.png")));
  EXPECT_TRUE(fs::exists(P("prev/scene_000004.yaml")));
  const Result m = Run("datagen merge --out " + P("all.h5") + " " + P("s1.h5") + " " + P("s0.h5"));
  ASSERT_EQ(m.code, 0) << m.err;
  const actsee::datagen::Dataset d = actsee::datagen::ReadDataset(P("all.h5"));
  EXPECT_EQ(d.scenes.rows(), 8u);
  EXPECT_EQ(d.scene_begin, 0);
  EXPECT_EQ(d.scene_end, 8);
  EXPECT_EQ(d.seed, 4u);
  const Result c = Run("datagen coverage --json " + P("all.h5"));
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("\"cells_below_min\""), std::string::npos);
  // A pipe gets no progress bar.
  EXPECT_EQ(a.err, "");
}

// stdout and stderr on pipes, as in a script: nothing on stderr, neither a
// progress bar nor PCL's RANSAC complaints (scenes whose floor is hidden make
// PCL print "isSampleGood ... collinear" unless its console is silenced).
TEST_F(DatagenCli, APipeGetsAnEmptyStderr) {
  const actsee::testing::SplitResult r = actsee::testing::RunActsee(
      "datagen --config " + Config() + " --scenes 40 --seed 11 --threads 2 --out " + P("pipe.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote " + P("pipe.h5")), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << r.out;  // no progress bar on stdout either
}

TEST_F(DatagenCli, RenderWritesTheFivePictures) {
  const std::string scene =
      std::string(ACTSEE_SOURCE_DIR) + "/scenarios/examples/two_in_a_row.yaml";
  const Result r = Run("render " + scene + " --out " + P("pics") + " --seed 3");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"colour", "depth", "depth_colour", "instance", "segmentation"}) {
    EXPECT_TRUE(fs::exists(P(std::string("pics/") + f + ".png"))) << f;
  }
  EXPECT_NE(r.out.find("object 0 pink_blue"), std::string::npos) << r.out;
  // `--out DIR/`, as the docs write it: the printed paths have one slash.
  const Result slash = Run("render " + scene + " --out " + P("pics2") + "/ --seed 3");
  ASSERT_EQ(slash.code, 0) << slash.err;
  EXPECT_NE(slash.out.find("wrote " + P("pics2") + "/colour.png\n"), std::string::npos)
      << slash.out;
  EXPECT_EQ(slash.out.find("//"), std::string::npos) << slash.out;
}

TEST_F(DatagenCli, BadConfigsAreOneLineNamingFileAndField) {
  const std::string unknown = Write("unknown.yaml", "datagen:\n  sampler:\n    objects: 3\n");
  ExpectInputError(Run("datagen --config " + unknown + " --scenes 2 --out " + P("o.h5")),
                   {unknown, "sampler.objects", "unknown key"});
  const std::string bins = Write("bins.yaml", "datagen:\n  features:\n    hue_bins: -3\n");
  ExpectInputError(Run("datagen --config " + bins + " --scenes 2 --out " + P("o.h5")),
                   {bins, "hue_bins"});
  const std::string many = Write("many.yaml", "datagen:\n  sampler:\n    max_objects: 9\n");
  ExpectInputError(Run("datagen --config " + many + " --scenes 2 --out " + P("o.h5")),
                   {many, "max_objects"});
  EXPECT_FALSE(fs::exists(P("o.h5")));
}

TEST_F(DatagenCli, ObjectLargerThanTheShelfIsRefused) {
  const std::string catalog = Write("catalog.yaml",
                                    "types:\n  - name: plank\n    shape: box\n    length_cm: 40\n"
                                    "    width_cm: 40\n    height_cm: 2\n    colours:\n"
                                    "      - {region: all, rgb: [1, 2, 3]}\n");
  ExpectInputError(Run("datagen --config " + Config() + " --catalog " + catalog +
                       " --scenes 2 --out " + P("o.h5")),
                   {catalog, "types[0] (plank)", "larger than the shelf"});
}

TEST_F(DatagenCli, BadShardAndUnwritableOutput) {
  const Result shard =
      Run("datagen --config " + Config() + " --scenes 4 --shard 3/2 --out " + P("o.h5"));
  EXPECT_EQ(shard.code, 2) << shard.err;  // a usage error
  EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
  EXPECT_NE(shard.err.find("3/2"), std::string::npos) << shard.err;
  const std::string bad = P("no_dir/o.h5");
  ExpectInputError(Run("datagen --config " + Config() + " --scenes 2 --out " + bad),
                   {bad, "cannot write"});
  EXPECT_FALSE(fs::exists(P("no_dir")));
  EXPECT_FALSE(fs::exists(P("o.h5")));
}

TEST_F(DatagenCli, ForeignFilesAndMismatchedShardsAreRefused) {
  const std::string text = Write("text.h5", "hello\n");
  ExpectInputError(Run("datagen coverage " + text), {text, "not an HDF5 file"});
  ASSERT_EQ(
      Run("datagen --config " + Config() + " --scenes 4 --seed 1 --shard 0/2 --out " + P("a.h5"))
          .code,
      0);
  const std::string other = Write("other.yaml", "datagen:\n  sampler:\n    max_objects: 2\n");
  ASSERT_EQ(
      Run("datagen --config " + other + " --scenes 4 --seed 1 --shard 1/2 --out " + P("b.h5")).code,
      0);
  ExpectInputError(Run("datagen merge --out " + P("m.h5") + " " + P("a.h5") + " " + P("b.h5")),
                   {P("b.h5"), "config_hash differs"});
  EXPECT_FALSE(fs::exists(P("m.h5")));
}

}  // namespace
