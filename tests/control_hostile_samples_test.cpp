// Hostile samples at an agent (issue 31, item 3), among its real motion-capture poses, while
// the real agent flies lf-sim's robot model along its plan:
// - poses for its robot stamped an hour ahead or at the start of time, at 1e300 m, or with a
//   broken orientation;
// - plans for its robot, with a newer plan id, that no planner of this fleet sends: a step of
//   1e-310 s or of 1e78 s (found by fuzzing: both reached the reference trajectory, giving
//   infinite speeds and an out-of-range time), a waypoint 1000 km out, 25 m/s between waypoints
//   or at the start, a start an hour ahead of the agent's clock or at the far end of int64.
// The agent must ignore or refuse each (a plan with one line): never blind, never in failsafe,
// every command finite, and its plan flown to the end.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "control_agents/control_agent.hpp"
#include "control_agents/plan_validation.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/multirotor_model.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kT0 = 1'700'000'000'000'000'000;
constexpr fleet::TimeNs kPhysicsStep = 1'000'000;   // 1 ms
constexpr fleet::TimeNs kControlStep = 10'000'000;  // 100 Hz
constexpr fleet::TimeNs kHour = 3'600'000'000'000;
constexpr double kMass = 0.034;

fleet::PlanMessage line_plan(const Eigen::Vector3d& start, std::uint64_t id = 1,
                             fleet::TimeNs t0 = kT0) {
  fleet::PlanMessage plan{"cf1", id, t0, 0.2, {}};
  for (int k = 0; k <= 15; ++k) plan.waypoints.push_back(start + Eigen::Vector3d(0.2 * k, 0, 0));
  for (int k = 0; k < 10; ++k) plan.waypoints.push_back(plan.waypoints.back());
  return plan;
}

// What an attacker (or a broken bridge) sends for the robot at `now`, where it truly is.
std::vector<fleet::Pose> hostile_poses(fleet::TimeNs now, const Eigen::Vector3d& truth) {
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  return {{"cf1", now + kHour, truth, level},
          {"cf1", std::numeric_limits<fleet::TimeNs>::max(), truth, level},
          {"cf1", now + kHour, truth + Eigen::Vector3d(5, 0, 0), level},
          {"cf1", 0, truth, level},
          {"cf1", now, Eigen::Vector3d(1e300, 0, 1), level},
          {"cf1", now, truth, Eigen::Quaterniond(0, 0, 0, 0)},
          {"cf2", now, truth + Eigen::Vector3d(0.5, 0, 0), level}};
}

// Plans with a newer id than the one flown, each broken in one way, sent at `now`.
std::vector<fleet::PlanMessage> hostile_plans(fleet::TimeNs now, const Eigen::Vector3d& at) {
  std::vector<fleet::PlanMessage> plans(7, line_plan(at, 2, now));
  plans[0].dt = 4.3e-310;
  plans[1].dt = 1e78;
  plans[2].waypoints[3].x() = 1e6;
  plans[3].waypoints[3].x() += 5;  // 25 m/s there and back
  plans[4].start_velocity = {25, 0, 0};
  plans[5].t0 = now + kHour;
  plans[6].t0 = std::numeric_limits<fleet::TimeNs>::min();
  return plans;
}

// Flies line_plan for 8 s with `inject` called at every control step from 1 s to 2 s, checking
// the agent at every control step once it flies; the robot must end at the plan's end.
void fly_among(
    const std::function<void(ControlAgent&, fleet::TimeNs, const Eigen::Vector3d&)>& inject) {
  AgentParameters parameters;
  parameters.mass = kMass;
  ControlAgent agent("cf1", parameters);
  const Eigen::Vector3d start(0, 0, 1);
  sim::MultirotorModel robot({}, kMass, kMass, start, 0);
  sim::MotionCapture mocap({}, kT0, 3);
  const fleet::PlanMessage plan = line_plan(start);
  ASSERT_TRUE(agent.on_plan(plan).accepted);
  const fleet::TimeNs hostile_from = kT0 + 1'000'000'000, hostile_until = kT0 + 2'000'000'000;
  fleet::Command command;
  for (fleet::TimeNs now = kT0; now < kT0 + 8'000'000'000; now += kPhysicsStep) {
    const sim::MultirotorState& truth = robot.state();
    if (mocap.due(now)) mocap.measure(now, {{"cf1", now, truth.position, robot.orientation()}});
    for (const fleet::Pose& pose : mocap.take_delivered(now)) agent.on_pose(pose);
    const bool control_step = (now - kT0) % kControlStep == 0;
    if (control_step && now >= hostile_from && now < hostile_until)
      inject(agent, now, truth.position);
    if (control_step) command = agent.step(now);
    // Checked once it is flying (blind until its first poses).
    if (control_step && now >= kT0 + 500'000'000) {
      const fleet::RobotState state = agent.state(now);
      ASSERT_NE(state.status, fleet::AgentStatus::failsafe) << "at " << fleet::seconds(now - kT0);
      const auto& a = command.attitude;
      ASSERT_TRUE(std::isfinite(a.roll) && std::isfinite(a.pitch) && std::isfinite(a.yaw_rate) &&
                  std::isfinite(a.thrust))
          << "at " << fleet::seconds(now - kT0);
      ASSERT_LT((state.position - truth.position).norm(), 0.1)
          << "at " << fleet::seconds(now - kT0);
    }
    robot.step(1e-9 * kPhysicsStep, command.attitude, Eigen::Vector3d::Zero());
  }
  EXPECT_LT((robot.state().position - plan.waypoints.back()).norm(), 0.1);
}

TEST(HostilePoses, TheAgentIgnoresThemAndFliesItsPlan) {
  fly_among([](ControlAgent& agent, fleet::TimeNs now, const Eigen::Vector3d& truth) {
    for (const fleet::Pose& pose : hostile_poses(now, truth)) agent.on_pose(pose);
  });
}

TEST(HostilePlans, EachIsRefusedWithOneLine) {
  const Eigen::Vector3d at(1, 2, 1);
  for (const fleet::PlanMessage& plan : hostile_plans(kT0, at)) {
    const std::string why = plan_rejection(plan, "cf1", 1, kT0);
    EXPECT_FALSE(why.empty()) << "dt " << plan.dt << ", t0 " << plan.t0;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
  }
  EXPECT_EQ(plan_rejection(line_plan(at, 2, kT0 + 5'000'000'000), "cf1", 1, kT0), "");
  EXPECT_EQ(plan_rejection(line_plan(at, 2, kT0 - kHour), "cf1", 1, kT0), "")
      << "a late plan is the agent's to hold (stale), not refused";
}

TEST(HostilePlans, TheAgentRefusesThemAndFliesItsPlan) {
  int refused = 0;
  fly_among([&refused](ControlAgent& agent, fleet::TimeNs now, const Eigen::Vector3d& truth) {
    if ((now - kT0) % (10 * kControlStep) != 0) return;
    for (const fleet::PlanMessage& hostile : hostile_plans(now, truth)) {
      ASSERT_FALSE(agent.on_plan(hostile).accepted) << "dt " << hostile.dt << ", t0 " << hostile.t0;
      ++refused;
    }
  });
  EXPECT_EQ(refused, 70);
}

}  // namespace
}  // namespace lf::control
