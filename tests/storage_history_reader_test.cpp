// The history's read side alone (storage/history_reader.hpp), as lf-history-server and lfctl's
// offline history open a recorded database: when each goal became active, the span of what is
// recorded, and a file of another schema refused without ever being written.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "storage/history_reader.hpp"
#include "storage/mission_store.hpp"
#include "storage/schema_migrations.hpp"
#include "storage/storage_error.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

GoalRecord goal(const std::string& id, GoalState state, TimeMs created, TimeMs updated) {
  return {.goal_id = id,
          .robot = "cf01",
          .position = {1, 2, 1},
          .state = state,
          .created_ms = created,
          .updated_ms = updated,
          .reason = ""};
}

// A history: goal 1 queued at 1000, active at 1500, reached at 3000; goal 2 queued at 1200 and
// cancelled at 2000 without ever becoming active; a plan at 900 and a sample at 3500.
void record(const std::filesystem::path& file) {
  MissionStore store({.path = file, .telemetry_period = std::chrono::milliseconds(0)});
  store.save_goal(goal("1", GoalState::queued, 1000, 1000));
  store.save_goal(goal("2", GoalState::queued, 1200, 1200));
  store.save_goal(goal("1", GoalState::active, 1000, 1500));
  store.save_goal(goal("2", GoalState::cancelled, 1200, 2000));
  store.save_goal(goal("1", GoalState::reached, 1000, 3000));
  store.save_plan({.plan_id = 1,
                   .time_ms = 900,
                   .solve_time_ms = 2.5,
                   .cost = 4.0,
                   .robots = 1,
                   .status = PlanStatus::solved,
                   .reused = false,
                   .reused_from_step = -1,
                   .message = ""});
  store.save_telemetry({.robot = "cf01",
                        .time_ms = 3500,
                        .position = {1, 2, 1},
                        .velocity = {0, 0, 0},
                        .tracking_error = 0.01,
                        .status = fleet::AgentStatus::holding,
                        .plan_id = 1});
  store.flush();
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void set_user_version(const std::filesystem::path& file, int version) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  const std::string sql = "PRAGMA user_version = " + std::to_string(version);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

std::string opening_error(const std::filesystem::path& file) {
  try {
    HistoryReader reader(file, std::chrono::milliseconds(100), HistoryReader::Mode::alone);
  } catch (const StorageError& error) {
    return error.what();
  }
  return "";
}

TEST(HistoryReader, EachGoalSaysWhenItBecameActiveAndTheSpanCoversEveryKind) {
  test::ScratchDir dir;
  record(dir.file("m.db"));
  HistoryReader reader(dir.file("m.db"), std::chrono::milliseconds(100),
                       HistoryReader::Mode::alone);
  const auto page = reader.goal_history({});
  ASSERT_EQ(page.items.size(), 2u);
  EXPECT_EQ(page.items[0].goal.goal_id, "1");
  EXPECT_EQ(page.items[0].goal.state, GoalState::reached);
  EXPECT_EQ(page.items[0].started_ms, 1500);
  EXPECT_EQ(page.items[1].goal.goal_id, "2");
  EXPECT_FALSE(page.items[1].started_ms.has_value());
  // Its pages are the goals' pages: the same cursors.
  const auto first = reader.goal_history({.limit = 1});
  EXPECT_EQ(first.next_cursor, reader.goals({.limit = 1}).next_cursor);
  EXPECT_EQ(reader.goal_history({.limit = 1, .cursor = first.next_cursor}).items.at(0).goal.goal_id,
            "2");
  const HistorySpan span = reader.span();
  EXPECT_EQ(span.first_ms, 900);
  EXPECT_EQ(span.last_ms, 3500);
}

TEST(HistoryReader, AnEmptyHistoryHasNoSpan) {
  test::ScratchDir dir;
  { MissionStore store({.path = dir.file("m.db")}); }
  HistoryReader reader(dir.file("m.db"), std::chrono::milliseconds(100),
                       HistoryReader::Mode::alone);
  EXPECT_FALSE(reader.span().first_ms.has_value());
  EXPECT_FALSE(reader.span().last_ms.has_value());
  EXPECT_TRUE(reader.goal_history({}).items.empty());
}

TEST(HistoryReader, AloneItNeverWritesTheFile) {
  test::ScratchDir dir;
  record(dir.file("m.db"));
  const std::string before = bytes_of(dir.file("m.db"));
  {
    HistoryReader reader(dir.file("m.db"), std::chrono::milliseconds(100),
                         HistoryReader::Mode::alone);
    reader.goal_history({});
    reader.telemetry({});
    reader.span();
  }
  EXPECT_EQ(bytes_of(dir.file("m.db")), before);
}

TEST(HistoryReader, AloneItRefusesAnotherSchemaNamingTheFileAndBothVersions) {
  test::ScratchDir dir;
  const int latest = latest_schema_version();
  record(dir.file("newer.db"));
  set_user_version(dir.file("newer.db"), latest + 1);
  EXPECT_THROW(HistoryReader(dir.file("newer.db"), std::chrono::milliseconds(100),
                             HistoryReader::Mode::alone),
               SchemaTooNew);
  // A build one schema ahead of this file's: the older file is refused, not migrated.
  record(dir.file("older.db"));
  Database older(dir.file("older.db"), {.query_only = true, .create = false});
  try {
    require_schema(older, latest + 1);
    FAIL() << "an older schema was accepted";
  } catch (const StorageError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("older.db"), std::string::npos) << message;
    EXPECT_NE(message.find("schema version " + std::to_string(latest) + " is older"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("(" + std::to_string(latest + 1) + ")"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(require_schema(older, latest));
  sqlite3* empty = nullptr;
  ASSERT_EQ(sqlite3_open(dir.file("empty.db").c_str(), &empty), SQLITE_OK);
  sqlite3_exec(empty, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(empty);
  EXPECT_NE(opening_error(dir.file("empty.db")).find("not a mission history"), std::string::npos);
  EXPECT_NE(opening_error(dir.file("gone.db")).find("gone.db"), std::string::npos);
}

}  // namespace
}  // namespace lf::storage
