// The versioned schema: migrating a new file, reopening without changes, refusing a newer file or
// a file that is not a database, and a failed migration leaving the file as it was.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <string>

#include "storage/database.hpp"
#include "storage/mission_store.hpp"
#include "storage/schema_migrations.hpp"
#include "storage/storage_error.hpp"
#include "storage/transaction.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

std::int64_t count_rows(Database& db, const std::string& table) {
  Statement statement = db.prepare(std::string("SELECT COUNT(*) FROM ").append(table));
  return statement.step() ? statement.int64(0) : -1;
}

bool has_table(Database& db, const std::string& name) {
  Statement statement = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  statement.bind(1, name);
  return statement.step();
}

std::string pragma_text(Database& db, const std::string& pragma) {
  Statement statement = db.prepare(std::string("PRAGMA ").append(pragma));
  return statement.step() ? statement.text(0) : "";
}

TEST(StorageSchema, MigratesAnEmptyFileToTheLatestVersion) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  EXPECT_EQ(schema_version(db), 0);
  EXPECT_EQ(apply_migrations(db), latest_schema_version());
  EXPECT_EQ(schema_version(db), latest_schema_version());
  for (const char* table :
       {"goals", "goal_transitions", "plans", "events", "obstacles", "telemetry"}) {
    EXPECT_TRUE(has_table(db, table)) << table;
  }
  EXPECT_EQ(count_rows(db, "schema_migrations"), latest_schema_version());
}

TEST(StorageSchema, ConnectionsUseWalNormalSyncAndForeignKeys) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  EXPECT_EQ(pragma_text(db, "journal_mode"), "wal");
  EXPECT_EQ(db.pragma_int("synchronous"), 1);  // NORMAL
  EXPECT_EQ(db.pragma_int("foreign_keys"), 1);
  EXPECT_EQ(db.pragma_int("busy_timeout"), 5000);
}

TEST(StorageSchema, ReopeningIsIdempotentAndKeepsTheData) {
  test::ScratchDir dir;
  const MissionStoreOptions options{.path = dir.file("fleet.db")};
  {
    MissionStore store(options);
    ASSERT_TRUE(
        store.save_goal({.goal_id = "g1", .robot = "cf01", .created_ms = 10, .updated_ms = 10}));
  }
  for (int reopen = 0; reopen < 2; ++reopen) {
    MissionStore store(options);
    EXPECT_EQ(store.restore(20).pending_goals.size(), 1u);
  }
  Database db(options.path);
  EXPECT_EQ(apply_migrations(db), latest_schema_version());
  EXPECT_EQ(count_rows(db, "schema_migrations"), latest_schema_version());
  EXPECT_EQ(count_rows(db, "goal_transitions"), 1);
}

TEST(StorageSchema, RefusesADatabaseWithANewerSchema) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  const int newer = latest_schema_version() + 3;
  {
    Database db(path);
    apply_migrations(db);
    db.execute(std::string("PRAGMA user_version = ").append(std::to_string(newer)));
  }
  try {
    MissionStore store({.path = path});
    FAIL() << "opened a database with a newer schema";
  } catch (const SchemaTooNew& error) {
    EXPECT_EQ(error.found_version(), newer);
    EXPECT_EQ(error.supported_version(), latest_schema_version());
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(std::string("schema version ").append(std::to_string(newer))),
              std::string::npos)
        << message;
  }
  Database db(path);
  EXPECT_EQ(schema_version(db), newer);  // left as it was
}

TEST(StorageSchema, AFileThatIsNotADatabaseIsAClearError) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  {
    std::ofstream garbage(path);
    for (int i = 0; i < 200; ++i) garbage << "this is not an SQLite database, line " << i << "\n";
  }
  try {
    MissionStore store({.path = path});
    FAIL() << "opened a text file as a database";
  } catch (const NotADatabase& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("not an SQLite database"), std::string::npos) << message;
  }
}

TEST(StorageSchema, ACorruptDatabaseIsAClearError) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  {
    MissionStore store({.path = path});
    store.save_goal({.goal_id = "g", .robot = "cf01", .created_ms = 1, .updated_ms = 1});
  }  // the last connection to close checkpoints the WAL into the file
  {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(100);  // past the 100-byte header: the schema page
    for (int i = 100; i < 4096; ++i) file.put(static_cast<char>(0xA5));
  }
  try {
    MissionStore store({.path = path});
    store.restore(10);
    FAIL() << "a corrupt database was read";
  } catch (const NotADatabase& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("corrupt"), std::string::npos) << message;
  }
}

TEST(StorageSchema, AFailedMigrationLeavesTheFileAsItWas) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  const std::array<Migration, 2> migrations{{
      {1, "a table", "CREATE TABLE first (x INTEGER)"},
      {2, "broken", "CREATE TABLE second (x INTEGER); INSERT INTO nowhere VALUES (1)"},
  }};
  EXPECT_THROW(apply_migrations(db, migrations), StorageError);
  EXPECT_EQ(schema_version(db), 0);
  EXPECT_FALSE(has_table(db, "first"));
  EXPECT_FALSE(has_table(db, "second"));
}

TEST(StorageSchema, MigrationsApplyInOrderFromTheStoredVersion) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  const std::array<Migration, 3> migrations{{
      {1, "first", "CREATE TABLE first (x INTEGER); INSERT INTO first VALUES (1)"},
      {2, "second", "CREATE TABLE second (x INTEGER)"},
      {3, "third", "INSERT INTO second SELECT x + 1 FROM first"},
  }};
  EXPECT_EQ(apply_migrations(db, std::span(migrations).first(1)), 1);
  db.execute("INSERT INTO first VALUES (10)");
  EXPECT_EQ(apply_migrations(db, migrations), 3);
  EXPECT_EQ(count_rows(db, "second"), 2);  // the third ran after the first's data was there
  EXPECT_EQ(count_rows(db, "schema_migrations"), 3);
  EXPECT_EQ(apply_migrations(db, migrations), 3);
  EXPECT_EQ(count_rows(db, "second"), 2);
}

TEST(StorageSchema, MigrationListsMustBeNumberedInOrder) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  const std::array<Migration, 2> gap{{{1, "a", "SELECT 1"}, {3, "c", "SELECT 1"}}};
  EXPECT_THROW(apply_migrations(db, gap), std::logic_error);
  EXPECT_EQ(schema_version(db), 0);
}

TEST(StorageSchema, TransactionsRollBackWhenLeftUncommitted) {
  test::ScratchDir dir;
  Database db(dir.file("fleet.db"));
  db.execute("CREATE TABLE t (x INTEGER)");
  {
    Transaction transaction(db);
    db.execute("INSERT INTO t VALUES (1)");
  }
  EXPECT_EQ(count_rows(db, "t"), 0);
  {
    Transaction transaction(db);
    db.execute("INSERT INTO t VALUES (1)");
    transaction.commit();
  }
  EXPECT_EQ(count_rows(db, "t"), 1);
}

}  // namespace
}  // namespace lf::storage
