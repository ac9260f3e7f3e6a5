// The write side's SQL: one prepared statement per kind of write, made once on the writer's
// connection. Implements how each WriteOp becomes rows (goal upsert plus its transition, etc.).
#pragma once

#include <optional>

#include "storage/database.hpp"
#include "storage/write_op.hpp"

namespace lf::storage {

// Not thread-safe: owned by the one thread that writes on `db`. Callers wrap writes in a
// transaction; each write() throws StorageError and leaves the transaction to the caller.
class RecordWriter {
 public:
  explicit RecordWriter(Database& db);

  void write(const WriteOp& op);

 private:
  void write_goal(const GoalRecord& goal);
  void write_plan(const PlanRecord& plan);
  void write_event(const EventRecord& event);
  void write_obstacle(const ObstacleRecord& obstacle);
  void write_removal(const ObstacleRemoval& removal);
  void write_telemetry(const TelemetryRecord& telemetry);
  void write_prune(const TelemetryPrune& prune);
  std::optional<std::string> stored_goal_state(const std::string& goal_id);

  Statement select_goal_state_;
  Statement upsert_goal_;
  Statement insert_transition_;
  Statement upsert_plan_;
  Statement insert_event_;
  Statement upsert_obstacle_;
  Statement remove_obstacle_;
  Statement insert_telemetry_;
  Statement prune_telemetry_;
};

}  // namespace lf::storage
