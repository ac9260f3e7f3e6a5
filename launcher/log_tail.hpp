// The fleet processes' logs as the launcher shows them: the lines written since it last looked
// (to follow a log under the board) and the last lines of a log (when a process stops or fails).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lf::launcher {

class LogFollower {
 public:
  LogFollower(std::string name, std::filesystem::path log)
      : name_(std::move(name)), log_(std::move(log)) {}

  const std::string& name() const { return name_; }
  // The complete non-empty lines written since the last call (a line still being written waits
  // for its end).
  std::vector<std::string> new_lines();
  // The newest complete non-empty line read so far; empty before the first.
  const std::string& newest() const { return newest_; }

 private:
  std::string name_;
  std::filesystem::path log_;
  std::uintmax_t read_to_ = 0;
  std::string newest_;
};

// The last `count` non-empty lines of `log` (fewer when it has fewer, none when it is missing).
std::vector<std::string> last_lines(const std::filesystem::path& log, int count);

// `line` cut to `width` characters (with "..." at the end), so that a board line never wraps.
std::string clipped(const std::string& line, std::size_t width);

}  // namespace lf::launcher
