// The benchmarks' command lines (lf-bench-loop, lf-bench-controller, lf-bench-planner,
// lf-bench-tracking) on the base's one parser: each bad value gives the same line as it always
// has, then the pointer to --help, with exit 2; --help prints the usage once and exits 0. Each
// tool is run as a real process and stops at its command line: nothing is benchmarked.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

struct BenchFlagCase {
  std::string label;  // the test's name: letters, digits and underscores only
  std::string tool;
  std::string binary;
  std::vector<std::string> arguments;
  std::string line;  // the whole first stderr line after "TOOL: "
};

std::vector<BenchFlagCase> loop_cases() {
  const std::string tool = "lf-bench-loop", binary = LF_BENCH_LOOP_BINARY;
  return {
      {"loop_cycles", tool, binary, {"--cycles", "0"}, "--cycles needs a positive integer"},
      {"loop_n",
       tool,
       binary,
       {"--n", "32,x"},
       "--n needs a comma-separated list of positive integers"},
      {"loop_rate",
       tool,
       binary,
       {"--rate-hz=0"},
       "--rate-hz needs a comma-separated list of positive numbers"},
      {"loop_pedestrians",
       tool,
       binary,
       {"--pedestrians", "-1"},
       "--pedestrians needs a non-negative integer"},
      {"loop_horizon",
       tool,
       binary,
       {"--horizon-s", "0"},
       "--horizon-s needs a positive number of seconds"},
      {"loop_margin",
       tool,
       binary,
       {"--pedestrian-margin", "-1"},
       "--pedestrian-margin needs a non-negative number of metres"},
      {"loop_reuse",
       tool,
       binary,
       {"--reuse-threshold", "0"},
       "--reuse-threshold needs a positive number of metres"},
      {"loop_seed", tool, binary, {"--seed", "-1"}, "--seed needs a non-negative integer"},
      {"loop_mode",
       tool,
       binary,
       {"--mode", "fast"},
       "unknown mode 'fast' (full, no-reuse, no-refine or all)"},
      {"loop_executor",
       tool,
       binary,
       {"--executor", "exact"},
       "--executor needs kinematic or filtered, not 'exact'"},
      {"loop_dump_max", tool, binary, {"--dump-max", "0"}, "--dump-max needs a positive integer"},
      {"loop_pairs",
       tool,
       binary,
       {"--n", "32,64", "--rate-hz", "20,10,5"},
       "--n and --rate-hz lists differ in length"},
      {"loop_dump_dir",
       tool,
       binary,
       {"--dump-failures", "/nonexistent/lf"},
       "--dump-failures: /nonexistent/lf is not a directory"},
  };
}

std::vector<BenchFlagCase> controller_cases() {
  const std::string tool = "lf-bench-controller", binary = LF_BENCH_CONTROLLER_BINARY;
  return {
      {"controller_robots", tool, binary, {"--robots", "0"}, "--robots needs a positive integer"},
      {"controller_iterations",
       tool,
       binary,
       {"--iterations", "x"},
       "--iterations needs a positive integer"},
      {"controller_repetitions",
       tool,
       binary,
       {"--repetitions=-2"},
       "--repetitions needs a positive integer"},
      {"controller_rate", tool, binary, {"--rate", "2000"}, "--rate needs (0, 1000]"},
      {"controller_kind",
       tool,
       binary,
       {"--kind", "boat"},
       "--kind must be multirotor, ground or both"},
  };
}

std::vector<BenchFlagCase> planner_and_tracking_cases() {
  const std::string planner = "lf-bench-planner", planner_binary = LF_BENCH_PLANNER_BINARY;
  const std::string tracking = "lf-bench-tracking", tracking_binary = LF_BENCH_TRACKING_BINARY;
  return {
      {"planner_instances",
       planner,
       planner_binary,
       {"--instances", "0"},
       "--instances needs a positive integer, got '0'"},
      {"planner_limit",
       planner,
       planner_binary,
       {"--limit-ms=fast"},
       "--limit-ms needs a positive integer, got 'fast'"},
      {"planner_suite",
       planner,
       planner_binary,
       {"--suite", "bogus"},
       "--suite: unknown suite 'bogus'"},
      {"planner_share",
       planner,
       planner_binary,
       {"--search-share", "2"},
       "--search-share needs a number from 0 to 1"},
      {"planner_n",
       planner,
       planner_binary,
       {"--n", "0"},
       "--n needs a comma-separated list of positive integers"},
      {"planner_plot",
       planner,
       planner_binary,
       {"--suite", "arena", "--out-anytime-svg", "a.svg"},
       "--out-anytime-svg plots the anytime suite, which --suite arena does not run"},
      {"tracking_no_case", tracking, tracking_binary, {}, "--case: at least one is required"},
      {"tracking_case",
       tracking,
       tracking_binary,
       {"--case", "a=b,c"},
       "--case: expected four files after NAME="},
  };
}

std::vector<BenchFlagCase> all_cases() {
  std::vector<BenchFlagCase> cases = loop_cases();
  for (auto more : {controller_cases(), planner_and_tracking_cases()})
    cases.insert(cases.end(), more.begin(), more.end());
  return cases;
}

class BenchFlag : public ::testing::TestWithParam<BenchFlagCase> {
 protected:
  ScratchDir scratch_;
};

TEST_P(BenchFlag, TheBenchmarksOwnLineThenThePointerToHelp) {
  const BenchFlagCase& c = GetParam();
  const CliRun run = run_cli(c.binary, c.arguments, scratch_.path(), 30);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, c.tool + ": " + c.line + "\n" + c.tool + ": see '" + c.tool +
                         " --help' for the usage\n");
}

std::string label(const ::testing::TestParamInfo<BenchFlagCase>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, BenchFlag, ::testing::ValuesIn(all_cases()), label);

TEST(BenchHelp, TheUsageOnceOnStdoutAndExit0) {
  const ScratchDir scratch;
  for (const auto& [tool, binary] : std::vector<std::pair<std::string, std::string>>{
           {"lf-bench-loop", LF_BENCH_LOOP_BINARY},
           {"lf-bench-controller", LF_BENCH_CONTROLLER_BINARY},
           {"lf-bench-planner", LF_BENCH_PLANNER_BINARY},
           {"lf-bench-tracking", LF_BENCH_TRACKING_BINARY}}) {
    for (const char* help : {"--help", "-h"}) {
      const CliRun run = run_cli(binary, {help}, scratch.path(), 30);
      EXPECT_EQ(run.exit_code, 0) << tool;
      EXPECT_EQ(run.err, "") << tool;
      EXPECT_EQ(run.out.rfind("usage: " + tool + " ", 0), 0u) << run.out;
      ASSERT_GE(run.out.size(), 2u) << tool;
      EXPECT_EQ(run.out.back(), '\n') << tool;
      EXPECT_NE(run.out[run.out.size() - 2], '\n') << tool << ": one newline at the end";
    }
  }
}

}  // namespace
}  // namespace lf::test
