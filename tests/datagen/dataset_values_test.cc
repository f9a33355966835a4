// The reader's refusal of values outside the schema's range, each named by file,
// column and row.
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
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "tests/datagen/dataset_test_support.h"
#include "tests/support/bad_world_json.h"

namespace actsee::datagen {
namespace {

// The reader's refusal of a file written by the project's own writer (so
// its content hash holds) with one value outside the schema's range.
std::string ErrorOfWritten(const std::string& name, const Dataset& d) {
  const std::string path = TempPath(name);
  WriteDataset(path, d);
  const std::string e = ErrorOf(path);
  std::remove(path.c_str());
  return e;
}

void ExpectRefused(const std::string& e, const std::string& field, const std::string& what) {
  EXPECT_NE(e.find(field), std::string::npos) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(DatasetValues, NanHistogramIsRefusedNamingFileColumnAndRow) {
  Dataset d = RandomDataset(12, 3);
  for (float& v : d.clusters.histogram) v = std::nanf("");
  const std::string e = ErrorOfWritten("nan_hist.h5", d);
  ExpectRefused(e, TempPath("nan_hist.h5") + ": /clusters/histogram: row 0, value 0: nan",
                "expected a finite value in [0, 1]");
}

TEST(DatasetValues, NegativeInfiniteAndAbsurdValuesAreRefused) {
  const std::size_t w =
      static_cast<std::size_t>(RandomDataset(1, 1).clusters.spec.histogram_size());
  for (float bad : {-5.0f, 3e38f, std::numeric_limits<float>::infinity()}) {
    Dataset d = RandomDataset(12, 3);
    d.clusters.histogram[5 * w + 2] = bad;
    ExpectRefused(ErrorOfWritten("bad_hist.h5", d),
                  "/clusters/histogram: row 5, value 2:", "expected a finite value in [0, 1]");
  }
  Dataset d = RandomDataset(12, 3);
  d.clusters.geometry[7] = std::nanf("");
  ExpectRefused(ErrorOfWritten("bad_geometry.h5", d), "/clusters/geometry: row 1, value 2: nan",
                "expected a finite value");
  d = RandomDataset(12, 3);
  d.clusters.occupancy[3] = 2.0f;
  ExpectRefused(ErrorOfWritten("bad_occupancy.h5", d), "/clusters/occupancy: row 0, value 3: 2",
                "expected a finite value in [0, 1]");
}

TEST(DatasetValues, HistogramRowsMustBeNormalised) {
  Dataset d = RandomDataset(12, 3);
  const std::size_t w = static_cast<std::size_t>(d.clusters.spec.histogram_size());
  for (std::size_t k = 0; k < w; ++k) d.clusters.histogram[4 * w + k] = 0.5f;
  ExpectRefused(ErrorOfWritten("unnormalised.h5", d), "/clusters/histogram: row 4: sums to 12",
                "expected 1 (L1-normalised) or 0");
  for (std::size_t k = 0; k < w; ++k) d.clusters.histogram[4 * w + k] = 0.0f;
  EXPECT_EQ(ErrorOfWritten("empty_row.h5", d), "(no error)");  // an empty cluster
}

TEST(DatasetValues, LabelsOutsideTheirRangeAreRefused) {
  auto with = [](auto edit) {
    Dataset d = RandomDataset(12, 3);
    edit(d.clusters);
    return ErrorOfWritten("bad_label.h5", d);
  };
  ExpectRefused(with([](ClusterTable& c) { c.theta_level[2] = 10; }),
                "/clusters/theta_level: row 2: theta level 10 outside 0..9", "");
  ExpectRefused(with([](ClusterTable& c) { c.merged[3] = 2; }),
                "/clusters/merged: row 3: merged flag 2 outside 0..1", "");
  ExpectRefused(with([](ClusterTable& c) { c.visib_fract[1] = std::nanf(""); }),
                "/clusters/visib_fract: row 1: nan", "[0, 1]");
  ExpectRefused(with([](ClusterTable& c) { c.visib_fract[1] = -0.25f; }),
                "/clusters/visib_fract: row 1: -0.25", "[0, 1]");
  ExpectRefused(with([](ClusterTable& c) { c.occlusion_ratio[0] = 1.5f; }),
                "/clusters/occlusion_ratio: row 0: 1.5", "[0, 1]");
  ExpectRefused(with([](ClusterTable& c) { c.px_count_all[6] = -1; }),
                "/clusters/px_count_all: row 6: pixel count -1 outside", "");
  ExpectRefused(with([](ClusterTable& c) { c.scene_id[4] = 9; }),
                "/clusters/scene_id: row 4: scene id 9 outside 5..8", "");
  ExpectRefused(with([](ClusterTable& c) { c.scene_id[4] = 4; }),
                "/clusters/scene_id: row 4: scene id 4 outside 5..8", "");
}

TEST(DatasetValues, SceneRowsAndProvenanceOutsideTheirRangeAreRefused) {
  Dataset d = RandomDataset(12, 3);
  d.scenes.missed_count[1] = -3;
  ExpectRefused(ErrorOfWritten("bad_scene.h5", d), "/scenes/missed_count: row 1: count -3", "");
  d = RandomDataset(12, 3);
  d.scenes.scene_id[0] = 100;
  ExpectRefused(ErrorOfWritten("bad_scene_id.h5", d), "/scenes/scene_id: row 0: scene id 100", "");
  d = RandomDataset(12, 3);
  d.shard_index = 4;  // of 4
  ExpectRefused(ErrorOfWritten("bad_shard.h5", d), "/@shard_index: 4, expected below shard_count 4",
                "");
  d = RandomDataset(12, 3);
  d.total_scenes = -5;
  ExpectRefused(ErrorOfWritten("bad_total.h5", d), "/@total_scenes: -5", "scene_end 9");
  d = RandomDataset(12, 3);
  d.shard_count = -1;
  ExpectRefused(ErrorOfWritten("neg_count.h5", d), "/@shard_count: -1 outside 0..", "");
}

TEST(DatasetValues, ThetaRangeFollowsTheShelfTheFileWasMadeWith) {
  Dataset d = RandomDataset(12, 3);
  d.shelf_json = testing::ShelfJsonWith([](nlohmann::json& j) { j["theta_levels"] = 12; });
  d.clusters.theta_level[2] = 11;
  EXPECT_EQ(ErrorOfWritten("theta12.h5", d), "(no error)");
  d.clusters.theta_level[2] = 12;
  ExpectRefused(ErrorOfWritten("theta12.h5", d), "theta level 12 outside 0..11", "");
  d.clusters.theta_level[2] = 0;
  d.clusters.x_cm[3] = 25.0f;
  ExpectRefused(ErrorOfWritten("x_out.h5", d), "/clusters/x_cm: row 3: 25", "[0, 24]");
}

// The reader reads shelf_json with the one strict reader of it
// (datagen::ShelfFromJson): not JSON, not an object, each of the seven keys
// missing, each kind of value of the wrong kind, each value out of
// core::Shelf::IsValid's range, are each refused in one line naming the
// file, /@shelf_json and the key, before any row is read.
TEST(DatasetValues, EveryKindOfBadShelfJsonIsRefusedNamingTheKey) {
  const std::vector<testing::BadWorldJson> cases = testing::BadShelfJsons();
  ASSERT_EQ(cases.size(), 25u);
  for (const testing::BadWorldJson& c : cases) {
    Dataset d = RandomDataset(12, 3);
    d.shelf_json = c.text;
    EXPECT_EQ(ErrorOfWritten("bad_shelf.h5", d),
              TempPath("bad_shelf.h5") + ": /@shelf_json: " + c.message)
        << c.text;
  }
  // A missing key, a wrong type and an out-of-range value, spelled out.
  Dataset d = RandomDataset(12, 3);
  d.shelf_json = testing::ShelfJsonWith([](nlohmann::json& j) { j.erase("cell_cm"); });
  EXPECT_EQ(ErrorOfWritten("shelf.h5", d),
            TempPath("shelf.h5") + ": /@shelf_json: missing 'cell_cm'");
  d.shelf_json = testing::ShelfJsonWith([](nlohmann::json& j) { j["theta_levels"] = "10"; });
  EXPECT_EQ(ErrorOfWritten("shelf.h5", d),
            TempPath("shelf.h5") + ": /@shelf_json: theta_levels: expected an integer");
  d.shelf_json = testing::ShelfJsonWith([](nlohmann::json& j) { j["depth_cm"] = 0; });
  EXPECT_EQ(ErrorOfWritten("shelf.h5", d),
            TempPath("shelf.h5") + ": /@shelf_json: depth_cm: must be in (0, 10000], got 0");
  // The partial shelves the reader once took ("{}": the bounds' defaults).
  d.shelf_json = R"({"depth_cm": 24, "width_cm": 34, "theta_levels": 10})";
  EXPECT_EQ(ErrorOfWritten("shelf.h5", d),
            TempPath("shelf.h5") + ": /@shelf_json: missing 'height_cm'");
  d.shelf_json = "{}";
  EXPECT_EQ(ErrorOfWritten("shelf.h5", d),
            TempPath("shelf.h5") + ": /@shelf_json: missing 'depth_cm'");
}

}  // namespace
}  // namespace actsee::datagen
