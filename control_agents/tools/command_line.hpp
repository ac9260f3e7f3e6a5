// Command-line flags of the fleet tools (lf-agent, lf-sim, lf-play-plan): "--flag value",
// "--flag=value", bare switches and positional arguments, each checked where it is parsed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace lf::control {

// A bad command line; what() is one line naming the flag, e.g. "--rate-hz: expected a positive
// number, got 'fast'".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "TOOL: message" on stderr as one line: newlines from deeper layers are folded.
void report_line(const std::string& tool, const std::string& message);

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

  // `usage` is printed for --help and after usage errors.
  explicit CommandLine(std::string usage) : usage_(std::move(usage)) {}

  void value(const std::string& flag, ValueHandler handler);
  void on_switch(const std::string& flag, SwitchHandler handler);
  // Arguments that do not start with "--", in order; without a handler they are errors.
  void positional(ValueHandler handler) { positional_ = std::move(handler); }

  // Runs the handlers in argument order. False when -h or --help was given (nothing else is
  // checked then); throws UsageError for an unknown flag, a missing value or a bad one.
  bool parse(int argc, const char* const* argv) const;

  const std::string& usage() const { return usage_; }

 private:
  void parse_flag(const std::vector<std::string>& arguments, std::size_t& i) const;

  std::string usage_;
  std::map<std::string, ValueHandler> values_;
  std::map<std::string, SwitchHandler> switches_;
  ValueHandler positional_;
};

}  // namespace lf::control
