// The benchmarks' flag values, read with the base's checked conversions (base/command_line.hpp)
// but failing with the line each benchmark has always given for its flag, e.g. "--cycles needs a
// positive integer", so that scripts and readers keep seeing the same errors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/command_line.hpp"

namespace lf::bench {

// Each returns the value or throws base::UsageError(problem).
int positive_int(const base::FlagValue& value, const std::string& problem);
int non_negative_int(const base::FlagValue& value, const std::string& problem);
double positive_number(const base::FlagValue& value, const std::string& problem);
double non_negative_number(const base::FlagValue& value, const std::string& problem);
double number_between(const base::FlagValue& value, double low, double high,
                      const std::string& problem);  // in [low, high]
// At most INT64_MAX, as every LF tool's --seed.
std::uint64_t seed_number(const base::FlagValue& value, const std::string& problem);

// "a,b,c" with every item a positive number.
std::vector<int> positive_int_list(const base::FlagValue& value, const std::string& problem);
std::vector<double> positive_number_list(const base::FlagValue& value, const std::string& problem);

}  // namespace lf::bench
