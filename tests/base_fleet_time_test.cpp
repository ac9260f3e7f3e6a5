// The fleet's one time base (base/fleet_time.hpp, base/fleet_clock.hpp): int64 nanoseconds, the
// same type the wire messages are stamped with, and the real-time fleet clock on the unix epoch.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <type_traits>

#include "base/fleet_clock.hpp"
#include "base/fleet_time.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::base {
namespace {

TEST(FleetTime, IsInt64NanosecondsAndTheMessagesStampType) {
  static_assert(std::is_same_v<TimeNs, std::int64_t>);
  static_assert(std::is_same_v<fleet::TimeNs, TimeNs>);
  static_assert(std::is_same_v<decltype(fleet::Pose::stamp), TimeNs>);
  EXPECT_DOUBLE_EQ(seconds(1'500'000'000), 1.5);
  EXPECT_EQ(nanoseconds(0.2), 200'000'000);
  EXPECT_EQ(nanoseconds(-2.0), -2'000'000'000);
  EXPECT_DOUBLE_EQ(fleet::seconds(nanoseconds(12.25)), 12.25);
}

TEST(FleetClock, IsTheRealtimeClockInNanoseconds) {
  const auto system_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  const std::int64_t before = system_ns();
  const TimeNs now = fleet_clock_now();
  const std::int64_t after = system_ns();
  EXPECT_GE(now, before - 1'000'000);  // a millisecond for clocks read a little apart
  EXPECT_LE(now, after + 1'000'000);
  EXPECT_GT(fleet_clock_now(), nanoseconds(1.7e9));  // after 2023: the unix epoch, not boot time
}

}  // namespace
}  // namespace lf::base
