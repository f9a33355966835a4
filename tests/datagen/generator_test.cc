// Determinism of a run: same seed same bytes, 1 and 2 threads agree, shards
// merge to the unsharded output; merging refuses shards of other runs.
#include "datagen/generator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace actsee::datagen {
namespace {

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A file in this test process's own temporary directory (removed at exit).
std::string Path(const std::string& name) {
  static const ::actsee::testing::TempDir dir;
  return dir.File(name);
}

class GeneratorTest : public ::testing::Test {
 protected:
  Dataset Run(int threads, int shard = 0, int shards = 1, std::uint64_t seed = 3) {
    RunSpec r;
    r.seed = seed;
    r.total_scenes = 36;
    r.threads = threads;
    r.shard_index = shard;
    r.shard_count = shards;
    return GenerateDataset(world_, config_, r);
  }
  std::string Write(const Dataset& d, const std::string& name) {
    const std::string p = Path(name);
    WriteDataset(p, d);
    return p;
  }
  World world_;
  DatagenConfig config_ = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
};

TEST_F(GeneratorTest, SameSeedSameBytesWhateverTheThreadCount) {
  const Dataset one = Run(1);
  ASSERT_GT(one.clusters.rows(), 36u);
  EXPECT_EQ(one.scenes.rows(), 36u);
  const std::string a = Write(one, "one.h5");
  const std::string b = Write(Run(2), "two.h5");
  const std::string bytes = Bytes(a);
  EXPECT_EQ(bytes, Bytes(b));
  const std::string c = Write(Run(1, 0, 1, 4), "other_seed.h5");
  EXPECT_NE(bytes, Bytes(c));
  // Rows come in scene order.
  for (std::size_t i = 1; i < one.clusters.rows(); ++i) {
    ASSERT_LE(one.clusters.scene_id[i - 1], one.clusters.scene_id[i]);
  }
  for (const std::string& p : {a, b, c}) std::remove(p.c_str());
}

TEST_F(GeneratorTest, ShardsMergeToTheUnshardedBytes) {
  const std::string whole = Write(Run(2), "whole.h5");
  std::vector<std::string> paths;
  for (int i : {2, 0, 1}) {  // merge sorts by scene range
    paths.push_back(Write(Run(1, i, 3), "shard" + std::to_string(i) + ".h5"));
  }
  EXPECT_EQ(ReadDataset(paths[1]).scene_begin, 0);
  EXPECT_EQ(ReadDataset(paths[1]).scene_end, 12);
  const std::string merged = Path("merged.h5");
  const MergeSummary m = MergeDatasetFiles(paths, merged);
  EXPECT_EQ(m.shards, 3u);
  EXPECT_EQ(m.scene_end, 36);
  EXPECT_EQ(m.cluster_rows, ReadDataset(whole).clusters.rows());
  EXPECT_EQ(Bytes(whole), Bytes(merged));
  // A missing shard or the same shard twice is refused, and no output is left.
  const std::string refused = Path("refused.h5");
  try {
    MergeDatasetFiles({paths[0], paths[1]}, refused);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  try {
    MergeDatasetFiles({paths[1], paths[1]}, refused);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(Bytes(refused).empty());
  // A partial merge keeps its scene range and says it is partial.
  const std::string partial = Path("partial.h5");
  MergeDatasetFiles({paths[2], paths[0]}, partial);
  const Dataset p = ReadDataset(partial);
  EXPECT_EQ(p.scene_begin, 12);
  EXPECT_EQ(p.scene_end, 36);
  EXPECT_EQ(p.shard_count, 0);
  for (const std::string& q : paths) std::remove(q.c_str());
  for (const std::string& q : {whole, merged, partial}) std::remove(q.c_str());
}

TEST_F(GeneratorTest, MergeRefusesShardsOfADifferentConfigOrSeed) {
  RunSpec r;
  r.seed = 3;
  r.total_scenes = 4;
  r.shard_count = 2;
  const std::string a = Write(GenerateDataset(world_, config_, r), "a.h5");
  DatagenConfig other = ParseDatagenConfig("datagen: {sampler: {max_objects: 3}}\n", "other");
  r.shard_index = 1;
  const std::string b = Write(GenerateDataset(world_, other, r), "b.h5");
  const std::string out = Path("ab.h5");
  try {
    MergeDatasetFiles({a, b}, out);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(b + ": cannot merge with " + a + ": config_hash differs"),
              std::string::npos)
        << e.what();
  }
  r.seed = 4;
  const std::string c = Write(GenerateDataset(world_, config_, r), "c.h5");
  EXPECT_THROW(MergeDatasetFiles({a, c}, out), InputError);
  EXPECT_TRUE(Bytes(out).empty());
  for (const std::string& q : {a, b, c}) std::remove(q.c_str());
}

// The progress hook (called from the worker threads, one call at a time)
// counts scenes up to the total.
TEST_F(GeneratorTest, ProgressCountsScenesUpToTheTotal) {
  RunSpec r;
  r.seed = 3;
  r.total_scenes = 40;
  r.threads = 3;
  std::vector<std::int64_t> seen;
  GenerateDataset(world_, config_, r, [&](std::int64_t done, std::int64_t total) {
    EXPECT_EQ(total, 40);
    seen.push_back(done);
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 40);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
}

TEST(Shards, RangesCoverEverySceneOnce) {
  for (int total : {1, 7, 100}) {
    for (int n : {1, 2, 3, 7}) {
      if (n > total) continue;
      std::int64_t expect = 0;
      for (int i = 0; i < n; ++i) {
        const auto [b, e] = ShardRange(total, i, n);
        EXPECT_EQ(b, expect);
        EXPECT_GE(e, b);
        expect = e;
      }
      EXPECT_EQ(expect, total);
    }
  }
}

}  // namespace
}  // namespace actsee::datagen
