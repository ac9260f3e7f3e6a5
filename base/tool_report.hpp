// How every LF executable reports a problem on stderr: one "TOOL: message" line, and for a bad
// command line one more line pointing to the help, with the exit code all the tools share for it.
#pragma once

#include <string>
#include <string_view>

namespace lf::base {

// The exit code of every LF executable for a bad command line (a flag, its value, a file it
// names).
inline constexpr int kExitBadUsage = 2;

// "TOOL: message" on stderr as one line: newlines from deeper layers are folded.
void report_line(std::string_view tool, std::string_view message);

// A bad command line: "TOOL: message" and "TOOL: see 'HELP' for the usage", where HELP is
// `help_command` or else "TOOL --help". Returns kExitBadUsage, for `return
// report_usage_error(...)`.
int report_usage_error(std::string_view tool, std::string_view message,
                       std::string_view help_command = {});

}  // namespace lf::base
