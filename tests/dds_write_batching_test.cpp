// Write batching (DomainConfig::write_batching) across a process boundary: a forked child's
// batching writer holds a pose back until it flushes, and the parent receives it then, over
// loopback UDP (within one process Cyclone would deliver at once, locally). Domain id 171; the only
// test in this binary, so the fork happens before this process has any DDS state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "fleet_api/fleet_dds.hpp"
#include "tests/support/fork_pipe.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kTimeout = 10s;
// How long the child holds the pose back before it flushes.
constexpr auto kHeldBack = 1500ms;

dds::DomainConfig domain(bool batching) {
  dds::DomainConfig config{.domain_id = 171};
  config.write_batching = batching;
  return config;
}

// The child: writes one pose as soon as the parent's reader matches, flushes kHeldBack later and
// keeps its participant until the parent is done.
int write_pose_then_flush(int parent_done) {
  try {
    dds::Participant participant(domain(true));
    dds::PoseWriter writer(participant);
    if (!writer.wait_for_readers(1, kTimeout)) return 1;
    fleet::Pose pose;
    pose.robot = "cf01";
    pose.stamp = 1;
    pose.position = {1, 2, 3};
    writer.write(pose);
    std::this_thread::sleep_for(kHeldBack);
    writer.flush();
    wait_until_closed(parent_done, kTimeout);
    return 0;
  } catch (...) {
    return 2;
  }
}

TEST(DdsWriteBatching, APoseIsHeldBackUntilTheWriterFlushes) {
  const ForkedChild child = fork_child(write_pose_then_flush);
  ASSERT_NE(child.pid, -1);

  std::vector<fleet::Pose> poses;
  Clock::duration waited{};
  {
    dds::Participant participant(domain(false));
    dds::PoseReader reader(participant);
    const bool matched = reader.wait_for_writers(1, kTimeout);
    const auto matched_at = Clock::now();
    if (matched && reader.wait_for_data(kTimeout)) poses = reader.take();
    waited = Clock::now() - matched_at;
  }
  close(child.done_write_end);
  EXPECT_EQ(exit_status(child.pid), 0);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].robot, "cf01");
  // Written as soon as both ends matched, it arrives only with the flush: discovery on loopback
  // matches both ends within a few milliseconds of each other, far less than the margin here.
  EXPECT_GT(waited, kHeldBack - 500ms);
}

}  // namespace
}  // namespace lf::test
