// The two ends of a test that forks a child before it has any DDS state: the child waits until
// the parent closes its end of a pipe, and the parent reads the child's exit status.
#pragma once

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

namespace lf::test {

// Blocks until the other end of the pipe is closed (or the timeout passes).
inline void wait_until_closed(int read_end, std::chrono::milliseconds timeout) {
  pollfd watched{.fd = read_end, .events = POLLIN, .revents = 0};
  static_cast<void>(poll(&watched, 1, static_cast<int>(timeout.count())));
}

// The child's exit code, or -1 when a signal ended it.
inline int exit_status(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace lf::test
