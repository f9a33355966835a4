// Test support: runs the `actsee` binary (ACTSEE_BINARY, defined by
// actsee_add_test) as a user's shell would, and returns what it printed:
// RunActseeMerged with stdout and stderr merged (on RunCommand, from
// run_command.h), RunActsee with each on a pipe of its own (neither is a
// terminal, as in a script or a CI log).
#pragma once

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "tests/support/run_command.h"

namespace actsee::testing {

// `actsee <args> 2>&1`: stdout and stderr interleaved in out.
inline CommandResult RunActseeMerged(const std::string& args) {
  return RunCommand(std::string(ACTSEE_BINARY) + " " + args + " 2>&1");
}

struct SplitResult {
  int exit_code = -1;  // -1: did not exit normally (or could not start)
  std::string out, err;
};

// `actsee <args>` through /bin/sh, stdout and stderr on two pipes read
// together (poll), so a chatty stderr cannot block the child.
inline SplitResult RunActsee(const std::string& args) {
  SplitResult r;
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0) return r;
  if (::pipe(err_pipe) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    return r;
  }
  const std::string command = std::string(ACTSEE_BINARY) + " " + args;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (pid < 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    return r;
  }
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_pipes = 2;
  char buffer[4096];
  while (open_pipes > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else {
        ::close(fds[i].fd);
        fds[i].fd = -1;  // poll ignores negative descriptors
        --open_pipes;
      }
    }
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

}  // namespace actsee::testing
