// One child process of the fleet launcher: fork + exec in a process group of its own, output to
// a log file, stopped with SIGINT (then SIGKILL of the whole group) and always reaped (RAII).
#include "launcher/fleet_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace lf::launcher {
namespace {

// Runs in the forked child: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(char* const* argv, const char* log, pid_t parent) {
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
  const int input = open("/dev/null", O_RDONLY);
  const int output = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (input < 0 || output < 0) _exit(127);
  dup2(input, 0);
  dup2(output, 1);
  dup2(output, 2);
  close(input);
  close(output);
  execv(argv[0], argv);
  _exit(127);
}

int decode_status(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

FleetProcess::FleetProcess(std::string name, const std::vector<std::string>& arguments,
                           const std::filesystem::path& log)
    : name_(std::move(name)), log_(log) {
  if (arguments.empty()) throw std::runtime_error(name_ + ": no command");
  if (access(arguments[0].c_str(), X_OK) != 0) {
    throw std::runtime_error(
        std::string(name_).append(": cannot run '").append(arguments[0]).append("' (not built?)"));
  }
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const std::string log_path = log_.string();
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    throw std::runtime_error(
        std::string(name_).append(": cannot fork: ").append(std::strerror(errno)));
  }
  if (pid_ == 0) exec_child(argv.data(), log_path.c_str(), parent);
  setpgid(pid_, pid_);  // also here, so the group exists before either side goes on
}

FleetProcess::~FleetProcess() {
  if (pid_ <= 0) return;
  if (!exit_code_) kill_group(SIGKILL);
  wait_exit(std::chrono::seconds(5));
}

void FleetProcess::kill_group(int signal) const {
  if (pid_ > 0) ::kill(-pid_, signal);
}

bool FleetProcess::running() {
  if (pid_ <= 0 || exit_code_) return false;
  int status = 0;
  const pid_t done = waitpid(pid_, &status, WNOHANG);
  if (done == pid_) exit_code_ = decode_status(status);
  return !exit_code_;
}

std::optional<int> FleetProcess::wait_exit(std::chrono::steady_clock::duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return exit_code_;
}

std::optional<int> FleetProcess::stop(std::chrono::steady_clock::duration grace) {
  if (!running()) return exit_code_;
  kill_group(SIGINT);
  if (!wait_exit(grace)) {
    killed_ = true;
    kill_group(SIGKILL);
    wait_exit(std::chrono::seconds(5));
  }
  return exit_code_;
}

}  // namespace lf::launcher
