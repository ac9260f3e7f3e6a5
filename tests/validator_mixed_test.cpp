// The independent validator on mixed fleets: each agent judged by its own radius, step and kind,
// and each pair by its two bodies (world/robot_body.hpp), failing where it should and only there.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <string>

#include "planner/validator/validator.hpp"
#include "tests/support/straight_paths.hpp"

namespace lf::planner {
namespace {

// A 10 x 10 x 4 m workspace of multirotors with agent_radius 0.1 and d = 0.5 unless they say.
Instance mixed_instance() {
  Instance instance;
  instance.workspace = {Vec3(0, 0, 0), Vec3(10, 10, 4)};
  instance.agent_radius = 0.1;
  instance.target_radius = 0.1;
  instance.travel_distance = 0.5;
  return instance;
}

// An agent of the instance's defaults (named fields: AgentTask's optional ones stay unset).
AgentTask task(const std::string& id, const Vec3& start, const Vec3& goal) {
  AgentTask agent;
  agent.id = id;
  agent.start = start;
  agent.goal = goal;
  return agent;
}

AgentTask multirotor(const std::string& id, const Vec3& start, const Vec3& goal, double radius) {
  AgentTask agent = task(id, start, goal);
  agent.radius = radius;
  return agent;
}

// A ground robot r 0.25 whose top is at 0.4 m, standing on the floor z = 0.
AgentTask rover(const std::string& id, const Vec3& start, const Vec3& goal) {
  AgentTask agent = task(id, start, goal);
  agent.kind = RobotKind::ground;
  agent.radius = 0.25;
  agent.height = 0.4;
  return agent;
}

using test::straight_solution;

// True when some violation is about `agent` and its sentence contains every fragment.
bool has_violation(const ValidationReport& report, const std::string& agent,
                   std::initializer_list<std::string> fragments) {
  return std::any_of(report.violations.begin(), report.violations.end(), [&](const Violation& v) {
    return v.agent == agent && std::all_of(fragments.begin(), fragments.end(), [&](const auto& f) {
             return v.what.find(f) != std::string::npos;
           });
  });
}

// A large (r 0.3) and a small (r 0.1) multirotor side by side, `gap` m apart in y, flying 2 m.
Instance large_and_small(double gap) {
  Instance instance = mixed_instance();
  instance.agents = {multirotor("big", Vec3(1, 1, 1), Vec3(3, 1, 1), 0.3),
                     multirotor("small", Vec3(1, 1 + gap, 1), Vec3(3, 1 + gap, 1), 0.1)};
  return instance;
}

TEST(ValidateMixedInstance, LargeAndSmallMultirotorsKeepTheSumOfTheirRadii) {
  const ValidationReport close = validate_instance(large_and_small(0.35));
  EXPECT_TRUE(has_violation(close, "big",
                            {"agent big and agent small: starts are 0.35 m apart",
                             "closer than their radii 0.3 + 0.1 = 0.4"}))
      << close.summary();
  EXPECT_TRUE(has_violation(close, "big", {"goals are 0.35 m apart"})) << close.summary();
  EXPECT_EQ(close.violations.size(), 2u) << close.summary();
  const ValidationReport apart = validate_instance(large_and_small(0.45));
  EXPECT_TRUE(apart.ok()) << apart.summary();
}

TEST(ValidateMixedSolution, LargeAndSmallMultirotorsKeepTheSumOfTheirRadii) {
  Instance instance = large_and_small(0.45);
  std::vector<Path> paths = straight_solution(instance, 5);
  const ValidationReport apart = validate_solution(instance, paths);
  EXPECT_TRUE(apart.ok()) << apart.summary();
  // The small one swerves to 0.35 m from the large one's line at step 2.
  paths[1][2].y() = 1.35;
  const ValidationReport close = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(close, "big",
                            {"agent big and agent small come 0.35 m apart during step 1 -> 2",
                             "closer than their radii 0.3 + 0.1 = 0.4"}))
      << close.summary();
  EXPECT_EQ(close.violations.size(), 1u) << close.summary();
}

// A small multirotor flying straight over a ground robot that stays where it is, at height z.
Instance overflight(double z) {
  Instance instance = mixed_instance();
  instance.agents = {multirotor("flyer", Vec3(4, 5, z), Vec3(6, 5, z), 0.1),
                     rover("rover", Vec3(5, 5, 0), Vec3(5, 5, 0))};
  return instance;
}

TEST(ValidateMixedSolution, MultirotorFliesOverAGroundRobotAboveItsHeightAndRadius) {
  // The rover's top is at 0.4; the flyer's centre keeps 0.4 + 0.1 = 0.5 above the floor.
  const Instance high = overflight(0.55);
  const ValidationReport over = validate_solution(high, straight_solution(high, 4));
  EXPECT_TRUE(over.ok()) << over.summary();
  EXPECT_TRUE(validate_instance(high).ok());
  const Instance low = overflight(0.45);
  const ValidationReport into = validate_solution(low, straight_solution(low, 4));
  EXPECT_TRUE(has_violation(
      into, "flyer",
      {"agent flyer and agent rover come 0 m apart horizontally during step "
       "1 -> 2",
       "closer than their radii 0.1 + 0.25 = 0.35",
       "with agent flyer below z = 0.5, agent rover's height 0.4 + agent flyer's radius 0.1"}))
      << into.summary();
  EXPECT_EQ(into.violations.size(), 1u) << into.summary();
}

TEST(ValidateMixedInstance, MultirotorStartOverAGroundRobot) {
  Instance instance = overflight(0.55);
  instance.agents[0].start = Vec3(5.1, 5, 0.45);  // above the rover, below 0.5
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "flyer",
                            {"agent flyer and agent rover: starts are 0.1 m apart horizontally"}))
      << report.summary();
  instance.agents[0].start.z() = 0.55;
  EXPECT_TRUE(validate_instance(instance).ok()) << validate_instance(instance).summary();
}

TEST(ValidateMixedSolution, EachAgentsStepIsItsOwn) {
  Instance instance = mixed_instance();
  instance.agents = {task("fast", Vec3(1, 1, 1), Vec3(1.9, 1, 1)),
                     task("slow", Vec3(1, 3, 1), Vec3(1.9, 3, 1))};
  instance.agents[1].max_speed = 1.0;  // d = 1 m/s * 0.2 s = 0.2 m
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  EXPECT_TRUE(has_violation(
      report, "slow",
      {"agent slow: step 0 -> 1 is 0.3 m long", "longer than its max_speed * step_duration = 0.2"}))
      << report.summary();
  EXPECT_EQ(report.violations.size(), 3u) << report.summary();  // its three steps, none of fast's
  const ValidationReport slower = validate_solution(instance, straight_solution(instance, 5));
  EXPECT_TRUE(slower.ok()) << slower.summary();
}

TEST(ValidateMixed, EachAgentKeepsItsOwnRadiusFromObstacles) {
  Instance instance = mixed_instance();
  instance.obstacles = {SphereObstacle{Vec3(5, 5, 1), 0.5}};
  // Both pass 0.75 m from the sphere's centre, 0.25 m from its surface.
  instance.agents = {multirotor("big", Vec3(4, 5.75, 1), Vec3(6, 5.75, 1), 0.3),
                     multirotor("small", Vec3(4, 4.25, 1), Vec3(6, 4.25, 1), 0.1)};
  const ValidationReport solution = validate_solution(instance, straight_solution(instance, 4));
  EXPECT_TRUE(has_violation(solution, "big",
                            {"agent big: segment of step 1 -> 2", "0.25 m from obstacles[0]",
                             "closer than its radius 0.3"}))
      << solution.summary();
  EXPECT_FALSE(has_violation(solution, "small", {}));
  instance.agents[0].start = Vec3(5, 5.75, 1);
  const ValidationReport start = validate_instance(instance);
  EXPECT_TRUE(has_violation(start, "big", {"agent big: start", "closer than its radius 0.3"}))
      << start.summary();
  EXPECT_EQ(start.violations.size(), 1u) << start.summary();
}

TEST(ValidateMixedSolution, EachAgentKeepsItsOwnRadiusFromPeople) {
  Instance instance = mixed_instance();
  MovingObstacle person;
  person.id = "p1";
  person.shape = CylinderObstacle{Vec2(5, 5), 0.25, 0, 2};  // standing still
  instance.moving_obstacles = {person};
  // Both pass 0.5 m from the person's axis, 0.25 m from its side.
  instance.agents = {multirotor("big", Vec3(4, 5.5, 1), Vec3(6, 5.5, 1), 0.3),
                     multirotor("small", Vec3(4, 4.5, 1), Vec3(6, 4.5, 1), 0.1)};
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 4));
  EXPECT_TRUE(has_violation(report, "big",
                            {"agent big: step 1 -> 2",
                             "comes within its radius 0.3 of moving "
                             "obstacle 'p1'"}))
      << report.summary();
  EXPECT_EQ(report.violations.size(), 1u) << report.summary();
}

TEST(ValidateMixed, GroundRobotKeepsItsStartsHeight) {
  Instance instance = mixed_instance();
  instance.agents = {rover("rover", Vec3(1, 1, 0), Vec3(3, 1, 0))};
  std::vector<Path> paths = straight_solution(instance, 5);
  EXPECT_TRUE(validate_solution(instance, paths).ok());
  paths[0][2].z() = 0.1;
  const ValidationReport climb = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(climb, "rover",
                            {"agent rover: point 2", "z = 0.1 is off its start's plane z = 0"}))
      << climb.summary();
  EXPECT_EQ(climb.violations.size(), 1u) << climb.summary();
  instance.agents[0].goal.z() = 0.3;
  EXPECT_TRUE(has_violation(validate_instance(instance), "rover",
                            {"agent rover: goal", "z = 0.3 is off its start's plane z = 0"}));
}

TEST(ValidateMixedInstance, KindsRadiiAndHeightsMustMakeSense) {
  Instance planar = mixed_instance();
  planar.workspace = {Vec3(0, 0, 0), Vec3(10, 10, 0)};
  planar.agents = {task("a", Vec3(1, 1, 0), Vec3(2, 1, 0))};
  planar.agents[0].kind = RobotKind::multirotor;
  EXPECT_TRUE(has_violation(validate_instance(planar), "a",
                            {"agent a: kind multirotor is not allowed in a planar workspace"}));
  Instance instance = mixed_instance();
  instance.workspace.max.y() = 1;
  instance.agents = {multirotor("wide", Vec3(1, 0.5, 1), Vec3(2, 0.5, 1), 0.6),
                     multirotor("bad", Vec3(5, 0.5, 1), Vec3(6, 0.5, 1), -0.1),
                     rover("low", Vec3(8, 0.5, 0.5), Vec3(9, 0.5, 0.5))};
  const ValidationReport fields = validate_instance(instance);
  EXPECT_TRUE(has_violation(fields, "bad", {"agent bad: radius must be a positive finite number"}))
      << fields.summary();
  EXPECT_TRUE(has_violation(fields, "low", {"agent low: height 0.4 must be above its start's z"}))
      << fields.summary();
  instance.agents.resize(1);
  const ValidationReport wide = validate_instance(instance);
  EXPECT_TRUE(has_violation(wide, "wide",
                            {"agent wide: radius 0.6 does not fit the workspace",
                             "2 * radius = 1.2 is more than its y extent 1"}))
      << wide.summary();
  EXPECT_EQ(wide.violations.size(), 1u) << wide.summary();
}

TEST(ValidateMixedSolution, EachKindHasItsOwnAccelerationBound) {
  Instance instance = mixed_instance();
  instance.max_acceleration = 0;         // multirotors, the workspace's kind: kinematic
  instance.ground_max_acceleration = 1;  // a ground robot's velocity changes by 0.2 m/s a step
  instance.agents = {task("flyer", Vec3(1, 5, 1), Vec3(3, 5, 1)),
                     rover("rover", Vec3(1, 1, 0), Vec3(3, 1, 0))};
  // Both leap from rest to 2.5 m/s at once; only the rover's kind forbids it.
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 4));
  EXPECT_TRUE(has_violation(report, "rover",
                            {"agent rover: at waypoint 0 the velocity changes by 2.5 m/s",
                             "more than max_acceleration.ground * step_duration = 0.2"}))
      << report.summary();
  EXPECT_EQ(report.violations.size(), 1u) << report.summary();
  instance.ground_max_acceleration = 0;
  const ValidationReport kinematic = validate_solution(instance, straight_solution(instance, 4));
  EXPECT_TRUE(kinematic.ok()) << kinematic.summary();
}

TEST(ValidateMixedSolution, FlownCurvesKeepEachPairsBodiesApart) {
  Instance instance = large_and_small(0.45);
  instance.max_acceleration = 3;
  // Both start at their cruising speed, so the curves are the straight lines 0.45 m apart.
  for (AgentTask& agent : instance.agents) agent.velocity = Vec3(2.5, 0, 0);
  instance.agents[0].goal.x() = 4;
  instance.agents[1].goal.x() = 4;
  std::vector<Path> paths = straight_solution(instance, 6);
  for (Path& path : paths) path.push_back(path.back());  // and then it must brake, too hard
  const ValidationReport apart = validate_solution(instance, paths);
  EXPECT_FALSE(has_violation(apart, "big", {"flown curves"})) << apart.summary();
  // The small one's waypoint 3 is pulled 0.1 m towards the large one: 0.35 m there, and its curve
  // 0.375 m, short of the 0.4 their radii need.
  paths[1][3].y() -= 0.1;
  const ValidationReport close = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(close, "big",
                            {"agent big and agent small come", "on their flown curves",
                             "closer than their radii 0.3 + 0.1 = 0.4"}))
      << close.summary();
}

}  // namespace
}  // namespace lf::planner
