// Paged history for get_history: goals, transitions, plans, events, telemetry by robot and time.
// Implements keyset paging on (time, id): pages never overlap or skip rows as the writer appends.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace lf::storage {

inline constexpr int kDefaultPageSize = 100;
inline constexpr int kMaxPageSize = 1000;

struct HistoryFilter {
  std::optional<std::string> robot{};  // only this robot's rows (plans are team-wide: ignored)
  std::vector<std::string> robots{};   // or only rows of any of these robots (empty: all)
  std::optional<TimeMs> from_ms{};     // time >= from_ms
  std::optional<TimeMs> to_ms{};       // time < to_ms
  int limit = kDefaultPageSize;        // rows per page: 1 and up, above kMaxPageSize is capped
  std::string cursor{};                // the previous page's next_cursor; empty for the first page
  bool newest_first = false;           // order by time descending instead of ascending
};

template <typename T>
struct Page {
  std::vector<T> items{};
  std::string next_cursor{};  // empty when this is the last page
};

// Goals by creation time (from/to apply to created_ms), optionally only in the given states.
Page<GoalRecord> query_goals(Database& db, const HistoryFilter& filter,
                             std::span<const GoalState> states = {});
// As query_goals, each with the time it first became active (the cursors are the same).
Page<GoalHistoryItem> query_goal_history(Database& db, const HistoryFilter& filter,
                                         std::span<const GoalState> states = {});
// Every state change by time, optionally only changes into the given states.
Page<GoalTransition> query_goal_transitions(Database& db, const HistoryFilter& filter,
                                            std::span<const GoalState> to_states = {});
Page<PlanRecord> query_plans(Database& db, const HistoryFilter& filter);
// Events by time, optionally only the given kinds.
Page<EventRecord> query_events(Database& db, const HistoryFilter& filter,
                               std::span<const EventKind> kinds = {});
Page<TelemetryRecord> query_telemetry(Database& db, const HistoryFilter& filter);

}  // namespace lf::storage
