#include "storage/schema_migrations.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "storage/records.hpp"
#include "storage/storage_error.hpp"
#include "storage/transaction.hpp"

namespace lf::storage {
namespace {

// Version 1: the mission history as the fleet server first ships it. A migration, once released,
// never changes: later schema changes are new migrations appended below.
constexpr const char* kVersion1 = R"sql(
CREATE TABLE goals (
  seq INTEGER PRIMARY KEY,
  goal_id TEXT NOT NULL UNIQUE,
  robot TEXT NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  z REAL NOT NULL,
  state TEXT NOT NULL CHECK (state IN ('queued', 'active', 'reached', 'cancelled', 'failed')),
  created_ms INTEGER NOT NULL,
  updated_ms INTEGER NOT NULL,
  reason TEXT NOT NULL DEFAULT ''
);
CREATE INDEX goals_pending ON goals (created_ms) WHERE state IN ('queued', 'active');
CREATE INDEX goals_created ON goals (created_ms);
CREATE INDEX goals_robot_created ON goals (robot, created_ms);

CREATE TABLE goal_transitions (
  seq INTEGER PRIMARY KEY,
  goal_id TEXT NOT NULL REFERENCES goals (goal_id) ON DELETE CASCADE,
  robot TEXT NOT NULL,
  from_state TEXT,
  to_state TEXT NOT NULL,
  time_ms INTEGER NOT NULL,
  reason TEXT NOT NULL DEFAULT ''
);
CREATE INDEX goal_transitions_time ON goal_transitions (time_ms);
CREATE INDEX goal_transitions_robot_time ON goal_transitions (robot, time_ms);
CREATE INDEX goal_transitions_goal ON goal_transitions (goal_id);

CREATE TABLE plans (
  plan_id INTEGER PRIMARY KEY,
  time_ms INTEGER NOT NULL,
  solve_time_ms REAL NOT NULL,
  cost REAL,
  robots INTEGER NOT NULL,
  status TEXT NOT NULL,
  reused INTEGER NOT NULL CHECK (reused IN (0, 1)),
  reused_from_step INTEGER NOT NULL DEFAULT -1,
  message TEXT NOT NULL DEFAULT ''
);
CREATE INDEX plans_time ON plans (time_ms);

CREATE TABLE events (
  event_id INTEGER PRIMARY KEY,
  time_ms INTEGER NOT NULL,
  kind TEXT NOT NULL,
  robot TEXT NOT NULL DEFAULT '',
  subject TEXT NOT NULL DEFAULT '',
  message TEXT NOT NULL DEFAULT '',
  detail TEXT NOT NULL DEFAULT 'null'
);
CREATE INDEX events_time ON events (time_ms);
CREATE INDEX events_robot_time ON events (robot, time_ms);
CREATE INDEX events_kind_time ON events (kind, time_ms);

CREATE TABLE obstacles (
  seq INTEGER PRIMARY KEY,
  obstacle_id TEXT NOT NULL UNIQUE,
  shape TEXT NOT NULL CHECK (shape IN ('sphere', 'cylinder', 'box')),
  geometry TEXT NOT NULL,
  vx REAL,
  vy REAL,
  vz REAL,
  expires_ms INTEGER,
  updated_ms INTEGER NOT NULL,
  removed_ms INTEGER
);
CREATE INDEX obstacles_live ON obstacles (expires_ms) WHERE removed_ms IS NULL;

CREATE TABLE telemetry (
  seq INTEGER PRIMARY KEY,
  robot TEXT NOT NULL,
  time_ms INTEGER NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  z REAL NOT NULL,
  vx REAL NOT NULL,
  vy REAL NOT NULL,
  vz REAL NOT NULL,
  tracking_error REAL NOT NULL,
  status TEXT NOT NULL,
  plan_id INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX telemetry_time ON telemetry (time_ms);
CREATE INDEX telemetry_robot_time ON telemetry (robot, time_ms);
)sql";

constexpr std::array<Migration, 1> kMigrations{{
    {1, "goals, goal transitions, plans, events, obstacles, telemetry", kVersion1},
}};

// The log of applied migrations; not itself versioned (it exists before version 1).
constexpr const char* kMigrationLog = R"sql(
CREATE TABLE IF NOT EXISTS schema_migrations (
  version INTEGER PRIMARY KEY,
  description TEXT NOT NULL,
  applied_ms INTEGER NOT NULL
))sql";

void check_order(std::span<const Migration> migrations) {
  for (std::size_t i = 0; i < migrations.size(); ++i) {
    if (migrations[i].version != static_cast<int>(i) + 1) {
      throw std::logic_error("storage: migrations must be numbered 1, 2, 3, ... in order");
    }
  }
}

void refuse_newer(const Database& db, int found, int supported) {
  throw SchemaTooNew(std::string("storage: ")
                         .append(db.path().string())
                         .append(": schema version ")
                         .append(std::to_string(found))
                         .append(" is newer than this build supports (")
                         .append(std::to_string(supported))
                         .append("); run a newer lf-server or restore an older database"),
                     found, supported);
}

void apply(Database& db, const Migration& migration) {
  db.execute(migration.sql);
  db.prepare("INSERT INTO schema_migrations (version, description, applied_ms) VALUES (?, ?, ?)")
      .bind(1, migration.version)
      .bind(2, migration.description)
      .bind(3, unix_ms_now())
      .run();
  // user_version takes no bound parameters; the value is an int from the table above.
  db.execute(std::string("PRAGMA user_version = ").append(std::to_string(migration.version)));
}

}  // namespace

std::span<const Migration> schema_migrations() {
  return kMigrations;
}

int latest_schema_version() {
  return kMigrations.back().version;
}

int schema_version(Database& db) {
  return static_cast<int>(db.pragma_int("user_version"));
}

void require_schema(Database& db, int latest) {
  const int found = schema_version(db);
  if (found > latest) refuse_newer(db, found, latest);
  if (found == latest) return;
  throw StorageError(std::string("storage: ")
                         .append(db.path().string())
                         .append(found == 0 ? ": not a mission history (no schema)"
                                            : ": schema version " + std::to_string(found) +
                                                  " is older than this build's (" +
                                                  std::to_string(latest) +
                                                  "); lf-server migrates it when it opens it, "
                                                  "and this reader does not write"));
}

int apply_migrations(Database& db, std::span<const Migration> migrations) {
  check_order(migrations);
  const int supported = static_cast<int>(migrations.size());
  Transaction transaction(db);
  const int found = schema_version(db);
  if (found > supported) refuse_newer(db, found, supported);
  if (found == supported) return found;  // the transaction rolls back: nothing changed
  db.execute(kMigrationLog);
  for (const Migration& migration : migrations.subspan(static_cast<std::size_t>(found))) {
    apply(db, migration);
  }
  transaction.commit();
  return supported;
}

}  // namespace lf::storage
