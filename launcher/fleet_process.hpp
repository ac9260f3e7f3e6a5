// One child process of the fleet launcher: fork + exec in a process group of its own, output to
// a log file, stopped with SIGINT (then SIGKILL of the whole group) and always reaped (RAII).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::launcher {

class FleetProcess {
 public:
  // Starts `arguments` (arguments[0] is the binary's path) with stdin from /dev/null and stdout
  // and stderr appended to `log`. The child gets an empty signal mask, its own process group (so
  // a terminal's Ctrl-C reaches only the launcher, which stops the children in order) and is
  // killed by the kernel should the launcher die without cleaning up (PR_SET_PDEATHSIG). Throws
  // std::runtime_error naming the process when it cannot be started.
  FleetProcess(std::string name, const std::vector<std::string>& arguments,
               const std::filesystem::path& log);
  ~FleetProcess();  // kills the group (SIGKILL) if still running, and reaps
  FleetProcess(const FleetProcess&) = delete;
  FleetProcess& operator=(const FleetProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  const std::filesystem::path& log() const { return log_; }
  bool running();  // reaps the child when it has exited
  // The exit code once exited (128 + N when signal N ended it).
  std::optional<int> exit_code() const { return exit_code_; }
  // Waits up to `timeout` for the child to exit; its exit code, or empty.
  std::optional<int> wait_exit(std::chrono::steady_clock::duration timeout);
  // SIGINT to the group, then SIGKILL to the group after `grace`; returns the exit code. `killed`
  // says whether the SIGKILL was needed.
  std::optional<int> stop(std::chrono::steady_clock::duration grace);
  bool killed() const { return killed_; }

 private:
  void kill_group(int signal) const;

  std::string name_;
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  bool killed_ = false;
};

}  // namespace lf::launcher
