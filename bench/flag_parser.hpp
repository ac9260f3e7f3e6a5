// Command-line flags for the benchmarks: "--flag value" or "--flag=value", each handed to a
// handler that checks its value, plus parsers for the value types the benchmarks take.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lf::bench {

// Applies one flag's value; returns an error message, empty when the value was accepted.
using FlagHandler = std::function<std::string(const std::string& value)>;

struct FlagParse {
  bool help = false;  // -h or --help was given
  std::string error;  // the first problem, empty when every flag was accepted
};

// Runs the handler of every flag in argv[1..argc); unknown flags and missing values are errors.
FlagParse parse_flags(int argc, const char* const* argv,
                      const std::map<std::string, FlagHandler>& handlers);

// The whole text as one value; empty when it is not one (trailing characters included).
std::optional<int> parse_positive_int(const std::string& text);
std::optional<int> parse_non_negative_int(const std::string& text);
std::optional<double> parse_positive_double(const std::string& text);
std::optional<double> parse_non_negative_double(const std::string& text);
std::optional<std::uint64_t> parse_uint64(const std::string& text);

// A comma-separated list of positive numbers; empty when any item is not one.
std::optional<std::vector<int>> parse_positive_int_list(const std::string& text);
std::optional<std::vector<double>> parse_positive_double_list(const std::string& text);

}  // namespace lf::bench
