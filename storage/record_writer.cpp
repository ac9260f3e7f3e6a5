#include "storage/record_writer.hpp"

#include "storage/obstacle_shape_json.hpp"

namespace lf::storage {
namespace {

// The first save creates the row; later saves keep created_ms and replace the rest.
constexpr const char* kUpsertGoal = R"sql(
INSERT INTO goals (goal_id, robot, x, y, z, state, created_ms, updated_ms, reason)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)
ON CONFLICT (goal_id) DO UPDATE SET
  robot = excluded.robot, x = excluded.x, y = excluded.y, z = excluded.z, state = excluded.state,
  updated_ms = excluded.updated_ms, reason = excluded.reason)sql";

constexpr const char* kInsertTransition = R"sql(
INSERT INTO goal_transitions (goal_id, robot, from_state, to_state, time_ms, reason)
VALUES (?1, ?2, ?3, ?4, ?5, ?6))sql";

constexpr const char* kUpsertPlan = R"sql(
INSERT INTO plans (plan_id, time_ms, solve_time_ms, cost, robots, status, reused,
                   reused_from_step, message)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)
ON CONFLICT (plan_id) DO UPDATE SET
  time_ms = excluded.time_ms, solve_time_ms = excluded.solve_time_ms, cost = excluded.cost,
  robots = excluded.robots, status = excluded.status, reused = excluded.reused,
  reused_from_step = excluded.reused_from_step, message = excluded.message)sql";

constexpr const char* kInsertEvent = R"sql(
INSERT INTO events (time_ms, kind, robot, subject, message, detail)
VALUES (?1, ?2, ?3, ?4, ?5, ?6))sql";

// Reporting a removed id again brings it back.
constexpr const char* kUpsertObstacle = R"sql(
INSERT INTO obstacles (obstacle_id, shape, geometry, vx, vy, vz, expires_ms, updated_ms)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)
ON CONFLICT (obstacle_id) DO UPDATE SET
  shape = excluded.shape, geometry = excluded.geometry, vx = excluded.vx, vy = excluded.vy,
  vz = excluded.vz, expires_ms = excluded.expires_ms, updated_ms = excluded.updated_ms,
  removed_ms = NULL)sql";

constexpr const char* kRemoveObstacle = R"sql(
UPDATE obstacles SET removed_ms = ?2 WHERE obstacle_id = ?1 AND removed_ms IS NULL)sql";

constexpr const char* kInsertTelemetry = R"sql(
INSERT INTO telemetry (robot, time_ms, x, y, z, vx, vy, vz, tracking_error, status, plan_id)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11))sql";

Statement& bind_vector(Statement& statement, int first, const Eigen::Vector3d& v) {
  return statement.bind(first, v.x()).bind(first + 1, v.y()).bind(first + 2, v.z());
}

// Validation has capped ids at 2^63 - 1.
std::int64_t stored_id(std::uint64_t id) {
  return static_cast<std::int64_t>(id);
}

}  // namespace

RecordWriter::RecordWriter(Database& db)
    : select_goal_state_(db.prepare("SELECT state FROM goals WHERE goal_id = ?1")),
      upsert_goal_(db.prepare(kUpsertGoal)),
      insert_transition_(db.prepare(kInsertTransition)),
      upsert_plan_(db.prepare(kUpsertPlan)),
      insert_event_(db.prepare(kInsertEvent)),
      upsert_obstacle_(db.prepare(kUpsertObstacle)),
      remove_obstacle_(db.prepare(kRemoveObstacle)),
      insert_telemetry_(db.prepare(kInsertTelemetry)),
      prune_telemetry_(db.prepare("DELETE FROM telemetry WHERE time_ms < ?1")) {}

void RecordWriter::write(const WriteOp& op) {
  struct Dispatch {
    RecordWriter& writer;
    void operator()(const GoalRecord& r) { writer.write_goal(r); }
    void operator()(const PlanRecord& r) { writer.write_plan(r); }
    void operator()(const EventRecord& r) { writer.write_event(r); }
    void operator()(const ObstacleRecord& r) { writer.write_obstacle(r); }
    void operator()(const ObstacleRemoval& r) { writer.write_removal(r); }
    void operator()(const TelemetryRecord& r) { writer.write_telemetry(r); }
    void operator()(const TelemetryPrune& r) { writer.write_prune(r); }
  };
  std::visit(Dispatch{*this}, op);
}

std::optional<std::string> RecordWriter::stored_goal_state(const std::string& goal_id) {
  select_goal_state_.bind(1, goal_id);
  std::optional<std::string> state;
  try {
    if (select_goal_state_.step()) state = select_goal_state_.text(0);
  } catch (...) {
    select_goal_state_.reset();
    throw;
  }
  select_goal_state_.reset();
  return state;
}

void RecordWriter::write_goal(const GoalRecord& goal) {
  const std::optional<std::string> before = stored_goal_state(goal.goal_id);
  const char* after = fleet::to_string(goal.state);
  upsert_goal_.bind(1, goal.goal_id).bind(2, goal.robot);
  bind_vector(upsert_goal_, 3, goal.position)
      .bind(6, after)
      .bind(7, goal.created_ms)
      .bind(8, goal.updated_ms)
      .bind(9, goal.reason)
      .run();
  if (before && *before == after) return;  // an update within the same state
  insert_transition_.bind(1, goal.goal_id)
      .bind(2, goal.robot)
      .bind(3, before)
      .bind(4, after)
      .bind(5, goal.updated_ms)
      .bind(6, goal.reason)
      .run();
}

void RecordWriter::write_plan(const PlanRecord& plan) {
  upsert_plan_.bind(1, stored_id(plan.plan_id))
      .bind(2, plan.time_ms)
      .bind(3, plan.solve_time_ms)
      .bind(4, plan.cost)
      .bind(5, plan.robots)
      .bind(6, to_string(plan.status))
      .bind(7, plan.reused ? 1 : 0)
      .bind(8, plan.reused_from_step)
      .bind(9, plan.message)
      .run();
}

void RecordWriter::write_event(const EventRecord& event) {
  insert_event_.bind(1, event.time_ms)
      .bind(2, to_string(event.kind))
      .bind(3, event.robot)
      .bind(4, event.subject)
      .bind(5, event.message)
      .bind(6, event.detail.dump())
      .run();
}

void RecordWriter::write_obstacle(const ObstacleRecord& obstacle) {
  upsert_obstacle_.bind(1, obstacle.obstacle_id)
      .bind(2, shape_name(obstacle.shape))
      .bind(3, shape_parameters(obstacle.shape).dump());
  if (obstacle.velocity) {
    bind_vector(upsert_obstacle_, 4, *obstacle.velocity);
  } else {
    upsert_obstacle_.bind_null(4).bind_null(5).bind_null(6);
  }
  upsert_obstacle_.bind(7, obstacle.expires_ms).bind(8, obstacle.updated_ms).run();
}

void RecordWriter::write_removal(const ObstacleRemoval& removal) {
  remove_obstacle_.bind(1, removal.obstacle_id).bind(2, removal.time_ms).run();
}

void RecordWriter::write_telemetry(const TelemetryRecord& telemetry) {
  insert_telemetry_.bind(1, telemetry.robot).bind(2, telemetry.time_ms);
  bind_vector(insert_telemetry_, 3, telemetry.position);
  bind_vector(insert_telemetry_, 6, telemetry.velocity)
      .bind(9, telemetry.tracking_error)
      .bind(10, fleet::to_string(telemetry.status))
      .bind(11, stored_id(telemetry.plan_id))
      .run();
}

void RecordWriter::write_prune(const TelemetryPrune& prune) {
  prune_telemetry_.bind(1, prune.before_ms).run();
}

}  // namespace lf::storage
