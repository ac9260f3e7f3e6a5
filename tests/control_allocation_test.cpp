// The control step allocates nothing: on_pose + step (tracking, holding, failsafe, multirotor and
// ground) counted with a replaced global operator new in this test binary only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "control_agents/control_agent.hpp"

namespace {
// Global because operator new is; only this test binary replaces it.
std::atomic<long> allocation_count{0};
}  // namespace

void* operator new(std::size_t size) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}

namespace lf::control {
namespace {

using fleet::nanoseconds;
using fleet::TimeNs;

constexpr TimeNs kT0 = 3'000'000'000;
constexpr TimeNs kPeriod = 10'000'000;

// Allocations made by `steps` control periods; poses stop after `poses_until` steps.
long allocations_while_stepping(ControlAgent& agent, TimeNs& now, int steps, int poses_until) {
  fleet::Pose pose{"cf1", now, {0, 0, 1}, Eigen::Quaterniond::Identity()};
  const long before = allocation_count.load();
  for (int k = 0; k < steps; ++k) {
    if (k < poses_until) {
      pose.stamp = now;
      pose.position.x() = 0.001 * k;
      agent.on_pose(pose);
    }
    const fleet::Command command = agent.step(now);
    EXPECT_GE(command.attitude.thrust, 0);
    now += kPeriod;
  }
  return allocation_count.load() - before;
}

void expect_no_allocations(fleet::RobotKind kind) {
  AgentParameters parameters;
  parameters.kind = kind;
  ControlAgent agent("cf1", parameters);
  TimeNs now = kT0;
  allocations_while_stepping(agent, now, 10, 10);  // first steps start the components
  fleet::PlanMessage plan{"cf1", 1, now, 0.2, {}};
  for (int k = 0; k <= 10; ++k) plan.waypoints.emplace_back(0.1 * k, 0, 1);
  ASSERT_TRUE(agent.on_plan(plan).accepted);
  EXPECT_EQ(allocations_while_stepping(agent, now, 200, 200), 0) << "tracking";
  EXPECT_EQ(allocations_while_stepping(agent, now, 200, 200), 0) << "holding";
  EXPECT_EQ(allocations_while_stepping(agent, now, 200, 0), 0) << "failsafe";
  EXPECT_EQ(agent.state(now).status, fleet::AgentStatus::failsafe);
}

TEST(ControlAllocation, CounterSeesAllocations) {
  const long before = allocation_count.load();
  fleet::PlanMessage plan;
  plan.waypoints.resize(100);  // a plan copy allocates: the counter must see it
  EXPECT_GT(allocation_count.load(), before);
  EXPECT_EQ(plan.waypoints.size(), 100u);
}

TEST(ControlAllocation, MultirotorStepAllocatesNothing) {
  expect_no_allocations(fleet::RobotKind::multirotor);
}

TEST(ControlAllocation, GroundStepAllocatesNothing) {
  expect_no_allocations(fleet::RobotKind::ground);
}

}  // namespace
}  // namespace lf::control
