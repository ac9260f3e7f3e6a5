// How every LF executable reports a problem (base/tool_report.hpp): one "TOOL: message" line with
// newlines folded, and for bad usage a second line pointing to the help, and exit code 2.
#include <gtest/gtest.h>

#include "base/tool_report.hpp"

namespace lf::base {
namespace {

TEST(ToolReport, ALineFoldsTheMessagesNewlines) {
  testing::internal::CaptureStderr();
  report_line("lf-sim", "instance.json:\nline 3\r\nbad");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "lf-sim: instance.json: line 3  bad\n");
}

TEST(ToolReport, BadUsagePointsToTheHelpAndExitsTwo) {
  testing::internal::CaptureStderr();
  const int exit_code = report_usage_error("lf-sim", "--seed: expected an integer");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "lf-sim: --seed: expected an integer\n"
            "lf-sim: see 'lf-sim --help' for the usage\n");
  EXPECT_EQ(exit_code, kExitBadUsage);
  EXPECT_EQ(kExitBadUsage, 2);
}

TEST(ToolReport, BadUsageCanPointToAnotherHelp) {
  testing::internal::CaptureStderr();
  report_usage_error("lfctl", "goal set: give at least one ROBOT X Y Z", "lfctl help goal");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "lfctl: goal set: give at least one ROBOT X Y Z\n"
            "lfctl: see 'lfctl help goal' for the usage\n");
}

}  // namespace
}  // namespace lf::base
