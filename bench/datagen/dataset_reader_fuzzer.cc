// Structure-aware libFuzzer target of the dataset reader: the input is a
// recipe, not a file. It draws a small dataset (bench/datagen/fuzz_dataset.h:
// values valid or just outside their range), writes it with the project's
// own writer, then damages the file through the HDF5 C API as a careless
// tool or hand would: columns deleted, or replaced by ones of another type,
// rank, width, length or layout; attributes deleted or replaced by other
// types (integers of every width, floats, strings of any bytes, arrays,
// empty ones); groups replaced or deleted; objects added. Every file is
// valid HDF5, so every crash found is actsee's. ReadDataset, and the merge
// of the file, must succeed or throw InputError, and a merged file must
// read back; anything else aborts.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/datagen/fuzz_dataset.h"
#include "bench/datagen/fuzz_file_cache.h"
#include "bench/fuzz/seed_corpus.h"
#include "core/error.h"
#include "datagen/dataset.h"
#include "datagen/dataset_file.h"
#include "datagen/dataset_schema.h"

namespace {

using actsee::datagen::internal::Handle;

const char* const kGroups[] = {"clusters", "scenes", "missed"};
const char* const kColumns[] = {"type",
                                "theta_level",
                                "occlusion_level",
                                "occlusion_ratio",
                                "cell",
                                "region_ratio",
                                "x_cm",
                                "y_cm",
                                "visib_fract",
                                "px_count_all",
                                "px_count_visib",
                                "scene_id",
                                "merged",
                                "histogram",
                                "occupancy",
                                "geometry",
                                "object_count",
                                "cluster_count",
                                "missed_count",
                                "merged_count",
                                "spurious_count"};
const char* const kRootAttributes[] = {
    "format",      "format_version", "tool_version", "seed",        "content_hash", "config_hash",
    "config_yaml", "catalog_json",   "shelf_json",   "camera_json", "type_names",   "scene_begin",
    "scene_end",   "total_scenes",   "shard_index",  "shard_count"};
const char* const kGroupAttributes[] = {
    "rows",         "colour_space", "hue_bins",     "saturation_bins",    "value_bins",
    "occupancy_nx", "occupancy_ny", "occupancy_nz", "occupancy_voxel_cm", "geometry_dims"};

hid_t PickType(FuzzedDataProvider& in) {
  const hid_t kTypes[] = {H5T_STD_I8LE,   H5T_STD_U8LE,   H5T_STD_I16BE, H5T_STD_I32LE,
                          H5T_STD_I32BE,  H5T_STD_I64LE,  H5T_STD_U64LE, H5T_IEEE_F32LE,
                          H5T_IEEE_F32BE, H5T_IEEE_F64LE, H5T_STD_B8LE,  H5T_STD_U32LE};
  return in.PickValueInArray(kTypes);
}

// A string type of `size` bytes (0: variable length) in ASCII or UTF-8.
Handle StringType(FuzzedDataProvider& in, std::size_t size) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), size == 0 ? H5T_VARIABLE : size);
  H5Tset_cset(t.get(), in.ConsumeBool() ? H5T_CSET_UTF8 : H5T_CSET_ASCII);
  H5Tset_strpad(t.get(), in.ConsumeBool() ? H5T_STR_NULLPAD : H5T_STR_NULLTERM);
  return t;
}

// Fills n bytes from the input (zeros once it runs out).
std::vector<unsigned char> Bytes(FuzzedDataProvider& in, std::size_t n) {
  std::vector<unsigned char> b = in.ConsumeBytes<unsigned char>(n);
  b.resize(n, 0);
  return b;
}

// Replaces (or adds) attribute `name` of `object` with one of a drawn type.
void PutAttribute(hid_t object, const char* name, FuzzedDataProvider& in) {
  if (H5Aexists(object, name) > 0) H5Adelete(object, name);
  const int kind = in.ConsumeIntegralInRange(0, 5);
  const hsize_t two = 2;
  Handle space(kind == 4   ? H5Screate_simple(1, &two, nullptr)
               : kind == 5 ? H5Screate(H5S_NULL)
                           : H5Screate(H5S_SCALAR),
               H5Sclose);
  if (kind == 0 || kind == 1) {  // a fixed or variable-length string
    const std::string text = kind == 0 ? in.ConsumeRandomLengthString(80) : "";
    if (kind == 0) {
      Handle t = StringType(in, std::max<std::size_t>(text.size(), 1));
      Handle a(H5Acreate2(object, name, t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
      std::string padded = text.empty() ? std::string(1, '\0') : text;
      H5Awrite(a.get(), t.get(), padded.data());
    } else {
      Handle t = StringType(in, 0);
      Handle a(H5Acreate2(object, name, t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
      const std::string value = in.ConsumeRandomLengthString(80);
      const char* p = value.c_str();
      H5Awrite(a.get(), t.get(), &p);
    }
    return;
  }
  const hid_t type = kind == 3 ? H5T_IEEE_F64LE : PickType(in);
  Handle a(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (kind == 5) return;
  const std::int64_t v[2] = {actsee::fuzz::SpecialInt(in), actsee::fuzz::SpecialInt(in)};
  const double f[2] = {actsee::fuzz::SpecialFloat(in), 1.5};
  if (kind == 3) {
    H5Awrite(a.get(), H5T_NATIVE_DOUBLE, f);
  } else {
    H5Awrite(a.get(), H5T_NATIVE_INT64, v);  // converted (or clipped) to the type
  }
}

// Replaces (or adds) dataset `name` of `group` with one of a drawn type,
// rank, shape and layout, its bytes from the input.
void PutColumn(hid_t group, const char* name, FuzzedDataProvider& in) {
  if (H5Lexists(group, name, H5P_DEFAULT) > 0) H5Ldelete(group, name, H5P_DEFAULT);
  const int rank = in.ConsumeIntegralInRange(0, 3);
  hsize_t dims[3] = {in.ConsumeIntegralInRange<hsize_t>(0, 20),
                     in.ConsumeIntegralInRange<hsize_t>(0, 12),
                     in.ConsumeIntegralInRange<hsize_t>(1, 3)};
  const bool is_string = in.ConsumeIntegralInRange(0, 9) == 0;
  Handle string_type = is_string ? StringType(in, 4) : Handle();
  const hid_t type = is_string ? string_type.get() : PickType(in);
  Handle space(rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  std::size_t n = 1;
  for (int k = 0; k < rank; ++k) n *= dims[k];
  if (rank > 0 && n > 0 && in.ConsumeBool()) {
    hsize_t chunk[3];
    for (int k = 0; k < rank; ++k) chunk[k] = in.ConsumeIntegralInRange<hsize_t>(1, dims[k] + 2);
    for (int k = 0; k < rank; ++k) chunk[k] = std::max<hsize_t>(1, std::min(chunk[k], dims[k]));
    H5Pset_chunk(dcpl.get(), rank, chunk);
    if (in.ConsumeBool()) H5Pset_shuffle(dcpl.get());
    if (in.ConsumeBool()) H5Pset_deflate(dcpl.get(), 1);
    if (in.ConsumeBool()) H5Pset_fletcher32(dcpl.get());
  }
  Handle ds(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid() || n == 0 || !in.ConsumeBool()) return;  // unwritten: the fill value
  const std::vector<unsigned char> bytes = Bytes(in, n * H5Tget_size(type));
  H5Dwrite(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
}

// One damage to the written file.
void Damage(hid_t file, FuzzedDataProvider& in) {
  const char* group_name = in.PickValueInArray(kGroups);
  Handle group(H5Gopen2(file, group_name, H5P_DEFAULT), H5Gclose);
  Handle root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0:
      if (group.valid()) H5Ldelete(group.get(), in.PickValueInArray(kColumns), H5P_DEFAULT);
      break;
    case 1:
    case 2:
      if (group.valid()) PutColumn(group.get(), in.PickValueInArray(kColumns), in);
      break;
    case 3:
      H5Adelete(root.get(), in.PickValueInArray(kRootAttributes));
      break;
    case 4:
      PutAttribute(root.get(), in.PickValueInArray(kRootAttributes), in);
      break;
    case 5:
      if (group.valid()) PutAttribute(group.get(), in.PickValueInArray(kGroupAttributes), in);
      break;
    case 6:  // a group replaced by a dataset, or gone
      group.Reset();
      H5Ldelete(file, group_name, H5P_DEFAULT);
      if (in.ConsumeBool()) PutColumn(file, group_name, in);
      break;
    default:  // something extra
      if (group.valid()) {
        PutColumn(group.get(), "extra", in);
        PutAttribute(group.get(), "extra", in);
      }
  }
}

// A dataset that reads is whole: every column has its rows.
void CheckWhole(const actsee::datagen::Dataset& d) {
  const auto& c = d.clusters;
  const std::size_t rows = c.rows();
  if (c.histogram.size() != rows * c.spec.histogram_size() ||
      c.occupancy.size() != rows * c.spec.occupancy_size() ||
      c.geometry.size() != rows * c.spec.geometry_dims || c.scene_id.size() != rows ||
      d.missed.region_ratio.size() != 2 * d.missed.rows() ||
      d.scenes.spurious_count.size() != d.scenes.rows()) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  actsee::fuzz::KeepHdf5FreeLists();
  // A few recipes (most bytes valid datasets).
  actsee::fuzz::WriteSeedsIfNew(*argc, *argv, actsee::fuzz::RecipeSeeds(4, 512, 53, 7));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The writer and the merge take paths; the file itself is read from memory.
  static const std::string path = actsee::fuzz::ScratchPath("actsee-dataset-fuzz", ".h5");
  static const std::string merged = actsee::fuzz::ScratchPath("actsee-dataset-fuzz", "-merged.h5");
  static actsee::fuzz::WrittenFiles written;
  FuzzedDataProvider in(data, size);
  // One input in eight is merged too (each HDF5 file opened costs the
  // most). Drawn first: an input the dataset has used up draws 0 from then
  // on, and so had been merged every time (two inputs in three).
  const bool merge = in.ConsumeIntegralInRange(0, 7) == 7;
  const actsee::datagen::Dataset d = actsee::fuzz::FuzzDataset(in);
  const std::string* image = nullptr;  // the written file's bytes, or the damaged ones
  try {
    bool hit = false;
    image = &written.Write(path, d, &hit).bytes;
  } catch (const actsee::InputError&) {
    return 0;  // a spec the writer refuses (never drawn; kept for safety)
  }
  std::string damaged;
  if (const int damages = in.ConsumeIntegralInRange(0, 3); damages > 0) {
    actsee::datagen::internal::QuietErrors quiet;
    Handle file = actsee::fuzz::OpenImage(*image, H5F_ACC_RDWR);
    if (!file.valid()) std::abort();
    for (int n = damages; n > 0; --n) Damage(file.get(), in);
    damaged = actsee::fuzz::ImageOf(file.get());
    image = &damaged;
  }
  try {
    CheckWhole(actsee::datagen::internal::ReadDatasetImage(path, *image));
  } catch (const actsee::InputError&) {
  }
  if (merge) {  // the merge reads its input from disk: ReadDataset's own open
    actsee::fuzz::WriteFileBytes(path, *image);
    bool merged_ok = false;
    try {
      actsee::datagen::MergeDatasetFiles({path}, merged);
      merged_ok = true;
    } catch (const actsee::InputError&) {
    }
    // What the merge writes, the reader reads (an InputError here aborts).
    if (merged_ok) CheckWhole(actsee::datagen::ReadDataset(merged));
    std::remove(path.c_str());
    std::remove(merged.c_str());
  }
  return 0;
}
