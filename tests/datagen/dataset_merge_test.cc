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

// A run of `scenes` scenes with a few clusters each, and its shards cut at
// the given scene ids: what `datagen --shard` writes, without rendering.
Dataset RunRows(std::int64_t scenes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> clusters(0, 4);
  Dataset d = RandomDataset(0, seed);
  d.scenes = SceneTable{};
  d.missed = MissedTable{};
  d.scene_begin = 0;
  d.scene_end = d.total_scenes = scenes;
  d.shard_index = 0;
  d.shard_count = 1;
  for (std::int64_t s = 0; s < scenes; ++s) {
    const int n = clusters(rng);
    const Dataset rows = RandomDataset(static_cast<std::size_t>(n), seed * 1000 + s);
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    ClusterTable& c = d.clusters;
    const ClusterTable& r = rows.clusters;
    append(c.type, r.type);
    append(c.theta_level, r.theta_level);
    append(c.occlusion_level, r.occlusion_level);
    append(c.occlusion_ratio, r.occlusion_ratio);
    append(c.cell, r.cell);
    append(c.region_ratio, r.region_ratio);
    append(c.x_cm, r.x_cm);
    append(c.y_cm, r.y_cm);
    append(c.visib_fract, r.visib_fract);
    append(c.px_count_all, r.px_count_all);
    append(c.px_count_visib, r.px_count_visib);
    for (int i = 0; i < n; ++i) c.scene_id.push_back(s);
    append(c.merged, r.merged);
    append(c.histogram, r.histogram);
    append(c.occupancy, r.occupancy);
    append(c.geometry, r.geometry);
    AddMissed(&d.missed, s, n + static_cast<int>(s), rng);
    d.scenes.scene_id.push_back(s);
    d.scenes.object_count.push_back(n + 1);
    d.scenes.cluster_count.push_back(n);
    d.scenes.missed_count.push_back(1);
    d.scenes.merged_count.push_back(0);
    d.scenes.spurious_count.push_back(0);
  }
  return d;
}

Dataset Shard(const Dataset& run, std::int64_t begin, std::int64_t end, int index, int count) {
  Dataset d = run;
  d.scene_begin = begin;
  d.scene_end = end;
  d.shard_index = index;
  d.shard_count = count;
  d.clusters = ClusterTable{};
  d.clusters.spec = run.clusters.spec;
  d.scenes = SceneTable{};
  d.missed = MissedTable{};
  const MissedTable& m = run.missed;
  for (std::size_t i = 0; i < m.rows(); ++i) {
    if (m.scene_id[i] < begin || m.scene_id[i] >= end) continue;
    d.missed.scene_id.push_back(m.scene_id[i]);
    d.missed.type.push_back(m.type[i]);
    d.missed.theta_level.push_back(m.theta_level[i]);
    d.missed.cell.push_back(m.cell[i]);
    d.missed.occlusion_ratio.push_back(m.occlusion_ratio[i]);
    d.missed.region_ratio.push_back(m.region_ratio[2 * i]);
    d.missed.region_ratio.push_back(m.region_ratio[2 * i + 1]);
    d.missed.visib_fract.push_back(m.visib_fract[i]);
    d.missed.px_count_visib.push_back(m.px_count_visib[i]);
  }
  const ClusterTable& c = run.clusters;
  const std::size_t hw = c.spec.histogram_size(), ow = c.spec.occupancy_size(),
                    gw = c.spec.geometry_dims;
  for (std::size_t i = 0; i < c.rows(); ++i) {
    if (c.scene_id[i] < begin || c.scene_id[i] >= end) continue;
    ClusterTable& o = d.clusters;
    o.type.push_back(c.type[i]);
    o.theta_level.push_back(c.theta_level[i]);
    o.occlusion_level.push_back(c.occlusion_level[i]);
    o.occlusion_ratio.push_back(c.occlusion_ratio[i]);
    o.cell.push_back(c.cell[i]);
    o.region_ratio.push_back(c.region_ratio[2 * i]);
    o.region_ratio.push_back(c.region_ratio[2 * i + 1]);
    o.x_cm.push_back(c.x_cm[i]);
    o.y_cm.push_back(c.y_cm[i]);
    o.visib_fract.push_back(c.visib_fract[i]);
    o.px_count_all.push_back(c.px_count_all[i]);
    o.px_count_visib.push_back(c.px_count_visib[i]);
    o.scene_id.push_back(c.scene_id[i]);
    o.merged.push_back(c.merged[i]);
    o.histogram.insert(o.histogram.end(), c.histogram.begin() + i * hw,
                       c.histogram.begin() + (i + 1) * hw);
    o.occupancy.insert(o.occupancy.end(), c.occupancy.begin() + i * ow,
                       c.occupancy.begin() + (i + 1) * ow);
    o.geometry.insert(o.geometry.end(), c.geometry.begin() + i * gw,
                      c.geometry.begin() + (i + 1) * gw);
  }
  for (std::int64_t s = begin; s < end; ++s) {
    const auto k = static_cast<std::size_t>(s);
    d.scenes.scene_id.push_back(run.scenes.scene_id[k]);
    d.scenes.object_count.push_back(run.scenes.object_count[k]);
    d.scenes.cluster_count.push_back(run.scenes.cluster_count[k]);
    d.scenes.missed_count.push_back(run.scenes.missed_count[k]);
    d.scenes.merged_count.push_back(run.scenes.merged_count[k]);
    d.scenes.spurious_count.push_back(run.scenes.spurious_count[k]);
  }
  return d;
}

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
