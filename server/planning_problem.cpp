#include "server/planning_problem.hpp"

#include <algorithm>
#include <limits>
#include <variant>

#include "world/obstacle_distance.hpp"

namespace lf::server {

namespace {

// Moving obstacles are spheres or cylinders (the API refuses moving boxes).
std::optional<planner::MovingObstacle> as_moving(const ReportedObstacle& reported,
                                                 bool at_top_speed) {
  planner::MovingObstacle moving;
  moving.id = reported.id;
  moving.velocity = reported.velocity;
  const double speed = reported.velocity.norm();
  if (at_top_speed && speed > 0 && reported.recent_top_speed > speed)
    moving.velocity *= reported.recent_top_speed / speed;
  if (const auto* sphere = std::get_if<planner::SphereObstacle>(&reported.shape)) {
    moving.shape = *sphere;
  } else if (const auto* cylinder = std::get_if<planner::CylinderObstacle>(&reported.shape)) {
    moving.shape = *cylinder;
  } else {
    return std::nullopt;
  }
  return moving;
}

// The most two goals' bodies allow their radii to grow by, each, and stay apart (robot_body.hpp):
// half the gap between centres (horizontally for a ground robot), or for a multirotor over a
// ground robot, as much as it flies above the overflight height.
double pair_margin(const world::RobotBody& a, const Vec3& pa, const world::RobotBody& b,
                   const Vec3& pb) {
  using world::RobotKind;
  const double reach = a.radius + b.radius;
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return ((pa - pb).norm() - reach) / 2;
  const Vec3 flat(pa.x() - pb.x(), pa.y() - pb.y(), 0);
  const double beside = (flat.norm() - reach) / 2;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground) return beside;
  const bool a_flies = a.kind == RobotKind::multirotor;
  const world::RobotBody& flyer = a_flies ? a : b;
  const world::RobotBody& rover = a_flies ? b : a;
  return std::max(beside, (a_flies ? pa : pb).z() - rover.height - flyer.radius);
}

// The margin every goal allows: goals the API accepted (r_i from obstacles, bodies apart) stay
// valid, so a goal near a pole shrinks this replan's margin rather than failing. Hold points do
// not shrink it: the planner moves them to where the margin fits (hold_points.hpp).
double usable_margin(const planner::Instance& instance, double margin) {
  if (!(margin > 0) || instance.agents.empty()) return 0;
  constexpr double kSlack = 1e-6;
  const double largest = instance.max_radius();
  const world::ObstacleDistance distance(instance.workspace, instance.obstacles,
                                         instance.octomap.get(), largest + margin + 0.01);
  const auto goal_body = [&](std::size_t i) {
    world::RobotBody body = instance.body_of(i);
    if (!instance.agents[i].height) body.height = instance.agents[i].goal.z() + body.radius;
    return body;
  };
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    if (instance.agents[i].hold) continue;
    const Vec3& goal = instance.agents[i].goal;
    const double r = instance.radius_of(i);
    margin = std::min(margin, distance(goal, r + margin + 2 * kSlack) - r - kSlack);
    for (std::size_t j = 0; j < i; ++j)
      if (!instance.agents[j].hold)
        margin = std::min(
            margin,
            pair_margin(goal_body(i), goal, goal_body(j), instance.agents[j].goal) - kSlack);
  }
  return std::max(0.0, margin);
}

// Seconds until `moving`, at its velocity, touches a side of `workspace` (x and y; z too for a
// sphere in a workspace that is not planar); infinity when it is still or moves along them.
double seconds_to_a_side(const planner::MovingObstacle& moving,
                         const planner::Workspace& workspace) {
  Vec3 centre;
  double radius = 0;
  int axes = 2;
  if (const auto* sphere = std::get_if<planner::SphereObstacle>(&moving.shape)) {
    centre = sphere->center;
    radius = sphere->radius;
    if (!workspace.planar()) axes = 3;
  } else {
    const auto& cylinder = std::get<planner::CylinderObstacle>(moving.shape);
    centre << cylinder.center, 0;
    radius = cylinder.radius;
  }
  double seconds = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < axes; ++axis) {
    const double speed = moving.velocity[axis];
    if (speed > 0)
      seconds = std::min(seconds, (workspace.max[axis] - radius - centre[axis]) / speed);
    if (speed < 0)
      seconds = std::min(seconds, (workspace.min[axis] + radius - centre[axis]) / speed);
  }
  return std::max(0.0, seconds);
}

// A copy's radius growth: `spread` times the obstacle's speed, at least its own growth.
double spread_growth(const planner::MovingObstacle& moving, double spread) {
  return std::max(moving.radius_growth, std::max(0.0, spread) * moving.velocity.norm());
}

}  // namespace

std::vector<PredictedGuess> predicted_guesses(const ReportedObstacle& reported,
                                              const MovingPrediction& prediction,
                                              const planner::Workspace& workspace, double horizon) {
  std::vector<PredictedGuess> guesses;
  auto moving = as_moving(reported, prediction.at_top_speed);
  if (!moving) return guesses;
  moving->radius_growth = std::max(0.0, prediction.radius_growth);
  std::visit([&](auto& shape) { shape.radius += std::max(0.0, prediction.margin); }, moving->shape);
  if (prediction.hold_seconds > 0 && moving->velocity.squaredNorm() > 0) {
    planner::MovingObstacle held = *moving;
    held.id += " (held)";
    held.velocity = Vec3::Zero();
    held.horizon = prediction.hold_seconds;
    held.hedge = true;
    held.radius_growth = spread_growth(*moving, prediction.hold_spread);
    guesses.push_back({PredictedGuess::Kind::held, std::move(held)});
  }
  const double to_a_side = seconds_to_a_side(*moving, workspace);
  const double turn_back_s = prediction.turn_back_seconds;
  if (turn_back_s > 0 && moving->velocity.squaredNorm() > 0 && to_a_side < horizon) {
    planner::MovingObstacle turning = *moving;
    turning.id += " (turning back)";
    turning.velocity = -moving->velocity;
    turning.horizon = turn_back_s;
    turning.hedge = true;
    turning.radius_growth = spread_growth(*moving, prediction.turn_back_spread);
    if (prediction.stop_at_sides) turning.stops_after = seconds_to_a_side(turning, workspace);
    guesses.push_back({PredictedGuess::Kind::turning_back, std::move(turning)});
  }
  if (prediction.stop_at_sides) moving->stops_after = to_a_side;
  guesses.push_back({PredictedGuess::Kind::ahead, std::move(*moving)});
  return guesses;
}

namespace {

const planner::AgentTask* in_file(const planner::Instance& base, const std::string& id) {
  const auto found = std::find_if(base.agents.begin(), base.agents.end(),
                                  [&](const planner::AgentTask& agent) { return agent.id == id; });
  return found == base.agents.end() ? nullptr : &*found;
}

}  // namespace

std::optional<double> ground_plane(const planner::Instance& base, const std::string& id) {
  const planner::AgentTask* agent = in_file(base, id);
  if (agent == nullptr || agent->kind.value_or(base.default_kind()) != planner::RobotKind::ground)
    return std::nullopt;
  return agent->start.z();
}

planner::AgentTask robot_task(const planner::Instance& base, const std::string& id,
                              const Vec3& start, const Vec3& goal, bool hold) {
  planner::AgentTask task{id, start, goal, hold};
  const planner::AgentTask* agent = in_file(base, id);
  if (agent == nullptr) return task;
  task.radius = agent->radius;
  task.max_speed = agent->max_speed;
  task.kind = agent->kind;
  task.height = agent->height;
  if (const auto plane = ground_plane(base, id)) task.start.z() = task.goal.z() = *plane;
  return task;
}

planner::Instance planning_problem(const planner::Instance& base, const PlanningSnapshot& snapshot,
                                   const MovingPrediction& prediction) {
  planner::Instance instance = base;
  instance.prediction_horizon = prediction_horizon(prediction, base);
  instance.agents.clear();
  // A robot without a goal holds where it is, giving way to other robots' goals (hold_points.hpp).
  for (const auto& robot : snapshot.robots)
    instance.agents.push_back(
        robot_task(base, robot.id, robot.position, robot.goal, !robot.goal_id.has_value()));
  // A robot not planned (lost, or in failsafe) is still there, or may be: others keep clear of
  // where it was last heard of, as large as the fleet's largest robot (the snapshot has no ids).
  for (const Vec3& position : snapshot.unplanned_robots)
    instance.obstacles.push_back(planner::SphereObstacle{position, base.max_radius()});
  for (const auto& reported : snapshot.obstacles) {
    if (!reported.moving()) {
      instance.obstacles.push_back(reported.shape);
      continue;
    }
    for (PredictedGuess& guess :
         predicted_guesses(reported, prediction, instance.workspace, instance.prediction_horizon))
      instance.moving_obstacles.push_back(std::move(guess.obstacle));
  }
  return instance;
}

double add_usable_margin(planner::Instance& instance, double margin) {
  const double usable = usable_margin(instance, margin);
  add_robot_margin(instance, usable);
  return usable;
}

void add_robot_margin(planner::Instance& instance, double margin) {
  if (!(margin > 0)) return;
  instance.agent_radius += margin;
  for (planner::AgentTask& agent : instance.agents)
    if (agent.radius) *agent.radius += margin;
  for (int axis = 0; axis < 3; ++axis) {
    if (instance.workspace.min[axis] == instance.workspace.max[axis]) continue;  // planar
    instance.workspace.min[axis] -= margin;
    instance.workspace.max[axis] += margin;
  }
}

}  // namespace lf::server
