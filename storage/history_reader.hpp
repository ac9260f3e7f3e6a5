// The mission history's read side: paged history and restore on one read-only connection, taken
// in turns. The fleet server reads through it beside its writer, and lf-history-server reads an
// old database through it alone, never writing to it.
#pragma once

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>

#include "storage/database.hpp"
#include "storage/history_queries.hpp"
#include "storage/records.hpp"
#include "storage/restore.hpp"

namespace lf::storage {

// The times the history spans: its oldest and newest recorded row of any kind.
struct HistorySpan {
  std::optional<TimeMs> first_ms{};
  std::optional<TimeMs> last_ms{};  // empty both when nothing is recorded
};

class HistoryReader {
 public:
  // How it opens the file: beside the fleet server's writer (a connection that only reads), or
  // alone (the file itself read-only; one of another schema version is refused, since a reader
  // cannot migrate it: schema_migrations.hpp, require_schema).
  enum class Mode { beside_writer, alone };
  // Opens an existing file. Throws NotADatabase or StorageError naming the file.
  HistoryReader(const std::filesystem::path& path, std::chrono::milliseconds busy_timeout,
                Mode mode);

  // Thread-safe: callers take turns on the connection.
  RestoredState restore(TimeMs now_ms);
  Page<GoalRecord> goals(const HistoryFilter& filter, std::span<const GoalState> states = {});
  Page<GoalHistoryItem> goal_history(const HistoryFilter& filter);
  Page<GoalTransition> goal_transitions(const HistoryFilter& filter,
                                        std::span<const GoalState> to_states = {});
  Page<PlanRecord> plans(const HistoryFilter& filter);
  Page<EventRecord> events(const HistoryFilter& filter, std::span<const EventKind> kinds = {});
  Page<TelemetryRecord> telemetry(const HistoryFilter& filter);
  HistorySpan span();

  const std::filesystem::path& path() const { return database_.path(); }

 private:
  std::mutex mutex_;
  Database database_;
};

}  // namespace lf::storage
