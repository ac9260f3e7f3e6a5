// lfctl's help, from the real binary: `lfctl COMMAND --help` (and -h, and `lfctl help COMMAND`)
// prints that command's usage only (synopsis, options, examples) and exits 0; `lfctl --help` is
// the overview; an unknown command is an error naming it. No server is needed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

const std::vector<std::string> kCommands = {"status",  "watch", "goal",   "obstacle", "history",
                                            "planner", "pause", "resume", "estop"};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class LfctlHelp : public ::testing::Test {
 protected:
  CliRun lfctl(const std::vector<std::string>& arguments) const {
    return run_cli(LFCTL_BINARY, arguments, scratch_.path(), 10);
  }

  // Exit 0 and, on stdout only, `command`'s usage: its synopsis and examples, no other command's.
  void expect_help_of(const std::string& command, const std::vector<std::string>& arguments) {
    SCOPED_TRACE("lfctl " + testing::PrintToString(arguments));
    const CliRun run = lfctl(arguments);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    EXPECT_EQ(run.out.rfind("usage: lfctl [OPTIONS] " + command, 0), 0u) << run.out;
    EXPECT_TRUE(contains(run.out, "example")) << run.out;
    EXPECT_TRUE(contains(run.out, "\n  lfctl " + command)) << run.out;  // an example of it
    EXPECT_FALSE(contains(run.out, "commands:")) << run.out;            // not the overview
    for (const std::string& other : kCommands) {
      if (other == command) continue;
      EXPECT_FALSE(contains(run.out, "lfctl [OPTIONS] " + other)) << other << " in:\n" << run.out;
      EXPECT_FALSE(contains(run.out, "\n  lfctl " + other)) << other << " in:\n" << run.out;
    }
  }

  ScratchDir scratch_;
};

TEST_F(LfctlHelp, EveryCommandHasItsOwnHelp) {
  for (const std::string& command : kCommands) {
    expect_help_of(command, {command, "--help"});
    expect_help_of(command, {command, "-h"});
    expect_help_of(command, {"help", command});
    expect_help_of(command, {"--server", "127.0.0.1:1", command, "--help"});
  }
}

TEST_F(LfctlHelp, SubcommandsShowTheirCommandsHelp) {
  expect_help_of("goal", {"goal", "set", "--help"});
  expect_help_of("goal", {"goal", "cancel", "cf01", "-h"});
  expect_help_of("obstacle", {"obstacle", "add", "--help"});
  expect_help_of("planner", {"planner", "set", "--help"});
  expect_help_of("history", {"history", "goals", "--db", "x.db", "--help"});
}

TEST_F(LfctlHelp, CommandHelpShowsItsSynopsisAndOptions) {
  const CliRun goal = lfctl({"goal", "--help"});
  EXPECT_TRUE(contains(goal.out, "goal set ROBOT X Y Z")) << goal.out;
  EXPECT_TRUE(contains(goal.out, "goal cancel")) << goal.out;
  EXPECT_TRUE(contains(goal.out, "--id N")) << goal.out;
  EXPECT_FALSE(contains(goal.out, "obstacle add")) << goal.out;
  const CliRun obstacle = lfctl({"obstacle", "-h"});
  for (const char* part : {"obstacle add ID sphere", "cylinder", "box", "obstacle remove",
                           "obstacle list", "--velocity", "--ttl-ms"})
    EXPECT_TRUE(contains(obstacle.out, part)) << part << " not in:\n" << obstacle.out;
  EXPECT_FALSE(contains(obstacle.out, "goal set")) << obstacle.out;
  const CliRun history = lfctl({"help", "history"});
  for (const char* part : {"--robot", "--from-ms", "--to-ms", "--limit", "--cursor", "--db"})
    EXPECT_TRUE(contains(history.out, part)) << part << " not in:\n" << history.out;
  const CliRun planner = lfctl({"planner", "--help"});
  for (const char* part : {"--rate-hz", "--trigger", "--goal-mode", "--time-limit-ms"})
    EXPECT_TRUE(contains(planner.out, part)) << part << " not in:\n" << planner.out;
  EXPECT_TRUE(contains(lfctl({"estop", "--help"}).out, "--land"));
  const CliRun watch = lfctl({"watch", "--help"});
  EXPECT_TRUE(contains(watch.out, "--interval-s")) << watch.out;
  EXPECT_TRUE(contains(watch.out, "--count")) << watch.out;
}

TEST_F(LfctlHelp, OverviewListsEveryCommandAndPointsToCommandHelp) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"--help"}, {"-h"}, {"help"}}) {
    const CliRun run = lfctl(arguments);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "lfctl COMMAND --help")) << run.out;
    for (const char* option : {"--server", "--token", "--json", "--timeout"})
      EXPECT_TRUE(contains(run.out, option)) << option << " not in:\n" << run.out;
    for (const std::string& command : kCommands)
      EXPECT_TRUE(contains(run.out, "\n  " + command + " ")) << command << " not in:\n" << run.out;
  }
}

TEST_F(LfctlHelp, UnknownCommandIsAnErrorNamingIt) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"fly", "--help"}, {"help", "fly"}, {"fly", "-h"}, {"fly"}}) {
    SCOPED_TRACE("lfctl " + testing::PrintToString(arguments));
    const CliRun run = lfctl(arguments);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(run.first_error_line.rfind("lfctl: unknown command 'fly'", 0), 0u) << run.err;
  }
}

TEST_F(LfctlHelp, AUsageErrorPointsToThatCommandsHelp) {
  const CliRun run = lfctl({"goal", "set", "cf01", "1", "x", "1"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "lfctl: X Y Z of cf01: expected a number, got 'x'\n"
            "lfctl: see 'lfctl goal --help' for the usage\n");
}

}  // namespace
}  // namespace lf::test
