// Outputs are written to a temporary name beside the destination and renamed
// when complete (docs/design.md section 9): an interrupted run never leaves a file
// that looks finished.
#pragma once

#include <string>
#include <string_view>

namespace actsee {

// Writes bytes to path via "<path>.tmp-<pid>" and an atomic rename.
// @throws InputError naming the path when it cannot be written.
void WriteFileAtomically(const std::string& path, std::string_view bytes);

// Temporary name for an output that a library writes itself (HDF5, libsvm):
// write there, then call CommitTemporary(temp, path).
std::string TemporaryPathFor(const std::string& path);
// Renames temp onto path, then removes what killed runs left beside it
// ("<path>.tmp-<pid>" files of processes that no longer exist).
// @throws InputError when the rename fails.
void CommitTemporary(const std::string& temp, const std::string& path);

}  // namespace actsee
