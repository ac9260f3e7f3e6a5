#include "storage/record_rows.hpp"

#include "storage/obstacle_shape_json.hpp"
#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

// Stored data that does not parse means a damaged or foreign file, not a caller's mistake.
template <typename Read>
auto stored(const char* column, Read read) {
  try {
    return read(std::string(column));
  } catch (const InvalidRecord& error) {
    throw StorageError(
        std::string("storage: unreadable stored value (").append(error.what()).append(")"));
  } catch (const nlohmann::json::exception& error) {
    throw StorageError(std::string("storage: unreadable stored JSON in ")
                           .append(column)
                           .append(": ")
                           .append(error.what()));
  }
}

Eigen::Vector3d vector_at(const Statement& row, int first) {
  return {row.real(first), row.real(first + 1), row.real(first + 2)};
}

}  // namespace

GoalRecord read_goal(const Statement& row) {
  return {.goal_id = row.text(0),
          .robot = row.text(1),
          .position = vector_at(row, 2),
          .state = stored("goals.state",
                          [&](const std::string& f) { return parse_goal_state(row.text(5), f); }),
          .created_ms = row.int64(6),
          .updated_ms = row.int64(7),
          .reason = row.text(8)};
}

GoalHistoryItem read_goal_history(const Statement& row) {
  return {.goal = read_goal(row), .started_ms = row.optional_int64(9)};
}

GoalTransition read_goal_transition(const Statement& row) {
  GoalTransition transition{
      .seq = row.int64(0),
      .goal_id = row.text(1),
      .robot = row.text(2),
      .from = std::nullopt,
      .to = stored("goal_transitions.to_state",
                   [&](const std::string& f) { return parse_goal_state(row.text(4), f); }),
      .time_ms = row.int64(5),
      .reason = row.text(6)};
  if (!row.is_null(3)) {
    transition.from = stored("goal_transitions.from_state", [&](const std::string& f) {
      return parse_goal_state(row.text(3), f);
    });
  }
  return transition;
}

PlanRecord read_plan(const Statement& row) {
  return {.plan_id = static_cast<std::uint64_t>(row.int64(0)),
          .time_ms = row.int64(1),
          .solve_time_ms = row.real(2),
          .cost = row.optional_real(3),
          .robots = static_cast<int>(row.int64(4)),
          .status = stored("plans.status",
                           [&](const std::string& f) { return parse_plan_status(row.text(5), f); }),
          .reused = row.int64(6) != 0,
          .reused_from_step = static_cast<int>(row.int64(7)),
          .message = row.text(8)};
}

EventRecord read_event(const Statement& row) {
  return {.event_id = row.int64(0),
          .time_ms = row.int64(1),
          .kind = stored("events.kind",
                         [&](const std::string& f) { return parse_event_kind(row.text(2), f); }),
          .robot = row.text(3),
          .subject = row.text(4),
          .message = row.text(5),
          .detail = stored("events.detail",
                           [&](const std::string&) { return nlohmann::json::parse(row.text(6)); })};
}

ObstacleRecord read_obstacle(const Statement& row) {
  ObstacleRecord obstacle{.obstacle_id = row.text(0),
                          .shape = stored("obstacles.geometry",
                                          [&](const std::string& f) {
                                            return shape_from_parameters(
                                                row.text(1), nlohmann::json::parse(row.text(2)), f);
                                          }),
                          .velocity = std::nullopt,
                          .expires_ms = row.optional_int64(6),
                          .updated_ms = row.int64(7)};
  if (!row.is_null(3)) obstacle.velocity = vector_at(row, 3);
  return obstacle;
}

TelemetryRecord read_telemetry(const Statement& row) {
  return {
      .robot = row.text(0),
      .time_ms = row.int64(1),
      .position = vector_at(row, 2),
      .velocity = vector_at(row, 5),
      .tracking_error = row.real(8),
      .status = stored("telemetry.status",
                       [&](const std::string& f) { return parse_agent_status(row.text(9), f); }),
      .plan_id = static_cast<std::uint64_t>(row.int64(10))};
}

}  // namespace lf::storage
