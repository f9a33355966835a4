// Content hashes for the pipeline's provenance records: a stage is re-run
// when the bytes of one of its inputs change, whatever their time stamps.
// FNV-1a 64 is enough here: it detects change, it is not a security seal.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace actsee::pipeline {

// "fnv1a64:<16 hex digits>" of the bytes.
std::string HashBytes(std::string_view bytes);

// Hash of a file's content, or of a directory's: every regular file below it
// (sorted by relative path, each path and content hashed), leaving out the
// pipeline's own provenance.json. @throws InputError naming the path when it
// does not exist or cannot be read.
std::string HashPath(const std::string& path);

}  // namespace actsee::pipeline
