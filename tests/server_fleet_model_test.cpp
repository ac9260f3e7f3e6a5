// The server's fleet model and replanning loop without the network: goal lifecycle (asynchronous
// and synchronous), lost robots, obstacle lifetimes, and plans, holds and kept plans.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <thread>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/validator/validator.hpp"
#include "server/fleet_model.hpp"
#include "server/planning_loop.hpp"
#include "server/planning_problem.hpp"
#include "tests/support/instances.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

using server::FleetModel;
using server::GoalState;

std::vector<server::RobotRecord> robots(int n) {
  std::vector<server::RobotRecord> records;
  for (int i = 0; i < n; ++i) {
    server::RobotRecord record;
    record.id = agent_name(i);
    records.push_back(std::move(record));
  }
  return records;
}

fleet::RobotState state_at(const std::string& robot, Vec3 position) {
  fleet::RobotState state;
  state.robot = robot;
  state.position = position;
  return state;
}

// A person at (3, 3) with `velocity`, as the API reports one.
server::ReportedObstacle person_walking(Vec3 velocity) {
  server::ReportedObstacle person;
  person.id = "person";
  person.shape = planner::CylinderObstacle{planner::Vec2(3, 3), 0.25, 0, 1.8};
  person.velocity = velocity;
  return person;
}

// One robot at (1, 1, 1) heading for (5, 5, 1).
server::PlanningSnapshot one_robot_snapshot() {
  server::PlanningSnapshot snapshot;
  snapshot.robots.push_back({"a00", Vec3(1, 1, 1), Vec3(5, 5, 1), {}});
  return snapshot;
}

TEST(FleetModel, AGoalIsActiveAtOnceAndReachedAfterSettling) {
  FleetModel fleet(robots(2), {.settle_ms = 300, .target_radius = 0.1});
  fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 0);
  const auto goals = fleet.set_goals({{"a00", Vec3(2, 1, 1)}}, 10);
  ASSERT_EQ(goals.size(), 1u);
  ASSERT_EQ(fleet.goals().size(), 1u);
  EXPECT_EQ(fleet.goals()[0].state, GoalState::active);
  fleet.on_robot_state(state_at("a00", Vec3(1.95, 1, 1)), 100);
  fleet.update_goals(100);
  fleet.update_goals(350);  // inside for 250 ms only
  EXPECT_EQ(fleet.goals().size(), 1u);
  fleet.update_goals(400);
  EXPECT_TRUE(fleet.goals().empty());
  const auto transitions = fleet.take_transitions();
  ASSERT_FALSE(transitions.empty());
  EXPECT_EQ(transitions.back().goal.state, GoalState::reached);
  EXPECT_EQ(transitions.back().goal.id, goals[0].id);
}

TEST(FleetModel, ANewGoalSupersedesTheOldOneAndCancelling) {
  FleetModel fleet(robots(1), {});
  const auto first = fleet.set_goals({{"a00", Vec3(2, 1, 1)}}, 0);
  const auto second = fleet.set_goals({{"a00", Vec3(3, 1, 1)}}, 5);
  EXPECT_GT(second[0].id, first[0].id);
  auto transitions = fleet.take_transitions();
  const auto superseded = std::find_if(transitions.begin(), transitions.end(), [&](const auto& t) {
    return t.goal.id == first[0].id && t.goal.state == GoalState::cancelled;
  });
  ASSERT_NE(superseded, transitions.end());
  EXPECT_NE(superseded->goal.reason.find("superseded"), std::string::npos);
  const auto cancelled = fleet.cancel_goal_ids({second[0].id}, 9, "operator");
  ASSERT_EQ(cancelled.size(), 1u);
  EXPECT_TRUE(fleet.goals().empty());
}

TEST(FleetModel, SynchronousGoalsStartTogetherOnceAllAreReached) {
  FleetModel fleet(robots(2), {.settle_ms = 0, .goal_mode = server::GoalMode::synchronous});
  fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 0);
  fleet.on_robot_state(state_at("a01", Vec3(1, 2, 1)), 0);
  fleet.set_goals({{"a00", Vec3(1, 1, 1)}, {"a01", Vec3(3, 2, 1)}}, 0);  // first batch: at once
  EXPECT_EQ(fleet.goals().size(), 2u);
  fleet.set_goals({{"a00", Vec3(2, 1, 1)}}, 1);  // queued behind the batch
  fleet.update_goals(2);                         // a00 arrives; a01 has not
  auto goals = fleet.goals();
  EXPECT_EQ(std::count_if(goals.begin(), goals.end(),
                          [](const auto& g) { return g.state == GoalState::queued; }),
            1);
  fleet.on_robot_state(state_at("a01", Vec3(3, 2, 1)), 3);
  fleet.update_goals(4);  // a01 arrives: the queued goal starts
  goals = fleet.goals();
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].state, GoalState::active);
  EXPECT_EQ(goals[0].robot, "a00");
}

TEST(FleetModel, SilentRobotsAreLostAndBecomeObstacles) {
  FleetModel fleet(robots(2), {.lost_after_ms = 1000});
  fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 0);
  fleet.on_robot_state(state_at("a01", Vec3(2, 2, 1)), 0);
  fleet.on_robot_state(state_at("a01", Vec3(2, 2, 1)), 900);
  EXPECT_EQ(fleet.mark_lost(1500), std::vector<std::string>{"a00"});
  EXPECT_TRUE(fleet.mark_lost(1600).empty());  // reported once
  const auto snapshot = fleet.snapshot(1600);
  ASSERT_EQ(snapshot.robots.size(), 1u);
  EXPECT_EQ(snapshot.robots[0].id, "a01");
  ASSERT_EQ(snapshot.unplanned_robots.size(), 1u);
  EXPECT_TRUE(fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 1700));  // found again
}

// A robot in failsafe (blind, or not hearing the server) follows no plan: the others are planned
// around where it is, and it is planned again once it reports otherwise.
TEST(FleetModel, RobotsInFailsafeAreNotPlannedButAvoided) {
  FleetModel fleet(robots(2), {});
  fleet::RobotState blind = state_at("a00", Vec3(1, 1, 1));
  blind.status = fleet::AgentStatus::failsafe;
  fleet.on_robot_state(blind, 0);
  fleet.on_robot_state(state_at("a01", Vec3(2, 2, 1)), 0);
  auto snapshot = fleet.snapshot(10);
  ASSERT_EQ(snapshot.robots.size(), 1u);
  EXPECT_EQ(snapshot.robots[0].id, "a01");
  ASSERT_EQ(snapshot.unplanned_robots.size(), 1u);
  EXPECT_EQ(snapshot.unplanned_robots[0], Vec3(1, 1, 1));
  fleet.on_robot_state(state_at("a00", Vec3(1.1, 1, 1)), 20);
  snapshot = fleet.snapshot(30);
  EXPECT_EQ(snapshot.robots.size(), 2u);
  EXPECT_TRUE(snapshot.unplanned_robots.empty());
}

// Plans start from the robots' velocities (issue 27): a moving robot cannot stop at once.
TEST(FleetModel, TheSnapshotCarriesEachRobotsVelocity) {
  FleetModel fleet(robots(1), {});
  fleet::RobotState moving = state_at("a00", Vec3(1, 1, 1));
  moving.velocity = Vec3(0.8, -0.2, 0);
  fleet.on_robot_state(moving, 0);
  const auto snapshot = fleet.snapshot(0);
  ASSERT_EQ(snapshot.robots.size(), 1u);
  EXPECT_EQ(snapshot.robots[0].velocity, Vec3(0.8, -0.2, 0));
}

TEST(FleetModel, ObstaclesExpireAfterTheirTimeToLive) {
  FleetModel fleet(robots(1), {});
  server::ReportedObstacle box;
  box.id = "crate";
  box.shape = planner::BoxObstacle{Vec3(1, 1, 0), Vec3(2, 2, 1)};
  box.expires_ms = 500;
  fleet.upsert_obstacles({box}, 0);
  EXPECT_EQ(fleet.snapshot(100).obstacles.size(), 1u);
  EXPECT_TRUE(fleet.snapshot(600).obstacles.empty());
  EXPECT_EQ(fleet.expire_obstacles(600), std::vector<std::string>{"crate"});
  EXPECT_EQ(fleet.remove_obstacles({"crate"}), std::vector<std::string>{"crate"});  // unknown now
}

// One person reported again and again, and what the fleet model keeps of them.
struct PersonReports {
  FleetModel fleet = FleetModel(robots(1), {});
  server::ReportedObstacle person = person_walking(Vec3::Zero());

  server::ReportedObstacle report(const Vec3& velocity, server::TimeMs at) {
    person.velocity = velocity;
    fleet.upsert_obstacles({person}, at);
    return fleet.obstacles().front();
  }
};

// A person slowing down to turn keeps the speed they walked at for kTopSpeedWindowMs; after that,
// or when they walk faster, the new speed is theirs.
TEST(FleetModel, AMovingObstacleKeepsItsRecentTopSpeed) {
  PersonReports reports;
  const auto report = [&](Vec3 velocity, server::TimeMs at) {
    return reports.report(velocity, at).recent_top_speed;
  };
  EXPECT_DOUBLE_EQ(report(Vec3(0.8, 0, 0), 0), 0.8);
  EXPECT_DOUBLE_EQ(report(Vec3(0.2, 0, 0), 1000), 0.8);   // slowing to turn
  EXPECT_DOUBLE_EQ(report(Vec3(-0.1, 0, 0), 2000), 0.8);  // turned, setting off again
  EXPECT_DOUBLE_EQ(report(Vec3(-0.3, 0, 0), server::kTopSpeedWindowMs + 1), 0.3);  // too long ago
  EXPECT_DOUBLE_EQ(report(Vec3(0, -0.9, 0), 4000), 0.9);
  EXPECT_DOUBLE_EQ(reports.fleet.obstacles().front().top_speed_ms, 4000);
}

TEST(FleetModel, SnapshotsCarryStatesAndMovingReportsForwardToTheirTime) {
  FleetModel fleet(robots(2), {});
  fleet::RobotState moving = state_at("a00", Vec3(1, 1, 1));
  moving.velocity = Vec3(1, 0, 0);
  moving.stamp = 1'000 * 1'000'000;  // ns: 1000 ms
  fleet.on_robot_state(moving, 1'000);
  fleet::RobotState still = state_at("a01", Vec3(3, 3, 1));
  still.stamp = 1'000 * 1'000'000;
  fleet.on_robot_state(still, 1'000);
  server::ReportedObstacle person;
  person.id = "person";
  person.shape = planner::CylinderObstacle{planner::Vec2(4, 4), 0.25, 0, 2};
  person.velocity = Vec3(0, -0.5, 0);
  fleet.upsert_obstacles({person}, 1'000);

  const auto snapshot = fleet.snapshot(1'100);  // 100 ms later
  ASSERT_EQ(snapshot.robots.size(), 2u);
  EXPECT_TRUE(snapshot.robots[0].position.isApprox(Vec3(1.1, 1, 1)));
  EXPECT_TRUE(snapshot.robots[0].goal.isApprox(Vec3(1.1, 1, 1)));  // no goal: hold there
  EXPECT_TRUE(snapshot.robots[1].position.isApprox(Vec3(3, 3, 1)));
  ASSERT_EQ(snapshot.obstacles.size(), 1u);
  const auto& cylinder = std::get<planner::CylinderObstacle>(snapshot.obstacles[0].shape);
  EXPECT_TRUE(cylinder.center.isApprox(planner::Vec2(4, 3.95)));
  // A state older than half a second (or from another clock) is taken as it is.
  const auto late = fleet.snapshot(1'600);
  ASSERT_EQ(late.robots.size(), 2u);
  EXPECT_TRUE(late.robots[0].position.isApprox(Vec3(1, 1, 1)));
}

// The loop's clock: plans are timed in wall-clock milliseconds.
server::TimeMs wall_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Loop settings with everything else at its default (designated initializers would leave the
// nested prediction settings to -Wmissing-field-initializers).
server::LoopSettings settings_at(double rate_hz,
                                 server::PlanTrigger trigger = server::PlanTrigger::periodic) {
  server::LoopSettings settings;
  settings.rate_hz = rate_hz;
  settings.trigger = trigger;
  return settings;
}

struct LoopFixture {
  planner::Instance base = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  FleetModel fleet{robots(3), {}};
  std::vector<server::FleetPlan> sent;
  server::PlanningLoop loop{base, fleet,
                            [this](const server::FleetPlan& plan) { sent.push_back(plan); },
                            settings_at(10)};
};

// Robot a00 appears at `from` with a goal at `to`: the loop's first plan.
server::FleetPlan first_plan_of_a00(LoopFixture& f, const Vec3& from, const Vec3& to) {
  const auto start = wall_now_ms();
  fleet::RobotState a00 = state_at("a00", from);
  a00.stamp = start * 1'000'000;
  f.fleet.on_robot_state(a00, start);
  f.fleet.set_goals({{"a00", to}}, start);
  return f.loop.replan_once();
}

// Where a plan has robot 0 at time t: the step it is on and the point between its waypoints.
struct PlanPoint {
  std::size_t step = 0;
  Vec3 position = Vec3::Zero();
};
PlanPoint point_on(const server::FleetPlan& plan, server::TimeMs t) {
  const double step = static_cast<double>(t - plan.t0_ms) / (plan.dt * 1000.0);
  const auto k = static_cast<std::size_t>(std::floor(step));
  const planner::Path& path = plan.paths[0];
  if (k + 1 >= path.size()) return {k, path.back()};
  return {k, path[k] + (step - static_cast<double>(k)) * (path[k + 1] - path[k])};
}

// a00's agent reports it at time t where the plan has it then.
PlanPoint report_a00_on(LoopFixture& f, const server::FleetPlan& plan, server::TimeMs t) {
  const PlanPoint point = point_on(plan, t);
  fleet::RobotState on_plan = state_at("a00", point.position);
  on_plan.stamp = t * 1'000'000;
  f.fleet.on_robot_state(on_plan, t);
  return point;
}

// The robots fly the current plan while the next is solved: the next one keeps the current one's
// waypoints until it can take over (after the solve's deadline), then goes on from there.
TEST(PlanningLoop, ANewPlanKeepsTheCurrentOneUntilItCanTakeOver) {
  LoopFixture f;
  const server::FleetPlan first = first_plan_of_a00(f, Vec3(1, 1, 1), Vec3(5, 1, 1));
  ASSERT_EQ(first.origin, "solved") << first.message;
  ASSERT_GE(first.paths[0].size(), 6u);

  // The robot is where the first plan has it now: the second keeps the first's grid and steps.
  const auto later = wall_now_ms();
  const auto [k, here] = report_a00_on(f, first, later);
  ASSERT_LT(k + 2, first.paths[0].size());
  const server::FleetPlan second = f.loop.replan_once();
  ASSERT_EQ(second.origin, "solved") << second.message;
  EXPECT_EQ(second.t0_ms, first.t0_ms + static_cast<server::TimeMs>(k * 200));
  // Kept until the takeover, due at least the deadline (90 ms at 10 Hz) and commit_ahead_s after
  // the snapshot: the agents' references read that far ahead into the plan they follow.
  const server::TimeMs commit_ahead_ms =
      std::llround(server::LoopSettings{}.commit_ahead_s * 1000.0);
  ASSERT_GE(commit_ahead_ms, 200);
  const auto kept = static_cast<std::size_t>(
      std::ceil(static_cast<double>(later + 90 + commit_ahead_ms - second.t0_ms) / 200.0));
  ASSERT_GE(kept, 2u);
  for (std::size_t j = 0; j <= kept && k + j < first.paths[0].size(); ++j)
    EXPECT_TRUE(second.paths[0][j].isApprox(first.paths[0][k + j])) << "waypoint " << j;
  EXPECT_LE((second.paths[0].back() - Vec3(5, 1, 1)).norm(), f.base.target_radius);

  // A robot far off its plan is planned from where it is, now.
  fleet::RobotState off = state_at("a00", here + Vec3(0, 0.5, 0));
  off.stamp = wall_now_ms() * 1'000'000;
  f.fleet.on_robot_state(off, wall_now_ms());
  const server::FleetPlan third = f.loop.replan_once();
  ASSERT_EQ(third.origin, "solved") << third.message;
  EXPECT_LE((third.paths[0].front() - off.position).norm(), 0.05);
}

// A new goal turns the robot only after the takeover: until commit_ahead_s past the deadline it
// flies the waypoints its reference is already reading ahead into.
// Ground robots (a planar workspace) read their plans further ahead than multirotors.
TEST(PlanningLoop, APlanarFleetIsCommittedLongerForItsGroundRobots) {
  EXPECT_DOUBLE_EQ(server::default_commit_ahead(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2))),
                   server::LoopSettings{}.commit_ahead_s);
  EXPECT_DOUBLE_EQ(server::default_commit_ahead(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0))), 0.5);
  // Stepping out of a person's way first, for ground robots only (default_step_aside_first).
  EXPECT_FALSE(server::default_step_aside_first(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2))));
  EXPECT_TRUE(server::default_step_aside_first(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0))));
}

TEST(PlanningLoop, ANewGoalTurnsTheRobotOnlyCommitAheadAfterTheDeadline) {
  LoopFixture f;
  const server::FleetPlan first = first_plan_of_a00(f, Vec3(1, 1, 1), Vec3(5, 1, 1));
  ASSERT_EQ(first.origin, "solved") << first.message;

  const auto later = wall_now_ms();
  const std::size_t k = report_a00_on(f, first, later).step;
  ASSERT_LT(k + 4, first.paths[0].size());
  f.fleet.set_goals({{"a00", Vec3(1, 5, 1)}}, later);  // back and to the side: a sharp turn
  const server::FleetPlan second = f.loop.replan_once();
  ASSERT_EQ(second.origin, "solved") << second.message;
  ASSERT_EQ(second.t0_ms, first.t0_ms + static_cast<server::TimeMs>(k * 200));
  // The takeover is the first waypoint (due every 200 ms) at or after the deadline (90 ms) plus
  // commit_ahead_s from the snapshot: up to it, the first plan's waypoints.
  const auto kept = static_cast<std::size_t>(std::ceil(
      (static_cast<double>(later + 90 - second.t0_ms) + 1000 * f.loop.settings().commit_ahead_s) /
      200.0));
  ASSERT_LT(k + kept + 2, first.paths[0].size());
  ASSERT_LT(kept + 2, second.paths[0].size());
  for (std::size_t j = 0; j <= kept; ++j)
    EXPECT_TRUE(second.paths[0][j].isApprox(first.paths[0][k + j])) << "waypoint " << j;
  EXPECT_FALSE(second.paths[0][kept + 2].isApprox(first.paths[0][k + kept + 2]));  // it turns
  EXPECT_LE((second.paths[0].back() - Vec3(1, 5, 1)).norm(), f.base.target_radius);
}

// One robot off its plan (dodging someone, say) does not restart the others' plans: they keep
// their committed waypoints, and it is planned from where it is, held there until the takeover.
TEST(PlanningLoop, ARobotOffItsPlanIsPlannedFromWhereItIsAndTheOthersKeepTheirs) {
  LoopFixture f;
  const auto start = wall_now_ms();
  for (const auto& [robot, at] : {std::pair{"a00", Vec3(1, 1, 1)}, {"a01", Vec3(1, 3, 1)}}) {
    fleet::RobotState state = state_at(robot, at);
    state.stamp = start * 1'000'000;
    f.fleet.on_robot_state(state, start);
  }
  f.fleet.set_goals({{"a00", Vec3(5, 1, 1)}, {"a01", Vec3(5, 3, 1)}}, start);
  const server::FleetPlan first = f.loop.replan_once();
  ASSERT_EQ(first.origin, "solved") << first.message;

  const auto later = wall_now_ms();
  const double step = static_cast<double>(later - first.t0_ms) / (first.dt * 1000.0);
  const auto k = static_cast<std::size_t>(std::floor(step));
  std::vector<Vec3> here;
  for (const auto& path : first.paths) {
    ASSERT_LT(k + 2, path.size());
    here.push_back(path[k] + (step - static_cast<double>(k)) * (path[k + 1] - path[k]));
  }
  const Vec3 off = here[0] + Vec3(0, 0.5, 0);
  for (const auto& [robot, at] : {std::pair{"a00", off}, {"a01", here[1]}}) {
    fleet::RobotState state = state_at(robot, at);
    state.stamp = later * 1'000'000;
    f.fleet.on_robot_state(state, later);
  }
  const server::FleetPlan second = f.loop.replan_once();
  ASSERT_EQ(second.origin, "solved") << second.message;
  ASSERT_EQ(second.robots, (std::vector<std::string>{"a00", "a01"}));
  EXPECT_EQ(second.t0_ms, first.t0_ms + static_cast<server::TimeMs>(k * 200));
  const auto kept = static_cast<std::size_t>(
      std::ceil(static_cast<double>(later + 90 + 1000 * server::LoopSettings{}.commit_ahead_s -
                                    second.t0_ms) /
                200.0));
  ASSERT_GE(kept, 2u);
  for (std::size_t j = 0; j <= kept; ++j) {
    EXPECT_TRUE(second.paths[1][j].isApprox(first.paths[1][k + j])) << "a01 waypoint " << j;
    if (j < kept) {
      EXPECT_TRUE(second.paths[0][j].isApprox(off)) << "a00 waypoint " << j;
    }
  }
  EXPECT_LE((second.paths[0][kept] - off).norm(), 0.05);
  EXPECT_LE((second.paths[0].back() - Vec3(5, 1, 1)).norm(), f.base.target_radius);
  EXPECT_LE((second.paths[1].back() - Vec3(5, 3, 1)).norm(), f.base.target_radius);
}

TEST(PlanningLoop, PlansTheRobotsThatAppearedTowardsTheirGoalsAndHoldsTheRest) {
  LoopFixture f;
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), now);
  f.fleet.on_robot_state(state_at("a01", Vec3(1, 2, 1)), now);
  f.fleet.set_goals({{"a00", Vec3(5, 5, 1)}}, now);
  const server::FleetPlan plan = f.loop.replan_once();
  ASSERT_EQ(plan.origin, "solved") << plan.message;
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(plan.robots, (std::vector<std::string>{"a00", "a01"}));  // a02 never appeared
  EXPECT_LE((plan.paths[0].back() - Vec3(5, 5, 1)).norm(), f.base.target_radius);
  EXPECT_LE((plan.paths[1].back() - Vec3(1, 2, 1)).norm(), f.base.target_radius);  // holds
  planner::Instance check = f.base;
  check.agents = {{"a00", Vec3(1, 1, 1), Vec3(5, 5, 1)}, {"a01", Vec3(1, 2, 1), Vec3(1, 2, 1)}};
  EXPECT_TRUE(planner::validate_solution(check, plan.paths).ok());
  EXPECT_GT(f.loop.current_plan().plan_id, 0u);
}

TEST(PlanningLoop, ARobotWhoseGoalAPersonWillCrossWaitsClearOfThemAndTheStatusSaysSo) {
  LoopFixture f;
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(3, 3, 1)), now);
  f.fleet.on_robot_state(state_at("a01", Vec3(1, 5, 1)), now);
  f.fleet.set_goals({{"a00", Vec3(3, 3, 1)}, {"a01", Vec3(2, 5, 1)}}, now);
  server::ReportedObstacle person;  // along y = 3 towards a00, 2 m away
  person.id = "person";
  person.shape = planner::CylinderObstacle{planner::Vec2(1, 3), 0.25, 0, 1.8};
  person.velocity = Vec3(0.8, 0, 0);
  f.fleet.upsert_obstacles({person}, now);
  const server::FleetPlan plan = f.loop.replan_once();
  ASSERT_EQ(plan.origin, "solved") << plan.message;
  EXPECT_EQ(plan.refuges, (std::vector<std::string>{"a00"}));
  // It ends off the person's line by their radius, margin and its own (0.25 + 0.05 + 0.25).
  EXPECT_GE(std::abs(plan.paths[0].back().y() - 3), 0.55 - f.base.target_radius);
  EXPECT_LE((plan.paths[1].back() - Vec3(2, 5, 1)).norm(), f.base.target_radius);
  EXPECT_EQ(f.loop.statistics().last_refuges, plan.refuges);
}

TEST(PlanningLoop, AnUnreachableGoalFailsAndTheRobotsHold) {
  LoopFixture f;
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), now);
  f.fleet.set_goals({{"a00", Vec3(9, 9, 1)}}, now);  // outside the workspace
  const server::FleetPlan plan = f.loop.replan_once();
  EXPECT_EQ(plan.origin, "hold");
  ASSERT_EQ(plan.paths.size(), 1u);
  EXPECT_EQ(plan.paths[0].front(), Vec3(1, 1, 1));
  EXPECT_TRUE(f.fleet.goals().empty());
  const auto transitions = f.fleet.take_transitions();
  EXPECT_EQ(transitions.back().goal.state, GoalState::failed);
  EXPECT_NE(transitions.back().goal.reason.find("a00"), std::string::npos);
  EXPECT_EQ(f.loop.replan_once().origin, "solved");  // without the goal it holds by plan
}

// Three robots in a row in a corridor 0.5 m wide, 0.42 m apart, the first 0.25 m from its end:
// closer than the 0.05 m margin allows (0.5), and boxed in between the end and the others, so that
// at that margin no start within the repair bound has room for it.
// The loop plans them at their own radius instead of holding the fleet for good.
TEST(PlanningLoop, RobotsBoxedInCloserThanTheMarginArePlannedAtTheirOwnRadius) {
  const planner::Instance corridor = empty_instance(Vec3(0, 0, 0), Vec3(4, 0.5, 0));
  FleetModel fleet(robots(3), {});
  server::PlanningLoop loop(
      corridor, fleet, [](const server::FleetPlan&) {}, settings_at(10));
  const auto now = wall_now_ms();
  for (int i = 0; i < 3; ++i)
    fleet.on_robot_state(state_at(agent_name(i), Vec3(0.25 + 0.42 * i, 0.25, 0)), now);
  // Goals well apart, so that they do not shrink the margin (add_usable_margin).
  fleet.set_goals({{agent_name(0), Vec3(2.5, 0.25, 0)},
                   {agent_name(1), Vec3(3.0, 0.25, 0)},
                   {agent_name(2), Vec3(3.5, 0.25, 0)}},
                  now);
  const server::FleetPlan plan = loop.replan_once();
  EXPECT_EQ(plan.origin, "solved") << plan.message;
  ASSERT_EQ(plan.paths.size(), 3u);
  EXPECT_GT(plan.paths[2].back().x(), 3.0);  // on its way to the goal
  planner::Instance planned = corridor;
  for (int i = 0; i < 3; ++i)
    planned.agents.push_back({agent_name(i), plan.paths[i].front(), plan.paths[i].back()});
  EXPECT_TRUE(planner::validate_solution(planned, planner::padded_to_common_length(plan.paths),
                                         planner::SolutionScope::complete)
                  .ok());
}

// Post-mortems: the problem of a replan that did not end solved is written as an instance file
// that reads back (lf-plan can run it); solved replans write nothing.
TEST(PlanningLoop, RecordsTheProblemsOfReplansThatDoNotEndSolved) {
  const ScratchDir scratch;
  LoopFixture f;
  const std::filesystem::path dir = scratch.file("problems");  // record_problems creates it
  f.loop.record_problems(dir, 1);
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), now);
  EXPECT_EQ(f.loop.replan_once().origin, "solved");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  f.fleet.set_goals({{"a00", Vec3(9, 9, 1)}}, now);  // outside the workspace
  const server::FleetPlan failed = f.loop.replan_once();
  ASSERT_NE(failed.origin, "solved");
  const std::filesystem::path file = dir / ("problem-" + std::to_string(failed.plan_id) + ".json");
  ASSERT_TRUE(std::filesystem::exists(file));
  const planner::Instance problem = planner::read_instance_file(file);
  ASSERT_EQ(problem.agents.size(), 1u);
  EXPECT_EQ(problem.agents[0].goal, Vec3(9, 9, 1));
  f.fleet.set_goals({{"a00", Vec3(9, 8, 1)}}, now);  // the limit of one file is reached
  f.loop.replan_once();
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

// Reported people are inflated by the margin, grow along the plan, and leave a still copy where
// they are for a moment, in case they stop or turn back; a still report is a static obstacle.
TEST(PlanningProblem, MovingReportsGetAMarginAndAShortLivedStillCopy) {
  const planner::Instance base = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  server::PlanningSnapshot snapshot = one_robot_snapshot();
  server::ReportedObstacle person = person_walking(Vec3(0.8, 0, 0));
  server::ReportedObstacle parked = person;
  parked.id = "parked";
  parked.velocity = Vec3::Zero();
  snapshot.obstacles = {person, parked};
  const planner::Instance problem = server::planning_problem(
      base, snapshot,
      {.radius_growth = 0.1, .margin = 0.05, .hold_seconds = 0.7, .horizon_s = 2.5});
  EXPECT_DOUBLE_EQ(problem.prediction_horizon, 2.5);  // the server's, not the fleet file's
  ASSERT_EQ(problem.moving_obstacles.size(), 2u);
  ASSERT_EQ(problem.obstacles.size(), 1u);  // parked: a still obstacle
  const auto& held = problem.moving_obstacles[0];
  const auto& walking = problem.moving_obstacles[1];
  EXPECT_EQ(held.id, "person (held)");
  EXPECT_EQ(held.velocity, Vec3::Zero());
  EXPECT_DOUBLE_EQ(held.horizon, 0.7);
  EXPECT_TRUE(held.hedge);                    // dropped by the planner when no plan clears it
  EXPECT_DOUBLE_EQ(held.radius_growth, 0.1);  // hold_spread 0
  EXPECT_EQ(walking.id, "person");
  EXPECT_FALSE(walking.hedge);
  EXPECT_TRUE(std::isinf(walking.horizon));
  EXPECT_DOUBLE_EQ(walking.radius_growth, 0.1);
  EXPECT_DOUBLE_EQ(std::get<planner::CylinderObstacle>(walking.shape).radius, 0.30);
  EXPECT_DOUBLE_EQ(std::get<planner::CylinderObstacle>(held.shape).radius, 0.30);
  ASSERT_EQ(problem.agents.size(), 1u);
  EXPECT_EQ(problem.agents[0].goal, Vec3(5, 5, 1));
  // With hold_spread the still copy grows at that fraction of the person's speed (0.8 m/s).
  const planner::Instance spread =
      server::planning_problem(base, snapshot, {.radius_growth = 0.1, .hold_spread = 0.5});
  EXPECT_DOUBLE_EQ(spread.moving_obstacles[0].radius_growth, 0.4);
  EXPECT_DOUBLE_EQ(spread.moving_obstacles[1].radius_growth, 0.1);
}

// Someone setting off again after a turn is predicted at their recent top speed along the way
// they head now; with at_top_speed off, at the speed of the moment.
TEST(PlanningProblem, APersonSlowedByATurnIsPredictedAtTheirRecentTopSpeed) {
  const planner::Instance base = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  server::PlanningSnapshot snapshot = one_robot_snapshot();
  server::ReportedObstacle person = person_walking(Vec3(-0.12, 0.16, 0));  // 0.2 m/s
  person.recent_top_speed = 0.8;
  snapshot.obstacles = {person};
  server::MovingPrediction prediction{.hold_seconds = 0, .turn_back_seconds = 0};
  const planner::Instance problem = server::planning_problem(base, snapshot, prediction);
  ASSERT_EQ(problem.moving_obstacles.size(), 1u);
  EXPECT_TRUE(problem.moving_obstacles[0].velocity.isApprox(Vec3(-0.48, 0.64, 0)));
  prediction.at_top_speed = false;
  EXPECT_TRUE(server::planning_problem(base, snapshot, prediction)
                  .moving_obstacles[0]
                  .velocity.isApprox(Vec3(-0.12, 0.16, 0)));
}

// A person who would reach a side of the workspace within the horizon must turn: a copy walks
// straight back from where they are for turn_back_seconds. One walking along a side, or who is
// further from the side they face than the horizon reaches, gets none; a vehicle (a sphere)
// heading for the ceiling does.
TEST(PlanningProblem, APersonHeadingForAWallGetsACopyTurningBack) {
  const planner::Instance base = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  server::PlanningSnapshot snapshot;
  snapshot.robots.push_back({"a00", Vec3(1, 1, 1), Vec3(5, 5, 1), {}});
  const auto person = [](const std::string& id, planner::Vec2 centre, Vec3 velocity) {
    server::ReportedObstacle reported;
    reported.id = id;
    reported.shape = planner::CylinderObstacle{centre, 0.25, 0, 1.8};
    reported.velocity = velocity;
    return reported;
  };
  server::ReportedObstacle drone;
  drone.id = "drone";
  drone.shape = planner::SphereObstacle{Vec3(3, 3, 1.2), 0.2};
  drone.velocity = Vec3(0, 0, 0.5);  // 0.55 m below the ceiling at its radius + margin: 1.1 s
  snapshot.obstacles = {
      person("to_wall", planner::Vec2(4.5, 3), Vec3(0.8, 0, 0)),           // 1.2 m to go: 1.5 s
      person("far", planner::Vec2(2.0, 3), Vec3(0.8, 0, 0)),               // 3.7 m to go: 4.6 s
      person("along", planner::Vec2(5.5, 3), Vec3(0, 0.8, 0)),             // 2.7 m to go: 3.4 s
      person("to_floor_side", planner::Vec2(3, 0.6), Vec3(0.3, -0.4, 0)),  // 0.75 s
      drone};
  const planner::Instance problem = server::planning_problem(base, snapshot,
                                                             {.radius_growth = 0.1,
                                                              .margin = 0.05,
                                                              .hold_seconds = 0.7,
                                                              .turn_back_seconds = 1.2,
                                                              .horizon_s = 2.5});
  const auto find = [&](const std::string& id) -> const planner::MovingObstacle* {
    for (const auto& moving : problem.moving_obstacles)
      if (moving.id == id) return &moving;
    return nullptr;
  };
  const auto* to_wall = find("to_wall (turning back)");
  ASSERT_NE(to_wall, nullptr);
  EXPECT_EQ(to_wall->velocity, Vec3(-0.8, 0, 0));
  EXPECT_DOUBLE_EQ(to_wall->horizon, 1.2);
  EXPECT_DOUBLE_EQ(to_wall->radius_growth, 0.4);  // turn_back_spread 0.5 of 0.8 m/s
  EXPECT_TRUE(to_wall->hedge);
  const auto& shape = std::get<planner::CylinderObstacle>(to_wall->shape);
  EXPECT_EQ(shape.center, planner::Vec2(4.5, 3));  // from where they are now
  EXPECT_DOUBLE_EQ(shape.radius, 0.30);
  EXPECT_EQ(find("far (turning back)"), nullptr);
  EXPECT_EQ(find("along (turning back)"), nullptr);
  ASSERT_NE(find("to_floor_side (turning back)"), nullptr);
  EXPECT_EQ(find("to_floor_side (turning back)")->velocity, Vec3(-0.3, 0.4, 0));
  ASSERT_NE(find("drone (turning back)"), nullptr);
  EXPECT_EQ(find("drone (turning back)")->velocity, Vec3(0, 0, -0.5));
  // Each walker keeps itself and its still copy; 3 of them turn back.
  EXPECT_EQ(problem.moving_obstacles.size(), 5u * 2u + 3u);
  // Each is predicted to stop at the side it heads for (radius 0.3 with the margin), the copy
  // walking back at the side behind them; one walking along a side stops at its end.
  EXPECT_NEAR(find("to_wall")->stops_after, (6 - 0.3 - 4.5) / 0.8, 1e-12);
  EXPECT_NEAR(find("far")->stops_after, (6 - 0.3 - 2.0) / 0.8, 1e-12);
  EXPECT_NEAR(find("along")->stops_after, (6 - 0.3 - 3) / 0.8, 1e-12);
  EXPECT_NEAR(find("to_floor_side")->stops_after, (0.6 - 0.3) / 0.4, 1e-12);
  EXPECT_NEAR(to_wall->stops_after, (4.5 - 0.3) / 0.8, 1e-12);
  EXPECT_NEAR(find("drone")->stops_after, (2 - 0.25 - 1.2) / 0.5, 1e-12);
  EXPECT_TRUE(std::isinf(find("to_wall (held)")->stops_after));
  // The spread is a fraction of their speed (0.8 m/s), for the copy walking back only.
  const planner::Instance spread = server::planning_problem(
      base, snapshot, {.radius_growth = 0.1, .turn_back_seconds = 1.2, .turn_back_spread = 1.0});
  const planner::Instance straight_back = server::planning_problem(
      base, snapshot, {.radius_growth = 0.1, .turn_back_seconds = 1.2, .turn_back_spread = 0});
  for (const auto* instance : {&spread, &straight_back}) {
    for (const auto& moving : instance->moving_obstacles) {
      if (moving.id == "to_wall (turning back)") {
        EXPECT_DOUBLE_EQ(moving.radius_growth, instance == &spread ? 0.8 : 0.1);
      } else if (moving.id == "to_wall" || moving.id == "to_wall (held)") {
        EXPECT_DOUBLE_EQ(moving.radius_growth, 0.1) << moving.id;
      }
    }
  }
  server::MovingPrediction walking_through;
  walking_through.stop_at_sides = false;
  for (const auto& moving :
       server::planning_problem(base, snapshot, walking_through).moving_obstacles)
    EXPECT_TRUE(std::isinf(moving.stops_after)) << moving.id;

  server::MovingPrediction no_turns;
  no_turns.turn_back_seconds = 0;
  EXPECT_EQ(server::planning_problem(base, snapshot, no_turns).moving_obstacles.size(), 10u);
}

// The robots are planned larger by the margin, the walls staying where they bind; a goal that
// the API accepted but the margin would not fit shrinks this replan's margin instead of failing.
TEST(PlanningProblem, TheRobotMarginShrinksToWhatTheGoalsAllow) {
  planner::Instance base = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  base.obstacles.push_back(planner::CylinderObstacle{planner::Vec2(3, 3), 0.2, 0, 2});
  server::PlanningSnapshot snapshot;
  // Robots with goals (ids): hold points of robots without one do not shrink the margin.
  snapshot.robots.push_back({"a00", Vec3(1, 1, 1), Vec3(5, 5, 1), 1});
  snapshot.robots.push_back({"a01", Vec3(1, 2, 1), Vec3(5, 4, 1), 2});
  const auto margin_of = [&](const server::PlanningSnapshot& s) {
    planner::Instance problem = server::planning_problem(base, s, {});
    const double added = server::add_usable_margin(problem, 0.05);
    EXPECT_DOUBLE_EQ(problem.agent_radius - base.agent_radius, added);
    EXPECT_NEAR(problem.workspace.min.x() + problem.agent_radius, 0.2, 1e-12);  // walls unmoved
    EXPECT_NEAR(problem.workspace.max.z() - problem.agent_radius, 1.8, 1e-12);
    return problem.agent_radius - base.agent_radius;
  };
  EXPECT_NEAR(margin_of(snapshot), 0.05, 1e-9);
  server::PlanningSnapshot close_goals = snapshot;
  close_goals.robots[1].goal = Vec3(5, 4.55, 1);  // 2r + 0.05 from a00's goal
  EXPECT_NEAR(margin_of(close_goals), 0.025, 1e-5);
  server::PlanningSnapshot by_the_pole = snapshot;
  by_the_pole.robots[1].goal = Vec3(3.42, 3, 1);  // r + 0.02 from the pole's surface
  EXPECT_NEAR(margin_of(by_the_pole), 0.02, 1e-5);
  planner::Instance unchanged = server::planning_problem(base, snapshot, {});
  EXPECT_DOUBLE_EQ(server::add_usable_margin(unchanged, 0), 0);
  EXPECT_DOUBLE_EQ(unchanged.agent_radius, 0.2);
  server::PlanningSnapshot holding = close_goals;  // a01 waits there without a goal: no shrink
  holding.robots[1].goal_id.reset();
  EXPECT_NEAR(margin_of(holding), 0.05, 1e-9);
}

TEST(PlanningLoop, EventTriggeredReplansOnEventsButNeverFasterThanTheRate) {
  LoopFixture f;
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), now);
  f.loop.set_settings(settings_at(4, server::PlanTrigger::event));
  f.loop.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the first replan
  const auto before = f.loop.statistics().replans;
  for (int i = 0; i < 20; ++i) {  // a burst of events within 0.2 s
    f.loop.notify();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  f.loop.stop();
  const auto during = f.loop.statistics().replans - before;
  EXPECT_GE(during, 1u);  // the events were acted on
  EXPECT_LE(during, 2u);  // at 4 Hz, 0.4 s holds at most two replans
}

// One-shot (the LF paper's baseline): a goal set is planned once and flown without replanning,
// whatever happens meanwhile; the next goal set is planned once again.
TEST(PlanningLoop, OneShotPlansEachGoalSetOnceAndNotWhileItIsFlown) {
  LoopFixture f;
  const auto report_for = [&](std::chrono::milliseconds span) {
    const auto until = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < until) {
      f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), wall_now_ms());
      f.loop.notify();  // events (tracking errors, obstacles) do not replan a one-shot loop
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), wall_now_ms());
  f.loop.set_settings(settings_at(10, server::PlanTrigger::one_shot));
  EXPECT_FALSE(f.loop.goal_set_planned());  // nothing solved yet
  f.loop.start();
  report_for(std::chrono::milliseconds(500));
  EXPECT_EQ(f.loop.statistics().replans, 1u);  // the robot holding, planned once
  f.fleet.set_goals({{"a00", Vec3(4, 4, 1)}}, wall_now_ms());
  report_for(std::chrono::milliseconds(600));
  EXPECT_EQ(f.loop.statistics().replans, 2u);  // the goal set, once, at 10 Hz for 0.6 s
  EXPECT_TRUE(f.loop.goal_set_planned());
  f.fleet.set_goals({{"a00", Vec3(2, 4, 1)}}, wall_now_ms());  // supersedes: a new goal set
  EXPECT_FALSE(f.loop.goal_set_planned());
  report_for(std::chrono::milliseconds(600));
  f.loop.stop();
  EXPECT_EQ(f.loop.statistics().replans, 3u);
  const server::FleetPlan last = f.loop.current_plan();
  ASSERT_EQ(last.paths.size(), 1u);
  EXPECT_NEAR((last.paths[0].back() - Vec3(2, 4, 1)).norm(), 0, 1e-6);
}

TEST(PlanningLoop, EmergencyStopHoldsOrLandsAndPauses) {
  LoopFixture f;
  f.fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1.5)), 0);
  f.loop.emergency_stop(true);
  EXPECT_TRUE(f.loop.paused());
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].origin, "land");
  EXPECT_NEAR(f.sent[0].paths[0].back().z(), f.base.agent_radius, 1e-9);
  for (std::size_t k = 1; k < f.sent[0].paths[0].size(); ++k)
    EXPECT_LE((f.sent[0].paths[0][k] - f.sent[0].paths[0][k - 1]).norm(),
              f.base.travel_distance + 1e-9);
}

}  // namespace
}  // namespace lf::test
