// Round trip of the HDF5 dataset, byte-identical rewriting, and the reader's
// refusal of every malformed file with a message naming the field.
#include "datagen/dataset.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "core/error.h"

namespace actsee::datagen {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "actsee_dataset_test_" + name;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Dataset RandomDataset(std::size_t rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::uniform_int_distribution<int> t(0, 5), lvl(0, 9);
  Dataset d;
  d.seed = seed;
  d.tool_version = "test";
  d.type_names = {"a", "b", "c", "d", "e", "f"};
  d.config_yaml = "datagen: {}\n";
  d.config_hash = "0123456789abcdef";
  d.catalog_json = "{}";
  d.shelf_json = "{}";
  d.camera_json = "{}";
  d.scene_begin = 5;
  d.scene_end = 9;
  d.total_scenes = 20;
  d.shard_index = 1;
  d.shard_count = 4;
  ClusterTable& c = d.clusters;
  c.spec.hue_bins = 4;
  c.spec.saturation_bins = 2;
  c.spec.value_bins = 3;
  c.spec.occupancy_nx = 2;
  c.spec.occupancy_ny = 3;
  c.spec.occupancy_nz = 4;
  c.spec.geometry_dims = 5;
  for (std::size_t i = 0; i < rows; ++i) {
    c.type.push_back(t(rng));
    c.theta_level.push_back(lvl(rng));
    c.occlusion_level.push_back(lvl(rng));
    c.occlusion_ratio.push_back(u(rng));
    c.x_cm.push_back(24 * u(rng));
    c.y_cm.push_back(34 * u(rng));
    c.visib_fract.push_back(u(rng));
    c.px_count_all.push_back(1000 + t(rng));
    c.px_count_visib.push_back(500 + t(rng));
    c.scene_id.push_back(5 + static_cast<std::int64_t>(i % 4));
    c.merged.push_back(static_cast<std::uint8_t>(i % 2));
    for (int k = 0; k < c.spec.histogram_size(); ++k) c.histogram.push_back(u(rng));
    for (int k = 0; k < c.spec.occupancy_size(); ++k) c.occupancy.push_back(u(rng) > 0.5f);
    for (int k = 0; k < c.spec.geometry_dims; ++k) c.geometry.push_back(u(rng));
  }
  for (std::int64_t s = 5; s < 9; ++s) {
    d.scenes.scene_id.push_back(s);
    d.scenes.object_count.push_back(3);
    d.scenes.cluster_count.push_back(2);
    d.scenes.missed_count.push_back(1);
    d.scenes.merged_count.push_back(0);
    d.scenes.spurious_count.push_back(1);
  }
  return d;
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadDataset(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Dataset, RoundTripKeepsEveryColumnAndAttribute) {
  const Dataset d = RandomDataset(37, 7);
  const std::string path = TempPath("roundtrip.h5");
  WriteDataset(path, d);
  const Dataset r = ReadDataset(path);
  EXPECT_EQ(r.path, path);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.tool_version, "test");
  EXPECT_EQ(r.type_names, d.type_names);
  EXPECT_EQ(r.config_yaml, d.config_yaml);
  EXPECT_EQ(r.config_hash, d.config_hash);
  EXPECT_EQ(r.scene_begin, 5);
  EXPECT_EQ(r.scene_end, 9);
  EXPECT_EQ(r.total_scenes, 20);
  EXPECT_EQ(r.shard_index, 1);
  EXPECT_EQ(r.shard_count, 4);
  EXPECT_EQ(r.clusters.spec, d.clusters.spec);
  EXPECT_EQ(r.clusters.rows(), 37u);
  EXPECT_EQ(r.clusters.type, d.clusters.type);
  EXPECT_EQ(r.clusters.theta_level, d.clusters.theta_level);
  EXPECT_EQ(r.clusters.occlusion_level, d.clusters.occlusion_level);
  EXPECT_EQ(r.clusters.occlusion_ratio, d.clusters.occlusion_ratio);
  EXPECT_EQ(r.clusters.x_cm, d.clusters.x_cm);
  EXPECT_EQ(r.clusters.y_cm, d.clusters.y_cm);
  EXPECT_EQ(r.clusters.visib_fract, d.clusters.visib_fract);
  EXPECT_EQ(r.clusters.px_count_all, d.clusters.px_count_all);
  EXPECT_EQ(r.clusters.px_count_visib, d.clusters.px_count_visib);
  EXPECT_EQ(r.clusters.scene_id, d.clusters.scene_id);
  EXPECT_EQ(r.clusters.merged, d.clusters.merged);
  EXPECT_EQ(r.clusters.histogram, d.clusters.histogram);
  EXPECT_EQ(r.clusters.occupancy, d.clusters.occupancy);
  EXPECT_EQ(r.clusters.geometry, d.clusters.geometry);
  EXPECT_EQ(r.scenes.scene_id, d.scenes.scene_id);
  EXPECT_EQ(r.scenes.missed_count, d.scenes.missed_count);
  EXPECT_EQ(r.content_hash, ContentHash(d.clusters));
  std::remove(path.c_str());
}

TEST(Dataset, EmptyTableRoundTrips) {
  Dataset d = RandomDataset(0, 1);
  const std::string path = TempPath("empty.h5");
  WriteDataset(path, d);
  EXPECT_EQ(ReadDataset(path).clusters.rows(), 0u);
  std::remove(path.c_str());
}

TEST(Dataset, SameDatasetGivesSameBytes) {
  const std::string a = TempPath("same_a.h5"), b = TempPath("same_b.h5");
  WriteDataset(a, RandomDataset(100, 3));
  WriteDataset(b, RandomDataset(100, 3));
  const std::string bytes = ReadBytes(a);
  EXPECT_FALSE(bytes.empty());
  EXPECT_EQ(bytes, ReadBytes(b));
  WriteDataset(b, RandomDataset(100, 4));
  EXPECT_NE(bytes, ReadBytes(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(Dataset, ContentHashSeesOneChangedValue) {
  Dataset d = RandomDataset(10, 5);
  const std::string h = ContentHash(d.clusters);
  d.clusters.histogram[17] += 1e-3f;
  EXPECT_NE(ContentHash(d.clusters), h);
}

TEST(Dataset, RejectsMissingAndNonHdf5Files) {
  EXPECT_NE(ErrorOf(TempPath("does_not_exist.h5")).find("cannot open"), std::string::npos);
  const std::string text = TempPath("text.h5");
  std::ofstream(text) << "not hdf5\n";
  EXPECT_NE(ErrorOf(text).find("not an HDF5 file"), std::string::npos);
  std::remove(text.c_str());
}

TEST(Dataset, RejectsHdf5FileThatIsNotADataset) {
  const std::string path = TempPath("foreign.h5");
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  const std::string e = ErrorOf(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("/@format"), std::string::npos) << e;
  EXPECT_NE(e.find("not an actsee dataset"), std::string::npos) << e;
  std::remove(path.c_str());
}

// Writes a valid file, then damages it with the HDF5 API.
template <typename Damage>
std::string ErrorAfterDamage(const std::string& name, Damage damage) {
  const std::string path = TempPath(name);
  WriteDataset(path, RandomDataset(12, 9));
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  damage(f);
  H5Fclose(f);
  std::string e = ErrorOf(path);
  std::remove(path.c_str());
  return e;
}

TEST(Dataset, NamesAMissingColumn) {
  const std::string e = ErrorAfterDamage("missing.h5", [](hid_t f) {
    H5Ldelete(f, "/clusters/histogram", H5P_DEFAULT);
  });
  EXPECT_NE(e.find("/clusters/histogram: missing dataset"), std::string::npos) << e;
}

TEST(Dataset, NamesAMissingAttribute) {
  const std::string e = ErrorAfterDamage("noattr.h5", [](hid_t f) {
    H5Adelete_by_name(f, "/clusters", "hue_bins", H5P_DEFAULT);
  });
  EXPECT_NE(e.find("/clusters@hue_bins: missing attribute"), std::string::npos) << e;
}

TEST(Dataset, NamesAWidthThatDisagreesWithTheSpec) {
  const std::string e = ErrorAfterDamage("width.h5", [](hid_t f) {
    hid_t g = H5Gopen2(f, "/clusters", H5P_DEFAULT);
    hid_t a = H5Aopen(g, "hue_bins", H5P_DEFAULT);
    const std::int64_t v = 5;
    H5Awrite(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
    H5Gclose(g);
  });
  EXPECT_NE(e.find("/clusters/histogram: expected width 30"), std::string::npos) << e;
}

TEST(Dataset, DetectsEditedValues) {
  const std::string e = ErrorAfterDamage("edited.h5", [](hid_t f) {
    hid_t ds = H5Dopen2(f, "/clusters/x_cm", H5P_DEFAULT);
    std::vector<float> x(12, 1.0f);
    H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
    H5Dclose(ds);
  });
  EXPECT_NE(e.find("/@content_hash"), std::string::npos) << e;
}

TEST(Dataset, RejectsTypeOutsideTheCatalog) {
  const std::string e = ErrorAfterDamage("badtype.h5", [](hid_t f) {
    hid_t ds = H5Dopen2(f, "/clusters/type", H5P_DEFAULT);
    std::vector<std::int32_t> t(12, 6);
    H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
    H5Dclose(ds);
  });
  EXPECT_NE(e.find("/clusters/type: row 0: type 6 outside 0..5"), std::string::npos) << e;
}

TEST(Dataset, TruncatedFileIsRefused) {
  const std::string path = TempPath("truncated.h5");
  WriteDataset(path, RandomDataset(50, 2));
  const std::string bytes = ReadBytes(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size() / 2);
  const std::string e = ErrorOf(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  std::remove(path.c_str());
}

TEST(Dataset, UnwritablePathIsAnInputErrorAndLeavesNothing) {
  const std::string path = TempPath("no_such_dir/out.h5");
  try {
    WriteDataset(path, RandomDataset(3, 1));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::ifstream in(path);
  EXPECT_FALSE(in.good());
}

}  // namespace
}  // namespace actsee::datagen
