// Every executable the project builds answers a bad flag the same way: exit 2, at most two stderr
// lines, the first "TOOL: ..." naming the flag, a second (if any) pointing to --help, nothing on
// stdout. Each tool is run as a real process, once with a bad value and once with an unknown flag;
// the tools that moved onto base::CommandLine in issue 28 with every kind of mistake.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

struct BadFlagCase {
  std::string label;  // the test's name: letters, digits and underscores only
  std::string tool;
  std::string binary;
  std::vector<std::string> arguments;
  std::string flag;  // what the first line must name
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// One bad value of a flag the tool has.
std::vector<BadFlagCase> bad_values() {
  return {
      {"lf_server",
       "lf-server",
       LF_SERVER_BINARY,
       {"--fleet", "f.json", "--rate-hz", "fast"},
       "--rate-hz"},
      {"lf_agent",
       "lf-agent",
       LF_AGENT_BINARY,
       {"--robots", "cf01", "--rate-hz", "fast"},
       "--rate-hz"},
      {"lf_sim", "lf-sim", LF_SIM_BINARY, {"--pose-noise-m", "-1"}, "--pose-noise-m"},
      {"lf_play_plan", "lf-play-plan", LF_PLAY_PLAN_BINARY, {"--domain", "999"}, "--domain"},
      {"lf_missiond", "lf-missiond", LF_MISSIOND_BINARY, {"--mode", "fast"}, "--mode"},
      {"lfctl", "lfctl", LFCTL_BINARY, {"--server", "nohost", "status"}, "--server"},
      {"lfctl_missing_db",
       "lfctl",
       LFCTL_BINARY,
       {"history", "goals", "--db", "/nonexistent/lf-missions.db"},
       "--db"},
      {"lf_history_server_missing_db",
       "lf-history-server",
       LF_HISTORY_SERVER_BINARY,
       {"--db", "/nonexistent/lf-missions.db", "--http", "127.0.0.1:0"},
       "--db"},
      {"lf_history_server",
       "lf-history-server",
       LF_HISTORY_SERVER_BINARY,
       {"--db", "m.db", "--http", "port-8080"},
       "--http"},
      {"lf_allocator_example",
       "lf-allocator-example",
       LF_ALLOCATOR_EXAMPLE_BINARY,
       {"--server", "nohost"},
       "--server"},
      {"lf_plan",
       "lf-plan",
       LF_PLAN_BINARY,
       {"i.json", "--time-limit-ms", "-5"},
       "--time-limit-ms"},
      {"lf_bench_planner",
       "lf-bench-planner",
       LF_BENCH_PLANNER_BINARY,
       {"--suite", "bogus"},
       "--suite"},
      {"lf_bench_loop", "lf-bench-loop", LF_BENCH_LOOP_BINARY, {"--cycles", "0"}, "--cycles"},
      {"lf_bench_controller",
       "lf-bench-controller",
       LF_BENCH_CONTROLLER_BINARY,
       {"--robots", "0"},
       "--robots"},
      {"lf_bench_api", "lf-bench-api", LF_BENCH_API_BINARY, {"--robots", "fast"}, "--robots"},
      {"lf_bench_tracking", "lf-bench-tracking", LF_BENCH_TRACKING_BINARY, {"--case"}, "--case"},
      {"lf_fleet", "lf-fleet", LF_FLEET_BINARY, {"--mode", "fast"}, "--mode"},
      {"lf_bench_fleet",
       "lf-bench-fleet",
       LF_BENCH_FLEET_BINARY,
       {"--duration-s", "-1"},
       "--duration-s"},
  };
}

// The same tools with a flag none of them has.
std::vector<BadFlagCase> unknown_flags() {
  std::vector<BadFlagCase> cases;
  for (BadFlagCase c : bad_values()) {
    if (c.label == "lfctl_missing_db" || c.label == "lf_history_server_missing_db") continue;
    c.label += "_unknown_flag";
    c.arguments = c.tool == "lfctl" ? std::vector<std::string>{"status", "--frobnicate", "1"}
                                    : std::vector<std::string>{"--frobnicate", "1"};
    c.flag = "--frobnicate";
    cases.push_back(c);
  }
  return cases;
}

// The tools that parsed their flags by hand until issue 28: a missing value, a bad number and an
// out-of-range one too.
std::vector<BadFlagCase> more_bad_usage() {
  return {
      {"lf_server_missing_value",
       "lf-server",
       LF_SERVER_BINARY,
       {"--fleet", "f.json", "--rate-hz"},
       "--rate-hz"},
      {"lf_server_out_of_range",
       "lf-server",
       LF_SERVER_BINARY,
       {"--fleet", "f.json", "--heartbeat-ms", "500"},
       "--heartbeat-ms"},
      {"lf_plan_missing_value", "lf-plan", LF_PLAN_BINARY, {"i.json", "-o"}, "-o"},
      {"lf_plan_bad_number", "lf-plan", LF_PLAN_BINARY, {"i.json", "--seed", "x"}, "--seed"},
      {"lf_plan_out_of_range",
       "lf-plan",
       LF_PLAN_BINARY,
       {"i.json", "--time-limit-ms", "1000000000001"},
       "--time-limit-ms"},
      {"lf_bench_api_missing_value",
       "lf-bench-api",
       LF_BENCH_API_BINARY,
       {"--clients"},
       "--clients"},
      {"lf_bench_api_out_of_range",
       "lf-bench-api",
       LF_BENCH_API_BINARY,
       {"--planner-hz", "0"},
       "--planner-hz"},
      {"lfctl_missing_value", "lfctl", LFCTL_BINARY, {"--timeout"}, "--timeout"},
      {"lfctl_bad_number", "lfctl", LFCTL_BINARY, {"--timeout", "soon", "status"}, "--timeout"},
      {"lfctl_out_of_range", "lfctl", LFCTL_BINARY, {"--timeout", "7200", "status"}, "--timeout"},
      {"lfctl_command_missing_value",
       "lfctl",
       LFCTL_BINARY,
       {"planner", "set", "--rate-hz"},
       "--rate-hz"},
      {"lfctl_command_bad_number",
       "lfctl",
       LFCTL_BINARY,
       {"watch", "--interval-s", "soon"},
       "--interval-s"},
      {"lfctl_command_unknown_flag",
       "lfctl",
       LFCTL_BINARY,
       {"planner", "set", "--frobnicate", "1"},
       "--frobnicate"},
  };
}

class BadFlag : public ::testing::TestWithParam<BadFlagCase> {
 protected:
  ScratchDir scratch_;
};

TEST_P(BadFlag, OneLineNamingTheFlagAPointerToHelpAndExit2) {
  const BadFlagCase& c = GetParam();
  const CliRun run = run_cli(c.binary, c.arguments, scratch_.path(), 30);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.out, "");
  const std::vector<std::string> lines = lines_of(run.err);
  ASSERT_GE(lines.size(), 1u);
  EXPECT_LE(lines.size(), 2u) << run.err;
  EXPECT_EQ(lines[0].rfind(c.tool + ": ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(c.flag), std::string::npos) << lines[0];
  if (lines.size() == 2) {
    EXPECT_NE(lines[1].find("--help"), std::string::npos) << lines[1];
  }
}

std::string label(const ::testing::TestParamInfo<BadFlagCase>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(EveryTool, BadFlag, ::testing::ValuesIn(bad_values()), label);
INSTANTIATE_TEST_SUITE_P(EveryToolUnknownFlag, BadFlag, ::testing::ValuesIn(unknown_flags()),
                         label);
INSTANTIATE_TEST_SUITE_P(FormerlyHandParsed, BadFlag, ::testing::ValuesIn(more_bad_usage()), label);

}  // namespace
}  // namespace lf::test
