// How records are laid out in result rows (the column lists history and restore select). Implements
// the row decoders; a stored value that no longer parses is a StorageError naming the column.
#pragma once

#include "storage/records.hpp"
#include "storage/statement.hpp"

namespace lf::storage {

inline constexpr const char* kGoalColumns =
    "goal_id, robot, x, y, z, state, created_ms, updated_ms, reason";
// kGoalColumns, then when the goal first became active (NULL if it never did), from its
// transitions: how long it waited in the queue.
inline constexpr const char* kGoalHistoryColumns =
    "goal_id, robot, x, y, z, state, created_ms, updated_ms, reason, "
    "(SELECT MIN(t.time_ms) FROM goal_transitions t "
    "WHERE t.goal_id = goals.goal_id AND t.to_state = 'active')";
inline constexpr const char* kGoalTransitionColumns =
    "seq, goal_id, robot, from_state, to_state, time_ms, reason";
inline constexpr const char* kPlanColumns =
    "plan_id, time_ms, solve_time_ms, cost, robots, status, reused, reused_from_step, message";
inline constexpr const char* kEventColumns =
    "event_id, time_ms, kind, robot, subject, message, detail";
inline constexpr const char* kObstacleColumns =
    "obstacle_id, shape, geometry, vx, vy, vz, expires_ms, updated_ms";
inline constexpr const char* kTelemetryColumns =
    "robot, time_ms, x, y, z, vx, vy, vz, tracking_error, status, plan_id";

// Each reads the columns above from column 0 of the current row.
GoalRecord read_goal(const Statement& row);
GoalHistoryItem read_goal_history(const Statement& row);
GoalTransition read_goal_transition(const Statement& row);
PlanRecord read_plan(const Statement& row);
EventRecord read_event(const Statement& row);
ObstacleRecord read_obstacle(const Statement& row);
TelemetryRecord read_telemetry(const Statement& row);

}  // namespace lf::storage
