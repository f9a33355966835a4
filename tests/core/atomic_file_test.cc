// Atomic outputs: the file appears whole, and what a killed run left beside
// it ("<path>.tmp-<pid>" of a process that no longer exists) is removed by
// the next run that writes the same output; a live process's is kept.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

namespace fs = std::filesystem;

// The id of a process that has exited (and been reaped).
pid_t DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(AtomicFile, WritesTheBytesWhole) {
  testing::TempDir dir;
  WriteFileAtomically(dir.File("out.txt"), "hello");
  EXPECT_EQ(testing::ReadFile(dir.File("out.txt")), "hello");
  EXPECT_FALSE(fs::exists(TemporaryPathFor(dir.File("out.txt"))));
}

TEST(AtomicFile, TheNextRunRemovesAKilledRunsTemporary) {
  testing::TempDir dir;
  const std::string out = dir.File("out.txt");
  const std::string stale = out + ".tmp-" + std::to_string(DeadPid());
  const std::string live = out + ".tmp-" + std::to_string(::getppid());  // alive: our parent
  const std::string other = dir.File("other.txt.tmp-") + std::to_string(DeadPid());
  dir.Write(fs::path(stale).filename().string(), "half");
  dir.Write(fs::path(live).filename().string(), "in progress");
  dir.Write(fs::path(other).filename().string(), "another output's");
  WriteFileAtomically(out, "whole");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));   // its process may still be writing it
  EXPECT_TRUE(fs::exists(other));  // not a temporary of this output
  EXPECT_EQ(testing::ReadFile(out), "whole");
}

}  // namespace
}  // namespace actsee
