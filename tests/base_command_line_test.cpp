// The one command-line parser (base/command_line.hpp): FlagValue's checked conversions, each
// failing with one line naming the flag; CommandLine's flags, switches and positional arguments;
// options_or_exit's --help and bad usage; tool_main's exit codes.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "base/command_line.hpp"

namespace lf::base {
namespace {

// The UsageError `read` throws, or "" when it throws none.
template <class Read>
std::string usage_error_of(Read read) {
  try {
    read();
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(FlagValue, NumbersAreWholeAndFinite) {
  EXPECT_DOUBLE_EQ((FlagValue{"--x", "-2.5"}.number()), -2.5);
  EXPECT_DOUBLE_EQ((FlagValue{"--x", "1e3"}.positive()), 1000);
  EXPECT_DOUBLE_EQ((FlagValue{"--x", "0"}.non_negative()), 0);
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--x", "2m"}.number();
            }),
            "--x: expected a number, got '2m'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--x", "inf"}.number();
            }),
            "--x: expected a number, got 'inf'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--x", ""}.number();
            }),
            "--x: expected a number, got ''");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--rate-hz", "0"}.positive();
            }),
            "--rate-hz: expected a positive number, got '0'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--x", "-1"}.non_negative();
            }),
            "--x: expected a non-negative number, got '-1'");
}

TEST(FlagValue, IntegersAreWholeAndInRange) {
  EXPECT_EQ((FlagValue{"--n", "7"}.integer(1, 10)), 7);
  EXPECT_EQ((FlagValue{"--n", "9223372036854775807"}.integer(0, INT64_MAX)), INT64_MAX);
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--n", "11"}.integer(1, 10);
            }),
            "--n: expected an integer in [1, 10], got '11'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--n", "2.5"}.integer(1, 10);
            }),
            "--n: expected an integer in [1, 10], got '2.5'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--n", "+3"}.integer(1, 10);
            }),
            "--n: expected an integer in [1, 10], got '+3'");
}

TEST(FlagValue, VectorsAndLists) {
  EXPECT_EQ((FlagValue{"--wind", "1,-2,0.5"}.vector3()), Eigen::Vector3d(1, -2, 0.5));
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--wind", "1,2"}.vector3();
            }),
            "--wind: expected three numbers x,y,z, got '1,2'");
  EXPECT_EQ((FlagValue{"--robots", "cf01,cf02"}.list()),
            (std::vector<std::string>{"cf01", "cf02"}));
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--robots", "cf01,"}.list();
            }),
            "--robots: empty item in 'cf01,'");
  EXPECT_EQ(usage_error_of([] {
              FlagValue{"--robots", ""}.list();
            }),
            "--robots: expected a comma-separated list, got an empty one");
}

// argv for CommandLine::parse, with a program name first.
class Arguments {
 public:
  Arguments(std::initializer_list<const char*> arguments) : pointers_{"tool"} {
    pointers_.insert(pointers_.end(), arguments);
  }
  int argc() const { return static_cast<int>(pointers_.size()); }
  const char* const* argv() const { return pointers_.data(); }

 private:
  std::vector<const char*> pointers_;
};

struct Parsed {
  double rate = 0;
  bool quiet = false;
  std::vector<std::string> files;
};

CommandLine parser_into(Parsed& parsed) {
  CommandLine cli("usage: tool [--rate HZ] [--quiet] FILE...");
  cli.value("--rate", [&](const FlagValue& v) { parsed.rate = v.positive(); });
  cli.on_switch("--quiet", [&] { parsed.quiet = true; });
  cli.positional([&](const FlagValue& v) { parsed.files.push_back(v.text); });
  return cli;
}

TEST(CommandLine, TakesValuesSwitchesAndPositionalArgumentsInOrder) {
  Parsed parsed;
  const CommandLine cli = parser_into(parsed);
  const Arguments arguments{"a.json", "--rate", "20", "--quiet", "b.json", "--rate=50"};
  EXPECT_TRUE(cli.parse(arguments.argc(), arguments.argv()));
  EXPECT_DOUBLE_EQ(parsed.rate, 50);
  EXPECT_TRUE(parsed.quiet);
  EXPECT_EQ(parsed.files, (std::vector<std::string>{"a.json", "b.json"}));
  EXPECT_EQ(cli.usage(), "usage: tool [--rate HZ] [--quiet] FILE...");
}

// lf-plan's "-o FILE": a short flag is one only when the tool has it, so "-1" and "-" stay
// arguments.
TEST(CommandLine, AShortFlagIsAFlagOnlyWhenTheToolHasIt) {
  Parsed parsed;
  CommandLine cli = parser_into(parsed);
  std::string output;
  cli.value("-o", [&](const FlagValue& v) { output = v.text; });
  const Arguments arguments{"-o", "out.json", "-", "-1"};
  EXPECT_TRUE(cli.parse(arguments.argc(), arguments.argv()));
  EXPECT_EQ(output, "out.json");
  EXPECT_EQ(parsed.files, (std::vector<std::string>{"-", "-1"}));
  const Arguments missing{"a.json", "-o"};
  EXPECT_EQ(usage_error_of([&] { cli.parse(missing.argc(), missing.argv()); }),
            "-o: needs a value");
}

// lfctl's options before its command: parsing stops at the command word, whose own flags (and
// --help) are the command's.
TEST(CommandLine, LeadingFlagsStopAtTheFirstArgument) {
  Parsed parsed;
  const CommandLine cli = parser_into(parsed);
  EXPECT_EQ(cli.parse_leading({"--rate", "20", "--quiet", "status", "--rate", "fast", "--help"}),
            std::optional<std::size_t>(3));
  EXPECT_DOUBLE_EQ(parsed.rate, 20);
  EXPECT_TRUE(parsed.quiet);
  EXPECT_TRUE(parsed.files.empty());
  EXPECT_EQ(cli.parse_leading({"--quiet"}), std::optional<std::size_t>(1));
  EXPECT_EQ(cli.parse_leading({"--quiet", "-h", "status"}), std::nullopt);
  EXPECT_EQ(usage_error_of([&] {
              cli.parse_leading({"--frobnicate", "status"});
            }),
            "unknown flag '--frobnicate'");
  EXPECT_TRUE(cli.parse(std::vector<std::string>{"a.json", "--rate=5"}));
  EXPECT_DOUBLE_EQ(parsed.rate, 5);
  EXPECT_EQ(parsed.files, (std::vector<std::string>{"a.json"}));
}

// lfctl's "--velocity VX VY VZ": the values are taken as they are, negative numbers too.
TEST(CommandLine, AFlagCanTakeSeveralValues) {
  Parsed parsed;
  CommandLine cli = parser_into(parsed);
  std::vector<double> velocity;
  cli.values("--velocity", 3, [&](const std::vector<FlagValue>& values) {
    for (const FlagValue& v : values) velocity.push_back(v.number());
  });
  const Arguments arguments{"a.json", "--velocity", "0.5", "-1", "0", "--quiet"};
  EXPECT_TRUE(cli.parse(arguments.argc(), arguments.argv()));
  EXPECT_EQ(velocity, (std::vector<double>{0.5, -1, 0}));
  EXPECT_TRUE(parsed.quiet);
  EXPECT_EQ(parsed.files, (std::vector<std::string>{"a.json"}));
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--velocity", "1", "2"},
                                              std::vector<std::string>{"--velocity=1,2,3"}}) {
    EXPECT_EQ(usage_error_of([&] { cli.parse(bad); }), "--velocity: needs 3 values after it");
  }
  EXPECT_EQ(usage_error_of([&] {
              cli.parse(std::vector<std::string>{"--velocity", "1", "x", "3"});
            }),
            "--velocity: expected a number, got 'x'");
}

TEST(CommandLine, HelpAnywhereChecksNothingElse) {
  for (const char* help : {"-h", "--help"}) {
    Parsed parsed;
    const Arguments arguments{"--rate", "fast", help, "--frobnicate"};
    EXPECT_FALSE(parser_into(parsed).parse(arguments.argc(), arguments.argv())) << help;
  }
}

TEST(CommandLine, EveryBadArgumentIsOneLineNamingIt) {
  const auto error_of = [](Arguments arguments, bool with_positional = true) {
    Parsed parsed;
    CommandLine cli = parser_into(parsed);
    if (!with_positional) cli = CommandLine("usage");
    return usage_error_of([&] { cli.parse(arguments.argc(), arguments.argv()); });
  };
  EXPECT_EQ(error_of({"--frobnicate", "1"}), "unknown flag '--frobnicate'");
  EXPECT_EQ(error_of({"--rate"}), "--rate: needs a value");
  EXPECT_EQ(error_of({"--rate", "fast"}), "--rate: expected a positive number, got 'fast'");
  EXPECT_EQ(error_of({"--quiet=yes"}), "--quiet: takes no value");
  EXPECT_EQ(error_of({"extra"}, false), "unexpected argument 'extra'");
}

TEST(OptionsOrExit, GivesTheOptionsOrTheExitCode) {
  using Options = std::string;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const auto help =
      options_or_exit<Options>("tool", "usage: tool", [] { return std::optional<Options>(); });
  const auto bad = options_or_exit<Options>("tool", "usage: tool", []() -> std::optional<Options> {
    throw UsageError("--rate: expected a positive number, got 'fast'");
  });
  const auto good =
      options_or_exit<Options>("tool", "usage: tool", [] { return std::optional<Options>("ok"); });
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "usage: tool\n");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "tool: --rate: expected a positive number, got 'fast'\n"
            "tool: see 'tool --help' for the usage\n");
  EXPECT_EQ(std::get<int>(help), kToolDone);
  EXPECT_EQ(std::get<int>(bad), kToolBadUsage);
  EXPECT_EQ(std::get<Options>(good), "ok");
}

TEST(ToolMain, AnExceptionIsOneLineAndAFailure) {
  EXPECT_EQ(tool_main("tool", [] { return 0; }), kToolDone);
  testing::internal::CaptureStderr();
  const int exit_code =
      tool_main("tool", []() -> int { throw std::runtime_error("no DDS\ndomain 7"); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "tool: no DDS domain 7\n");
  EXPECT_EQ(exit_code, kToolFailure);
  EXPECT_EQ(kToolBadUsage, kExitBadUsage);
}

}  // namespace
}  // namespace lf::base
