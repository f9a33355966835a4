// Reader of the observation table format (tables/FORMAT.md, version 3.2 and
// the older versions it still reads): a bounds-checked cursor over the
// bytes, every field validated before the table is built.
#include "planner/table_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/table_format.h"

namespace actsee::planner {
namespace {

using namespace table_format;  // NOLINT: the format's limits, name rules and CRC

std::string Hex32(std::uint32_t v) {
  static const char* kDigits = "0123456789abcdef";
  std::string s = "0x";
  for (int i = 7; i >= 0; --i) s.push_back(kDigits[(v >> (4 * i)) & 0xF]);
  return s;
}

// Bounds-checked little-endian reads; every failure names the field and the
// byte offset.
class Cursor {
 public:
  Cursor(std::string_view bytes, std::size_t end, const std::string& name)
      : bytes_(bytes), end_(end), name_(name) {}

  [[noreturn]] void Fail(const std::string& what) const { FailAt(what, offset_); }
  [[noreturn]] void FailAt(const std::string& what, std::size_t at) const {
    throw InputError("table file '" + name_ + "': " + what + " (at byte " + std::to_string(at) +
                     ")");
  }

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return end_ - offset_; }

  void Need(std::size_t n, const std::string& field) const {
    if (n > remaining()) {
      Fail(field + ": needs " + std::to_string(n) + " bytes, only " + std::to_string(remaining()) +
           " left before the CRC");
    }
  }
  std::uint8_t U8(const std::string& field) {
    Need(1, field);
    return static_cast<std::uint8_t>(bytes_[offset_++]);
  }
  std::uint16_t U16(const std::string& field) {
    Need(2, field);
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i) {
      v = static_cast<std::uint16_t>(v |
                                     (static_cast<std::uint8_t>(bytes_[offset_ + i]) << (8 * i)));
    }
    offset_ += 2;
    return v;
  }
  std::uint32_t U32(const std::string& field) {
    Need(4, field);
    std::uint32_t v = RawU32(offset_);
    offset_ += 4;
    return v;
  }
  std::uint32_t RawU32(std::size_t at) const {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes_[at + i])) << (8 * i);
    }
    return v;
  }
  std::string_view Bytes(std::size_t n, const std::string& field) {
    Need(n, field);
    std::string_view s = bytes_.substr(offset_, n);
    offset_ += n;
    return s;
  }
  void Skip(std::size_t n, const std::string& field) {
    Need(n, field);
    offset_ += n;
  }
  // A count that must lie in lo..hi: "<field> is N, expected lo..hi".
  std::uint32_t U32InRange(const std::string& field, std::uint32_t lo, std::uint32_t hi) {
    const std::size_t at = offset_;
    const std::uint32_t v = U32(field);
    if (v < lo || v > hi) {
      FailAt(field + " is " + std::to_string(v) + ", expected " + std::to_string(lo) + ".." +
                 std::to_string(hi),
             at);
    }
    return v;
  }
  // A name after its one-byte length (1..kMaxNameBytes), every character
  // passing `ok` (`allowed` says which in messages). `what` is the name's
  // word within `field` ("key" in a provenance entry; empty for a type name).
  std::string Name(const std::string& field, const std::string& what, bool (*ok)(char),
                   const char* allowed) {
    const std::string named = what.empty() ? field : field + " " + what;
    const std::string lead = what.empty() ? "" : what + " ";
    const std::size_t at = offset_;
    const std::uint8_t length = U8(named + " length");
    if (length < 1 || length > kMaxNameBytes) {
      FailAt(field + ": " + lead + "length " + std::to_string(length) + ", expected 1.." +
                 std::to_string(kMaxNameBytes),
             at);
    }
    std::string text(Bytes(length, named));
    for (char c : text) {
      if (!ok(c)) {
        FailAt(field + ": " + (what.empty() ? "a character" : what + " has a character") +
                   " outside " + allowed,
               at + 1);
      }
    }
    return text;
  }

 private:
  std::string_view bytes_;
  std::size_t end_;  // the CRC's offset
  std::string name_;
  std::size_t offset_ = 0;
};

// The header's dimensions. Version 1 has no region levels and no cell
// schemes: its O field is W, and every type is kWhole.
struct Dimensions {
  std::uint16_t major = 0;
  std::uint32_t types = 0, thetas = 0, whole = 0, region = 1, entries = 0;
};

struct Framing {
  std::uint16_t major = 0, minor = 0;
  std::size_t crc_at = 0;  // the CRC's offset
};

// Magic, version, size and CRC: the checks that come before any field is
// believed.
Framing CheckFraming(std::string_view bytes, const std::string& name) {
  auto fail = [&](const std::string& what, std::size_t at) {
    throw InputError("table file '" + name + "': " + what + " (at byte " + std::to_string(at) +
                     ")");
  };
  const std::size_t size = bytes.size();
  // Magic first, on as many bytes as there are: a file that is not a table
  // says so even when it is short.
  const std::size_t magic_bytes = std::min(size, sizeof kMagic);
  if (size == 0) fail("empty file, expected an observation table (magic ACTSPTAB)", 0);
  if (std::memcmp(bytes.data(), kMagic, magic_bytes) != 0) {
    fail("bad magic, not an actsee observation table (expected the bytes ACTSPTAB)", 0);
  }
  if (size < kV1HeaderBytes) {
    fail("truncated: " + std::to_string(size) + " bytes, the header alone needs " +
             std::to_string(kV1HeaderBytes),
         size);
  }
  Cursor header(bytes, kV1HeaderBytes, name);
  header.Skip(sizeof kMagic, "magic");
  const std::uint16_t major = header.U16("major version");
  const std::uint16_t minor = header.U16("minor version");
  if (major < kOldestMajorVersion || major > kMajorVersion) {
    fail("version " + std::to_string(major) + "." + std::to_string(minor) +
             " is not supported: this reader knows major versions " +
             std::to_string(kOldestMajorVersion) + " to " + std::to_string(kMajorVersion) +
             " (regenerate the table with `actsee tables fit` or `actsee tables synthetic`)",
         8);
  }
  const std::size_t header_bytes = major == kOldestMajorVersion ? kV1HeaderBytes : kHeaderBytes;
  const std::uint32_t declared_size = header.U32("file size");
  if (declared_size > kMaxFileBytes) {
    fail("file size field says " + std::to_string(declared_size) + " bytes, over the limit of " +
             std::to_string(kMaxFileBytes),
         12);
  }
  if (declared_size < header_bytes + 4) {
    fail("file size field says " + std::to_string(declared_size) +
             " bytes, less than the header and CRC need",
         12);
  }
  if (declared_size > size) {
    fail("truncated: " + std::to_string(size) + " bytes, the header declares " +
             std::to_string(declared_size),
         size);
  }
  if (declared_size < size) {
    fail(std::to_string(size - declared_size) + " trailing bytes after the declared end of " +
             std::to_string(declared_size) + " bytes",
         declared_size);
  }
  const std::size_t crc_at = declared_size - 4;
  const std::uint32_t stored_crc = Cursor(bytes, crc_at, name).RawU32(crc_at);
  const std::uint32_t actual_crc = table_format::Crc32(bytes.data(), crc_at);
  if (stored_crc != actual_crc) {
    fail("CRC mismatch: stored " + Hex32(stored_crc) + ", computed " + Hex32(actual_crc) +
             " (the file is corrupt)",
         crc_at);
  }
  return {major, minor, crc_at};
}

// "{0.25, 0.5, 0.9}": core's edges in a message, and stored ones to as
// many digits as tell a float32 apart from them.
std::string EdgeList(const std::vector<double>& edges, const char* format = "%g") {
  std::string s;
  for (double e : edges) {
    if (!s.empty()) s += ", ";
    char text[32];
    std::snprintf(text, sizeof text, format, e);
    s += text;
  }
  return "{" + s + "}";
}

// The R - 1 region level edges of version 3: the planner computes region
// cells with core's edges (core::RegionLevelEdges), so a table whose edges
// differ would mean other views to it, and is refused.
void ReadRegionEdges(Cursor& cursor, std::uint32_t region_levels) {
  const std::size_t at = cursor.offset();
  const std::vector<double> expected = core::RegionLevelEdges(static_cast<int>(region_levels));
  std::vector<double> stored;
  bool same = true;
  for (double e : expected) {
    const std::uint32_t bits = cursor.U32("region level edges");
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    same = same && f == static_cast<float>(e);
    stored.push_back(f);
  }
  if (!same) {
    cursor.FailAt("region level edges " + EdgeList(stored, "%.9g") + " differ from this reader's " +
                      EdgeList(expected) + " for " + std::to_string(region_levels) +
                      " levels (core/region_occlusion.h): regenerate the table with `actsee "
                      "tables fit`",
                  at);
  }
}

Dimensions ReadDimensions(Cursor& cursor, std::uint16_t major) {
  Dimensions d;
  d.major = major;
  cursor.Skip(16, "header");
  d.types = cursor.U32InRange("number of types", 1, kMaxTypes);
  d.thetas = cursor.U32InRange("theta levels", 1, kMaxThetaLevels);
  if (major == kOldestMajorVersion) {
    d.whole = cursor.U32InRange("occlusion levels", 1, kMaxOcclusionLevels);
  } else {
    d.whole = cursor.U32InRange("whole-object occlusion levels", 1, kMaxOcclusionLevels);
    d.region = cursor.U32InRange("region levels", 1, kMaxRegionLevels);
  }
  d.entries = cursor.U32InRange("provenance entries", 0, kMaxProvenanceEntries);
  if (major >= 3) ReadRegionEdges(cursor, d.region);
  return d;
}

void ReadTypes(Cursor& cursor, const Dimensions& d, std::vector<std::string>* names,
               std::vector<core::CellScheme>* schemes) {
  for (std::uint32_t t = 0; t < d.types; ++t) {
    const std::string field = "type name " + std::to_string(t);
    const std::size_t at = cursor.offset();
    std::string type_name = cursor.Name(field, "", IsNameChar, "[A-Za-z0-9_.-]");
    for (std::uint32_t u = 0; u < t; ++u) {
      if ((*names)[u] == type_name) {
        cursor.FailAt(field + ": '" + type_name + "' repeats type name " + std::to_string(u), at);
      }
    }
    names->push_back(std::move(type_name));
    std::uint8_t scheme = 0;
    if (d.major != kOldestMajorVersion) {
      const std::size_t scheme_at = cursor.offset();
      scheme = cursor.U8("cell scheme of type " + std::to_string(t));
      if (scheme > kMaxCellScheme) {
        cursor.FailAt("cell scheme of type " + std::to_string(t) + " ('" + names->back() +
                          "') is " + std::to_string(scheme) + ", expected 0 (whole) or 1 (regions)",
                      scheme_at);
      }
    }
    schemes->push_back(static_cast<core::CellScheme>(scheme));
    if (d.major == kUniformRegionsMajorVersion && scheme != 0) {
      cursor.FailAt("type " + std::to_string(t) + " ('" + names->back() +
                        "') has region cells of version 2, whose top region level starts at a "
                        "ratio of " +
                        std::to_string(d.region - 1) + "/" + std::to_string(d.region) +
                        "; version 3's starts where the camera sees (almost) none of the region "
                        "(" +
                        EdgeList({core::kHiddenRegionRatio}) +
                        "): regenerate the table with `actsee tables fit`",
                    cursor.offset() - 1);
    }
  }
}

std::map<std::string, std::string> ReadProvenance(Cursor& cursor, std::uint32_t entries) {
  std::map<std::string, std::string> provenance;
  std::string previous_key;
  for (std::uint32_t e = 0; e < entries; ++e) {
    const std::string field = "provenance entry " + std::to_string(e);
    const std::size_t at = cursor.offset();
    std::string key = cursor.Name(field, "key", IsKeyChar, "[a-z0-9_.]");
    if (e > 0 && !(previous_key < key)) {
      cursor.FailAt(field + ": key '" + key + "' is not after '" + previous_key +
                        "' (keys must be unique and increasing)",
                    at + 1);
    }
    const std::size_t value_at = cursor.offset();
    const std::uint32_t value_length = cursor.U32(field + " value length");
    if (value_length > kMaxValueBytes) {
      cursor.FailAt(field + " ('" + key + "'): value length " + std::to_string(value_length) +
                        ", expected at most " + std::to_string(kMaxValueBytes),
                    value_at);
    }
    std::string value(cursor.Bytes(value_length, field + " ('" + key + "') value"));
    if (value.find('\0') != std::string::npos) {
      cursor.FailAt(field + " ('" + key + "'): value holds a NUL byte", value_at + 4);
    }
    previous_key = key;
    provenance.emplace(std::move(key), std::move(value));
  }
  return provenance;
}

// The data section must be exactly the rows and counts the dimensions
// call for; a version 2 file whose rows lack the "not seen" entry is named
// as such.
void CheckDataSize(Cursor& cursor, const Dimensions& d, std::uint64_t rows) {
  const std::uint64_t entries = d.types + (d.major == kOldestMajorVersion ? 0 : 1);
  const std::uint64_t need = rows * entries * 4 + rows * 4;
  if (need == cursor.remaining()) return;
  if (d.major != kOldestMajorVersion && rows * d.types * 4 + rows * 4 == cursor.remaining()) {
    cursor.Fail("the rows have no 'not seen' entries: " + std::to_string(rows) + " rows of " +
                std::to_string(entries) + " probabilities (the types, then P(not seen)) need " +
                std::to_string(need) + " bytes with the counts, the file holds rows of " +
                std::to_string(d.types));
  }
  if (need > cursor.remaining()) {
    cursor.Fail("probabilities and counts need " + std::to_string(need) + " bytes for " +
                std::to_string(rows) + " rows, only " + std::to_string(cursor.remaining()) +
                " left before the CRC");
  }
  cursor.FailAt(std::to_string(cursor.remaining() - need) +
                    " unexpected bytes between the counts and the CRC",
                static_cast<std::size_t>(cursor.offset() + need));
}

// Reads and checks every row; `where(r)` names row r ("[t][theta][cell]").
std::vector<float> ReadRows(Cursor& cursor, std::uint64_t rows, std::uint32_t entries,
                            bool not_seen, const std::function<std::string(std::size_t)>& where) {
  std::vector<float> probabilities(static_cast<std::size_t>(rows * entries));
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t row_at = cursor.offset();
    double sum = 0.0;
    for (std::uint32_t u = 0; u < entries; ++u) {
      const std::uint32_t bits = cursor.U32("probability");
      float p = 0.0f;
      std::memcpy(&p, &bits, sizeof p);
      if (!std::isfinite(p) || p < 0.0f) {
        const std::string what = std::isnan(p)   ? " is NaN"
                                 : std::isinf(p) ? " is infinite"
                                                 : " is negative (" + std::to_string(p) + ")";
        cursor.FailAt("probabilities" + where(r) + "[" + std::to_string(u) + "]" + what,
                      cursor.offset() - 4);
      }
      probabilities[r * entries + u] = p;
      sum += p;
    }
    if (std::abs(sum - 1.0) > kRowSumTolerance) {
      cursor.FailAt("row probabilities" + where(r) + " sums to " + std::to_string(sum) +
                        (not_seen ? " with its 'not seen' entry" : "") + ", expected 1 within 1e-4",
                    row_at);
    }
  }
  return probabilities;
}

// The extension block's sections this reader knows, and where the 3.2
// section starts (its groups' offset, named when SetConfusion refuses them).
struct Extension {
  std::vector<float> concentrations;  // 3.1: per row; empty before
  std::vector<std::uint8_t> groups;   // 3.2: per type; empty before
  std::vector<float> weights;         // 3.2: per (type, theta), t-major
  std::size_t confusion_at = 0;
};

// "NaN", "infinite" or "negative (x)" for a float that is not finite and >= 0.
std::string BadFloat(float x) {
  return std::isnan(x)   ? "is NaN"
         : std::isinf(x) ? "is infinite"
                         : "is negative (" + std::to_string(x) + ")";
}

float F32(Cursor& cursor, const std::string& field) {
  const std::uint32_t bits = cursor.U32(field);
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The 3.2 section: T group ids in the file's canonical numbering, then the
// T x H weights, each finite and in [0, 1).
void ReadConfusion(Cursor& cursor, const Dimensions& d, const std::vector<std::string>& names,
                   Extension* out) {
  out->confusion_at = cursor.offset();
  int next = 1;
  for (std::uint32_t t = 0; t < d.types; ++t) {
    const std::string field =
        "confusion group of type " + std::to_string(t) + " ('" + names[t] + "')";
    const std::uint8_t g = cursor.U8(field);
    if (!NextConfusionGroup(g, &next)) {
      cursor.FailAt(field + " is " + std::to_string(g) +
                        ", expected 0, an earlier type's group or " + std::to_string(next) +
                        " (groups are numbered in the order of their first type)",
                    cursor.offset() - 1);
    }
    out->groups.push_back(g);
  }
  for (std::uint32_t t = 0; t < d.types; ++t) {
    for (std::uint32_t k = 0; k < d.thetas; ++k) {
      const std::string field = "confusable_weights[" + names[t] + "][" + std::to_string(k) + "]";
      const float eps = F32(cursor, field);
      if (!std::isfinite(eps) || eps < 0.0f || eps >= 1.0f) {
        cursor.FailAt(
            field + " " +
                (std::isfinite(eps) && eps >= 1.0f ? "is " + std::to_string(eps) : BadFloat(eps)) +
                ", expected finite and in [0, 1)",
            cursor.offset() - 4);
      }
      out->weights.push_back(eps);
    }
  }
}

// The extension block, a sequence of sections in minor-version order
// (FORMAT.md): 3.1's N rows' look concentrations (float32, finite and
// >= 0), then 3.2's confusion groups and weights. A file of a known minor
// version holds exactly its sections; a newer one at least the ones this
// reader knows, the rest skipped, as is the whole block of an earlier file.
Extension ReadExtension(Cursor& cursor, const Framing& framing, const Dimensions& d,
                        std::uint64_t rows, const std::vector<std::string>& names,
                        const std::function<std::string(std::size_t)>& where) {
  const std::size_t extension_at = cursor.offset();
  const std::uint32_t extension = cursor.U32("extension length");
  if (extension > cursor.remaining()) {
    cursor.FailAt("extension length " + std::to_string(extension) + " runs past the end",
                  extension_at);
  }
  Extension out;
  const int known = framing.major == kMajorVersion ? std::min(framing.minor, kMinorVersion) : 0;
  if (known < kConcentrationsMinorVersion) {
    cursor.Skip(extension, "extension");
    return out;
  }
  std::uint64_t need = rows * 4;
  std::string sections = "the concentrations of the " + std::to_string(rows) + " rows, float32";
  if (known >= kConfusionMinorVersion) {
    need += d.types + 4ull * d.types * d.thetas;
    sections += ", then " + std::to_string(d.types) + " confusion groups, u8, and " +
                std::to_string(d.types) + " x " + std::to_string(d.thetas) +
                " confusable weights, float32";
  }
  const bool exact = framing.minor == known;
  if (exact ? extension != need : extension < need) {
    cursor.FailAt("extension length " + std::to_string(extension) + ", expected " +
                      (exact ? "" : "at least ") + std::to_string(need) + " (" + sections +
                      ") in version " + std::to_string(framing.major) + "." +
                      std::to_string(framing.minor),
                  extension_at);
  }
  out.concentrations.resize(static_cast<std::size_t>(rows));
  for (std::size_t r = 0; r < out.concentrations.size(); ++r) {
    const float a = F32(cursor, "concentration");
    if (!std::isfinite(a) || a < 0.0f) {
      cursor.FailAt("concentrations" + where(r) + " " + BadFloat(a) + ", expected finite and >= 0",
                    cursor.offset() - 4);
    }
    out.concentrations[r] = a;
  }
  if (known >= kConfusionMinorVersion) ReadConfusion(cursor, d, names, &out);
  cursor.Skip(static_cast<std::size_t>(extension - need), "extension");
  return out;
}

}  // namespace

ObservationTable ParseObservationTable(std::string_view bytes, const std::string& name,
                                       TableFileVersion* version) {
  const Framing framing = CheckFraming(bytes, name);
  const std::uint16_t major = framing.major;
  Cursor cursor(bytes, framing.crc_at, name);
  const Dimensions d = ReadDimensions(cursor, major);
  std::vector<std::string> type_names;
  std::vector<core::CellScheme> schemes;
  ReadTypes(cursor, d, &type_names, &schemes);
  std::map<std::string, std::string> provenance = ReadProvenance(cursor, d.entries);

  // Rows per type: theta levels x its cells. Sizes in 64 bits: the limits
  // keep them far from overflow, and they are checked against the bytes
  // present before anything is allocated.
  std::vector<std::uint64_t> first_row;
  std::uint64_t rows = 0;
  for (core::CellScheme scheme : schemes) {
    first_row.push_back(rows);
    rows += static_cast<std::uint64_t>(d.thetas) *
            core::CellCount(scheme, static_cast<int>(d.whole), static_cast<int>(d.region));
  }
  auto where = [&](std::size_t r) {
    std::size_t t = 0;
    while (t + 1 < first_row.size() && first_row[t + 1] <= r) ++t;
    const int cells =
        core::CellCount(schemes[t], static_cast<int>(d.whole), static_cast<int>(d.region));
    const std::size_t in_type = r - first_row[t];
    return "[" + std::to_string(t) + "][" + std::to_string(in_type / cells) + "][" +
           std::to_string(in_type % cells) + "]";
  };
  const Extension extension = ReadExtension(cursor, framing, d, rows, type_names, where);

  CheckDataSize(cursor, d, rows);
  const bool v1 = major == kOldestMajorVersion;
  const std::uint32_t entries = d.types + (v1 ? 0 : 1);
  const std::vector<float> probabilities = ReadRows(cursor, rows, entries, !v1, where);
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(rows));
  for (std::size_t r = 0; r < rows; ++r) counts[r] = cursor.U32("count");

  // Every check of the bytes has passed: only now is the table built. A
  // version 1 row gets P(not seen) = 0, a row of a file before version 3.1
  // a = 0, and a file before 3.2 no confusion groups and eps = 0.
  ObservationTable table(std::move(type_names), std::move(schemes), static_cast<int>(d.thetas),
                         static_cast<int>(d.whole), static_cast<int>(d.region));
  std::vector<float> row(d.types + 1, 0.0f);
  std::size_t r = 0;
  for (int t = 0; t < table.num_types(); ++t) {
    for (int h = 0; h < table.theta_levels(); ++h) {
      for (int c = 0; c < table.cells(t); ++c, ++r) {
        std::copy(probabilities.begin() + static_cast<std::ptrdiff_t>(r * entries),
                  probabilities.begin() + static_cast<std::ptrdiff_t>((r + 1) * entries),
                  row.begin());
        table.SetRow(t, h, c, row);
        table.SetCount(t, h, c, counts[r]);
        if (!extension.concentrations.empty()) {
          table.SetConcentration(t, h, c, extension.concentrations[r]);
        }
      }
    }
  }
  // SetConfusion's own checks (a weight of a type without a group of two or
  // more, a group of mixed cell schemes, a weight above what the rows allow)
  // name the file and the 3.2 section.
  if (!extension.groups.empty()) {
    try {
      table.SetConfusion(extension.groups, extension.weights);
    } catch (const InputError& e) {
      cursor.FailAt(e.what(), extension.confusion_at);
    }
  }
  table.provenance() = std::move(provenance);
  if (version != nullptr) *version = {framing.major, framing.minor};
  return table;
}
ObservationTable ReadObservationTable(const std::string& path, TableFileVersion* version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("table file '" + path + "': cannot be opened");
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  if (end < 0) throw InputError("table file '" + path + "': cannot be read (no size)");
  if (static_cast<std::uint64_t>(end) > kMaxTableFileBytes) {
    throw InputError("table file '" + path + "': " + std::to_string(end) +
                     " bytes, over the limit of " + std::to_string(kMaxTableFileBytes) +
                     " for an observation table");
  }
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(end), '\0');
  if (end > 0 && !in.read(bytes.data(), end)) {
    throw InputError("table file '" + path + "': read failed");
  }
  return ParseObservationTable(bytes, path, version);
}

}  // namespace actsee::planner
