// Crash safety: a child process writes through MissionStore and is killed with SIGKILL (no
// destructors, no clean close); the parent reopens the file and restores pending goals and live
// obstacles. Also a kill in the middle of continuous writing leaves a consistent database.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "storage/database.hpp"
#include "storage/mission_store.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

using namespace std::chrono_literals;

constexpr TimeMs kNow = 1'700'000'000'000;

GoalRecord goal(const std::string& id, GoalState state, TimeMs updated,
                const std::string& reason = "") {
  return {.goal_id = id,
          .robot = "cf01",
          .position = {1, 2, 1},
          .state = state,
          .created_ms = kNow - 60'000,
          .updated_ms = updated,
          .reason = reason};
}

// The goals and obstacles of the first test, as the server would have reported them.
void write_fleet_state(MissionStore& store) {
  store.save_goal(goal("queued", GoalState::queued, kNow - 50'000));
  for (const char* id : {"active", "reached", "cancelled", "failed"}) {
    store.save_goal(goal(id, GoalState::queued, kNow - 50'000));
    store.save_goal(goal(id, GoalState::active, kNow - 40'000));
  }
  store.save_goal(goal("reached", GoalState::reached, kNow - 30'000));
  store.save_goal(goal("cancelled", GoalState::cancelled, kNow - 30'000, "client"));
  store.save_goal(goal("failed", GoalState::failed, kNow - 30'000, "unreachable"));

  store.save_obstacle({.obstacle_id = "wall",
                       .shape = BoxShape{.min = {0, 0, 0}, .max = {0.2, 4, 2}},
                       .velocity = std::nullopt,
                       .expires_ms = std::nullopt,
                       .updated_ms = kNow - 50'000});
  store.save_obstacle(
      {.obstacle_id = "person",
       .shape = CylinderShape{.center = {2, 2}, .radius = 0.3, .z_min = 0, .z_max = 1.8},
       .velocity = Eigen::Vector3d(0.4, 0, 0),
       .expires_ms = kNow + 3'600'000,
       .updated_ms = kNow - 1'000});
  store.save_obstacle({.obstacle_id = "expired",
                       .shape = SphereShape{.center = {3, 3, 1}, .radius = 0.5},
                       .velocity = std::nullopt,
                       .expires_ms = kNow - 1'000,
                       .updated_ms = kNow - 20'000});
  store.save_obstacle({.obstacle_id = "gone",
                       .shape = SphereShape{.center = {4, 4, 1}, .radius = 0.5},
                       .velocity = std::nullopt,
                       .expires_ms = std::nullopt,
                       .updated_ms = kNow - 20'000});
  store.remove_obstacle({.obstacle_id = "gone", .time_ms = kNow - 10'000});
}

// The child's side: never returns (exits or waits to be killed).
[[noreturn]] void child(const std::filesystem::path& path, int ready, bool keep_writing) {
  try {
    MissionStore store(
        {.path = path, .writer = {.queue_capacity = 4096, .max_batch = 64, .flush_interval = 1ms}});
    write_fleet_state(store);
    store.flush();  // committed: must survive the kill
    const char byte = 'r';
    if (write(ready, &byte, 1) != 1) _exit(3);
    for (int i = 0; keep_writing; ++i) {
      const std::string id = std::string("loop-").append(std::to_string(i));
      store.save_goal(goal(id, GoalState::queued, kNow + i));
      store.save_goal(goal(id, GoalState::active, kNow + i));
      if (i % 2 == 0) store.save_goal(goal(id, GoalState::reached, kNow + i));
      if (i % 64 == 0) std::this_thread::sleep_for(100us);
    }
    while (true) pause();
  } catch (...) {
    _exit(2);
  }
}

// Forks the writer, waits until it has flushed, lets it run `extra` longer, then SIGKILLs it.
// Returns true when the child was killed by the signal (not exited on its own).
bool run_and_kill_writer(const std::filesystem::path& path, bool keep_writing,
                         std::chrono::milliseconds extra) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) return false;
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    close(pipe_ends[0]);
    child(path, pipe_ends[1], keep_writing);
  }
  close(pipe_ends[1]);
  pollfd ready{.fd = pipe_ends[0], .events = POLLIN, .revents = 0};
  const bool flushed = poll(&ready, 1, 30'000) == 1 && (ready.revents & POLLIN) != 0;
  char byte = 0;
  const bool got_byte = flushed && read(pipe_ends[0], &byte, 1) == 1;
  close(pipe_ends[0]);
  std::this_thread::sleep_for(extra);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return got_byte && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

std::set<std::string> ids_of(const RestoredState& state) {
  std::set<std::string> ids;
  for (const GoalRecord& g : state.pending_goals) ids.insert(g.goal_id);
  for (const ObstacleRecord& o : state.live_obstacles) ids.insert(o.obstacle_id);
  return ids;
}

std::string single_text(Database& db, const std::string& sql) {
  Statement statement = db.prepare(sql);
  return statement.step() ? statement.text(0) : "";
}

TEST(StorageCrash, AfterKillNineTheFlushedFleetStateIsRestored) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  ASSERT_TRUE(run_and_kill_writer(path, false, 0ms));

  MissionStore store({.path = path});
  const RestoredState restored = store.restore(kNow);
  EXPECT_EQ(ids_of(restored), (std::set<std::string>{"queued", "active", "wall", "person"}));
  ASSERT_EQ(restored.pending_goals.size(), 2u);
  for (const GoalRecord& g : restored.pending_goals) {
    EXPECT_EQ(g.state, g.goal_id == "active" ? GoalState::active : GoalState::queued);
  }
  for (const ObstacleRecord& o : restored.live_obstacles) {
    if (o.obstacle_id != "person") continue;
    EXPECT_EQ(o.velocity, Eigen::Vector3d(0.4, 0, 0));
    EXPECT_EQ(o.expires_ms, kNow + 3'600'000);
  }
  const Page<GoalTransition> failed =
      store.goal_transitions({.robot = "cf01", .from_ms = kNow - 30'000, .to_ms = kNow});
  EXPECT_EQ(failed.items.size(), 3u);  // reached, cancelled, failed
}

TEST(StorageCrash, AKillDuringContinuousWritesLeavesAConsistentDatabase) {
  test::ScratchDir dir;
  const auto path = dir.file("fleet.db");
  ASSERT_TRUE(run_and_kill_writer(path, true, 150ms));

  {
    Database db(path);
    EXPECT_EQ(single_text(db, "PRAGMA integrity_check"), "ok");
    // A goal's row and its transitions are written in one transaction: never one without the
    // other, whatever the kill interrupted.
    EXPECT_EQ(single_text(db,
                          "SELECT COUNT(*) FROM goals g WHERE g.state IS NOT (SELECT to_state FROM "
                          "goal_transitions t WHERE t.goal_id = g.goal_id ORDER BY seq DESC "
                          "LIMIT 1)"),
              "0");
    EXPECT_NE(single_text(db, "SELECT COUNT(*) FROM goals WHERE goal_id LIKE 'loop-%'"), "0");
  }
  MissionStore store({.path = path});
  const RestoredState restored = store.restore(kNow);
  EXPECT_TRUE(ids_of(restored).count("queued"));
  EXPECT_TRUE(ids_of(restored).count("person"));
  for (const GoalRecord& g : restored.pending_goals) EXPECT_TRUE(is_pending(g.state));
}

}  // namespace
}  // namespace lf::storage
