// The dedicated writer: a full queue refuses and counts (never blocks), whatever it accepted is on
// disk after flush() or shutdown, a write SQLite refuses does not take its batch down, and the
// sustained insert rate (printed, not asserted).
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <string>

#include "storage/batch_writer.hpp"
#include "storage/mission_store.hpp"
#include "storage/schema_migrations.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

using namespace std::chrono_literals;

Database migrated(const std::filesystem::path& path) {
  Database db(path);
  apply_migrations(db);
  return db;
}

std::int64_t rows_on_disk(const std::filesystem::path& path, const std::string& table) {
  Database db(path, {.query_only = true, .create = false});
  Statement statement = db.prepare(std::string("SELECT COUNT(*) FROM ").append(table));
  return statement.step() ? statement.int64(0) : -1;
}

EventRecord event(int i) {
  return {.time_ms = 1000 + i,
          .kind = EventKind::failure,
          .robot = "cf01",
          .subject = "",
          .message = std::string("burst ").append(std::to_string(i)),
          .detail = nullptr};
}

TelemetryRecord telemetry(int i) {
  return {.robot = std::string("cf").append(std::to_string(i % 16)),
          .time_ms = 1'700'000'000'000 + i,
          .position = {0.001 * i, 1, 2},
          .velocity = {0, 0, 0},
          .tracking_error = 0.02,
          .status = fleet::AgentStatus::tracking,
          .plan_id = 1};
}

TEST(StorageBatchWriter, AFullQueueRefusesAndCountsInsteadOfBlocking) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  // The thread only wakes on flush(): the queue fills up deterministically.
  BatchWriter writer(migrated(path),
                     {.queue_capacity = 16, .max_batch = 1000, .flush_interval = 1h});
  int accepted = 0;
  int refused = 0;
  for (int i = 0; i < 100; ++i) (writer.enqueue(event(i)) ? accepted : refused)++;
  EXPECT_EQ(accepted, 16);
  EXPECT_EQ(refused, 84);
  WriterStats stats = writer.stats();
  EXPECT_EQ(stats.accepted, 16u);
  EXPECT_EQ(stats.dropped, 84u);
  EXPECT_EQ(stats.queued, 16u);
  EXPECT_EQ(stats.max_queued, 16u);

  writer.flush();
  stats = writer.stats();
  EXPECT_EQ(stats.written, 16u);
  EXPECT_EQ(stats.failed, 0u);
  EXPECT_EQ(stats.queued, 0u);
  EXPECT_EQ(rows_on_disk(path, "events"), 16);
  EXPECT_TRUE(writer.enqueue(event(200)));  // room again
}

TEST(StorageBatchWriter, ABurstThroughTheStoreReportsDropsAndKeepsWhatItAccepted) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  std::uint64_t accepted = 0;
  bool refused_once = false;
  {
    MissionStore store(
        {.path = path, .writer = {.queue_capacity = 64, .max_batch = 32, .flush_interval = 5ms}});
    for (int i = 0; i < 20'000; ++i) {
      if (store.save_event(event(i))) {
        ++accepted;
      } else {
        refused_once = true;
      }
    }
    store.flush();
    const WriterStats stats = store.writer_stats();
    EXPECT_TRUE(refused_once);
    EXPECT_GT(stats.dropped, 0u);
    EXPECT_EQ(stats.accepted, accepted);
    EXPECT_EQ(stats.accepted + stats.dropped, 20'000u);
    EXPECT_EQ(stats.written, accepted);
    EXPECT_LE(stats.max_queued, 64u);
    EXPECT_EQ(rows_on_disk(path, "events"), static_cast<std::int64_t>(accepted));
  }
  EXPECT_EQ(rows_on_disk(path, "events"), static_cast<std::int64_t>(accepted));
}

TEST(StorageBatchWriter, ShutdownDrainsTheQueue) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  {
    BatchWriter writer(migrated(path),
                       {.queue_capacity = 5000, .max_batch = 100, .flush_interval = 1h});
    for (int i = 0; i < 3000; ++i) ASSERT_TRUE(writer.enqueue(event(i)));
  }
  EXPECT_EQ(rows_on_disk(path, "events"), 3000);
}

TEST(StorageBatchWriter, TheIntervalCommitsWithoutAFlush) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  BatchWriter writer(migrated(path), {.flush_interval = 10ms});
  ASSERT_TRUE(writer.enqueue(event(1)));
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (writer.stats().written == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_EQ(writer.stats().written, 1u);
  EXPECT_EQ(writer.stats().batches, 1u);
}

TEST(StorageBatchWriter, AWriteSqliteRefusesDoesNotTakeItsBatchDown) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  BatchWriter writer(migrated(path), {.flush_interval = 1h});
  // Unvalidated on purpose (MissionStore would refuse it): NaN is stored as NULL, which the NOT
  // NULL constraint on goals.x refuses.
  GoalRecord bad{.goal_id = "bad", .robot = "cf01", .created_ms = 1, .updated_ms = 1};
  bad.position.x() = std::nan("");
  ASSERT_TRUE(writer.enqueue(event(1)));
  ASSERT_TRUE(writer.enqueue(bad));
  ASSERT_TRUE(writer.enqueue(event(2)));
  writer.flush();
  const WriterStats stats = writer.stats();
  EXPECT_EQ(stats.written, 2u);
  EXPECT_EQ(stats.failed, 1u);
  EXPECT_NE(stats.last_error.find("NOT NULL"), std::string::npos) << stats.last_error;
  EXPECT_EQ(rows_on_disk(path, "events"), 2);
  EXPECT_EQ(rows_on_disk(path, "goals"), 0);
}

TEST(StorageBatchWriter, MeasuresTheSustainedInsertRate) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  constexpr int kRows = 200'000;
  BatchWriter writer(migrated(path), {.queue_capacity = kRows, .max_batch = 512});
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRows; ++i) ASSERT_TRUE(writer.enqueue(telemetry(i)));
  const auto queued = std::chrono::steady_clock::now();
  writer.flush();
  const auto done = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(done - start).count();
  const double enqueue_us =
      std::chrono::duration<double, std::micro>(queued - start).count() / kRows;
  std::cout << "[ storage  ] batch writer: " << kRows << " telemetry rows in " << seconds
            << " s = " << static_cast<long>(kRows / seconds) << " inserts/s; enqueue " << enqueue_us
            << " us each; " << writer.stats().batches << " transactions\n";
  RecordProperty("inserts_per_second", static_cast<int>(kRows / seconds));
  EXPECT_EQ(writer.stats().written, static_cast<std::uint64_t>(kRows));
  EXPECT_EQ(rows_on_disk(path, "telemetry"), kRows);

  // Goals cost more: a lookup, an upsert and a transition row per save.
  constexpr int kGoals = 50'000;
  const auto goals_start = std::chrono::steady_clock::now();
  for (int i = 0; i < kGoals; ++i) {
    ASSERT_TRUE(
        writer.enqueue(GoalRecord{.goal_id = std::string("g").append(std::to_string(i / 2)),
                                  .robot = "cf01",
                                  .state = i % 2 == 0 ? GoalState::queued : GoalState::active,
                                  .created_ms = 1,
                                  .updated_ms = 1 + i}));
  }
  writer.flush();
  const double goal_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - goals_start).count();
  std::cout << "[ storage  ] batch writer: " << kGoals << " goal saves in " << goal_seconds
            << " s = " << static_cast<long>(kGoals / goal_seconds) << " saves/s\n";
  EXPECT_EQ(rows_on_disk(path, "goal_transitions"), kGoals);
}

}  // namespace
}  // namespace lf::storage
