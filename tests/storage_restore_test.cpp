// What a restarted server reads back: pending goals (queued and active), live obstacles (not
// removed, not expired) with their shapes and velocities, and the last plan id.
#include <gtest/gtest.h>

#include <string>

#include "storage/database.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

ObstacleRecord sphere(const std::string& id, TimeMs updated, std::optional<TimeMs> expires = {}) {
  return {.obstacle_id = id,
          .shape = SphereShape{.center = {1, 2, 3}, .radius = 0.5},
          .velocity = std::nullopt,
          .expires_ms = expires,
          .updated_ms = updated};
}

TEST(StorageRestore, PendingGoalsComeBackOldestFirst) {
  test::ScratchDir dir;
  const MissionStoreOptions options{.path = dir.file("fleet.db")};
  {
    MissionStore store(options);
    store.save_goal({.goal_id = "late", .robot = "cf02", .created_ms = 300, .updated_ms = 300});
    store.save_goal({.goal_id = "early",
                     .robot = "cf01",
                     .position = {1, 1, 1},
                     .state = GoalState::active,
                     .created_ms = 100,
                     .updated_ms = 200});
    for (const GoalState done : {GoalState::reached, GoalState::cancelled, GoalState::failed}) {
      store.save_goal({.goal_id = std::string("done-").append(to_string(done)),
                       .robot = "cf03",
                       .state = done,
                       .created_ms = 50,
                       .updated_ms = 60});
    }
    store.save_plan({.plan_id = 41, .time_ms = 10, .robots = 3, .status = PlanStatus::solved});
    store.save_plan({.plan_id = 7, .time_ms = 20, .robots = 3, .status = PlanStatus::timeout});
  }
  MissionStore store(options);
  const RestoredState restored = store.restore(1000);
  ASSERT_EQ(restored.pending_goals.size(), 2u);
  EXPECT_EQ(restored.pending_goals[0].goal_id, "early");
  EXPECT_EQ(restored.pending_goals[0].state, GoalState::active);
  EXPECT_EQ(restored.pending_goals[0].position, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(restored.pending_goals[1].goal_id, "late");
  EXPECT_EQ(restored.last_plan_id, 41u);
}

// Servers before issue 26 sent their reflex's dashes with plan ids of their own that only their
// evasion events record. Such a history, written by an old server (the rows as it wrote them),
// still opens and restores, numbering goes on after the dashes, and the events read back.
TEST(StorageRestore, AnOlderHistoryWithTheReflexsEvasionEventsStillRestores) {
  test::ScratchDir dir;
  const MissionStoreOptions options{.path = dir.file("fleet.db")};
  {
    MissionStore store(options);
    store.save_plan({.plan_id = 41, .time_ms = 10, .robots = 3, .status = PlanStatus::solved});
    store.save_event({.time_ms = 30,
                      .kind = EventKind::failure,
                      .message = "not a dash",
                      .detail = {{"plan_id", 99}}});
  }
  {
    Database old_server(options.path);
    old_server.execute(
        "INSERT INTO events (time_ms, kind, robot, subject, message, detail) VALUES (20, "
        "'evasion', 'cf01', 'person', 'dash from person: gap -0.10 m on its path, 0.20 m on the "
        "dash', '{\"plan_id\":43,\"gap_before\":-0.1,\"gap_after\":0.2}')");
  }
  MissionStore store(options);
  EXPECT_EQ(store.restore(1000).last_plan_id, 43u);
  const Page<EventRecord> events = store.events({});
  ASSERT_EQ(events.items.size(), 2u);
  EXPECT_EQ(events.items[0].kind, EventKind::evasion);
  EXPECT_STREQ(to_string(events.items[0].kind), "evasion");
  EXPECT_EQ(events.items[0].robot, "cf01");
  EXPECT_EQ(events.items[0].detail["plan_id"], 43);
  EXPECT_EQ(events.items[1].kind, EventKind::failure);
}

TEST(StorageRestore, LiveObstaclesExcludeRemovedAndExpiredOnes) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db")});
  store.save_obstacle(sphere("static", 100));
  store.save_obstacle(sphere("ttl-future", 100, 5000));
  store.save_obstacle(sphere("ttl-past", 100, 900));
  store.save_obstacle(sphere("removed", 100));
  store.remove_obstacle({.obstacle_id = "removed", .time_ms = 200});
  store.save_obstacle(sphere("revived", 100));
  store.remove_obstacle({.obstacle_id = "revived", .time_ms = 200});
  store.save_obstacle(sphere("revived", 300));
  store.flush();

  const RestoredState restored = store.restore(1000);
  std::vector<std::string> ids;
  for (const ObstacleRecord& o : restored.live_obstacles) ids.push_back(o.obstacle_id);
  EXPECT_EQ(ids, (std::vector<std::string>{"static", "ttl-future", "revived"}));
  EXPECT_TRUE(store.restore(5000).live_obstacles.size() == 2u);  // expires_ms is exclusive
}

TEST(StorageRestore, ObstacleShapesAndVelocitiesRoundTrip) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db")});
  store.save_obstacle(
      {.obstacle_id = "person",
       .shape = CylinderShape{.center = {1.5, -2}, .radius = 0.3, .z_min = 0, .z_max = 1.8},
       .velocity = Eigen::Vector3d(0.5, -0.25, 0),
       .expires_ms = 9000,
       .updated_ms = 1234});
  store.save_obstacle({.obstacle_id = "crate",
                       .shape = BoxShape{.min = {0, 0, 0}, .max = {1, 2, 0.5}},
                       .velocity = std::nullopt,
                       .expires_ms = std::nullopt,
                       .updated_ms = 1000});
  store.save_obstacle({.obstacle_id = "balloon",
                       .shape = SphereShape{.center = {3, 3, 2}, .radius = 0.4},
                       .velocity = Eigen::Vector3d(0, 0, 0.1),
                       .expires_ms = std::nullopt,
                       .updated_ms = 1100});
  store.flush();

  const RestoredState restored = store.restore(2000);
  ASSERT_EQ(restored.live_obstacles.size(), 3u);
  const ObstacleRecord& person = restored.live_obstacles[0];
  ASSERT_TRUE(std::holds_alternative<CylinderShape>(person.shape));
  const auto& cylinder = std::get<CylinderShape>(person.shape);
  EXPECT_EQ(cylinder.center, Eigen::Vector2d(1.5, -2));
  EXPECT_EQ(cylinder.radius, 0.3);
  EXPECT_EQ(cylinder.z_max, 1.8);
  EXPECT_EQ(person.velocity, Eigen::Vector3d(0.5, -0.25, 0));
  EXPECT_EQ(person.expires_ms, 9000);
  EXPECT_EQ(person.updated_ms, 1234);

  const ObstacleRecord& crate = restored.live_obstacles[1];
  ASSERT_TRUE(std::holds_alternative<BoxShape>(crate.shape));
  EXPECT_EQ(std::get<BoxShape>(crate.shape).max, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_FALSE(crate.velocity.has_value());
  EXPECT_FALSE(crate.expires_ms.has_value());

  const ObstacleRecord& balloon = restored.live_obstacles[2];
  ASSERT_TRUE(std::holds_alternative<SphereShape>(balloon.shape));
  EXPECT_EQ(std::get<SphereShape>(balloon.shape).radius, 0.4);
}

TEST(StorageRestore, AnEmptyDatabaseRestoresNothing) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db")});
  const RestoredState restored = store.restore(unix_ms_now());
  EXPECT_TRUE(restored.pending_goals.empty());
  EXPECT_TRUE(restored.live_obstacles.empty());
  EXPECT_FALSE(restored.last_plan_id.has_value());
}

}  // namespace
}  // namespace lf::storage
