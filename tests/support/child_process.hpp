// A child process for tests that run the real programs: spawned with its output in a log file,
// stopped (SIGTERM, then SIGKILL) and reaped on destruction so that no test leaves an orphan.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace lf::test {

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream contents;
  contents << stream.rdbuf();
  return contents.str();
}

// A child process (posix_spawn) with stdin from /dev/null and stdout and stderr to a log file.
// The destructor stops it if it still runs (SIGTERM, then SIGKILL after a grace period) and
// always reaps it, so a failing test leaves no orphan behind.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& arguments, const std::filesystem::path& log)
      : log_(log) {
    std::vector<char*> argv;
    for (const std::string& argument : arguments)
      argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int error = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) pid_ = -1;
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

  // The exit code once it has exited (-1 when a signal ended it), or empty after `timeout`.
  std::optional<int> wait_exit(std::chrono::steady_clock::duration timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exit_code_ && pid_ > 0) {
      int status = 0;
      const pid_t done = waitpid(pid_, &status, WNOHANG);
      if (done == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      } else if (std::chrono::steady_clock::now() >= deadline) {
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    return exit_code_;
  }

  // SIGKILL at once (a crash, as kill -9 makes one); returns once it is reaped.
  void kill_now() {
    if (pid_ <= 0 || exit_code_) return;
    ::kill(pid_, SIGKILL);
    wait_exit(std::chrono::seconds(5));
  }

  // SIGTERM, and SIGKILL if it has not exited 3 s later; returns the exit code.
  std::optional<int> stop() {
    if (pid_ <= 0 || exit_code_) return exit_code_;
    ::kill(pid_, SIGTERM);
    if (!wait_exit(std::chrono::seconds(3))) {
      ::kill(pid_, SIGKILL);
      wait_exit(std::chrono::seconds(3));
    }
    return exit_code_;
  }

  std::string log() const { return read_file(log_); }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace lf::test
