// The dataset file's schema in code (docs/dataset.md): the format's name and
// version, the HDF5 types of the columns (listed in order in
// dataset_columns.h), the content hash and the feature-spec checks. Private to datagen:
// the writer and the merge (dataset_io.cc) and the reader (dataset_read.cc)
// share it, so the three cannot disagree on a column.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/fnv1a.h"
#include "datagen/dataset.h"
#include "datagen/dataset_columns.h"
#include "datagen/hdf5_file.h"

namespace actsee::datagen::internal {

inline constexpr const char* kFormat = "actsee-dataset";
// 2: the cluster columns cell and region_ratio and the /missed group
// (docs/dataset.md). Version 1 files are refused with a message to regenerate them.
inline constexpr std::int64_t kFormatVersion = 2;

template <typename T>
hid_t MemType() {
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

template <typename T>
hid_t FileType() {
  if constexpr (std::is_same_v<T, float>) return H5T_IEEE_F32LE;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_STD_I32LE;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
}

// The three row groups of a file.
enum class Group { kClusters, kScenes, kMissed };

// The columns of any table, and the words naming its group: what the
// per-group writing, reading and checking below share.
template <typename Table>
inline constexpr bool kIsClusterTable = std::is_same_v<std::remove_const_t<Table>, ClusterTable>;
template <typename Table>
inline constexpr bool kIsMissedTable = std::is_same_v<std::remove_const_t<Table>, MissedTable>;

template <typename Table>
constexpr Group GroupKindOf() {
  return kIsClusterTable<Table> ? Group::kClusters
                                : (kIsMissedTable<Table> ? Group::kMissed : Group::kScenes);
}

template <typename Table, typename F>
void ForEachColumn(Table& t, F&& f) {
  if constexpr (kIsClusterTable<Table>) {
    ForEachClusterColumn(t, f);
  } else if constexpr (kIsMissedTable<Table>) {
    ForEachMissedColumn(t, f);
  } else {
    ForEachSceneColumn(t, f);
  }
}

inline const char* GroupName(Group g) {  // the HDF5 group
  return g == Group::kClusters ? "/clusters" : g == Group::kMissed ? "/missed" : "/scenes";
}

template <typename Table>
const char* GroupOf() {
  return GroupName(GroupKindOf<Table>());
}

template <typename Table>
const char* ColumnKind() {  // in messages: "cluster column x"
  return kIsClusterTable<Table> ? "cluster" : kIsMissedTable<Table> ? "missed-object" : "scene";
}

// The content hash: 64-bit FNV-1a over, for each cluster column in schema
// order, its name, its value count and its values. Fed in pieces, so a merge
// can hash columns it never holds whole.
class ContentHasher {
 public:
  void BeginColumn(const char* name, std::uint64_t values) {
    Add(name, std::strlen(name));
    Add(&values, sizeof values);
  }
  void Add(const void* data, std::size_t size) { h_ = Fnv1a64(data, size, h_); }
  std::string Hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = kFnv1aOffsetBasis;
};

// Written first and replaced once the columns are hashed: a hash has 16 hex
// digits, so the attribute keeps its size and place in the file.
inline constexpr const char* kHashPlaceholder = "0000000000000000";

inline std::size_t Values(std::size_t rows, std::size_t width) {
  return rows * std::max<std::size_t>(width, 1);
}

inline void CheckSpec(const FeatureSpec& s, const std::string& where) {
  std::string why;
  if (!s.IsValid(&why)) throw InputError(where + ": feature spec " + why);
}

inline std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += '\n';
    out += names[i];
  }
  return out;
}

inline std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// Calls f(column) with the column of table t named `name`.
template <typename Table, typename F>
void WithColumn(const Table& t, const char* name, F&& f) {
  auto pick = [&](const char* n, const auto& column, std::size_t) {
    if (std::strcmp(n, name) == 0) f(column);
  };
  ForEachColumn(t, pick);
}

}  // namespace actsee::datagen::internal
