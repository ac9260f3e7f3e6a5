// lfctl's help texts: the overview (`lfctl --help`) and each command's own usage
// (`lfctl COMMAND --help`, `lfctl help COMMAND`): synopsis, options and examples.
#pragma once

#include <string>

namespace lf::lfctl {

// Whether lfctl has a command of this name (status, goal, obstacle, ...).
bool is_command(const std::string& name);

// `lfctl --help`: the global options and one line per command.
std::string overview();
// One command's usage (only that command's); the overview if `name` is not a command.
std::string command_help(const std::string& name);

}  // namespace lf::lfctl
