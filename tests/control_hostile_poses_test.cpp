// Hostile poses at an agent (issue 31, item 3): samples on lf/pose for its robot stamped an hour
// ahead or at the start of time, at 1e300 m, or with a broken orientation, among its real
// motion-capture poses. The real agent flying lf-sim's robot model must ignore them: never blind,
// never in failsafe, every command finite, and its plan flown to the end.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control_agents/control_agent.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/multirotor_model.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kT0 = 1'700'000'000'000'000'000;
constexpr fleet::TimeNs kPhysicsStep = 1'000'000;   // 1 ms
constexpr fleet::TimeNs kControlStep = 10'000'000;  // 100 Hz
constexpr double kMass = 0.034;

fleet::PlanMessage line_plan(const Eigen::Vector3d& start) {
  fleet::PlanMessage plan{"cf1", 1, kT0, 0.2, {}};
  for (int k = 0; k <= 15; ++k) plan.waypoints.push_back(start + Eigen::Vector3d(0.2 * k, 0, 0));
  for (int k = 0; k < 10; ++k) plan.waypoints.push_back(plan.waypoints.back());
  return plan;
}

// What an attacker (or a broken bridge) sends for the robot at `now`, where it truly is.
std::vector<fleet::Pose> hostile_poses(fleet::TimeNs now, const Eigen::Vector3d& truth) {
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  constexpr fleet::TimeNs kHour = 3'600'000'000'000;
  return {{"cf1", now + kHour, truth, level},
          {"cf1", std::numeric_limits<fleet::TimeNs>::max(), truth, level},
          {"cf1", now + kHour, truth + Eigen::Vector3d(5, 0, 0), level},
          {"cf1", 0, truth, level},
          {"cf1", now, Eigen::Vector3d(1e300, 0, 1), level},
          {"cf1", now, truth, Eigen::Quaterniond(0, 0, 0, 0)},
          {"cf2", now, truth + Eigen::Vector3d(0.5, 0, 0), level}};
}

TEST(HostilePoses, TheAgentIgnoresThemAndFliesItsPlan) {
  AgentParameters parameters;
  parameters.mass = kMass;
  ControlAgent agent("cf1", parameters);
  const Eigen::Vector3d start(0, 0, 1);
  sim::MultirotorModel robot({}, kMass, kMass, start, 0);
  sim::MotionCapture mocap({}, kT0, 3);
  const fleet::PlanMessage plan = line_plan(start);
  ASSERT_TRUE(agent.on_plan(plan).accepted);
  const fleet::TimeNs hostile_from = kT0 + 1'000'000'000, hostile_until = kT0 + 2'000'000'000;
  const fleet::TimeNs end = kT0 + 8'000'000'000;
  fleet::Command command;
  for (fleet::TimeNs now = kT0; now < end; now += kPhysicsStep) {
    const sim::MultirotorState& truth = robot.state();
    if (mocap.due(now)) mocap.measure(now, {{"cf1", now, truth.position, robot.orientation()}});
    for (const fleet::Pose& pose : mocap.take_delivered(now)) agent.on_pose(pose);
    if (now >= hostile_from && now < hostile_until && (now - kT0) % kControlStep == 0)
      for (const fleet::Pose& pose : hostile_poses(now, truth.position)) agent.on_pose(pose);
    if ((now - kT0) % kControlStep == 0) {
      command = agent.step(now);
    }
    // Checked once it is flying (blind until its first poses), at every control step.
    if ((now - kT0) % kControlStep == 0 && now >= kT0 + 500'000'000) {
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

}  // namespace
}  // namespace lf::control
