// Passive safety with the real agent (estimator, LQR, safety filter, flatness map) flying lf-sim's
// robot models through motion capture: a robot held against a wall by a person who walks up to
// it and stops must be stopped while they touch, not shaking towards them. Its filter has nothing
// to satisfy there and brakes, so this is the braking fallback flown through the robot's lag.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "control_agents/control_agent.hpp"
#include "sim_fleet/ground_robot_model.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/multirotor_model.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kT0 = 1'700'000'000'000'000'000;
constexpr fleet::TimeNs kPhysicsStep = 1'000'000;  // 1 ms
constexpr fleet::TimeNs kControlStep = 10'000'000;
constexpr double kRadius = 0.2;
constexpr double kPersonRadius = 0.25;
constexpr double kPersonSpeed = 0.8;
constexpr double kPersonSlowing = 1.5;  // m/s^2, as lf-sim's walkers slow down

struct Contact {
  int onsets = 0;
  double fastest_towards = -1;  // m/s, the robot's true speed towards the person while touching
};

// Either robot model behind one interface: the true pose, the true velocity, one physics step.
struct Robot {
  fleet::RobotKind kind;
  sim::MultirotorModel multirotor;
  sim::GroundRobotModel ground;

  Robot(fleet::RobotKind k, const Eigen::Vector3d& start)
      : kind(k), multirotor({}, 1.0, 1.0, start, 0), ground({}, start, 0) {}
  Eigen::Vector3d position() const {
    return kind == fleet::RobotKind::multirotor ? multirotor.state().position
                                                : ground.state().position;
  }
  Eigen::Vector2d velocity() const {
    return kind == fleet::RobotKind::multirotor ? multirotor.state().velocity.head<2>()
                                                : ground.state().velocity;
  }
  Eigen::Quaterniond orientation() const {
    return kind == fleet::RobotKind::multirotor ? multirotor.orientation() : ground.orientation();
  }
  void step(double dt, const fleet::Command& command) {
    if (kind == fleet::RobotKind::multirotor)
      multirotor.step(dt, command.attitude, Eigen::Vector3d::Zero());
    else
      ground.step(dt, command.velocity);
  }
};

// The robot holds 1 cm from the wall x = 0 (as the planner parks one at r from it); a person
// walks at it along -x and slows to stop `overlap` m past touching it, then stands for 4 s.
Contact pinned_by_a_person(fleet::RobotKind kind, double overlap, std::uint64_t seed) {
  AgentParameters parameters;
  parameters.kind = kind;
  ControlAgent agent("r1", parameters);
  // 1 cm off the nearest the filter lets it come to the wall: it can back away no further.
  const double wall_gap = kRadius - parameters.safety.surface_tolerance + 0.01;
  const Eigen::Vector3d home(wall_gap, 3.0, kind == fleet::RobotKind::multirotor ? 0.8 : 0);
  Robot robot(kind, home);
  sim::MotionCapture mocap({}, kT0, seed);
  fleet::PlanMessage hold{"r1", 1, kT0, 0.2, std::vector<Eigen::Vector3d>(100, home)};
  EXPECT_TRUE(agent.on_plan(hold).accepted);
  Eigen::Vector3d person(home.x() + 2.0, home.y() + 0.1, 0);
  double person_speed = kPersonSpeed;
  const double stop_x = home.x() + kRadius + kPersonRadius - overlap;
  Contact contact;
  bool touching = false;
  fleet::Command command;
  constexpr double dt = 1e-9 * kPhysicsStep;
  for (fleet::TimeNs now = kT0; now < kT0 + 7'000'000'000; now += kPhysicsStep) {
    if (person.x() - stop_x <= person_speed * person_speed / (2 * kPersonSlowing))
      person_speed = std::max(0.0, person_speed - kPersonSlowing * dt);
    person.x() -= person_speed * dt;
    if (mocap.due(now)) mocap.measure(now, {{"r1", now, robot.position(), robot.orientation()}});
    for (const fleet::Pose& pose : mocap.take_delivered(now)) agent.on_pose(pose);
    if ((now - kT0) % kControlStep == 0) {
      const Eigen::Vector3d seen = agent.state(now).position;
      const std::vector<SafetyObject> objects = {
          {SafetyObjectKind::surface, Eigen::Vector3d(0, seen.y(), seen.z()),
           Eigen::Vector3d::Zero(), kRadius, 0, true},
          {SafetyObjectKind::person, Eigen::Vector3d(person.x(), person.y(), seen.z()),
           Eigen::Vector3d(-person_speed, 0, 0), kRadius + kPersonRadius, 0}};
      command = agent.step(now, objects);
    }
    robot.step(dt, command);
    const Eigen::Vector2d to_person = person.head<2>() - robot.position().head<2>();
    const bool touch = to_person.norm() < kRadius + kPersonRadius;
    if (touch) {
      contact.onsets += touching ? 0 : 1;
      contact.fastest_towards =
          std::max(contact.fastest_towards, robot.velocity().dot(to_person.normalized()));
    }
    touching = touch;
  }
  return contact;
}

TEST(SafetyPinned, AMultirotorHeldAgainstAWallByAPersonIsStoppedWhileTheyTouch) {
  for (const double overlap : {0.05, 0.1, 0.3}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Contact contact = pinned_by_a_person(fleet::RobotKind::multirotor, overlap, seed);
      EXPECT_GE(contact.onsets, 1) << "the person must reach the robot: overlap " << overlap;
      EXPECT_LT(contact.fastest_towards, 0.1) << "overlap " << overlap << ", seed " << seed;
    }
  }
}

TEST(SafetyPinned, AGroundRobotHeldAgainstAWallByAPersonIsStoppedWhileTheyTouch) {
  for (const double overlap : {0.05, 0.1, 0.3}) {
    const Contact contact = pinned_by_a_person(fleet::RobotKind::ground, overlap, 1);
    EXPECT_GE(contact.onsets, 1) << "the person must reach the robot: overlap " << overlap;
    EXPECT_LT(contact.fastest_towards, 0.1) << "overlap " << overlap;
  }
}

}  // namespace
}  // namespace lf::control
