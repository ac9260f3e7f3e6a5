// ControlAgent failsafes and plan handling: pose loss (blind: braking and holding on dead
// reckoning, then a slow descent; ground stop; recovery),
// finished and stale plans (hold), and the plans and poses it must ignore, with their reasons.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "control_agents/control_agent.hpp"
#include "control_agents/flatness_map.hpp"

namespace lf::control {
namespace {

using fleet::AgentStatus;
using fleet::nanoseconds;
using fleet::TimeNs;

constexpr TimeNs kT0 = 1'700'000'000'000'000'000;  // unix-epoch-like stamps
constexpr double kRate = 100;
constexpr TimeNs kPeriod = 10'000'000;

// A point-mass robot: multirotor a = (T/m) R e_z - g e_z, or a ground robot that follows its
// velocity command exactly. Poses are exact.
struct PointRobot {
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double mass = 1.0;
  Eigen::Vector3d position{0, 0, 1};
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0;

  void apply(const fleet::Command& command, double dt) {
    if (kind == fleet::RobotKind::ground) {
      velocity << command.velocity.velocity, 0;
      yaw += command.velocity.yaw_rate * dt;
    } else {
      velocity += acceleration_from_attitude(command.attitude, yaw, mass) * dt;
      yaw += command.attitude.yaw_rate * dt;
    }
    position += velocity * dt;
  }
  fleet::Pose pose(TimeNs stamp) const {
    return {"cf1", stamp, position,
            Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
  }
};

struct Harness {
  ControlAgent agent;
  PointRobot robot;
  TimeNs now = kT0;
  fleet::Command last;

  explicit Harness(fleet::RobotKind kind = fleet::RobotKind::multirotor)
      : agent("cf1", parameters(kind)), robot{.kind = kind} {}

  static AgentParameters parameters(fleet::RobotKind kind) {
    AgentParameters p;
    p.kind = kind;
    p.loop_rate_hz = kRate;
    return p;
  }
  // Runs for `seconds`, delivering poses only when `with_poses`.
  void run(double seconds, bool with_poses = true) {
    for (int k = 0; k < static_cast<int>(std::lround(seconds * kRate)); ++k) {
      if (with_poses) agent.on_pose(robot.pose(now));
      last = agent.step(now);
      robot.apply(last, 1 / kRate);
      now += kPeriod;
    }
  }
  AgentStatus status() const { return agent.state(now).status; }
};

fleet::PlanMessage line_plan(const Eigen::Vector3d& from, const Eigen::Vector3d& to, TimeNs t0,
                             std::uint64_t id = 1, int steps = 10) {
  fleet::PlanMessage plan{"cf1", id, t0, 0.2, {}};
  for (int k = 0; k <= steps; ++k) plan.waypoints.push_back(from + (to - from) * k / steps);
  return plan;
}

TEST(ControlFailsafe, WithoutAnyPoseItIsInFailsafeAndLevel) {
  ControlAgent agent("cf1", AgentParameters{});
  const fleet::Command command = agent.step(kT0);
  EXPECT_EQ(agent.state(kT0).status, AgentStatus::failsafe);
  EXPECT_EQ(command.kind, fleet::RobotKind::multirotor);
  EXPECT_EQ(command.attitude.roll, 0);
  EXPECT_EQ(command.attitude.pitch, 0);
  EXPECT_LT(command.attitude.thrust, AgentParameters{}.mass * fleet::kGravity);
}

TEST(ControlFailsafe, ABlindMultirotorHoldsLevelThenDescendsSlowly) {
  Harness h;
  h.run(2);
  EXPECT_EQ(h.status(), AgentStatus::idle);
  const double height = h.robot.position.z();
  EXPECT_NEAR(height, 1, 0.01);
  const FailsafeOptions& f = h.agent.parameters().failsafe;
  h.run(f.blind_after - 0.05, false);  // a few poses missed: still controlling on the estimate
  EXPECT_EQ(h.status(), AgentStatus::idle);
  h.run(0.1, false);
  EXPECT_EQ(h.status(), AgentStatus::failsafe);
  EXPECT_FALSE(h.agent.landing()) << "it holds until pose_timeout has passed";
  h.run(f.pose_timeout - f.blind_after, false);
  bool thrust_below_weight = false;
  for (int k = 0; k < 300; ++k) {
    h.run(0.01, false);
    EXPECT_NEAR(h.last.attitude.roll, 0, 1e-3);
    EXPECT_NEAR(h.last.attitude.pitch, 0, 1e-3);
    EXPECT_GT(h.last.attitude.thrust, 0);
    thrust_below_weight |= h.last.attitude.thrust < h.robot.mass * fleet::kGravity - 0.1;
  }
  EXPECT_TRUE(h.agent.landing());
  EXPECT_TRUE(thrust_below_weight);
  EXPECT_NEAR(h.robot.velocity.z(), -f.descent_speed, 0.02);
  EXPECT_LT(h.robot.position.z(), height - 0.7);
  EXPECT_LT(h.robot.velocity.head<2>().norm(), 0.01);
  EXPECT_NEAR(h.agent.state(h.now).position.z(), h.robot.position.z(), 0.05)
      << "its state is the dead reckoning, not the last pose";
}

TEST(ControlFailsafe, RecoversWhenPosesReturn) {
  Harness h;
  h.run(2);
  const Eigen::Vector3d hold_point = h.robot.position;
  h.run(1.5, false);
  ASSERT_EQ(h.status(), AgentStatus::failsafe);
  ASSERT_LT(h.robot.position.z(), hold_point.z() - 0.2);
  h.run(0.05);
  EXPECT_EQ(h.status(), AgentStatus::idle);
  // The reference resumes from the robot's state and leads it smoothly back to its target.
  double fastest = 0;
  for (int k = 0; k < 600; ++k) {
    h.run(0.01);
    fastest = std::max(fastest, h.robot.velocity.norm());
  }
  EXPECT_LT(fastest, 1.0);
  EXPECT_LT((h.robot.position - hold_point).norm(), 0.02);
  EXPECT_LT(h.agent.state(h.now).tracking_error, 0.02);
}

TEST(ControlFailsafe, GroundRobotStopsWithoutPose) {
  Harness h(fleet::RobotKind::ground);
  h.robot.position = {0, 0, 0};
  h.run(0.5);
  ASSERT_TRUE(h.agent.on_plan(line_plan({0, 0, 0}, {3, 0, 0}, h.now, 1, 30)).accepted);
  h.run(2);
  EXPECT_EQ(h.status(), AgentStatus::tracking);
  const double speed = h.last.velocity.velocity.norm();
  EXPECT_GT(speed, 0.3);
  h.run(0.5, false);
  double previous = h.last.velocity.velocity.norm();
  for (int k = 0; k < 100; ++k) {
    h.run(0.01, false);
    const double now_speed = h.last.velocity.velocity.norm();
    EXPECT_LE(now_speed, previous + 1e-12);
    EXPECT_GE(now_speed, previous - AgentParameters{}.ground.max_acceleration * 0.01 - 1e-9);
    previous = now_speed;
  }
  EXPECT_EQ(h.status(), AgentStatus::failsafe);
  EXPECT_EQ(h.last.velocity.velocity.norm(), 0);
  EXPECT_EQ(h.last.velocity.yaw_rate, 0);
}

TEST(ControlFailsafe, FinishedPlanHoldsTheLastPoint) {
  Harness h;
  h.run(1);
  const Eigen::Vector3d goal(1, 0.5, 1.5);
  ASSERT_TRUE(h.agent.on_plan(line_plan({0, 0, 1}, goal, h.now + nanoseconds(0.5))).accepted);
  h.run(1);
  EXPECT_EQ(h.status(), AgentStatus::tracking);
  EXPECT_EQ(h.agent.state(h.now).plan_id, 1u);
  h.run(4);  // the plan ended 2.5 s ago
  EXPECT_EQ(h.status(), AgentStatus::holding);
  EXPECT_LT((h.agent.reference().position - goal).norm(), 1e-3);
  EXPECT_LT((h.robot.position - goal).norm(), 0.01);
  EXPECT_LT(h.robot.velocity.norm(), 0.02);
}

TEST(ControlFailsafe, StalePlanIsHeldNotChased) {
  Harness h;
  h.run(1);
  const Eigen::Vector3d here = h.robot.position;
  const PlanDecision decision =
      h.agent.on_plan(line_plan(here, {3, 0, 1}, h.now - nanoseconds(10), 7));
  EXPECT_TRUE(decision.accepted);
  EXPECT_NE(decision.reason.find("stale"), std::string::npos) << decision.reason;
  h.run(3);
  EXPECT_EQ(h.status(), AgentStatus::holding);
  EXPECT_EQ(h.agent.state(h.now).plan_id, 7u);
  EXPECT_LT((h.robot.position - here).norm(), 0.02);
}

TEST(ControlFailsafe, IgnoresPlansItMustNotFollow) {
  Harness h;
  h.run(0.5);
  ASSERT_TRUE(h.agent.on_plan(line_plan({0, 0, 1}, {1, 0, 1}, h.now, 5)).accepted);
  const auto expect_ignored = [&](const fleet::PlanMessage& plan, const std::string& phrase) {
    const PlanDecision decision = h.agent.on_plan(plan);
    EXPECT_FALSE(decision.accepted) << phrase;
    EXPECT_NE(decision.reason.find(phrase), std::string::npos) << decision.reason;
    EXPECT_EQ(h.agent.last_plan_rejection(), decision.reason);
    EXPECT_EQ(h.agent.state(h.now).plan_id, 5u);
  };
  fleet::PlanMessage other = line_plan({0, 0, 1}, {1, 0, 1}, h.now, 6);
  other.robot = "cf2";
  expect_ignored(other, "is for robot 'cf2'");
  fleet::PlanMessage empty = line_plan({0, 0, 1}, {1, 0, 1}, h.now, 6);
  empty.waypoints.clear();
  expect_ignored(empty, "no waypoints");
  fleet::PlanMessage nan_waypoint = line_plan({0, 0, 1}, {1, 0, 1}, h.now, 6);
  nan_waypoint.waypoints[3].y() = std::numeric_limits<double>::quiet_NaN();
  expect_ignored(nan_waypoint, "non-finite waypoint (index 3)");
  fleet::PlanMessage bad_dt = line_plan({0, 0, 1}, {1, 0, 1}, h.now, 6);
  bad_dt.dt = std::numeric_limits<double>::infinity();
  expect_ignored(bad_dt, "step dt");
  bad_dt.dt = 0;
  expect_ignored(bad_dt, "step dt");
  expect_ignored(line_plan({0, 0, 1}, {1, 0, 1}, h.now, 4), "older than the current plan 5");
  expect_ignored(line_plan({0, 0, 1}, {1, 0, 1}, h.now, 5), "already the current plan");
  EXPECT_TRUE(h.agent.on_plan(line_plan({0, 0, 1}, {1, 0, 1}, h.now, 6)).accepted);
  EXPECT_EQ(h.agent.state(h.now).plan_id, 6u);
}

TEST(ControlFailsafe, IgnoresOtherRobotsAndBrokenPoses) {
  ControlAgent agent("cf1", AgentParameters{});
  fleet::Pose pose{"cf2", kT0, {0, 0, 1}, Eigen::Quaterniond::Identity()};
  EXPECT_FALSE(agent.on_pose(pose));
  pose.robot = "cf1";
  pose.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(agent.on_pose(pose));
  pose.position.x() = 0;
  pose.orientation.coeffs().setZero();
  EXPECT_FALSE(agent.on_pose(pose));
  pose.orientation = Eigen::Quaterniond::Identity();
  EXPECT_TRUE(agent.on_pose(pose));
  agent.step(kT0);
  EXPECT_EQ(agent.state(kT0).status, AgentStatus::idle);
  EXPECT_LT((agent.reference().position - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9);
}

}  // namespace
}  // namespace lf::control

namespace lf::control {
namespace {

// Flies a 1 m/s line, then the server falls silent: the robot must stop within its braking
// distance at the filter's braking rate (plus the reference's and the loop's lag), report
// failsafe, ignore plans until the server is heard, and then take any plan.
void expect_stops_when_the_server_falls_silent(fleet::RobotKind kind) {
  Harness h(kind);
  if (kind == fleet::RobotKind::ground) h.robot.position.z() = 0;
  h.run(0.5);
  const Eigen::Vector3d start = h.robot.position;
  ASSERT_TRUE(
      h.agent.on_plan(line_plan(start, start + Eigen::Vector3d(4, 0, 0), h.now, 7, 20)).accepted);
  h.run(1.5);
  ASSERT_EQ(h.status(), AgentStatus::tracking);
  const double speed = h.robot.velocity.norm();
  ASSERT_GT(speed, 0.8);
  const Eigen::Vector3d at_silence = h.robot.position;
  h.agent.on_server_silent(h.now);
  EXPECT_EQ(h.status(), AgentStatus::failsafe);
  h.run(3);
  const double braking = h.agent.parameters().safety.braking;
  const double travelled = (h.robot.position - at_silence).norm();
  EXPECT_LT(travelled, speed * speed / (2 * braking) + 0.2) << "braking distance exceeded";
  EXPECT_LT(h.robot.velocity.norm(), 0.03);
  const PlanDecision while_silent = h.agent.on_plan(line_plan(h.robot.position, start, h.now, 8));
  EXPECT_FALSE(while_silent.accepted);
  EXPECT_NE(while_silent.reason.find("server is silent"), std::string::npos);
  h.agent.on_server_heard();
  h.run(0.1);
  EXPECT_EQ(h.status(), AgentStatus::idle);
  EXPECT_TRUE(h.agent.on_plan(line_plan(h.robot.position, start, h.now, 1)).accepted)
      << "a restarted server counts its plans from 1 again";
}

TEST(ControlFailsafe, AMultirotorStopsWhenTheServerFallsSilent) {
  expect_stops_when_the_server_falls_silent(fleet::RobotKind::multirotor);
}

TEST(ControlFailsafe, AGroundRobotStopsWhenTheServerFallsSilent) {
  expect_stops_when_the_server_falls_silent(fleet::RobotKind::ground);
}

TEST(ControlFailsafe, AMultirotorLandsAfterTheServerStaysSilent) {
  Harness h;
  h.run(1);
  h.agent.on_server_silent(h.now);
  const FailsafeOptions& f = h.agent.parameters().failsafe;
  h.run(f.land_after - 0.5);
  EXPECT_NEAR(h.robot.position.z(), 1, 0.02) << "hovers until land_after";
  EXPECT_FALSE(h.agent.landing());
  h.run(0.5 + 1 / f.descent_speed + 2);
  EXPECT_TRUE(h.agent.landing());
  EXPECT_NEAR(h.robot.position.z(), f.landing_height, 0.05);
  EXPECT_EQ(h.status(), AgentStatus::failsafe);
}

}  // namespace
}  // namespace lf::control

namespace lf::control {
namespace {

// A multirotor flying at 1 m/s loses its poses: held level it would drift on at that speed;
// braking on its dead reckoning, it comes nearly to rest.
TEST(ControlFailsafe, AMultirotorWithoutPosesBrakesItsDrift) {
  Harness h;
  h.run(0.5);
  const Eigen::Vector3d start = h.robot.position;
  ASSERT_TRUE(
      h.agent.on_plan(line_plan(start, start + Eigen::Vector3d(6, 0, 0), h.now, 1, 30)).accepted);
  h.run(1.5);
  ASSERT_GT(h.robot.velocity.head<2>().norm(), 0.8);
  h.run(1.5, false);  // the pose timeout, then the failsafe's braking
  ASSERT_EQ(h.status(), AgentStatus::failsafe);
  EXPECT_LT(h.robot.velocity.head<2>().norm(), 0.15);
  h.run(0.5, false);
  EXPECT_NEAR(h.last.attitude.roll, 0, 0.01);  // level once the braking is done
  EXPECT_NEAR(h.last.attitude.pitch, 0, 0.01);
}

}  // namespace
}  // namespace lf::control
