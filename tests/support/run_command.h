// Test support: runs a shell command line (through popen, so /bin/sh) and
// returns its exit code and what it wrote to stdout. It knows no binary of
// its own: run_actsee.h builds `actsee` command lines on it, and tests of
// other programs (planner_bench) pass their own. Where stderr goes is the
// command line's business ("2>&1" to merge it, "2>file" to keep it apart).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace actsee::testing {

struct CommandResult {
  int exit_code = -1;  // -1: did not exit normally (or could not start)
  std::string out;     // stdout (and stderr, where the command merges it)
};

inline CommandResult RunCommand(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace actsee::testing
