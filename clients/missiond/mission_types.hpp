// The vocabulary of the mission policies: what they see of the fleet and the goals they order.
// Plain data, independent of the wire: lf-missiond converts FleetClient's types into these.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace lf::missions {

using Vec3 = Eigen::Vector3d;
// Seconds on the mission's clock (lf-missiond: a steady clock); the policies never read a clock.
using Seconds = double;

// One robot as get_state shows it.
struct RobotObservation {
  std::string id;
  bool seen = false;  // its agent's first state has arrived
  bool lost = false;
  Vec3 position = Vec3::Zero();
  std::optional<std::int64_t> goal_id;  // its active goal, if it has one
  Vec3 goal = Vec3::Zero();
};

// One goal transition of the goal_events stream (docs/api.md): `to` is queued, active, reached,
// cancelled or failed.
struct GoalTransition {
  std::string robot;
  std::int64_t goal_id = 0;
  Vec3 position = Vec3::Zero();
  std::string to;
  std::string reason;
};

// A goal the mission wants the server to give a robot (one entry of set_goals).
struct GoalOrder {
  std::string robot;
  Vec3 position = Vec3::Zero();
};

// A point another robot holds (its goal, or where it stands without one), and which robot.
struct Occupant {
  std::string robot;
  Vec3 position = Vec3::Zero();
};

// The server's answer to one GoalOrder: the goal id it created.
struct GoalAccepted {
  std::string robot;
  std::int64_t goal_id = 0;
};

}  // namespace lf::missions
