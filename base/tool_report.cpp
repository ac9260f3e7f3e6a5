#include "base/tool_report.hpp"

#include <iostream>

namespace lf::base {

void report_line(std::string_view tool, std::string_view message) {
  std::string line(message);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << tool << ": " << line << '\n';
}

int report_usage_error(std::string_view tool, std::string_view message,
                       std::string_view help_command) {
  report_line(tool, message);
  const std::string help =
      help_command.empty() ? std::string(tool).append(" --help") : std::string(help_command);
  std::cerr << tool << ": see '" << help << "' for the usage\n";
  return kExitBadUsage;
}

}  // namespace lf::base
