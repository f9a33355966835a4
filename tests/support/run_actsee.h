// Test support: runs the `actsee` binary (ACTSEE_BINARY, defined by
// actsee_add_test) with its stdout and stderr merged, and returns both.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace actsee::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr, interleaved
};

inline CommandResult RunActseeMerged(const std::string& args) {
  const std::string command = std::string(ACTSEE_BINARY) + " " + args + " 2>&1";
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
