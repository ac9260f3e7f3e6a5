// The content of a fleet or instance file (docs/instance-format.md) as plain data: the static
// world, the map, the robots' parameters, the agents with their starts and goals, and the moving
// obstacles. What the agents, the simulator, lf-missiond and lf-server read a fleet into; the
// planner converts it into its own Instance (planner/io/instance_json.hpp).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "world/robot_body.hpp"
#include "world/shapes.hpp"

namespace octomap {
class OcTree;
}

namespace lf::scenario {

using world::Vec3;

struct Scenario {
  // An entry of "agents": a robot's id, where it starts and its first goal.
  struct Agent {
    std::string id;
    Vec3 start = Vec3::Zero();
    Vec3 goal = Vec3::Zero();
    bool hold = false;             // the goal is a hold point
    Vec3 velocity = Vec3::Zero();  // m/s at the start
    // A mixed fleet's own body and speed (the planner's AgentTask); unset, the file's defaults
    // apply: agent_radius, travel_distance, the workspace's kind.
    std::optional<double> radius{};     // m
    std::optional<double> max_speed{};  // m/s
    std::optional<world::RobotKind> kind{};
    std::optional<double> height{};  // m, a ground robot's top
  };
  // An entry of "moving_obstacles": a shape now, moving at a constant velocity.
  struct MovingObstacle {
    struct Deficit {
      std::string agent;
      double metres = 0;
    };
    std::string id;
    std::variant<world::SphereObstacle, world::CylinderObstacle> shape;
    Vec3 velocity = Vec3::Zero();  // m/s
    double radius_growth = 0;      // m/s of prediction
    std::vector<Deficit> deficits;
    double deficit_recovery = 0;                                   // m/s of prediction
    double horizon = std::numeric_limits<double>::infinity();      // s; absent: forever
    double stops_after = std::numeric_limits<double>::infinity();  // s; absent: never
    bool hedge = false;
  };

  world::Workspace workspace;
  std::vector<world::Obstacle> obstacles;
  // The file's "octomap", loaded; shared because maps are large and read-only.
  std::shared_ptr<const octomap::OcTree> octomap;
  double agent_radius = 0;
  double target_radius = 0;
  double travel_distance = 0;
  std::vector<Agent> agents;
  std::vector<MovingObstacle> moving_obstacles;
  double step_duration = 0.2;       // s, the format's default
  double prediction_horizon = 5.0;  // s, the format's default
  // m/s^2 for the workspace's kind of robot; absent: that kind's default, which is the planner's
  // (planner/step_dynamics.hpp).
  std::optional<double> max_acceleration;
  // m/s^2 per kind, from the object form {"multirotor": a, "ground": a}: what the file gives for
  // each kind (the workspace's kind's entry is max_acceleration too).
  std::optional<double> multirotor_max_acceleration;
  std::optional<double> ground_max_acceleration;
};

}  // namespace lf::scenario
