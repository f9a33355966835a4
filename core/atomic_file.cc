// Write-to-temporary-then-rename output files.
#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace actsee {

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
}

namespace {

// Removes the "<path>.tmp-<pid>" files that a killed run of another
// process left beside path: those whose process no longer exists (a live
// one may still be writing its own). A process lives while /proc/<pid>
// does (core stays std-only: no kill(2)); without /proc nothing is removed.
// Best effort: errors are ignored.
void RemoveStaleTemporaries(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists("/proc/self", ec)) return;
  const fs::path p(path);
  const std::string prefix = p.filename().string() + ".tmp-";
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code ignored;
    if (std::stol(digits) == static_cast<long>(::getpid()) ||
        fs::exists("/proc/" + digits, ignored))
      continue;
    if (it->is_regular_file(ignored)) fs::remove(it->path(), ignored);
  }
}

}  // namespace

void CommitTemporary(const std::string& temp, const std::string& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp.c_str());
    throw InputError(path + ": cannot write output (" + why + ")");
  }
  RemoveStaleTemporaries(path);
}

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  const std::string temp = TemporaryPathFor(path);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path + ": cannot write output (" + std::strerror(errno) + ")");
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError(path + ": write failed");
    }
  }
  CommitTemporary(temp, path);
}

}  // namespace actsee
