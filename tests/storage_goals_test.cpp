// The goal lifecycle on disk: every transition recorded with its time and reason, queryable by
// goal, robot and target state; the goal row keeps its creation time.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "storage/mission_store.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

GoalRecord goal(const std::string& id, const std::string& robot, GoalState state, TimeMs created,
                TimeMs updated, const std::string& reason = "") {
  return {.goal_id = id,
          .robot = robot,
          .position = {1.0, 2.0, 0.5},
          .state = state,
          .created_ms = created,
          .updated_ms = updated,
          .reason = reason};
}

std::vector<GoalTransition> transitions_of(MissionStore& store, const std::string& goal_id) {
  std::vector<GoalTransition> found;
  for (const GoalTransition& t : store.goal_transitions({.limit = kMaxPageSize}).items) {
    if (t.goal_id == goal_id) found.push_back(t);
  }
  return found;
}

class StorageGoals : public ::testing::Test {
 protected:
  test::ScratchDir dir_;
  MissionStore store_{{.path = dir_.file("fleet.db")}};
};

TEST_F(StorageGoals, EveryTransitionIsRecordedWithItsTime) {
  ASSERT_TRUE(store_.save_goal(goal("g1", "cf01", GoalState::queued, 1000, 1000)));
  ASSERT_TRUE(store_.save_goal(goal("g1", "cf01", GoalState::active, 1000, 1500)));
  ASSERT_TRUE(store_.save_goal(goal("g1", "cf01", GoalState::reached, 1000, 4200)));
  store_.flush();

  const std::vector<GoalTransition> steps = transitions_of(store_, "g1");
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_FALSE(steps[0].from.has_value());
  EXPECT_EQ(steps[0].to, GoalState::queued);
  EXPECT_EQ(steps[0].time_ms, 1000);
  EXPECT_EQ(steps[1].from, GoalState::queued);
  EXPECT_EQ(steps[1].to, GoalState::active);
  EXPECT_EQ(steps[1].time_ms, 1500);
  EXPECT_EQ(steps[2].from, GoalState::active);
  EXPECT_EQ(steps[2].to, GoalState::reached);
  EXPECT_EQ(steps[2].time_ms, 4200);
  EXPECT_LT(steps[0].seq, steps[1].seq);
  EXPECT_LT(steps[1].seq, steps[2].seq);

  const Page<GoalRecord> rows = store_.goals({});
  ASSERT_EQ(rows.items.size(), 1u);
  EXPECT_EQ(rows.items[0].state, GoalState::reached);
  EXPECT_EQ(rows.items[0].created_ms, 1000);
  EXPECT_EQ(rows.items[0].updated_ms, 4200);
  EXPECT_EQ(rows.items[0].position, Eigen::Vector3d(1.0, 2.0, 0.5));
}

TEST_F(StorageGoals, CancelledAndFailedKeepTheirReasons) {
  store_.save_goal(goal("g1", "cf01", GoalState::queued, 100, 100));
  store_.save_goal(goal("g1", "cf01", GoalState::cancelled, 100, 300, "cancelled by client"));
  store_.save_goal(goal("g2", "cf02", GoalState::queued, 110, 110));
  store_.save_goal(goal("g2", "cf02", GoalState::active, 110, 120));
  store_.save_goal(goal("g2", "cf02", GoalState::failed, 110, 400, "unreachable"));
  store_.flush();

  const std::vector<GoalTransition> g1 = transitions_of(store_, "g1");
  ASSERT_EQ(g1.size(), 2u);
  EXPECT_EQ(g1[1].to, GoalState::cancelled);
  EXPECT_EQ(g1[1].reason, "cancelled by client");
  const std::vector<GoalTransition> g2 = transitions_of(store_, "g2");
  ASSERT_EQ(g2.size(), 3u);
  EXPECT_EQ(g2[2].from, GoalState::active);
  EXPECT_EQ(g2[2].to, GoalState::failed);
  EXPECT_EQ(g2[2].reason, "unreachable");
  EXPECT_EQ(g2[2].time_ms, 400);
}

TEST_F(StorageGoals, SavingInTheSameStateUpdatesWithoutATransition) {
  GoalRecord g = goal("g1", "cf01", GoalState::queued, 100, 100);
  store_.save_goal(g);
  g.position = {5, 5, 1};
  g.updated_ms = 200;
  store_.save_goal(g);
  store_.flush();
  EXPECT_EQ(transitions_of(store_, "g1").size(), 1u);
  const Page<GoalRecord> rows = store_.goals({});
  ASSERT_EQ(rows.items.size(), 1u);
  EXPECT_EQ(rows.items[0].position, Eigen::Vector3d(5, 5, 1));
  EXPECT_EQ(rows.items[0].updated_ms, 200);
}

TEST_F(StorageGoals, TransitionsAreQueryableByRobotTimeAndState) {
  store_.save_goal(goal("a", "cf01", GoalState::queued, 100, 100));
  store_.save_goal(goal("b", "cf02", GoalState::queued, 150, 150));
  store_.save_goal(goal("a", "cf01", GoalState::active, 100, 200));
  store_.save_goal(goal("b", "cf02", GoalState::active, 150, 250));
  store_.save_goal(goal("a", "cf01", GoalState::reached, 100, 300));
  store_.flush();

  const Page<GoalTransition> cf01 = store_.goal_transitions({.robot = "cf01"});
  ASSERT_EQ(cf01.items.size(), 3u);
  for (const GoalTransition& t : cf01.items) EXPECT_EQ(t.robot, "cf01");

  const Page<GoalTransition> window = store_.goal_transitions({.from_ms = 150, .to_ms = 300});
  ASSERT_EQ(window.items.size(), 3u);  // b queued, a active, b active; 300 is excluded
  EXPECT_EQ(window.items[0].time_ms, 150);
  EXPECT_EQ(window.items[2].time_ms, 250);

  const std::array<GoalState, 1> active{GoalState::active};
  const Page<GoalTransition> activations = store_.goal_transitions({}, active);
  ASSERT_EQ(activations.items.size(), 2u);

  const std::array<GoalState, 2> pending{GoalState::queued, GoalState::active};
  const Page<GoalRecord> open = store_.goals({}, pending);
  ASSERT_EQ(open.items.size(), 1u);
  EXPECT_EQ(open.items[0].goal_id, "b");
}

TEST_F(StorageGoals, ReassigningAGoalRecordsTheNewRobot) {
  store_.save_goal(goal("g", "", GoalState::queued, 100, 100));  // not assigned yet
  store_.save_goal(goal("g", "cf03", GoalState::active, 100, 140));
  store_.flush();
  const std::vector<GoalTransition> steps = transitions_of(store_, "g");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].robot, "");
  EXPECT_EQ(steps[1].robot, "cf03");
  EXPECT_EQ(store_.goals({.robot = "cf03"}).items.size(), 1u);
}

}  // namespace
}  // namespace lf::storage
