// The continuous-space MAPF problem: workspace, obstacles, agents and their parameters.
// Implements the problem definition of "LF: Online Multi-Robot Path Planning Meets Optimal
// Trajectory Control" (Shankar, Okumura, Prorok), section "Problem Definition".
#pragma once

#include <Eigen/Core>
#include <algorithm>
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

namespace lf::planner {

// The static world's shapes are world/'s; the planner names them as its own.
using world::BoxObstacle;
using world::CylinderObstacle;
using world::Obstacle;
using world::RobotBody;
using world::RobotKind;
using world::SphereObstacle;
using world::Vec2;
using world::Vec3;
using world::Workspace;
using Path = std::vector<Vec3>;

// An obstacle that moves (a person, another vehicle): its shape now, a constant velocity, and an
// uncertainty that inflates its radius as the prediction reaches further ahead.
struct MovingObstacle {
  std::string id;
  std::variant<SphereObstacle, CylinderObstacle> shape;  // where it is at the plan's step 0
  Vec3 velocity = Vec3::Zero();                          // m/s (z ignored for cylinders)
  double radius_growth = 0;                              // m/s of prediction
  // Set by replan() for robots that were already inside the clearance (a pedestrian walked up to
  // them): for each, the radius starts `metres` smaller and recovers at deficit_recovery m/s, so
  // that robot's plan must win the clearance back. Other robots see the whole radius.
  struct Deficit {
    std::string agent;
    double metres = 0;
  };
  std::vector<Deficit> deficits;
  double deficit_recovery = 0;  // m/s of prediction
  // Seconds it is predicted for (the instance's prediction_horizon caps it): a short-lived copy,
  // such as where a person is now held still for a moment in case they stop or turn back.
  double horizon = std::numeric_limits<double>::infinity();
  // Seconds after which it stands still where its velocity has taken it, until its horizon: a
  // person heading for a wall stops at it rather than walking on through (a constant-velocity
  // guess would free the place by the wall while they are still there).
  double stops_after = std::numeric_limits<double>::infinity();
  // A hedge: a guess at where it may be instead (a person held still in case they stop, or
  // walking back in case they turn), kept clear of when a plan can be found that way. replan()
  // drops the hedges when none can (ReplanRequest::hedge_share).
  bool hedge = false;

  // The radius predicted t seconds ahead, given the radius of its shape and the robot's deficit.
  double predicted_radius(double shape_radius, double t, double deficit = 0) const {
    return shape_radius + std::max(0.0, radius_growth) * t -
           std::max(0.0, deficit - deficit_recovery * t);
  }
  double deficit_of(const std::string& agent) const {
    for (const Deficit& d : deficits)
      if (d.agent == agent) return d.metres;
    return 0;
  }
};

struct AgentTask {
  std::string id;
  Vec3 start;
  Vec3 goal;
  // The goal is a hold point: where a robot without a task waits, which the planner may move
  // (hold_points.hpp) so that it never blocks another robot's goal.
  bool hold = false;
  // m/s at the start: a robot already moving cannot stop at once (with Instance::max_acceleration).
  Vec3 velocity = Vec3::Zero();
  // A mixed fleet's robots differ: each may have its own body and speed. Unset, the instance's
  // defaults apply (agent_radius, travel_distance, the workspace's kind); Instance's accessors
  // below resolve them.
  std::optional<double> radius{};     // m
  std::optional<double> max_speed{};  // m/s: its step is max_speed * step_duration
  std::optional<RobotKind> kind{};
  std::optional<double> height{};  // m, a ground robot's top (unset: its start's z plus its radius)
};

struct Instance {
  Workspace workspace;
  std::vector<Obstacle> obstacles;
  // Optional static map; its occupied leaves are obstacles. Shared because maps are large and
  // read-only: many planners may use one map at once.
  std::shared_ptr<const octomap::OcTree> octomap;
  double agent_radius = 0;
  double target_radius = 0;
  double travel_distance = 0;
  std::vector<AgentTask> agents;
  std::vector<MovingObstacle> moving_obstacles;
  // Time per plan step, for predicting moving obstacles along the plan (seconds).
  double step_duration = 0.2;
  // Moving obstacles are predicted this far ahead (seconds); later steps ignore them.
  double prediction_horizon = 5.0;
  // m/s^2: the most each plan step may change a robot's velocity by, over the step duration
  // (step_dynamics.hpp). 0: kinematic steps, which may turn or stop at once.
  double max_acceleration = 0;
  // m/s^2 for each kind in a mixed fleet, in place of max_acceleration for agents of that kind.
  // Unset: max_acceleration for the workspace's kind, that kind's default for the other one
  // (step_dynamics.hpp).
  std::optional<double> multirotor_max_acceleration;
  std::optional<double> ground_max_acceleration;

  // The kind of robot an agent is unless it says: a planar workspace holds ground robots.
  RobotKind default_kind() const {
    return workspace.planar() ? RobotKind::ground : RobotKind::multirotor;
  }
  double radius_of(std::size_t agent) const { return agents[agent].radius.value_or(agent_radius); }
  // d_i: the longest move of one step for this agent.
  double step_of(std::size_t agent) const {
    const auto& speed = agents[agent].max_speed;
    return speed ? *speed * step_duration : travel_distance;
  }
  RobotKind kind_of(std::size_t agent) const { return agents[agent].kind.value_or(default_kind()); }
  RobotBody body_of(std::size_t agent) const {
    const double radius = radius_of(agent);
    // The goal's z: a measured start may be a little off the robot's plane.
    return {kind_of(agent), radius, agents[agent].height.value_or(agents[agent].goal.z() + radius)};
  }
  double max_radius() const {
    double largest = agent_radius;
    for (std::size_t i = 0; i < agents.size(); ++i) largest = std::max(largest, radius_of(i));
    return largest;
  }
  double max_step() const {
    double largest = travel_distance;
    for (std::size_t i = 0; i < agents.size(); ++i) largest = std::max(largest, step_of(i));
    return largest;
  }
  // Some agent has its own radius, speed or kind: the fleet is mixed.
  bool mixed() const {
    for (std::size_t i = 0; i < agents.size(); ++i)
      if (radius_of(i) != agent_radius || step_of(i) != travel_distance ||
          kind_of(i) != default_kind())
        return true;
    return false;
  }
};

}  // namespace lf::planner
