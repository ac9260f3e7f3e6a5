// History pages for get_history: filters by robot, time range and kind; pages in a stable order
// that never overlap or skip rows, even while rows are appended between pages.
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "storage/mission_store.hpp"
#include "storage/storage_error.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

const std::array<std::string, 3> kRobots{"cf01", "cf02", "gr01"};

TelemetryRecord sample(const std::string& robot, TimeMs time_ms) {
  return {.robot = robot,
          .time_ms = time_ms,
          .position = {static_cast<double>(time_ms), 0, 1},
          .velocity = {0.1, 0, 0},
          .tracking_error = 0.01,
          .status = fleet::AgentStatus::tracking,
          .plan_id = 3};
}

EventKind kind_of(int i) {
  return i % 3 == 0 ? EventKind::collision
                    : (i % 3 == 1 ? EventKind::robot_lost : EventKind::robot_found);
}

class StorageHistory : public ::testing::Test {
 protected:
  // 3 robots x 40 samples, 10 ms apart, interleaved; several samples share a time stamp.
  void SetUp() override {
    for (int i = 0; i < 40; ++i) {
      for (const std::string& robot : kRobots) {
        ASSERT_EQ(store_.save_telemetry(sample(robot, 1000 + 10 * i)), TelemetryOutcome::queued);
      }
      store_.save_event({.time_ms = 1000 + 5 * (i / 2),  // pairs of events share a time
                         .kind = kind_of(i),
                         .robot = kRobots[static_cast<std::size_t>(i) % kRobots.size()],
                         .subject = "",
                         .message = std::string("event ").append(std::to_string(i)),
                         .detail = {{"i", i}}});
    }
    store_.flush();
  }

  template <typename T, typename Query>
  std::vector<T> all_pages(HistoryFilter filter, Query query, int* pages = nullptr) {
    std::vector<T> rows;
    int count = 0;
    while (true) {
      Page<T> page = query(filter);
      EXPECT_LE(static_cast<int>(page.items.size()), filter.limit);
      rows.insert(rows.end(), page.items.begin(), page.items.end());
      ++count;
      if (page.next_cursor.empty()) break;
      filter.cursor = page.next_cursor;
      if (count > 1000) break;
    }
    if (pages != nullptr) *pages = count;
    return rows;
  }

  std::vector<TelemetryRecord> telemetry_pages(const HistoryFilter& filter, int* pages = nullptr) {
    return all_pages<TelemetryRecord>(
        filter, [&](const HistoryFilter& f) { return store_.telemetry(f); }, pages);
  }

  test::ScratchDir dir_;
  MissionStore store_{
      {.path = dir_.file("fleet.db"), .telemetry_period = std::chrono::milliseconds(0)}};
};

TEST_F(StorageHistory, PagesCoverEveryRowOnceInOrder) {
  int pages = 0;
  const std::vector<TelemetryRecord> rows = telemetry_pages({.limit = 7}, &pages);
  ASSERT_EQ(rows.size(), 120u);
  EXPECT_EQ(pages, 18);  // 17 full pages and one of 1
  std::set<std::pair<std::string, TimeMs>> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_TRUE(seen.insert({rows[i].robot, rows[i].time_ms}).second) << "row repeated";
    if (i > 0) {
      EXPECT_LE(rows[i - 1].time_ms, rows[i].time_ms);
    }
  }
}

TEST_F(StorageHistory, AnExactMultipleOfThePageSizeEndsWithoutAnEmptyPage) {
  int pages = 0;
  EXPECT_EQ(telemetry_pages({.limit = 40}, &pages).size(), 120u);
  EXPECT_EQ(pages, 3);
}

TEST_F(StorageHistory, FiltersByRobotAndTimeRange) {
  const std::vector<TelemetryRecord> rows =
      telemetry_pages({.robot = "cf02", .from_ms = 1100, .to_ms = 1200, .limit = 3});
  ASSERT_EQ(rows.size(), 10u);  // 1100, 1110, ..., 1190
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].robot, "cf02");
    EXPECT_EQ(rows[i].time_ms, 1100 + 10 * static_cast<TimeMs>(i));
    EXPECT_EQ(rows[i].position.x(), static_cast<double>(rows[i].time_ms));
    EXPECT_EQ(rows[i].status, fleet::AgentStatus::tracking);
    EXPECT_EQ(rows[i].plan_id, 3u);
  }
  EXPECT_TRUE(telemetry_pages({.robot = "nobody"}).empty());
  // Several robots: any of them, in pages that still join up.
  const std::vector<TelemetryRecord> two =
      telemetry_pages({.robots = {"cf01", "gr01"}, .from_ms = 1100, .to_ms = 1200, .limit = 4});
  ASSERT_EQ(two.size(), 20u);
  for (const TelemetryRecord& row : two) EXPECT_NE(row.robot, "cf02");
}

TEST_F(StorageHistory, NewestFirstPagesGoBackInTime) {
  const std::vector<TelemetryRecord> rows =
      telemetry_pages({.robot = "gr01", .limit = 6, .newest_first = true});
  ASSERT_EQ(rows.size(), 40u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].time_ms, 1390 - 10 * static_cast<TimeMs>(i));
  }
}

TEST_F(StorageHistory, EventsFilterByKindAndShareTimesAcrossPageBoundaries) {
  const std::vector<EventRecord> all = all_pages<EventRecord>(
      {.limit = 3}, [&](const HistoryFilter& f) { return store_.events(f); });
  ASSERT_EQ(all.size(), 40u);
  std::set<std::int64_t> ids;
  for (const EventRecord& e : all) EXPECT_TRUE(ids.insert(e.event_id).second);
  EXPECT_EQ(all[7].message, "event 7");
  EXPECT_EQ(all[7].detail.at("i"), 7);

  const std::array<EventKind, 1> collisions{EventKind::collision};
  const std::vector<EventRecord> hits = all_pages<EventRecord>(
      {.limit = 4}, [&](const HistoryFilter& f) { return store_.events(f, collisions); });
  ASSERT_EQ(hits.size(), 14u);  // i = 0, 3, ..., 39
  for (const EventRecord& e : hits) EXPECT_EQ(e.kind, EventKind::collision);

  const std::vector<EventRecord> lost_cf02 =
      all_pages<EventRecord>({.robot = "cf02", .limit = 2}, [&](const HistoryFilter& f) {
        const std::array<EventKind, 1> lost{EventKind::robot_lost};
        return store_.events(f, lost);
      });
  for (const EventRecord& e : lost_cf02) {
    EXPECT_EQ(e.robot, "cf02");
    EXPECT_EQ(e.kind, EventKind::robot_lost);
  }
  EXPECT_EQ(lost_cf02.size(), 13u);  // i % 3 == 1: i = 1, 4, ..., 37 all belong to cf02
}

TEST_F(StorageHistory, RowsAppendedBetweenPagesAreNeitherRepeatedNorSkipped) {
  Page<TelemetryRecord> first = store_.telemetry({.robot = "cf01", .limit = 25});
  ASSERT_EQ(first.items.size(), 25u);
  // New rows after the first page: later ones and one with a time already paged past.
  store_.save_telemetry(sample("cf01", 5000));
  store_.save_telemetry(sample("cf01", 1000));
  store_.flush();
  const std::vector<TelemetryRecord> rest =
      telemetry_pages({.robot = "cf01", .limit = 25, .cursor = first.next_cursor});
  ASSERT_EQ(rest.size(), 16u);  // 15 left of the 40, then 5000; the late 1000 sorts before
  EXPECT_EQ(rest.front().time_ms, 1250);
  EXPECT_EQ(rest.back().time_ms, 5000);
}

TEST_F(StorageHistory, PlansPageByTimeAndIgnoreTheRobotFilter) {
  for (int i = 0; i < 12; ++i) {
    store_.save_plan({.plan_id = static_cast<std::uint64_t>(100 - i),  // ids against time order
                      .time_ms = 2000 + 100 * i,
                      .solve_time_ms = 12.5,
                      .cost = i % 4 == 0 ? std::nullopt : std::optional<double>(40.0 + i),
                      .robots = 8,
                      .status = i % 4 == 0 ? PlanStatus::timeout : PlanStatus::solved,
                      .reused = i % 2 == 1,
                      .reused_from_step = i % 2 == 1 ? 3 : -1,
                      .message = ""});
  }
  store_.flush();
  const std::vector<PlanRecord> plans =
      all_pages<PlanRecord>({.robot = "cf01", .from_ms = 2100, .limit = 5},
                            [&](const HistoryFilter& f) { return store_.plans(f); });
  ASSERT_EQ(plans.size(), 11u);
  EXPECT_EQ(plans[0].plan_id, 99u);
  EXPECT_EQ(plans[0].cost, 41.0);
  EXPECT_TRUE(plans[0].reused);
  EXPECT_EQ(plans[0].reused_from_step, 3);
  EXPECT_FALSE(plans[3].cost.has_value());
  EXPECT_EQ(plans[3].status, PlanStatus::timeout);
  EXPECT_EQ(plans[10].plan_id, 89u);
}

TEST_F(StorageHistory, PageSizeIsCappedAndCursorsAreChecked) {
  EXPECT_EQ(store_.telemetry({.limit = 1'000'000}).items.size(), 120u);  // capped, still all
  EXPECT_THROW(store_.telemetry({.limit = 0}), InvalidRecord);
  EXPECT_THROW(store_.telemetry({.from_ms = 10, .to_ms = 5}), InvalidRecord);

  const Page<TelemetryRecord> page = store_.telemetry({.limit = 5});
  ASSERT_FALSE(page.next_cursor.empty());
  try {
    store_.events({.cursor = page.next_cursor});
    FAIL() << "a telemetry cursor was accepted for events";
  } catch (const InvalidRecord& error) {
    EXPECT_EQ(error.field(), "history.cursor");
  }
  EXPECT_THROW(store_.telemetry({.cursor = page.next_cursor, .newest_first = true}), InvalidRecord);
  EXPECT_THROW(store_.telemetry({.cursor = "telemetry/a/12/x"}), InvalidRecord);
  EXPECT_THROW(store_.telemetry({.cursor = "garbage"}), InvalidRecord);
}

TEST(StorageHistoryLimits, TheMaximumPageSizeHolds) {
  test::ScratchDir dir;
  MissionStore store(
      {.path = dir.file("fleet.db"), .telemetry_period = std::chrono::milliseconds(0)});
  for (int i = 0; i < kMaxPageSize + 10; ++i) store.save_telemetry(sample("cf01", i));
  store.flush();
  const Page<TelemetryRecord> page = store.telemetry({.limit = kMaxPageSize * 5});
  EXPECT_EQ(page.items.size(), static_cast<std::size_t>(kMaxPageSize));
  EXPECT_FALSE(page.next_cursor.empty());
  EXPECT_EQ(store.telemetry({.limit = kMaxPageSize, .cursor = page.next_cursor}).items.size(), 10u);
}

}  // namespace
}  // namespace lf::storage
