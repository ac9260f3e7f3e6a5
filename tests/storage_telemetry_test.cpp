// Telemetry downsampling: at most one sample per robot per configured period, robots independent,
// a sample refused by a full queue does not count as kept; conversion from RobotState; retention.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "storage/mission_store.hpp"
#include "storage/telemetry_downsampler.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

using namespace std::chrono_literals;

TelemetryRecord sample(const std::string& robot, TimeMs time_ms) {
  return {.robot = robot, .time_ms = time_ms, .status = fleet::AgentStatus::tracking};
}

TEST(StorageTelemetryDownsampler, KeepsOneSamplePerPeriodPerRobot) {
  TelemetryDownsampler downsampler(100);
  int kept_a = 0;
  int kept_b = 0;
  for (TimeMs t = 0; t < 1000; t += 7) {  // ~143 Hz
    kept_a += downsampler.keep("a", t) ? 1 : 0;
    kept_b += downsampler.keep("b", t + 3) ? 1 : 0;
  }
  // Kept at 0, 105, 210, ... (the first sample at least 100 ms after the last kept one).
  EXPECT_EQ(kept_a, 10);
  EXPECT_EQ(kept_b, 10);
  EXPECT_FALSE(downsampler.keep("a", 999));
  EXPECT_TRUE(downsampler.keep("c", 999));  // a new robot starts at once
}

TEST(StorageTelemetryDownsampler, SpacingIsAtLeastOnePeriodAndBackwardJumpsRestart) {
  TelemetryDownsampler downsampler(50);
  EXPECT_TRUE(downsampler.keep("a", 1000));
  EXPECT_FALSE(downsampler.keep("a", 1049));
  EXPECT_TRUE(downsampler.keep("a", 1050));
  EXPECT_FALSE(downsampler.keep("a", 1020));  // slightly out of order: skipped
  EXPECT_TRUE(downsampler.keep("a", 10));     // the clock went back (simulator restart)
  EXPECT_FALSE(downsampler.keep("a", 40));
}

TEST(StorageTelemetryDownsampler, AZeroPeriodKeepsEverything) {
  TelemetryDownsampler downsampler(0);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(downsampler.keep("a", 100));
}

TEST(StorageTelemetry, TheStoreKeepsOneSamplePerPeriodPerRobot) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db"), .telemetry_period = 200ms});
  const std::array<std::string, 3> robots{"cf01", "cf02", "gr01"};
  int queued = 0;
  for (TimeMs t = 0; t < 2000; t += 10) {  // 100 Hz for 2 s
    for (const std::string& robot : robots) {
      queued += store.save_telemetry(sample(robot, 5000 + t)) == TelemetryOutcome::queued;
    }
  }
  store.flush();
  EXPECT_EQ(queued, 30);
  EXPECT_EQ(store.telemetry_downsampled(), 600u - 30u);
  for (const std::string& robot : robots) {
    const Page<TelemetryRecord> page = store.telemetry({.robot = robot});
    ASSERT_EQ(page.items.size(), 10u) << robot;
    for (std::size_t i = 0; i < page.items.size(); ++i) {
      EXPECT_EQ(page.items[i].time_ms, 5000 + 200 * static_cast<TimeMs>(i));
    }
  }
}

TEST(StorageTelemetry, ASampleDroppedByAFullQueueLeavesTheNextOneDue) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db"),
                      .writer = {.queue_capacity = 1, .max_batch = 100, .flush_interval = 1h},
                      .telemetry_period = 100ms});
  EXPECT_EQ(store.save_telemetry(sample("a", 0)), TelemetryOutcome::queued);
  EXPECT_EQ(store.save_telemetry(sample("b", 0)), TelemetryOutcome::dropped);
  store.flush();
  EXPECT_EQ(store.save_telemetry(sample("b", 10)), TelemetryOutcome::queued);
  EXPECT_EQ(store.writer_stats().dropped, 1u);
}

TEST(StorageTelemetry, RobotStatesConvertToUnixMilliseconds) {
  fleet::RobotState state;
  state.robot = "cf07";
  state.stamp = 1'700'000'000'123'456'789;
  state.position = {1, 2, 3};
  state.velocity = {0.1, 0.2, 0.3};
  state.status = fleet::AgentStatus::failsafe;
  state.tracking_error = 0.05;
  state.plan_id = 12;
  const TelemetryRecord record = TelemetryRecord::from_state(state);
  EXPECT_EQ(record.time_ms, 1'700'000'000'123);
  EXPECT_EQ(record.robot, "cf07");
  EXPECT_EQ(record.velocity, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(record.status, fleet::AgentStatus::failsafe);
  EXPECT_EQ(record.plan_id, 12u);
  EXPECT_EQ(unix_ms(-1), -1);  // rounds down
}

TEST(StorageTelemetry, PruningDeletesOlderSamples) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db"), .telemetry_period = 0ms});
  for (TimeMs t = 0; t < 100; ++t) store.save_telemetry(sample("a", t));
  ASSERT_TRUE(store.prune_telemetry(60));
  store.flush();
  const Page<TelemetryRecord> page = store.telemetry({});
  ASSERT_EQ(page.items.size(), 40u);
  EXPECT_EQ(page.items.front().time_ms, 60);
}

}  // namespace
}  // namespace lf::storage
