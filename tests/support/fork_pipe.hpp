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

// A forked child running `body(read_end)` until it returns its exit code; the parent closes
// `done_write_end` when it is done, which the child sees through wait_until_closed.
struct ForkedChild {
  pid_t pid = -1;  // -1: fork or pipe failed
  int done_write_end = -1;
};

template <class Body>
ForkedChild fork_child(Body body) {
  int done_pipe[2];
  if (pipe(done_pipe) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(done_pipe[1]);
    _exit(body(done_pipe[0]));
  }
  close(done_pipe[0]);
  return {pid, done_pipe[1]};
}

// The child's exit code, or -1 when a signal ended it.
inline int exit_status(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace lf::test
