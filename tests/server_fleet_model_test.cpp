// The server's fleet model without the network: goal lifecycle (asynchronous and synchronous),
// lost robots, obstacle lifetimes, and the planning problem it gives the planner (moving reports,
// margins). The replanning loop is tests/server_planning_loop_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/metrics.hpp"
#include "server/fleet_model.hpp"
#include "server/planning_problem.hpp"
#include "tests/support/fleet_model_records.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using server::FleetModel;
using server::GoalState;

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
  EXPECT_EQ(fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 1700),
            FleetModel::Arrival::found_again);
  EXPECT_EQ(fleet.on_robot_state(state_at("a00", Vec3(1, 1, 1)), 1800), FleetModel::Arrival::heard);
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

}  // namespace
}  // namespace lf::test
