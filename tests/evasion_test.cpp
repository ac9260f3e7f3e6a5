// The reflex between replans (planner/evasion.hpp): which robots a moving obstacle's latest motion
// sets off, and that each dash keeps clear of it, of the other robots and of the static world.
#include "planner/evasion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::EvasionProblem;
using planner::MovingObstacle;
using planner::TimedPath;

MovingObstacle person_at(double x, double y, Vec3 velocity, std::string id = "person") {
  MovingObstacle person;
  person.id = std::move(id);
  person.shape = planner::CylinderObstacle{planner::Vec2(x, y), 0.25, 0, 1.8};
  person.velocity = velocity;
  return person;
}

TimedPath holding_at(const Vec3& p) {
  return {{p, p}, 0, 0.2};
}

// Robots holding at `positions` (on a grid whose current step began 0.05 s ago).
EvasionProblem holding(const planner::Instance& world, std::vector<Vec3> positions,
                       std::vector<MovingObstacle> moving) {
  EvasionProblem problem;
  problem.environment = &world;
  problem.moving = std::move(moving);
  for (const Vec3& p : positions) problem.paths.push_back(holding_at(p));
  problem.positions = std::move(positions);
  problem.grid_first_s = -0.05;
  problem.dt = 0.2;
  return problem;
}

double robot_gap(const TimedPath& a, const TimedPath& b, double radius) {
  double gap = 1e9;
  for (double t = 0; t <= 1.2; t += 0.01)
    gap = std::min(gap, (a.at(t) - b.at(t)).norm() - 2 * radius);
  return gap;
}

TEST(Evasion, ATimedPathStandsAtItsEndsAndInterpolatesBetween) {
  const TimedPath path{{Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 2, 1)}, -0.1, 0.2};
  EXPECT_TRUE(path.at(-1).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(path.at(0).isApprox(Vec3(0.5, 0, 1)));
  EXPECT_TRUE(path.at(0.2).isApprox(Vec3(1, 1, 1)));
  EXPECT_TRUE(path.at(5).isApprox(Vec3(1, 2, 1)));
}

TEST(Evasion, APersonWalkingAtAHoldingRobotSendsItOnADashClearOfThem) {
  const planner::Instance world = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // 0.75 m ahead of a person walking at it: contact in about 0.4 s.
  const EvasionProblem problem =
      holding(world, {Vec3(3.75, 3, 1), Vec3(1, 1, 1)}, {person_at(3, 3, Vec3(0.8, 0, 0))});
  const planner::EvasionSettings settings;
  ASSERT_LT(planner::moving_gap(problem.paths[0], 0.2, problem.moving[0], 1.2, 0.05), 0);

  const auto evasions = planner::plan_evasions(problem, settings);
  ASSERT_EQ(evasions.size(), 1u);  // the far robot is left alone
  const planner::Evasion& dash = evasions[0];
  EXPECT_EQ(dash.robot, 0);
  EXPECT_EQ(dash.obstacle, "person");
  EXPECT_LT(dash.gap_before, 0);
  // From rest, at the robot's acceleration, it cannot get all of clear_gap away.
  EXPECT_GT(dash.gap_after, 0.1);
  EXPECT_GE(planner::moving_gap(dash.path, 0.2, problem.moving[0], 2.0, 0.01), 0.1);
  // On the plan's grid, from where the robot is, no step faster than the dash's speed.
  EXPECT_DOUBLE_EQ(dash.path.first_s, problem.grid_first_s);
  EXPECT_TRUE(dash.path.waypoints.front().isApprox(Vec3(3.75, 3, 1)));
  for (std::size_t k = 1; k < dash.path.waypoints.size(); ++k)
    EXPECT_LE((dash.path.waypoints[k] - dash.path.waypoints[k - 1]).norm(),
              settings.speed * problem.dt + 1e-9);
  // Same problem, same dash.
  const auto again = planner::plan_evasions(problem, settings);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].path.waypoints, dash.path.waypoints);
}

TEST(Evasion, APathThatKeepsClearOfEveryoneIsLeftAlone) {
  const planner::Instance world = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // Walking away from the robot, and another passing 1 m to its side.
  const EvasionProblem problem =
      holding(world, {Vec3(3.75, 3, 1)},
              {person_at(3, 3, Vec3(-0.8, 0, 0)), person_at(2, 4, Vec3(0.8, 0, 0), "other")});
  EXPECT_TRUE(planner::plan_evasions(problem).empty());
  // Nor does anything happen without moving obstacles.
  EXPECT_TRUE(planner::plan_evasions(holding(world, {Vec3(3.75, 3, 1)}, {})).empty());
}

TEST(Evasion, ADashKeepsClearOfTheOtherRobotsPolesAndSides) {
  planner::Instance world = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // The robot stands by the side y = 6 with a pole to one side of it and another robot to the
  // other; a person comes straight at it along the side.
  world.obstacles.push_back(planner::CylinderObstacle{planner::Vec2(4.0, 5.0), 0.2, 0, 2});
  const planner::ObstacleDistance poles(world, 1.0);
  EvasionProblem problem = holding(world, {Vec3(4.0, 5.7, 1), Vec3(4.6, 5.1, 1)},
                                   {person_at(2.9, 5.7, Vec3(0.8, 0, 0))});
  problem.static_distances.push_back(&poles);
  const planner::EvasionSettings settings;
  const auto evasions = planner::plan_evasions(problem, settings);
  ASSERT_FALSE(evasions.empty());
  ASSERT_EQ(evasions[0].robot, 0);
  const TimedPath& dash = evasions[0].path;
  // Boxed in, it gets as far from the person as the pole and the robot (which it may push out of
  // its way) let it.
  EXPECT_GT(evasions[0].gap_after, evasions[0].gap_before + 0.1);
  const TimedPath& other = evasions.size() > 1 ? evasions[1].path : problem.paths[1];
  EXPECT_GE(robot_gap(dash, other, 0.2), settings.robot_gap - 0.02);
  for (double t = 0; t <= 1.2; t += 0.05) {
    const Vec3 p = dash.at(t);
    EXPECT_LE(p.y(), 6 - 0.2 + 1e-9) << "t " << t;
    EXPECT_GE(poles(p, 1.0) - 0.2, settings.static_gap - 1e-9) << "t " << t;
  }
}

TEST(Evasion, TheMostUrgentRobotDashesFirstAndTheNextKeepsClearOfItsDash) {
  const planner::Instance world = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // Two robots side by side in a person's way; the nearer one moves first.
  const EvasionProblem problem =
      holding(world, {Vec3(4.2, 3.25, 1), Vec3(3.8, 2.8, 1)}, {person_at(3, 3, Vec3(0.8, 0, 0))});
  const auto evasions = planner::plan_evasions(problem);
  ASSERT_EQ(evasions.size(), 2u);
  EXPECT_EQ(evasions[0].robot, 1);
  EXPECT_EQ(evasions[1].robot, 0);
  EXPECT_GE(robot_gap(evasions[0].path, evasions[1].path, 0.2), 0.0);
}

TEST(Evasion, ARobotTrackingLeftCloserToAnotherThanTheGapStillDashes) {
  const planner::Instance world = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  // 3 cm between their surfaces, less than robot_gap: holding would not pass either.
  const EvasionProblem problem =
      holding(world, {Vec3(3.75, 3, 1), Vec3(3.75, 2.57, 1)}, {person_at(3, 3, Vec3(0.8, 0, 0))});
  const auto evasions = planner::plan_evasions(problem);
  ASSERT_FALSE(evasions.empty());
  EXPECT_EQ(evasions[0].robot, 0);
  EXPECT_GT(evasions[0].gap_after, evasions[0].gap_before);
  const TimedPath& other = evasions.size() > 1 ? evasions[1].path : problem.paths[1];
  EXPECT_GE(robot_gap(evasions[0].path, other, 0.2), 0.02);
}

TEST(Evasion, ARobotBoxedInByOthersPushesOneOutOfItsWay) {
  // A planar fleet (no escape up or down): a person walks at a robot flanked by two others 15 cm
  // from it, reaching it in about a second. Its own dashes squeeze past a neighbour at best.
  const planner::Instance world = empty_instance(Vec3(0, 0, 0.1), Vec3(6, 6, 0.1), 0.2, 0.1);
  const EvasionProblem problem =
      holding(world, {Vec3(1.8, 3, 0.1), Vec3(1.8, 3.55, 0.1), Vec3(1.8, 2.45, 0.1)},
              {person_at(0.5, 3, Vec3(0.8, 0, 0))});
  planner::EvasionSettings alone;
  alone.pushes = 0;
  const auto boxed = planner::plan_evasions(problem, alone);
  ASSERT_FALSE(boxed.empty());
  ASSERT_EQ(boxed[0].robot, 0);
  EXPECT_LT(boxed[0].gap_after, alone.clear_gap);

  const planner::EvasionSettings settings;
  const auto evasions = planner::plan_evasions(problem, settings);
  ASSERT_FALSE(evasions.empty());
  EXPECT_EQ(evasions[0].robot, 0);
  EXPECT_EQ(evasions[0].making_room_for, -1);
  EXPECT_GT(evasions[0].gap_after, boxed[0].gap_after + 0.05);
  // A neighbour was pushed for it, keeping at least as much room from the person, and every
  // robot keeps its gap to every other on the paths they end up with.
  std::vector<TimedPath> paths = problem.paths;
  int pushed = 0;
  for (const planner::Evasion& evasion : evasions) {
    paths[evasion.robot] = evasion.path;
    if (evasion.making_room_for != 0) continue;
    ++pushed;
    EXPECT_GE(evasion.gap_after, std::min(settings.clear_gap, evasion.gap_before));
  }
  EXPECT_EQ(pushed, 1);
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      EXPECT_GE(robot_gap(paths[a], paths[b], 0.2), settings.robot_gap - 0.02) << a << " " << b;
}

TEST(Evasion, APlanarFleetDashesInItsPlane) {
  const planner::Instance world = empty_instance(Vec3(0, 0, 0.1), Vec3(6, 6, 0.1), 0.2, 0.1);
  const EvasionProblem problem =
      holding(world, {Vec3(3.6, 3, 0.1)}, {person_at(3, 3, Vec3(0.8, 0, 0))});
  planner::EvasionSettings settings;
  settings.speed = 0.5;
  const auto evasions = planner::plan_evasions(problem, settings);
  ASSERT_EQ(evasions.size(), 1u);
  for (const Vec3& p : evasions[0].path.waypoints) EXPECT_DOUBLE_EQ(p.z(), 0.1);
  EXPECT_GT(evasions[0].gap_after, evasions[0].gap_before);
}

}  // namespace
}  // namespace lf::test
