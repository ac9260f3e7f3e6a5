#include "storage/restore.hpp"

#include <string>

#include "storage/record_rows.hpp"
#include "storage/transaction.hpp"

namespace lf::storage {
namespace {

std::vector<GoalRecord> pending_goals(Database& db) {
  Statement statement = db.prepare(std::string("SELECT ")
                                       .append(kGoalColumns)
                                       .append(" FROM goals WHERE state IN ('queued', 'active')"
                                               " ORDER BY created_ms, seq"));
  std::vector<GoalRecord> goals;
  while (statement.step()) goals.push_back(read_goal(statement));
  return goals;
}

std::vector<ObstacleRecord> live_obstacles(Database& db, TimeMs now_ms) {
  Statement statement = db.prepare(std::string("SELECT ")
                                       .append(kObstacleColumns)
                                       .append(" FROM obstacles WHERE removed_ms IS NULL"
                                               " AND (expires_ms IS NULL OR expires_ms > ?1)"
                                               " ORDER BY seq"));
  statement.bind(1, now_ms);
  std::vector<ObstacleRecord> obstacles;
  while (statement.step()) obstacles.push_back(read_obstacle(statement));
  return obstacles;
}

// Team plans are in `plans`. Servers before issue 26 also dispatched their reflex's dashes with
// ids of their own, recorded only in their (historical) evasion events. Agents refuse a plan id
// they have seen, so an older history's numbering continues after both.
std::optional<std::uint64_t> last_plan_id(Database& db) {
  Statement statement = db.prepare(
      "SELECT MAX(id) FROM (SELECT MAX(plan_id) AS id FROM plans UNION ALL"
      " SELECT MAX(CAST(json_extract(detail, '$.plan_id') AS INTEGER)) FROM events"
      " WHERE kind = 'evasion')");
  if (!statement.step() || statement.is_null(0)) return std::nullopt;
  return static_cast<std::uint64_t>(statement.int64(0));
}

}  // namespace

RestoredState restore(Database& db, TimeMs now_ms) {
  Transaction snapshot(db, TransactionKind::deferred);
  RestoredState state{.pending_goals = pending_goals(db),
                      .live_obstacles = live_obstacles(db, now_ms),
                      .last_plan_id = last_plan_id(db)};
  snapshot.commit();
  return state;
}

}  // namespace lf::storage
