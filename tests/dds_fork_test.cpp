// A plan crosses a process boundary: a forked child writes it over loopback UDP (not Cyclone's
// in-process shortcut) and the parent receives it. Domain id 170; the only test in this binary,
// so the fork happens before this process has any DDS state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <vector>

#include "fleet_api/fleet_dds.hpp"
#include "tests/support/fork_pipe.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;

constexpr auto kTimeout = 10s;
const dds::DomainConfig kDomain{.domain_id = 170};

fleet::PlanMessage sample_plan() {
  fleet::PlanMessage plan;
  plan.robot = "cf03";
  plan.plan_id = 11;
  plan.t0 = 1'700'000'000'000'000'000;
  plan.dt = 0.2;
  for (int k = 0; k < 500; ++k) plan.waypoints.emplace_back(0.01 * k, -0.02 * k, 1.0);
  return plan;
}

// The child: writes the plan and keeps its writer (which holds the transient-local plan) alive
// until the parent closes `parent_done`. Acknowledgements are no proof here: a reader that has
// not answered a heartbeat yet does not count for them.
int write_plan_until_parent_is_done(int parent_done) {
  try {
    dds::Participant participant(kDomain);
    dds::PlanWriter writer(participant);
    writer.write(sample_plan());
    const bool matched = writer.wait_for_readers(1, kTimeout);
    wait_until_closed(parent_done, kTimeout);
    return matched ? 0 : 1;
  } catch (...) {
    return 2;
  }
}

TEST(DdsAcrossProcesses, PlanFromAChildProcessArrives) {
  const ForkedChild child = fork_child(write_plan_until_parent_is_done);
  ASSERT_NE(child.pid, -1);

  std::vector<fleet::PlanMessage> plans;
  {
    dds::Participant participant(kDomain);
    dds::PlanReader reader(participant);
    if (reader.wait_for_data(kTimeout)) plans = reader.take();
  }
  close(child.done_write_end);
  EXPECT_EQ(exit_status(child.pid), 0);
  ASSERT_EQ(plans.size(), 1u);
  const fleet::PlanMessage sent = sample_plan();
  EXPECT_EQ(plans[0].robot, sent.robot);
  EXPECT_EQ(plans[0].plan_id, sent.plan_id);
  EXPECT_EQ(plans[0].waypoints, sent.waypoints);
}

}  // namespace
}  // namespace lf::test
