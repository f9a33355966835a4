// `datagen merge`: shards merged stream to the unsharded file byte for byte,
// and every input is checked as the reader checks it.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "tests/datagen/dataset_test_support.h"

namespace actsee::datagen {
namespace {

// More rows than one chunk (4096), shards that end mid-chunk: the streamed
// merge still writes the unsharded file byte for byte.
TEST(DatasetMerge, StreamsAcrossChunksToTheUnshardedBytes) {
  const Dataset run = RunRows(6000, 3);
  ASSERT_GT(run.clusters.rows(), 2 * 4096u);
  const std::string whole = TempPath("merge_whole.h5");
  WriteDataset(whole, run);
  const std::vector<std::int64_t> cuts = {0, 1777, 1778, 4500, 6000};  // one shard of one scene
  std::vector<std::string> shards;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    shards.push_back(TempPath("merge_shard" + std::to_string(i) + ".h5"));
    WriteDataset(shards.back(), Shard(run, cuts[i], cuts[i + 1], static_cast<int>(i), 4));
  }
  const std::string merged = TempPath("merge_out.h5");
  const MergeSummary m = MergeDatasetFiles({shards[3], shards[1], shards[0], shards[2]}, merged);
  EXPECT_EQ(m.shards, 4u);
  EXPECT_EQ(m.cluster_rows, run.clusters.rows());
  EXPECT_EQ(m.scene_rows, 6000u);
  const std::string bytes = ReadBytes(whole);
  ASSERT_FALSE(bytes.empty());
  EXPECT_TRUE(bytes == ReadBytes(merged));
  EXPECT_EQ(m.missed_rows, run.missed.rows());
  EXPECT_EQ(ReadDataset(merged).content_hash, ContentHash(run.clusters, run.missed));
  for (const std::string& p : shards) std::remove(p.c_str());
  std::remove(whole.c_str());
  std::remove(merged.c_str());
}

// A damaged shard is named, as ReadDataset names it, and nothing is written.
TEST(DatasetMerge, ChecksEveryInputAsTheReaderDoes) {
  const Dataset run = RunRows(40, 5);
  const std::string a = TempPath("check_a.h5"), b = TempPath("check_b.h5");
  const std::string out = TempPath("check_out.h5");
  auto merge_error = [&] {
    try {
      MergeDatasetFiles({a, b}, out);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  auto damage = [&](const char* column, auto value, hid_t type) {
    WriteDataset(a, Shard(run, 0, 20, 0, 2));
    WriteDataset(b, Shard(run, 20, 40, 1, 2));
    hid_t f = H5Fopen(b.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t ds = H5Dopen2(f, column, H5P_DEFAULT);
    hid_t space = H5Dget_space(ds);
    std::vector<decltype(value)> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)),
                                   value);
    H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(ds);
    H5Fclose(f);
  };
  damage("/clusters/x_cm", 1.0f, H5T_NATIVE_FLOAT);
  std::string e = merge_error();
  EXPECT_NE(e.find(b + ": /@content_hash"), std::string::npos) << e;
  damage("/clusters/type", std::int32_t{6}, H5T_NATIVE_INT32);
  e = merge_error();
  EXPECT_NE(e.find(b + ": /clusters/type: row 0: type 6 outside 0..5"), std::string::npos) << e;
  std::ifstream in(out);
  EXPECT_FALSE(in.good());
  for (const std::string& p : {a, b}) std::remove(p.c_str());
}

TEST(DatasetMerge, RefusesValuesOutsideTheSchemaAsTheReaderDoes) {
  const Dataset run = RunRows(40, 5);
  const std::string a = TempPath("nan_a.h5"), b = TempPath("nan_b.h5");
  const std::string out = TempPath("nan_out.h5");
  WriteDataset(a, Shard(run, 0, 20, 0, 2));
  Dataset bad = Shard(run, 20, 40, 1, 2);
  ASSERT_GT(bad.clusters.rows(), 0u);
  for (float& v : bad.clusters.histogram) v = std::nanf("");
  WriteDataset(b, bad);
  std::string e = "(no error)";
  try {
    MergeDatasetFiles({a, b}, out);
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find(b + ": /clusters/histogram: row 0, value 0: nan"), std::string::npos) << e;
  EXPECT_FALSE(std::ifstream(out).good());
  for (const std::string& p : {a, b}) std::remove(p.c_str());
}

}  // namespace
}  // namespace actsee::datagen
