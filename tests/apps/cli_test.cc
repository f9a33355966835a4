// The `actsee` command line as a user meets it: help, version, exit codes
// (0 success, 1 bad input, 2 usage error), one-line errors, scene JSON.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

Result RunActsee(const std::string& args) {
  testing::TempDir dir;
  const std::string out = dir.File("out"), err = dir.File("err");
  const std::string command = std::string(ACTSEE_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = testing::ReadFile(out);
  r.err = testing::ReadFile(err);
  return r;
}

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

const std::string kScenes = std::string(ACTSEE_SOURCE_DIR) + "/scenarios/examples/";

TEST(Cli, HelpAndVersionSucceed) {
  const Result help = RunActsee("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("scene"));
  const Result version = RunActsee("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.out, HasSubstr("actsee 0."));
  EXPECT_EQ(RunActsee("scene --help").exit_code, 0);
  EXPECT_THAT(RunActsee("scene check --help").out, HasSubstr("--json"));
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  for (const char* args : {"", "--no-such-flag", "frobnicate", "scene", "scene check",
                           "scene draw x.yaml", "scene check a.yaml --margin -1"}) {
    const Result r = RunActsee(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(Lines(r.err), 1) << args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("actsee: ")) << args;
  }
}

TEST(Cli, BadInputExitsOneNamingTheFileAndTheFault) {
  testing::TempDir dir;
  const std::string bad = dir.Write("bad.yaml",
                                    "target: pink_blue\nobjects:\n"
                                    "  - {type: pink_blue, x: 3, y: 8, theta: 0}\n"
                                    "  - {type: green_block, x: 4, y: 9, theta: 0}\n");
  const Result r = RunActsee("scene check " + bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(bad + ":3: objects[0]: collides with objects[1]"));
  EXPECT_TRUE(r.out.empty());

  const Result missing = RunActsee("scene check " + dir.File("absent.yaml"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("absent.yaml: cannot open file"));

  const Result bad_catalog = RunActsee("scene check " + kScenes + "two_in_a_row.yaml --catalog " +
                                       dir.Write("c.yaml", "types: []\n"));
  EXPECT_EQ(bad_catalog.exit_code, 1);
  EXPECT_THAT(bad_catalog.err, HasSubstr("c.yaml:1: types: at least one object type"));
}

TEST(Cli, SceneCheckJson) {
  const Result r = RunActsee("scene check " + kScenes + "two_in_a_row.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["objects"].size(), 2u);
  const auto& back = j["objects"][0];
  EXPECT_EQ(back["index"], 0);
  EXPECT_EQ(back["type"], "pink_blue");
  EXPECT_EQ(back["x"], 3);
  EXPECT_EQ(back["y"], 8);
  EXPECT_EQ(back["theta"], 0);
  // Hidden over [18, 20] of [14, 20] by the equally tall yellow_blue.
  EXPECT_NEAR(back["occlusion_ratio"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(back["occlusion_level"], 3);
  EXPECT_EQ(back["movable"], false);
  EXPECT_EQ(j["objects"][1]["movable"], true);
  EXPECT_EQ(j["objects"][1]["occlusion_ratio"], 0.0);
}

TEST(Cli, SceneDrawWritesAPng) {
  testing::TempDir dir;
  const std::string png = dir.File("scene.png");
  const Result r = RunActsee("scene draw " + kScenes + "two_in_a_row.yaml --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = testing::ReadFile(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");

  const Result unwritable = RunActsee("scene draw " + kScenes + "two_in_a_row.yaml --out " +
                                      dir.File("no/such/dir/scene.png"));
  EXPECT_EQ(unwritable.exit_code, 1);
  EXPECT_THAT(unwritable.err, HasSubstr("cannot write output"));
}

}  // namespace
}  // namespace actsee
