#include "server/record_conversions.hpp"

#include <algorithm>
#include <charconv>

#include "base/overloaded.hpp"

namespace lf::server {

namespace {

using base::Overloaded;

storage::PlanStatus to_record(planner::PlanStatus status) {
  switch (status) {
    case planner::PlanStatus::solved:
      return storage::PlanStatus::solved;
    case planner::PlanStatus::partial:
      return storage::PlanStatus::partial;
    case planner::PlanStatus::invalid:
      return storage::PlanStatus::invalid;
    case planner::PlanStatus::timeout:
      break;
  }
  return storage::PlanStatus::timeout;
}

}  // namespace

storage::GoalRecord to_record(const Goal& goal) {
  return {std::to_string(goal.id), goal.robot,      goal.position, goal.state,
          goal.created_ms,         goal.updated_ms, goal.reason};
}

std::optional<Goal> from_record(const storage::GoalRecord& record) {
  Goal goal;
  const auto& text = record.goal_id;
  if (std::from_chars(text.data(), text.data() + text.size(), goal.id).ec != std::errc())
    return std::nullopt;
  goal.robot = record.robot;
  goal.position = record.position;
  goal.state = record.state;
  goal.created_ms = record.created_ms;
  goal.updated_ms = record.updated_ms;
  goal.reason = record.reason;
  return goal;
}

storage::ObstacleRecord to_record(const ReportedObstacle& obstacle) {
  storage::ObstacleRecord record;
  record.obstacle_id = obstacle.id;
  record.shape =
      std::visit(Overloaded{[](const planner::SphereObstacle& s) -> storage::ObstacleShape {
                              return storage::SphereShape{s.center, s.radius};
                            },
                            [](const planner::CylinderObstacle& c) -> storage::ObstacleShape {
                              return storage::CylinderShape{c.center, c.radius, c.z_min, c.z_max};
                            },
                            [](const planner::BoxObstacle& b) -> storage::ObstacleShape {
                              return storage::BoxShape{b.min, b.max};
                            }},
                 obstacle.shape);
  if (obstacle.moving()) record.velocity = obstacle.velocity;
  record.expires_ms = obstacle.expires_ms;
  record.updated_ms = obstacle.updated_ms;
  return record;
}

ReportedObstacle from_record(const storage::ObstacleRecord& record) {
  ReportedObstacle obstacle;
  obstacle.id = record.obstacle_id;
  obstacle.shape = std::visit(
      Overloaded{[](const storage::SphereShape& s) -> planner::Obstacle {
                   return planner::SphereObstacle{s.center, s.radius};
                 },
                 [](const storage::CylinderShape& c) -> planner::Obstacle {
                   return planner::CylinderObstacle{c.center, c.radius, c.z_min, c.z_max};
                 },
                 [](const storage::BoxShape& b) -> planner::Obstacle {
                   return planner::BoxObstacle{b.min, b.max};
                 }},
      record.shape);
  obstacle.velocity = record.velocity.value_or(Vec3::Zero());
  obstacle.expires_ms = record.expires_ms;
  obstacle.updated_ms = record.updated_ms;
  return obstacle;
}

storage::PlanRecord to_record(const FleetPlan& plan, TimeMs now) {
  storage::PlanRecord record;
  record.plan_id = plan.plan_id;
  record.time_ms = now;
  record.solve_time_ms = plan.solve_ms;
  if (plan.origin == "solved" || plan.origin == "partial") record.cost = plan.sum_of_costs;
  record.robots = static_cast<int>(plan.robots.size());
  record.status = to_record(plan.status);
  record.reused = plan.reused;
  record.message = plan.message;
  return record;
}

ReportedObstacle from_report(const api::ObstacleReport& report, TimeMs now) {
  ReportedObstacle obstacle;
  obstacle.id = report.id;
  obstacle.shape = std::visit(
      Overloaded{[](const api::SphereShape& s) -> planner::Obstacle {
                   return planner::SphereObstacle{s.center, s.radius};
                 },
                 [](const api::CylinderShape& c) -> planner::Obstacle {
                   return planner::CylinderObstacle{c.center, c.radius, c.z_min, c.z_max};
                 },
                 [](const api::BoxShape& b) -> planner::Obstacle {
                   return planner::BoxObstacle{b.min, b.max};
                 }},
      report.shape);
  obstacle.velocity = report.velocity.value_or(Vec3::Zero());
  if (report.ttl_ms) obstacle.expires_ms = now + *report.ttl_ms;
  obstacle.updated_ms = now;
  return obstacle;
}

nlohmann::ordered_json vector_json(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::ordered_json shape_json(const planner::Obstacle& shape) {
  return std::visit(
      Overloaded{
          [](const planner::SphereObstacle& s) -> nlohmann::ordered_json {
            return {{"type", "sphere"}, {"center", vector_json(s.center)}, {"radius", s.radius}};
          },
          [](const planner::CylinderObstacle& c) -> nlohmann::ordered_json {
            return {{"type", "cylinder"},
                    {"center", {c.center.x(), c.center.y()}},
                    {"radius", c.radius},
                    {"z", {c.z_min, c.z_max}}};
          },
          [](const planner::BoxObstacle& b) -> nlohmann::ordered_json {
            return {{"type", "box"}, {"min", vector_json(b.min)}, {"max", vector_json(b.max)}};
          }},
      shape);
}

nlohmann::ordered_json goal_json(const Goal& goal) {
  return {{"goal_id", goal.id},
          {"robot", goal.robot},
          {"position", vector_json(goal.position)},
          {"state", to_string(goal.state)},
          {"created_ms", goal.created_ms},
          {"updated_ms", goal.updated_ms},
          {"reason", goal.reason}};
}

nlohmann::ordered_json goal_event_json(const GoalTransition& transition) {
  const Goal& goal = transition.goal;
  return {{"time_ms", goal.updated_ms},
          {"goal_id", goal.id},
          {"robot", goal.robot},
          {"position", vector_json(goal.position)},
          {"from", transition.created ? nlohmann::ordered_json() : to_string(transition.from)},
          {"to", to_string(goal.state)},
          {"reason", goal.reason}};
}

nlohmann::ordered_json obstacle_json(const ReportedObstacle& obstacle) {
  nlohmann::ordered_json json = {{"id", obstacle.id}, {"shape", shape_json(obstacle.shape)}};
  json["velocity"] = obstacle.moving() ? vector_json(obstacle.velocity) : nlohmann::ordered_json();
  json["expires_ms"] =
      obstacle.expires_ms ? nlohmann::ordered_json(*obstacle.expires_ms) : nlohmann::ordered_json();
  json["updated_ms"] = obstacle.updated_ms;
  return json;
}

nlohmann::ordered_json robot_state_json(const fleet::RobotState& state) {
  return {{"robot", state.robot},
          {"kind", world::to_string(state.kind)},
          {"status", fleet::to_string(state.status)},
          {"time_ms", storage::unix_ms(state.stamp)},
          {"position", vector_json(state.position)},
          {"velocity", vector_json(state.velocity)},
          {"yaw", state.yaw},
          {"tracking_error", state.tracking_error},
          {"plan_id", state.plan_id}};
}

nlohmann::ordered_json plan_json(const FleetPlan& plan, const std::vector<std::string>& robots) {
  nlohmann::ordered_json json = {{"plan_id", plan.plan_id}};
  const bool any = !plan.robots.empty();
  json["t0_ms"] = any ? nlohmann::ordered_json(plan.t0_ms) : nlohmann::ordered_json();
  json["dt_ms"] = any ? nlohmann::ordered_json(plan.dt * 1000) : nlohmann::ordered_json();
  json["status"] =
      any ? nlohmann::ordered_json(planner::to_string(plan.status)) : nlohmann::ordered_json();
  json["origin"] = any ? nlohmann::ordered_json(plan.origin) : nlohmann::ordered_json();
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    if (!robots.empty() && std::find(robots.begin(), robots.end(), plan.robots[i]) == robots.end())
      continue;
    nlohmann::ordered_json waypoints = nlohmann::ordered_json::array();
    for (const Vec3& p : plan.paths[i]) waypoints.push_back(vector_json(p));
    const Vec3 start_velocity =
        i < plan.start_velocities.size() ? plan.start_velocities[i] : Vec3::Zero();
    entries.push_back({{"robot", plan.robots[i]},
                       {"waypoints", std::move(waypoints)},
                       {"start_velocity", vector_json(start_velocity)}});
  }
  json["robots"] = std::move(entries);
  return json;
}

}  // namespace lf::server
