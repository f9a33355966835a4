// Round trip of the HDF5 dataset, byte-identical rewriting, and the reader's
// refusal of every malformed file with a message naming the field.
#include "datagen/dataset.h"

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
#include "datagen/coverage.h"
#include "datagen/dataset_file.h"
#include "tests/datagen/dataset_test_support.h"

namespace actsee::datagen {
namespace {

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
  EXPECT_EQ(r.clusters.cell, d.clusters.cell);
  EXPECT_EQ(r.clusters.region_ratio, d.clusters.region_ratio);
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
  ASSERT_EQ(r.missed.rows(), 4u);
  EXPECT_EQ(r.missed.scene_id, d.missed.scene_id);
  EXPECT_EQ(r.missed.type, d.missed.type);
  EXPECT_EQ(r.missed.theta_level, d.missed.theta_level);
  EXPECT_EQ(r.missed.cell, d.missed.cell);
  EXPECT_EQ(r.missed.occlusion_ratio, d.missed.occlusion_ratio);
  EXPECT_EQ(r.missed.region_ratio, d.missed.region_ratio);
  EXPECT_EQ(r.missed.visib_fract, d.missed.visib_fract);
  EXPECT_EQ(r.missed.px_count_visib, d.missed.px_count_visib);
  EXPECT_EQ(r.content_hash, ContentHash(d.clusters, d.missed));
  EXPECT_NE(r.content_hash, ContentHash(d.clusters));  // the missed rows are in the identity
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
  const std::string e = ErrorAfterDamage(
      "missing.h5", [](hid_t f) { H5Ldelete(f, "/clusters/histogram", H5P_DEFAULT); });
  EXPECT_NE(e.find("/clusters/histogram: missing dataset"), std::string::npos) << e;
}

TEST(Dataset, NamesAMissingAttribute) {
  const std::string e = ErrorAfterDamage(
      "noattr.h5", [](hid_t f) { H5Adelete_by_name(f, "/clusters", "hue_bins", H5P_DEFAULT); });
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

void SetIntAttribute(hid_t f, const char* group, const char* name, std::int64_t v) {
  hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  hid_t a = H5Aopen(g, name, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
  H5Gclose(g);
}

TEST(Dataset, FeatureSpecThatOverflowsAnIntIsRefusedByName) {
  // 2 x 3 x 67108872 wraps a 32-bit int; 2^33 does not fit one at all.
  std::string e = ErrorAfterDamage(
      "overflow.h5", [](hid_t f) { SetIntAttribute(f, "/clusters", "occupancy_nz", 67108872); });
  EXPECT_NE(e.find(": /clusters: feature spec occupancy_nz: 67108872 outside 1..64"),
            std::string::npos)
      << e;
  e = ErrorAfterDamage("overflow2.h5", [](hid_t f) {
    SetIntAttribute(f, "/clusters", "hue_bins", std::int64_t{1} << 33);
  });
  EXPECT_NE(e.find("/clusters@hue_bins: 8589934592 outside 1.."), std::string::npos) << e;
}

// Replaces the root attribute `name` by a string attribute of another kind
// (as h5py writes them): fixed-length ASCII, or variable-length.
void RewriteAsForeignString(hid_t f, const char* name, const std::string& value, bool variable) {
  H5Adelete(f, name);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, variable ? H5T_VARIABLE : value.size());
  H5Tset_cset(type, variable ? H5T_CSET_UTF8 : H5T_CSET_ASCII);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  if (variable) {
    H5Awrite(a, type, &text);
  } else {
    H5Awrite(a, type, text);
  }
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

TEST(Dataset, ReadsAsciiAndVariableLengthStringsAsH5pyWritesThem) {
  for (bool variable : {false, true}) {
    const std::string e = ErrorAfterDamage("ascii.h5", [&](hid_t f) {
      RewriteAsForeignString(f, "format", "actsee-dataset", variable);
      RewriteAsForeignString(f, "tool_version", "h5py-edited", variable);
    });
    EXPECT_EQ(e, "(no error)") << (variable ? "variable-length" : "fixed-length ASCII");
  }
  const std::string e = ErrorAfterDamage("ascii_wrong.h5", [&](hid_t f) {
    RewriteAsForeignString(f, "format", "something-else", false);
  });
  EXPECT_NE(e.find("/@format: missing or not 'actsee-dataset'"), std::string::npos) << e;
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

// The fuzzers read files from memory: the same dataset, and the same
// message for a damaged file, as the file on disk gives.
TEST(Dataset, ReadsAFileImageAsItReadsTheFile) {
  const Dataset d = RandomDataset(37, 7);
  const std::string path = TempPath("image.h5");
  WriteDataset(path, d);
  const Dataset r = internal::ReadDatasetImage("in-memory.h5", ReadBytes(path));
  EXPECT_EQ(r.path, "in-memory.h5");
  EXPECT_EQ(r.content_hash, ReadDataset(path).content_hash);
  EXPECT_EQ(r.clusters.histogram, d.clusters.histogram);
  EXPECT_EQ(r.scenes.spurious_count, d.scenes.spurious_count);
  EXPECT_EQ(r.missed.px_count_visib, d.missed.px_count_visib);
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hid_t ds = H5Dopen2(f, "/clusters/x_cm", H5P_DEFAULT);
  const std::vector<float> x(37, 1.0f);
  H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
  H5Dclose(ds);
  H5Fclose(f);
  std::string from_image = "(no error)";
  try {
    internal::ReadDatasetImage(path, ReadBytes(path));
  } catch (const InputError& e) {
    from_image = e.what();
  }
  EXPECT_NE(from_image.find("/@content_hash"), std::string::npos) << from_image;
  EXPECT_EQ(from_image, ErrorOf(path));
  EXPECT_THROW(internal::ReadDatasetImage("cut.h5", ReadBytes(path).substr(0, 600)), InputError);
  std::remove(path.c_str());
}

TEST(Dataset, RefusesVersionOneSayingWhatIsMissingAndHowToRegenerate) {
  const std::string e = ErrorAfterDamage("v1.h5", [](hid_t f) {
    hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
    const std::int64_t v = 1;
    H5Awrite(a, H5T_NATIVE_INT64, &v);
    H5Aclose(a);
  });
  EXPECT_NE(e.find("/@format_version: version 1 is not supported (expected 2)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("per-region occlusion labels"), std::string::npos) << e;
  EXPECT_NE(e.find("actsee datagen"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;  // one line
}

TEST(Dataset, NamesMissingPerRegionLabelsAndMissedObjects) {
  std::string e =
      ErrorAfterDamage("nocell.h5", [](hid_t f) { H5Ldelete(f, "/clusters/cell", H5P_DEFAULT); });
  EXPECT_NE(e.find("/clusters/cell: missing dataset"), std::string::npos) << e;
  e = ErrorAfterDamage("noregion.h5",
                       [](hid_t f) { H5Ldelete(f, "/clusters/region_ratio", H5P_DEFAULT); });
  EXPECT_NE(e.find("/clusters/region_ratio: missing dataset"), std::string::npos) << e;
  e = ErrorAfterDamage("nomissed.h5", [](hid_t f) { H5Ldelete(f, "/missed", H5P_DEFAULT); });
  EXPECT_NE(e.find("missed"), std::string::npos) << e;
  e = ErrorAfterDamage("badcell.h5", [](hid_t f) {
    hid_t ds = H5Dopen2(f, "/missed/cell", H5P_DEFAULT);
    std::vector<std::int32_t> c(4, 16);
    H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data());
    H5Dclose(ds);
  });
  EXPECT_NE(e.find("/missed/cell: row 0: cell 16 outside 0..15"), std::string::npos) << e;
  e = ErrorAfterDamage("editedmissed.h5", [](hid_t f) {
    hid_t ds = H5Dopen2(f, "/missed/occlusion_ratio", H5P_DEFAULT);
    std::vector<float> x(4, 0.5f);
    H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
    H5Dclose(ds);
  });
  EXPECT_NE(e.find("/@content_hash"), std::string::npos) << e;
}

TEST(Coverage, CountsClustersAndMissedObjectsPerCellAndKnowsSelfOcclusion) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  Dataset d = RandomDataset(0, 1);
  d.type_names = catalog.Names();
  ClusterTable& c = d.clusters;
  Dataset one = RandomDataset(1, 2);
  c = one.clusters;
  c.type = {0};
  c.theta_level = {7};
  c.cell = {12};  // n3p0
  c.merged = {0};
  d.missed = MissedTable{};
  std::mt19937_64 rng(1);
  AddMissed(&d.missed, 5, 0, rng);  // type 0, theta 0, cell 0
  const CoverageReport r = Coverage(d, catalog, shelf, core::Camera{});
  EXPECT_EQ(r.cells[0], 16);
  EXPECT_EQ(r.cells[2], 10);
  EXPECT_EQ(r.counts[r.Index(0, 7, 12)], 1);
  EXPECT_EQ(r.missed[r.Index(0, 0, 0)], 1);
  EXPECT_EQ(r.Samples(r.Index(0, 0, 0)), 1);
  // At theta level 3 (108 degrees) the pink half stands in front of the
  // blue one: a visible blue region (level 0) is impossible; side-on
  // (theta 0) every cell is reachable.
  EXPECT_NE(r.impossible[r.Index(0, 3, 0)].find("own other half"), std::string::npos);
  EXPECT_TRUE(r.impossible[r.Index(0, 0, 0)].empty());
  EXPECT_TRUE(r.impossible[r.Index(2, 3, 0)].empty());
  c.cell = {16};
  EXPECT_THROW(Coverage(d, catalog, shelf, core::Camera{}), InputError);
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

void ExpectRefused(const std::string& e, const std::string& field, const std::string& what) {
  EXPECT_NE(e.find(field), std::string::npos) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// Replaces /clusters/<name> (12 rows of int32 in the file above) by a
// dataset of `type`, created with `dcpl`; write(ds) fills it.
template <typename Write>
void ReplaceTypeColumn(hid_t f, hid_t type, hid_t dcpl, Write write) {
  H5Ldelete(f, "/clusters/type", H5P_DEFAULT);
  const hsize_t dims[1] = {12};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(f, "/clusters/type", type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  write(ds);
  H5Dclose(ds);
  H5Sclose(space);
}

// A damaged datatype size (an int32 whose size field says 16777220 bytes)
// made libhdf5 1.10.8 read past its buffer inside H5Dread; a type of any
// size but HDF5's standard ones is refused before the read.
TEST(DatasetStorage, ANonStandardNumberTypeIsRefusedBeforeItIsRead) {
  const std::string e = ErrorAfterDamage("oddtype.h5", [](hid_t f) {
    hid_t type = H5Tcopy(H5T_STD_I32LE);
    H5Tset_size(type, 5);  // 32 bits of precision in 5 bytes
    ReplaceTypeColumn(f, type, H5P_DEFAULT, [&](hid_t ds) {
      std::vector<std::int32_t> t(12, 1);
      H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
    });
    H5Tclose(type);
  });
  ExpectRefused(e, "/clusters/type", "non-standard 5 bytes number type");
}

// A chunk whose filter mask says "deflate skipped" but which holds fewer
// bytes than the chunk: libhdf5 1.10.8 copies the chunk's nominal size out
// of the shorter buffer (the heap overflow the byte fuzzer found).
TEST(DatasetStorage, AChunkShorterThanItsExtentIsRefusedBeforeItIsRead) {
  const std::string e = ErrorAfterDamage("shortchunk.h5", [](hid_t f) {
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    const hsize_t chunk[1] = {12};
    H5Pset_chunk(dcpl, 1, chunk);
    H5Pset_deflate(dcpl, 4);
    ReplaceTypeColumn(f, H5T_STD_I32LE, dcpl, [](hid_t ds) {
      const hsize_t offset[1] = {0};
      const std::int32_t raw[3] = {1, 2, 3};  // 12 bytes where the chunk holds 48
      H5Dwrite_chunk(ds, H5P_DEFAULT, 1u, offset, sizeof raw, raw);
    });
    H5Pclose(dcpl);
  });
  ExpectRefused(e, "/clusters/type", "chunk at row 0: 12 bytes stored, expected 48 bytes");
}

TEST(DatasetStorage, ContiguousAndUncompressedColumnsAsH5pyWritesThemAreRead) {
  const std::string path = TempPath("contiguous.h5");
  const Dataset d = RandomDataset(12, 9);
  WriteDataset(path, d);
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ReplaceTypeColumn(f, H5T_STD_I64BE, H5P_DEFAULT, [&](hid_t ds) {  // another width and order
    H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.clusters.type.data());
  });
  H5Fclose(f);
  EXPECT_EQ(ReadDataset(path).clusters.type, d.clusters.type);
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

// A 300 KB tmpfs, mounted for the test where it may (root), so that a
// write fills the disk; unmounted at the end.
class FullDisk {
 public:
  FullDisk() {
    std::string pattern = ::testing::TempDir() + "actsee_full_disk_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      why_ = "mkdtemp failed";
      return;
    }
    dir_ = pattern;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=300k") != 0) {
      why_ = std::string("cannot mount a tmpfs (needs root): ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~FullDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    if (!dir_.empty()) ::rmdir(dir_.c_str());
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  std::string File(const std::string& name) const { return dir_ + "/" + name; }
  std::size_t Entries() const {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) n += e.exists() ? 1 : 0;
    return n;
  }

 private:
  std::string dir_, why_;
  bool mounted_ = false;
};

// Runs write() in a child process that then exits as `actsee` does (exit
// handlers included, where HDF5 closes what is left open): its exit code,
// -signal when a signal ended it, and the InputError's message in *message.
int ExitOfChild(const std::function<void()>& write, std::string* message) {
  const std::string message_file = TempPath("child_message.txt");
  std::remove(message_file.c_str());
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 0;
    try {
      write();
    } catch (const InputError& e) {
      std::ofstream(message_file) << e.what();
      code = 1;
    }
    std::exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  *message = ReadBytes(message_file);
  std::remove(message_file.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(DatasetFullDisk, WriteFailsWithOneLineAndLeavesNoFile) {
  const FullDisk disk;
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const Dataset d = RandomDataset(20000, 4);  // about 4 MB: cannot fit
  const std::string path = disk.File("big.h5");
  std::string message;
  EXPECT_EQ(ExitOfChild([&] { WriteDataset(path, d); }, &message), 1) << message;
  EXPECT_NE(message.find(path + ": cannot write the dataset"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(disk.Entries(), 0u);  // neither the file nor its temporary
}

TEST(DatasetFullDisk, MergeFailsWithOneLineAndLeavesNoFile) {
  const FullDisk disk;
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const Dataset run = RunRows(6000, 8);
  const std::string a = TempPath("full_a.h5"), b = TempPath("full_b.h5");
  WriteDataset(a, Shard(run, 0, 3000, 0, 2));
  WriteDataset(b, Shard(run, 3000, 6000, 1, 2));
  const std::string out = disk.File("merged.h5");
  std::string message;
  EXPECT_EQ(ExitOfChild([&] { MergeDatasetFiles({a, b}, out); }, &message), 1) << message;
  EXPECT_NE(message.find(out + ": cannot write the dataset"), std::string::npos) << message;
  EXPECT_EQ(disk.Entries(), 0u);
  for (const std::string& p : {a, b}) std::remove(p.c_str());
}

}  // namespace
}  // namespace actsee::datagen
