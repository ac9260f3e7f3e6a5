// Conversions between the server's model, the mission store's records and the API's shapes and
// JSON (docs/api.md); kept apart so each layer keeps its own types.
#pragma once

#include <nlohmann/json.hpp>

#include "fleet_api/api_requests.hpp"
#include "server/fleet_model.hpp"
#include "server/planning_loop.hpp"
#include "storage/records.hpp"

namespace lf::server {

storage::GoalRecord to_record(const Goal& goal);
std::optional<Goal> from_record(const storage::GoalRecord& record);  // none for a bad id
storage::ObstacleRecord to_record(const ReportedObstacle& obstacle);
ReportedObstacle from_record(const storage::ObstacleRecord& record);
storage::PlanRecord to_record(const FleetPlan& plan, TimeMs now);
ReportedObstacle from_report(const api::ObstacleReport& report, TimeMs now);

nlohmann::ordered_json vector_json(const Vec3& v);
nlohmann::ordered_json shape_json(const planner::Obstacle& shape);
nlohmann::ordered_json goal_json(const Goal& goal);
// One line of the goal_events stream (docs/api.md): `from` is null when the goal was created.
nlohmann::ordered_json goal_event_json(const GoalTransition& transition);
nlohmann::ordered_json obstacle_json(const ReportedObstacle& obstacle);
nlohmann::ordered_json robot_state_json(const fleet::RobotState& state);
nlohmann::ordered_json plan_json(const FleetPlan& plan, const std::vector<std::string>& robots);

}  // namespace lf::server
