#include "storage/history_reader.hpp"

#include "storage/schema_migrations.hpp"

namespace lf::storage {
namespace {

Database open_for_reading(const std::filesystem::path& path, std::chrono::milliseconds busy_timeout,
                          HistoryReader::Mode mode) {
  const bool alone = mode == HistoryReader::Mode::alone;
  Database db(
      path,
      {.busy_timeout = busy_timeout, .query_only = true, .create = false, .read_only_file = alone});
  if (alone) {
    // Closing the last connection would checkpoint the write-ahead log into the file: not ours.
    sqlite3_db_config(db.handle(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    require_schema(db);
  }
  return db;
}

}  // namespace

HistoryReader::HistoryReader(const std::filesystem::path& path,
                             std::chrono::milliseconds busy_timeout, Mode mode)
    : database_(open_for_reading(path, busy_timeout, mode)) {}

RestoredState HistoryReader::restore(TimeMs now_ms) {
  const std::lock_guard lock(mutex_);
  return storage::restore(database_, now_ms);
}

Page<GoalRecord> HistoryReader::goals(const HistoryFilter& filter,
                                      std::span<const GoalState> states) {
  const std::lock_guard lock(mutex_);
  return query_goals(database_, filter, states);
}

Page<GoalHistoryItem> HistoryReader::goal_history(const HistoryFilter& filter) {
  const std::lock_guard lock(mutex_);
  return query_goal_history(database_, filter);
}

Page<GoalTransition> HistoryReader::goal_transitions(const HistoryFilter& filter,
                                                     std::span<const GoalState> to_states) {
  const std::lock_guard lock(mutex_);
  return query_goal_transitions(database_, filter, to_states);
}

Page<PlanRecord> HistoryReader::plans(const HistoryFilter& filter) {
  const std::lock_guard lock(mutex_);
  return query_plans(database_, filter);
}

Page<EventRecord> HistoryReader::events(const HistoryFilter& filter,
                                        std::span<const EventKind> kinds) {
  const std::lock_guard lock(mutex_);
  return query_events(database_, filter, kinds);
}

Page<TelemetryRecord> HistoryReader::telemetry(const HistoryFilter& filter) {
  const std::lock_guard lock(mutex_);
  return query_telemetry(database_, filter);
}

HistorySpan HistoryReader::span() {
  const std::lock_guard lock(mutex_);
  // Each MIN and MAX is one index lookup, except the goals' updated_ms (goals are few).
  Statement statement = database_.prepare(
      "SELECT MIN(first), MAX(last) FROM ("
      "SELECT MIN(created_ms) AS first, MAX(updated_ms) AS last FROM goals UNION ALL "
      "SELECT MIN(time_ms), MAX(time_ms) FROM plans UNION ALL "
      "SELECT MIN(time_ms), MAX(time_ms) FROM events UNION ALL "
      "SELECT MIN(time_ms), MAX(time_ms) FROM telemetry)");
  HistorySpan span;
  if (statement.step()) {
    span.first_ms = statement.optional_int64(0);
    span.last_ms = statement.optional_int64(1);
  }
  return span;
}

}  // namespace lf::storage
