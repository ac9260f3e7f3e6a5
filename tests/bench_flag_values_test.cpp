// The benchmarks' flag values (bench/bench_flag_values.hpp): the base's checked conversions, each
// failing with the benchmark's own line for the flag instead of the base's standard one.
#include "bench/bench_flag_values.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lf::bench {
namespace {

constexpr const char* kProblem = "--x needs what the benchmark says";

// The UsageError `read` throws, or "" when it throws none.
template <class Read>
std::string usage_error_of(Read read) {
  try {
    read();
  } catch (const base::UsageError& error) {
    return error.what();
  }
  return "";
}

base::FlagValue flag(const std::string& text) {
  return {"--x", text};
}

TEST(BenchFlagValues, IntegersKeepTheBenchmarksLine) {
  EXPECT_EQ(positive_int(flag("32"), kProblem), 32);
  EXPECT_EQ(non_negative_int(flag("0"), kProblem), 0);
  EXPECT_EQ(seed_number(flag("9223372036854775807"), kProblem), std::uint64_t{INT64_MAX});
  for (const char* bad : {"0", "-1", "2.5", "x", "", "2147483648"})
    EXPECT_EQ(usage_error_of([&] { positive_int(flag(bad), kProblem); }), kProblem) << bad;
  for (const char* bad : {"-1", "1e3", "9223372036854775808"})
    EXPECT_EQ(usage_error_of([&] { seed_number(flag(bad), kProblem); }), kProblem) << bad;
  EXPECT_EQ(usage_error_of([&] { non_negative_int(flag("-1"), kProblem); }), kProblem);
}

TEST(BenchFlagValues, NumbersKeepTheBenchmarksLine) {
  EXPECT_DOUBLE_EQ(positive_number(flag("0.05"), kProblem), 0.05);
  EXPECT_DOUBLE_EQ(non_negative_number(flag("0"), kProblem), 0);
  EXPECT_DOUBLE_EQ(number_between(flag("1"), 0, 1, kProblem), 1);
  EXPECT_DOUBLE_EQ(number_between(flag("0"), 0, 1, kProblem), 0);
  for (const char* bad : {"0", "-0.5", "inf", "nan", "fast", ""})
    EXPECT_EQ(usage_error_of([&] { positive_number(flag(bad), kProblem); }), kProblem) << bad;
  for (const char* bad : {"1.5", "-0.1", "nan", "half"})
    EXPECT_EQ(usage_error_of([&] { number_between(flag(bad), 0, 1, kProblem); }), kProblem) << bad;
  EXPECT_EQ(usage_error_of([&] { non_negative_number(flag("-1"), kProblem); }), kProblem);
}

TEST(BenchFlagValues, ListsOfPositiveNumbers) {
  EXPECT_EQ(positive_int_list(flag("32,64"), kProblem), (std::vector<int>{32, 64}));
  EXPECT_EQ(positive_int_list(flag("8"), kProblem), (std::vector<int>{8}));
  EXPECT_EQ(positive_number_list(flag("20,7.5"), kProblem), (std::vector<double>{20, 7.5}));
  for (const char* bad : {"", "32,0", "32,,64", ",32", "32,x", "32;64"})
    EXPECT_EQ(usage_error_of([&] { positive_int_list(flag(bad), kProblem); }), kProblem) << bad;
  EXPECT_EQ(usage_error_of([&] { positive_number_list(flag("20,-1"), kProblem); }), kProblem);
}

}  // namespace
}  // namespace lf::bench
