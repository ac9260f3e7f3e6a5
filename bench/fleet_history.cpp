// What the load test reads back from the server's SQLite history after the run, read-only: each
// plan's time and solve time, and the goals reached, within the measured window.
#include "bench/fleet_history.hpp"

#include "storage/database.hpp"
#include "storage/history_queries.hpp"

namespace lf::bench {
namespace {

// Every row of a paged query, page after page.
template <class Query, class Each>
void for_each_row(storage::HistoryFilter filter, Query&& query, Each&& each) {
  filter.limit = storage::kMaxPageSize;
  for (;;) {
    auto page = query(filter);
    for (const auto& row : page.items) each(row);
    if (page.next_cursor.empty()) return;
    filter.cursor = page.next_cursor;
  }
}

}  // namespace

FleetHistory read_fleet_history(const std::filesystem::path& db, storage::TimeMs from_ms,
                                storage::TimeMs to_ms) {
  storage::Database database(db, {.query_only = true, .create = false});
  const storage::HistoryFilter window{.from_ms = from_ms, .to_ms = to_ms};
  FleetHistory history;
  for_each_row(
      window, [&](const storage::HistoryFilter& f) { return storage::query_plans(database, f); },
      [&](const storage::PlanRecord& plan) {
        history.plans.push_back(
            {plan.time_ms, plan.solve_time_ms, storage::to_string(plan.status)});
      });
  for_each_row(
      window,
      [&](const storage::HistoryFilter& f) { return storage::query_goal_transitions(database, f); },
      [&](const storage::GoalTransition& transition) {
        if (!transition.from) ++history.goals_created;
        if (transition.to == storage::GoalState::reached) ++history.goals_reached;
        if (transition.to == storage::GoalState::failed) ++history.goals_failed;
      });
  return history;
}

}  // namespace lf::bench
