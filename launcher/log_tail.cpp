// The fleet processes' logs as the launcher shows them: the lines written since it last looked
// (to follow a log under the board) and the last lines of a log (when a process stops or fails).
#include "launcher/log_tail.hpp"

#include <deque>
#include <fstream>

namespace lf::launcher {

std::vector<std::string> LogFollower::new_lines() {
  std::vector<std::string> lines;
  std::ifstream stream(log_, std::ios::binary);
  if (!stream) return lines;
  stream.seekg(static_cast<std::streamoff>(read_to_));
  std::string line;
  while (std::getline(stream, line)) {
    if (stream.eof()) break;  // no '\n' yet: read it again once it is complete
    read_to_ += line.size() + 1;
    if (line.empty()) continue;
    newest_ = line;
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<std::string> last_lines(const std::filesystem::path& log, int count) {
  std::ifstream stream(log);
  std::deque<std::string> last;
  for (std::string line; std::getline(stream, line);) {
    if (line.empty()) continue;
    last.push_back(line);
    if (static_cast<int>(last.size()) > count) last.pop_front();
  }
  return {last.begin(), last.end()};
}

std::string clipped(const std::string& line, std::size_t width) {
  return line.size() <= width ? line : line.substr(0, width - 3).append("...");
}

}  // namespace lf::launcher
