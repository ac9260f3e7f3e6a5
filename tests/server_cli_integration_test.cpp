// lf-server's bad-input contract for its flags: a numeric flag given a word, an empty value or a
// number out of range ends the server at once (exit 1) with a first stderr line naming the flag
// and its range; valid values get past the flags (to the fleet file); --help lists every flag.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

struct NumericFlagCase {
  std::string flag, in_range, too_big, range;
};

const std::vector<NumericFlagCase> kNumericFlags = {
    {"--rate-hz", "10", "51", "Hz from 0.1 to 50"},  // as set_planner
    {"--token-pause", "30", "3601", "seconds from 0.1 to 3600"},
    {"--robot-margin", "0.05", "1.5", "metres from 0 to 1"},
    {"--commit-ahead", "0.2", "3", "seconds from 0 to 2"},
    {"--moving-margin", "0.1", "2", "metres from 0 to 1"},
    {"--moving-growth", "0.05", "2.5", "m/s from 0 to 2"},
    {"--hold-seconds", "1", "11", "seconds from 0 to 10"},
    {"--hold-spread", "0.5", "3", "a fraction of the speed from 0 to 2"},
    {"--turn-back-seconds", "0.6", "11", "seconds from 0 to 10"},
    {"--prediction-horizon", "3", "31", "seconds from 0.2 to 30"},
    {"--heartbeat-ms", "50", "101", "a whole number of milliseconds from 10 to 100"},
};

class ServerCli : public ::testing::Test {
 protected:
  CliRun run(std::vector<std::string> arguments) const {
    return run_cli(LF_SERVER_BINARY, arguments, scratch_.path(), 30);
  }
  std::string missing_fleet() const { return (scratch_.path() / "missing.json").string(); }

 private:
  ScratchDir scratch_;
};

TEST_F(ServerCli, ABadNumberNamesTheFlagAndItsRange) {
  for (const NumericFlagCase& c : kNumericFlags) {
    for (const std::string& bad :
         {std::string("fast"), std::string(""), c.too_big, std::string("-1")}) {
      const CliRun result = run({"--fleet", missing_fleet(), c.flag, bad});
      EXPECT_EQ(result.exit_code, 2) << c.flag << " " << bad;
      EXPECT_EQ(result.first_error_line,
                "lf-server: " + c.flag + ": expected " + c.range + ", got '" + bad + "'");
    }
  }
}

TEST_F(ServerCli, ACountRefusesFractions) {
  const CliRun result = run({"--fleet", missing_fleet(), "--heartbeat-ms", "50.5"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(
      result.first_error_line,
      "lf-server: --heartbeat-ms: expected a whole number of milliseconds from 10 to 100, got "
      "'50.5'");
}

TEST_F(ServerCli, ValidNumbersGetPastTheFlagsToTheFleetFile) {
  std::vector<std::string> arguments{"--fleet", missing_fleet()};
  for (const NumericFlagCase& c : kNumericFlags)
    arguments.insert(arguments.end(), {c.flag, c.in_range});
  const CliRun result = run(arguments);
  EXPECT_EQ(result.exit_code, 2);  // the fleet file, not a flag, is what is wrong
  EXPECT_NE(result.first_error_line.find("missing.json"), std::string::npos)
      << result.first_error_line;
}

TEST_F(ServerCli, HelpListsEveryFlag) {
  const CliRun result = run({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  for (const NumericFlagCase& c : kNumericFlags)
    EXPECT_NE(result.out.find("  " + c.flag), std::string::npos) << c.flag;
}

TEST_F(ServerCli, ASwitchTakesOnOrOffAndNamesItselfOtherwise) {
  const std::vector<std::string> switches = {"--stop-at-sides", "--walk-back-from-sides",
                                             "--step-aside", "--refuges"};
  std::vector<std::string> valid{"--fleet", missing_fleet()};
  for (const std::string& flag : switches) {
    const CliRun result = run({"--fleet", missing_fleet(), flag, "maybe"});
    EXPECT_EQ(result.exit_code, 2) << flag;
    EXPECT_EQ(result.first_error_line, "lf-server: " + flag + ": expected on or off, got 'maybe'");
    valid.insert(valid.end(), {flag, "off"});
  }
  const CliRun result = run(valid);
  EXPECT_EQ(result.exit_code, 2);  // the fleet file is what is wrong
  const CliRun help = run({"--help"});
  for (const std::string& flag : switches)
    EXPECT_NE(help.out.find("  " + flag), std::string::npos) << flag;
}

// The loop's trigger, by set_planner's names; one_shot is the LF paper's one-shot baseline.
TEST_F(ServerCli, TheTriggerTakesTheNamesOfSetPlanner) {
  const CliRun bad = run({"--fleet", missing_fleet(), "--trigger", "sometimes"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.first_error_line,
            "lf-server: --trigger: expected periodic, event or one_shot, got 'sometimes'");
  for (const std::string trigger : {"periodic", "event", "one_shot"}) {
    const CliRun result = run({"--fleet", missing_fleet(), "--trigger", trigger});
    EXPECT_EQ(result.exit_code, 2);  // the fleet file, not the flag, is what is wrong
    EXPECT_NE(result.first_error_line.find("missing.json"), std::string::npos) << trigger;
  }
  EXPECT_NE(run({"--help"}).out.find("  --trigger"), std::string::npos);
}

TEST_F(ServerCli, AnUnknownFlagOrAMissingValueIsNamed) {
  CliRun result = run({"--fleet", missing_fleet(), "--moving-margn", "0.1"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.first_error_line, "lf-server: unknown flag '--moving-margn'");
  result = run({"--fleet", missing_fleet(), "--hold-seconds"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.first_error_line, "lf-server: --hold-seconds: needs a value");
}

// The reflex's flags went with it (issue 26): a script that still passes them is told at once.
TEST_F(ServerCli, TheRemovedReflexFlagsAreUnknown) {
  for (const std::string flag : {"--evasion", "--evasion-pushes"}) {
    const CliRun result = run({"--fleet", missing_fleet(), flag, "1"});
    EXPECT_EQ(result.exit_code, 2) << flag;
    EXPECT_EQ(result.first_error_line, "lf-server: unknown flag '" + flag + "'");
  }
  EXPECT_EQ(run({"--help"}).out.find("evasion"), std::string::npos);
}

}  // namespace
}  // namespace lf::test
