// The one command-line parser of the LF tools (lf-server, lf-plan, lf-agent, lf-sim, lf-play-plan,
// lf-missiond, lf-fleet, lfctl, the client example and the benchmarks): "--flag value",
// "--flag=value", bare switches and positional arguments, each checked where it is parsed, and the
// tools' shared main and exit codes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "base/tool_report.hpp"

namespace lf::base {

// A bad command line; what() is one line naming the flag, e.g. "--rate-hz: expected a positive
// number, got 'fast'".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The tools' exit codes.
enum ToolExit : int { kToolDone = 0, kToolBadUsage = kExitBadUsage, kToolFailure = 3 };

// A tool's main: runs `body`; an exception becomes one "TOOL: ..." line and kToolFailure.
int tool_main(const std::string& tool, const std::function<int()>& body);

// What `parse` read, or the exit code when there is nothing to run: --help (parse gives nothing)
// prints `usage` and exits 0; a UsageError prints its line and a pointer to --help and exits 2.
template <class Options, class Parse>
std::variant<Options, int> options_or_exit(const std::string& tool, const char* usage,
                                           Parse&& parse) {
  try {
    std::optional<Options> options = parse();
    if (!options) {
      std::cout << usage << '\n';
      return kToolDone;
    }
    return std::move(*options);
  } catch (const UsageError& error) {
    return report_usage_error(tool, error.what());
  }
}

// One flag's value and the checked conversions of it; each throws UsageError naming the flag.
struct FlagValue {
  std::string flag;
  std::string text;

  [[noreturn]] void fail(const std::string& why) const;
  double number() const;        // any finite number
  double positive() const;      // > 0
  double non_negative() const;  // >= 0
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  Eigen::Vector3d vector3() const;        // "x,y,z"
  std::vector<std::string> list() const;  // "a,b,c": non-empty items
};

class CommandLine {
 public:
  using ValueHandler = std::function<void(const FlagValue&)>;
  using SwitchHandler = std::function<void()>;
  using ValuesHandler = std::function<void(const std::vector<FlagValue>&)>;
  using FinalCheck = std::function<void()>;

  // `usage` is printed for --help.
  explicit CommandLine(std::string usage) : usage_(std::move(usage)) {}

  // `flag` is "--name", or a short "-n" (taken as a flag only when given exactly like that).
  void value(const std::string& flag, ValueHandler handler);
  void on_switch(const std::string& flag, SwitchHandler handler);
  // A flag followed by `count` values, each taken as it is ("-0.5" too): lfctl's
  // "--velocity VX VY VZ".
  void values(const std::string& flag, std::size_t count, ValuesHandler handler);
  // Arguments that are not flags (not "--..." nor a short flag the tool has), in order; without a
  // handler they are errors.
  void positional(ValueHandler handler) { positional_ = std::move(handler); }
  // Runs after every argument was handled, in the order added: for what depends on several flags
  // whatever their order (a flag that overrides part of a file another flag names). Throws
  // UsageError like a handler.
  void after_parse(FinalCheck check) { final_checks_.push_back(std::move(check)); }

  // Runs the handlers in argument order. False when -h or --help was given (nothing else is
  // checked then); throws UsageError for an unknown flag, a missing value or a bad one.
  bool parse(int argc, const char* const* argv) const;
  // The same for arguments without the program name (a subcommand's words, as lfctl's).
  bool parse(const std::vector<std::string>& arguments) const;
  // Only the flags before the first argument that is not one (lfctl's options before its
  // command): the index of that argument (the size when there is none), or nothing when -h or
  // --help is among those flags. Positional arguments are not taken.
  std::optional<std::size_t> parse_leading(const std::vector<std::string>& arguments) const;

  const std::string& usage() const { return usage_; }

 private:
  static bool is_help(const std::string& argument);
  bool is_flag(const std::string& argument) const;
  void parse_flag(const std::vector<std::string>& arguments, std::size_t& i) const;

  std::string usage_;
  std::map<std::string, ValueHandler> values_;
  std::map<std::string, SwitchHandler> switches_;
  std::map<std::string, std::pair<std::size_t, ValuesHandler>> lists_;
  ValueHandler positional_;
  std::vector<FinalCheck> final_checks_;
};

}  // namespace lf::base
