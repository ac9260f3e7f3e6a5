// Runs a command-line tool for a test: arguments shell-quoted, stdout and stderr captured in files
// of the test's scratch directory, under `timeout` so that a hang fails the test instead of it.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"

namespace lf::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::string first_error_line;  // the first line of stderr
};

inline std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline CliRun run_cli(const std::string& binary, const std::vector<std::string>& arguments,
                      const std::filesystem::path& scratch, int timeout_s = 120) {
  // append, not " " + ...: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string command = std::string("timeout -k 5 ")
                            .append(std::to_string(timeout_s))
                            .append(" ")
                            .append(shell_quoted(binary));
  for (const auto& argument : arguments) command.append(" ").append(shell_quoted(argument));
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  command.append(" >").append(shell_quoted(out.string()));
  command.append(" 2>").append(shell_quoted(err.string())).append(" </dev/null");
  const int status = std::system(command.c_str());
  CliRun result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  std::istringstream lines(result.err);
  std::getline(lines, result.first_error_line);
  return result;
}

}  // namespace lf::test
