// FNV-1a 64 over files and directory trees, streamed in blocks.
#include "pipeline/content_hash.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "core/fnv1a.h"
#include "pipeline/provenance.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kOffset = kFnv1aOffsetBasis;

void Mix(std::uint64_t* h, std::string_view bytes) { *h = Fnv1a64(bytes, *h); }

std::string Format(std::uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string out = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) out += digits[(h >> shift) & 0xF];
  return out;
}

void MixFile(std::uint64_t* h, const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read input");
  std::array<char, 1 << 16> block;
  while (in) {
    in.read(block.data(), block.size());
    Mix(h, std::string_view(block.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw InputError(path.string() + ": read failed");
}

}  // namespace

std::string HashBytes(std::string_view bytes) {
  std::uint64_t h = kOffset;
  Mix(&h, bytes);
  return Format(h);
}

std::string HashPath(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path + ": input does not exist");
  std::uint64_t h = kOffset;
  if (fs::is_regular_file(status)) {
    MixFile(&h, path);
    return Format(h);
  }
  if (!fs::is_directory(status))
    throw InputError(path + ": input is neither a file nor a directory");
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(path)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), path).generic_string();
    if (rel == kProvenanceFile) continue;
    files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  for (const std::string& rel : files) {
    Mix(&h, rel);
    Mix(&h, std::string_view("\0", 1));
    MixFile(&h, fs::path(path) / rel);
    Mix(&h, std::string_view("\0", 1));
  }
  return Format(h);
}

}  // namespace actsee::pipeline
