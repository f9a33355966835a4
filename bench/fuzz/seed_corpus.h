// Seeds for a fuzzer's corpus, written by the fuzzer itself: the corpus
// folder named on its command line is created, when absent, and filled with
// valid inputs made by the project's own writers, so that no generated file
// lives in the repository and a fresh folder gives the same run each time.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace actsee::fuzz {

using Seeds = std::vector<std::pair<std::string, std::string>>;  // name, bytes

// The corpus folder: the first argument that is not a -flag ("" if none).
inline std::string CorpusDir(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return {};
}

// Writes `seeds` into the corpus folder of argv when that folder is new.
inline void WriteSeedsIfNew(int argc, char** argv, const Seeds& seeds) {
  const std::string dir = CorpusDir(argc, argv);
  struct stat st;
  if (dir.empty() || ::stat(dir.c_str(), &st) == 0) return;
  std::string partial;  // mkdir -p
  for (std::size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!partial.empty()) ::mkdir(partial.c_str(), 0755);
    }
    if (i < dir.size()) partial.push_back(dir[i]);
  }
  for (const auto& [name, bytes] : seeds) {
    std::FILE* f = std::fopen((dir + "/" + name).c_str(), "wb");
    if (f == nullptr) continue;
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
}

// The whole of a file ("" when it cannot be read).
inline std::string FileBytes(const std::string& path) {
  std::string out;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
    std::fclose(f);
  }
  return out;
}

// Writes `bytes` as the whole of a file (best effort: a fuzzer's scratch file).
inline void WriteFileBytes(const std::string& path, const std::string& bytes) {
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
}

// A scratch file name of this process (on a tmpfs when there is one), for
// fuzzers whose reader takes a path: stem, the process id, then suffix.
// Every name given out is removed when the process exits normally (the end
// of -runs), so a fuzzer leaves nothing behind; a crash leaves its file.
inline std::string ScratchPath(const char* stem, const char* suffix) {
  struct Names {
    std::vector<std::string> paths;
    ~Names() {
      for (const std::string& p : paths) std::remove(p.c_str());
    }
  };
  static Names names;
  struct stat st;
  const std::string dir = ::stat("/dev/shm", &st) == 0 ? "/dev/shm" : "/tmp";
  names.paths.push_back(dir + "/" + stem + "-" + std::to_string(::getpid()) + suffix);
  return names.paths.back();
}

}  // namespace actsee::fuzz
