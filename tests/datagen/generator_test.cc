// Determinism of a run: same seed same bytes, 1 and 2 threads agree, shards
// merge to the unsharded output; merging refuses shards of other runs.
#include "datagen/generator.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "core/error.h"

namespace actsee::datagen {
namespace {

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Path(const std::string& name) { return ::testing::TempDir() + "actsee_gen_" + name; }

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
  std::vector<Dataset> shards;
  std::vector<std::string> paths;
  for (int i : {2, 0, 1}) {  // merge sorts by scene range
    paths.push_back(Write(Run(1, i, 3), "shard" + std::to_string(i) + ".h5"));
    shards.push_back(ReadDataset(paths.back()));
  }
  EXPECT_EQ(shards[1].scene_begin, 0);
  EXPECT_EQ(shards[1].scene_end, 12);
  const std::string merged = Write(MergeDatasets(shards), "merged.h5");
  EXPECT_EQ(Bytes(whole), Bytes(merged));
  // A missing shard or the same shard twice is refused.
  try {
    MergeDatasets({shards[0], shards[1]});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  try {
    MergeDatasets({shards[1], shards[1]});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
  for (const std::string& p : paths) std::remove(p.c_str());
  std::remove(whole.c_str());
  std::remove(merged.c_str());
}

TEST_F(GeneratorTest, MergeRefusesShardsOfADifferentConfigOrSeed) {
  RunSpec r;
  r.seed = 3;
  r.total_scenes = 4;
  r.shard_count = 2;
  Dataset a = GenerateDataset(world_, config_, r);
  a.path = "a.h5";
  DatagenConfig other = ParseDatagenConfig("datagen: {sampler: {max_objects: 3}}\n", "other");
  r.shard_index = 1;
  Dataset b = GenerateDataset(world_, other, r);
  b.path = "b.h5";
  try {
    MergeDatasets({a, b});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.h5: cannot merge with a.h5: config_hash differs"),
              std::string::npos)
        << e.what();
  }
  r.seed = 4;
  Dataset c = GenerateDataset(world_, config_, r);
  c.path = "c.h5";
  EXPECT_THROW(MergeDatasets({a, c}), InputError);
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

TEST(Shards, ParseRefusesBadSpecs) {
  EXPECT_EQ(ParseShard("1/4"), std::make_pair(1, 4));
  for (const char* bad : {"3/2", "2/2", "-1/2", "1/0", "a/b", "1/2x", "12"}) {
    try {
      ParseShard(bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace actsee::datagen
