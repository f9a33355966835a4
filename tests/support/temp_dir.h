// Test support: a fresh temporary directory removed at the end of the test,
// and small helpers to write and read files in it.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace actsee::testing {

// A fresh directory of the caller's own under the temporary directory,
// <prefix>-XXXXXX made by mkdtemp (no fixed name two runs could share); the
// caller removes it.
inline std::filesystem::path MakeTempDirectory(const std::string& prefix = "actsee-test") {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) std::abort();
  return pattern;
}

// A MakeTempDirectory removed when it goes out of scope.
class TempDir {
 public:
  TempDir() : path_(MakeTempDirectory()), owner_(::getpid()) {}
  ~TempDir() {
    if (::getpid() != owner_) return;  // a forked child exiting leaves it to its parent
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  // Writes text to name and returns the full path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream out(File(name), std::ios::binary);
    out << text;
    return File(name);
  }

 private:
  std::filesystem::path path_;
  pid_t owner_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace actsee::testing
