#include "bench/bench_env.hpp"

#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <string_view>
#include <thread>

namespace lf::bench {
namespace {

// First line of a shell command's stdout, without the newline; empty on any failure.
std::string first_output_line(const std::string& command) {
  const auto close_pipe = [](std::FILE* pipe) { pclose(pipe); };
  std::unique_ptr<std::FILE, decltype(close_pipe)> pipe(popen(command.c_str(), "r"), close_pipe);
  if (!pipe) return {};
  std::array<char, 256> buffer{};
  if (!std::fgets(buffer.data(), buffer.size(), pipe.get())) return {};
  std::string line = buffer.data();
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? std::string() : line.substr(start);
  }
  return "unknown CPU";
}

bool needs_quoting(const std::string& word) {
  if (word.empty()) return true;
  for (const char c : word) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string_view("-_./=:,+@%").find(c) != std::string_view::npos;
    if (!safe) return true;
  }
  return false;
}

std::string shell_quote(const std::string& word) {
  if (!needs_quoting(word)) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::string machine_description() {
  return cpu_model() + " (" + std::to_string(std::thread::hardware_concurrency()) + " threads)";
}

std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> buffer{};
  std::strftime(buffer.data(), buffer.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer.data();
}

std::string git_commit(const std::string& source_dir) {
  const std::string git = "git -C " + shell_quote(source_dir);
  const std::string commit = first_output_line(git + " rev-parse --short HEAD 2>/dev/null");
  if (commit.empty()) return "unknown";
  // Benchmarks are often run on uncommitted work; say so rather than imply the commit alone.
  // Other tables just written (bench/results) are outputs, not the code that was measured.
  const std::string changes = first_output_line(
      git + " status --porcelain --untracked-files=no -- . ':(exclude)bench/results' 2>/dev/null");
  return changes.empty() ? commit : commit + "+dirty";
}

std::string shell_command(int argc, const char* const* argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) command += ' ';
    command += shell_quote(argv[i]);
  }
  return command;
}

}  // namespace lf::bench
