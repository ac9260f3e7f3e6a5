// Moving obstacles: prediction along the plan's time axis, plans that dodge them (including
// robots resting on a goal a person walks over), the validator's independent check, and files.
#include "planner/moving_obstacles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "planner/clearance_deficit.hpp"
#include "planner/geometry.hpp"
#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::MovingObstacle;
using planner::PlanStatus;
using planner::SphereObstacle;

MovingObstacle walker(Vec2 at, Vec3 velocity, double growth = 0) {
  MovingObstacle moving;
  moving.id = "walker";
  moving.shape = CylinderObstacle{at, 0.25, 0, 2};
  moving.velocity = velocity;
  moving.radius_growth = growth;
  return moving;
}

double distance_to_walker(const Instance& instance, const Vec3& p, int step) {
  const auto& cylinder = std::get<CylinderObstacle>(instance.moving_obstacles[0].shape);
  const Vec2 centre = cylinder.center + instance.moving_obstacles[0].velocity.head<2>() * step *
                                            instance.step_duration;
  return (p.head<2>() - centre).norm();
}

planner::PlanResult plan_for(const Instance& instance, bool anytime = false) {
  planner::PlannerOptions options;
  options.time_limit = std::chrono::milliseconds(2000);
  options.anytime = anytime;
  options.max_refine_iterations = anytime ? 50 : 0;
  return planner::plan(instance, options);
}

TEST(MovingObstacles, PredictsAtConstantVelocityUpToTheHorizon) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 0.5;
  instance.prediction_horizon = 2.0;
  MovingObstacle ball;
  ball.id = "ball";
  ball.shape = SphereObstacle{Vec3(1, 5, 1), 0.3};
  ball.velocity = Vec3(1, 0, 0);
  instance.moving_obstacles.push_back(ball);
  const planner::MovingObstacles moving(instance);
  // At step 2 (1 s) the ball is at x = 2: a robot resting at x = 2 is hit, one at x = 4 is not yet.
  EXPECT_FALSE(moving.move_clear(0, Vec3(2, 5, 1), Vec3(2, 5, 1), 2));
  EXPECT_TRUE(moving.move_clear(0, Vec3(4, 5, 1), Vec3(4, 5, 1), 2));
  // Within the 2 s horizon it reaches x = 3: resting there is unsafe, at x = 4 safe; beyond the
  // horizon nothing is predicted.
  EXPECT_FALSE(moving.rest_clear(0, Vec3(3, 5, 1), 0));
  EXPECT_TRUE(moving.rest_clear(0, Vec3(4, 5, 1), 0));
  EXPECT_TRUE(moving.move_clear(0, Vec3(3, 5, 1), Vec3(3, 5, 1), 4));
}

// A short-lived prediction (a person held still where they are for a moment) binds only until
// its own horizon, a step that crosses it only for the part before; the validator agrees.
TEST(MovingObstacles, AShortLivedPredictionEndsAtItsOwnHorizon) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2), 0.2, 1.5);
  instance.step_duration = 0.5;
  instance.agents.push_back({"a", Vec3(1, 5, 1), Vec3(9, 5, 1)});
  MovingObstacle held = walker(Vec2(5, 5), Vec3::Zero());
  held.horizon = 1.25;  // steps 0 and 1, and half of step 2
  instance.moving_obstacles.push_back(held);
  const planner::MovingObstacles moving(instance);
  const Vec3 on(5, 5, 1), beside(5.6, 5, 1), far(6.5, 5, 1);
  EXPECT_FALSE(moving.move_clear(0, on, on, 1));
  EXPECT_TRUE(moving.move_clear(0, on, on, 3));
  // Step 2 runs 1.0 to 1.5 s: leaving the obstacle is hit, arriving after 1.25 s is not.
  EXPECT_FALSE(moving.move_clear(0, on, far, 2));
  EXPECT_TRUE(moving.move_clear(0, far, beside, 2));  // 0.45 from its centre only after 1.25 s
  EXPECT_FALSE(moving.rest_clear(0, on, 0));
  EXPECT_TRUE(moving.rest_clear(0, on, 3));
  EXPECT_FALSE(moving.position_clear(0, on));

  const Vec3 near(5.3, 5, 1);                                        // within reach of its centre
  std::vector<planner::Path> paths = {{far, far, far, near, near}};  // arrives at 1.5 s
  instance.agents[0] = {"a", far, near};
  const auto report = planner::validate_solution(instance, paths, planner::SolutionScope::prefix);
  EXPECT_TRUE(report.ok()) << report.summary();
  paths = {{far, far, near, near, near}};  // arrives at 1.0 s, still within its horizon
  EXPECT_FALSE(planner::validate_solution(instance, paths, planner::SolutionScope::prefix).ok());
  const Instance back = planner::parse_instance(planner::instance_to_json(instance));
  EXPECT_DOUBLE_EQ(back.moving_obstacles[0].horizon, 1.25);
}

// A walker who stops (at a wall) stands where their velocity took them: the place beyond the stop
// stays clear, the place of the stop stays taken until the horizon, a step that passes the stop
// point after they arrived is hit; the validator agrees and files carry it.
TEST(MovingObstacles, AWalkerWhoStopsStandsWhereTheyStopped) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 0.5;
  instance.prediction_horizon = 4.0;
  instance.agents.push_back({"a", Vec3(5, 8, 1), Vec3(5, 2, 1)});
  MovingObstacle stopping = walker(Vec2(1, 5), Vec3(1, 0, 0));
  stopping.stops_after = 1.25;  // at x = 2.25 from 1.25 s on
  instance.moving_obstacles.push_back(stopping);
  const planner::MovingObstacles moving(instance);
  const Vec3 stop_point(2.25, 5, 1), beyond(3.0, 5, 1);  // beyond: 0.75 from the stop point
  EXPECT_TRUE(moving.rest_clear(0, beyond, 0));          // walking on, it would reach x = 3 at 2 s
  EXPECT_FALSE(moving.rest_clear(0, stop_point, 6));     // 3 s: still there
  EXPECT_FALSE(moving.move_clear(0, stop_point, stop_point, 7));
  // Step 2 (1.0 to 1.5 s) ends by the stop point's side: hit only because it stops there.
  const Vec3 side(2.25, 5.4, 1), off(2.25, 6.4, 1);
  EXPECT_FALSE(moving.move_clear(0, off, side, 2));
  EXPECT_TRUE(moving.move_clear(0, off, Vec3(2.25, 5.6, 1), 2));
  // Without the stop the same place is clear at 3 s, long after the walker passed.
  Instance walking_on = instance;
  walking_on.moving_obstacles[0].stops_after = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(planner::MovingObstacles(walking_on).rest_clear(0, stop_point, 6));
  EXPECT_FALSE(planner::MovingObstacles(walking_on).rest_clear(0, beyond, 0));
  EXPECT_TRUE(planner::MovingObstacles(walking_on).move_clear(0, off, side, 2));

  // A path that comes down to 0.4 m from the stop point by 3.5 s: fine for a walker walking on,
  // not for one who stops; and the other way round for resting beyond it.
  const auto at_y = [](double y) { return Vec3(2.25, y, 1); };
  std::vector<planner::Path> to_stop = {
      {at_y(6.0), at_y(6.0), at_y(6.0), at_y(6.0), at_y(6.0), at_y(5.8), at_y(5.6), at_y(5.4)}};
  instance.agents[0] = {"a", at_y(6.0), at_y(5.4)};
  walking_on.agents[0] = instance.agents[0];
  using planner::SolutionScope;
  EXPECT_FALSE(planner::validate_solution(instance, to_stop, SolutionScope::prefix).ok());
  EXPECT_TRUE(planner::validate_solution(walking_on, to_stop, SolutionScope::prefix).ok());
  std::vector<planner::Path> at_beyond = {{beyond, beyond, beyond, beyond, beyond}};
  instance.agents[0] = {"a", beyond, beyond};
  walking_on.agents[0] = instance.agents[0];
  EXPECT_TRUE(planner::validate_solution(instance, at_beyond, SolutionScope::prefix).ok());
  EXPECT_FALSE(planner::validate_solution(walking_on, at_beyond, SolutionScope::prefix).ok());

  const Instance back = planner::parse_instance(planner::instance_to_json(instance));
  EXPECT_DOUBLE_EQ(back.moving_obstacles[0].stops_after, 1.25);
  EXPECT_TRUE(std::isinf(planner::parse_instance(planner::instance_to_json(walking_on))
                             .moving_obstacles[0]
                             .stops_after));
  nlohmann::json bad = nlohmann::json::parse(planner::instance_to_json(instance));
  bad["moving_obstacles"][0]["stops_after"] = -1;
  try {
    planner::parse_instance(bad.dump());
    FAIL() << "a negative stops_after was accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("moving_obstacles[0] (walker).stops_after"),
              std::string::npos)
        << error.what();
  }
}

// How long resting somewhere stays clear: the rank of places to wait when none is safe.
TEST(MovingObstacles, StepsClearRestingCountUntilTheObstacleArrives) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 0.5;
  instance.prediction_horizon = 5.0;
  instance.moving_obstacles.push_back(walker(Vec2(1, 5), Vec3(1, 0, 0)));
  const planner::MovingObstacles moving(instance);
  // r + R = 0.45: the walker's reach touches x = 3 when its centre is at 2.55 (1.55 s, step 3).
  EXPECT_EQ(moving.steps_clear_resting(0, Vec3(3, 5, 1), 0, 10), 3);
  EXPECT_EQ(moving.steps_clear_resting(0, Vec3(4, 5, 1), 0, 10), 5);  // 2.55 s
  EXPECT_EQ(moving.steps_clear_resting(0, Vec3(4, 5, 1), 2, 10), 3);
  EXPECT_EQ(moving.steps_clear_resting(0, Vec3(4, 8, 1), 0, 10), 10);  // never reached
  EXPECT_EQ(moving.steps_clear_resting(0, Vec3(1.2, 5, 1), 0, 10), 0);
}

TEST(MovingObstacles, AStepIsTowardsOrOutOfTheWayOfAWalkerComingAtTheAgent) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 0.2;
  instance.prediction_horizon = 3.0;
  instance.moving_obstacles.push_back(walker(Vec2(5, 5), Vec3(-0.8, 0, 0)));
  const planner::MovingObstacles moving(instance);
  using Approach = planner::MovingObstacles::Approach;
  const auto approach = [&](const Vec3& p, const Vec3& q, int until = 15) {
    return moving.approach(0, p, q, 0, until, 0.1);
  };
  const Vec3 on_line(4, 5, 1);  // the walker reaches it resting within 1 s
  EXPECT_EQ(approach(on_line, Vec3(4.2, 5, 1)), Approach::closer);
  EXPECT_EQ(approach(on_line, Vec3(4.1, 5.2, 1)), Approach::closer);  // aside, but nearer
  EXPECT_EQ(approach(on_line, Vec3(4, 5.2, 1)), Approach::sideways);
  EXPECT_EQ(approach(on_line, Vec3(3.9, 4.8, 1)), Approach::sideways);
  EXPECT_EQ(approach(on_line, Vec3(4, 5.05, 1)), Approach::unaffected);  // less than the gain
  EXPECT_EQ(approach(on_line, Vec3(3.8, 5, 1)), Approach::unaffected);   // flees along the line
  EXPECT_EQ(approach(on_line, on_line), Approach::unaffected);
  // Behind the walker, or beyond their reach within the look-ahead: nothing to step out of.
  EXPECT_EQ(approach(Vec3(6, 5, 1), Vec3(5.8, 5, 1)), Approach::unaffected);
  EXPECT_EQ(approach(Vec3(2.5, 5, 1), Vec3(2.7, 5, 1)), Approach::closer);  // reached in 2.6 s
  EXPECT_EQ(approach(Vec3(2.5, 5, 1), Vec3(2.7, 5, 1), 5), Approach::unaffected);  // not in 1 s
  EXPECT_EQ(approach(Vec3(1, 5, 1), Vec3(1.2, 5, 1)), Approach::unaffected);       // not in 3 s
}

TEST(MovingObstacles, WithStepAsideFirstARobotInAPocketLeavesAWalkersLineInsteadOfClosingOnThem) {
  // Ground robot between the wall y = 0 and a box, its goal just beyond a person walking along
  // the wall at it: every step within reach is one the person reaches anyway. In the way to the
  // goal's order the first step goes towards them (seen live, docs/planner.md "Stepping out of
  // the way"); stepping aside first, it leaves their line or at least does not close on them.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0));
  instance.obstacles.push_back(BoxObstacle{Vec3(2.7, 1.0, 0), Vec3(3.3, 2.5, 0.5)});
  instance.step_duration = 0.2;
  instance.prediction_horizon = 3;
  instance.agents.push_back({"pocketed", Vec3(2.73, 0.65, 0), Vec3(3.27, 0.43, 0)});
  instance.agents.push_back({"elsewhere", Vec3(1, 4.5, 0), Vec3(5, 4.5, 0)});
  MovingObstacle person = walker(Vec2(3.87, 0.57), Vec3(-0.8, 0, 0), 0.05);
  person.shape = CylinderObstacle{Vec2(3.87, 0.57), 0.3, 0, 1.8};
  instance.moving_obstacles.push_back(person);

  planner::ReplanRequest request;
  request.instance = instance;
  request.options.time_limit = std::chrono::milliseconds(200);
  request.options.step_aside_first = true;
  const auto replanned = planner::replan(request);
  ASSERT_EQ(replanned.plan.status, PlanStatus::solved) << replanned.plan.message;
  const auto& path = replanned.plan.paths[0];
  ASSERT_GE(path.size(), 2u);
  const Vec3& start = instance.agents[0].start;
  EXPECT_GE(distance_to_walker(instance, path[1], 1), distance_to_walker(instance, start, 1));
  EXPECT_GT(std::abs(path[1].y() - 0.57), std::abs(start.y() - 0.57) + 0.05);  // off their line
  const auto report = planner::validate_solution(planner::planned_instance(request, replanned),
                                                 replanned.plan.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
}

TEST(MovingObstacles, UncertaintyInflatesTheRadiusAlongThePlan) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(10, 10, 2));
  instance.step_duration = 1.0;
  instance.moving_obstacles.push_back(walker(Vec2(5, 5), Vec3::Zero(), 0.1));
  const planner::MovingObstacles moving(instance);
  const Vec3 near(5.75, 5, 1);                        // 0.5 from the walker's surface at first
  EXPECT_TRUE(moving.move_clear(0, near, near, 0));   // radius 0.35 by the end of step 0
  EXPECT_FALSE(moving.move_clear(0, near, near, 4));  // 0.75 by the end of step 4
}

TEST(MovingObstacles, PlansDodgeAWalkerCrossingTheirWay) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  for (int i = 0; i < 4; ++i) {
    instance.agents.push_back({agent_name(i), Vec3(0.6, 1.5 + i, 1), Vec3(5.4, 1.5 + i, 1)});
  }
  instance.moving_obstacles.push_back(walker(Vec2(3, 0.3), Vec3(0, 0.8, 0)));
  const auto result = plan_for(instance);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  const auto report = planner::validate_solution(instance, result.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
  // The same plan is not valid once the walker is ignored by the planner: it matters here.
  Instance ignoring = instance;
  ignoring.moving_obstacles.clear();
  EXPECT_FALSE(planner::validate_solution(instance, plan_for(ignoring).paths).ok());
}

TEST(MovingObstacles, RobotsStepOffAGoalSomeoneWillWalkOver) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"sitter", Vec3(3, 3, 1), Vec3(3, 3, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 0.5), Vec3(0, 1.0, 0)));
  instance.prediction_horizon = 6.0;  // long enough to pass the goal and leave it again
  const auto result = plan_for(instance);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  EXPECT_TRUE(planner::validate_solution(instance, result.paths).ok());
  EXPECT_GT(planner::sum_of_costs(result.paths), 0);  // it had to move away and come back
}

TEST(MovingObstacles, ARobotAWalkerCameUpToIsRefusedByPlanAndBacksAwayWithReplan) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"bumped", Vec3(3, 3.3, 1), Vec3(5, 5, 1)});
  instance.agents.push_back({"bystander", Vec3(3.9, 3.3, 1), Vec3(1, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 3), Vec3(0, 0.5, 0)));  // towards it
  const auto refused = plan_for(instance);
  EXPECT_EQ(refused.status, PlanStatus::invalid);
  EXPECT_NE(refused.message.find("agent bumped"), std::string::npos) << refused.message;

  planner::ReplanRequest request;
  request.instance = instance;
  request.options.time_limit = std::chrono::milliseconds(200);
  const auto replanned = planner::replan(request);
  ASSERT_EQ(replanned.plan.status, PlanStatus::solved) << replanned.plan.message;
  ASSERT_EQ(replanned.shrunk_obstacles.size(), 1u);
  EXPECT_EQ(replanned.shrunk_obstacles[0].agent, "bumped");
  EXPECT_FALSE(replanned.shrunk_obstacles[0].may_rest);  // open space all round: it backs away
  EXPECT_TRUE(replanned.repairs.empty());
  const auto& path = replanned.plan.paths[0];
  EXPECT_EQ(path.front(), instance.agents[0].start);
  // It wins the clearance back: never closer than now, and clear of the whole walker soon.
  const double now = distance_to_walker(instance, path.front(), 0);
  for (int k = 1; k < 6; ++k) EXPECT_GE(distance_to_walker(instance, path[k], k), now - 1e-9);
  EXPECT_GE(distance_to_walker(instance, path[4], 4), 0.45);
  // Valid against the cut it reported; against the whole walker only the bumped robot fails.
  Instance planned = instance;
  planned.moving_obstacles = replanned.moving_obstacles;
  EXPECT_TRUE(planner::validate_solution(planned, replanned.plan.paths).ok());
  const auto uncut = planner::validate_solution(instance, replanned.plan.paths);
  ASSERT_FALSE(uncut.ok());
  for (const auto& violation : uncut.violations) EXPECT_EQ(violation.agent, "bumped");
}

TEST(ClearanceDeficit, ARobotThatCannotBackAwayMayHoldStillAndOthersSeeTheWholeRadius) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"bumped", Vec3(3, 3.3, 1), Vec3(5, 5, 1)});
  instance.agents.push_back({"clear", Vec3(4.5, 3, 1), Vec3(1, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 3), Vec3(0, 0.5, 0)));
  Instance walled = instance;
  const auto nowhere = [](int, const Vec3&, const Vec3&) { return false; };
  const auto cornered = planner::fit_moving_obstacles_to_starts(walled, 1.0, nowhere);
  ASSERT_EQ(cornered.size(), 1u);
  EXPECT_TRUE(cornered[0].may_rest);
  const planner::MovingObstacles holding(walled);
  EXPECT_TRUE(holding.move_clear(0, Vec3(3, 3.3, 1), Vec3(3, 3.3, 1), 0));   // may hold still
  EXPECT_FALSE(holding.move_clear(0, Vec3(3, 3.3, 1), Vec3(3, 3.3, 1), 3));  // but not for long
  EXPECT_FALSE(holding.move_clear(1, Vec3(3, 3.3, 1), Vec3(3, 3.3, 1), 0));  // not another robot

  Instance open = instance;
  const auto anywhere = [](int, const Vec3&, const Vec3&) { return true; };
  const auto backing = planner::fit_moving_obstacles_to_starts(open, 0.2, anywhere);
  ASSERT_EQ(backing.size(), 1u);
  EXPECT_FALSE(backing[0].may_rest);
  const planner::MovingObstacles backs(open);
  EXPECT_TRUE(backs.position_clear(0, Vec3(3, 3.3, 1)));
  EXPECT_FALSE(backs.move_clear(0, Vec3(3, 3.3, 1), Vec3(3, 3.3, 1), 0));  // must not hold
  EXPECT_TRUE(backs.move_clear(0, Vec3(3, 3.3, 1), Vec3(3, 3.5, 1), 0));   // backs away
  EXPECT_FALSE(backs.position_clear(1, Vec3(3, 3.3, 1)));
}

TEST(ClearanceDeficit, ARobotSqueezedBetweenTwoWalkersHoldsAndTheFleetStillGetsAPlan) {
  // Inside both walkers' clearances: backing away from either one alone is possible, so each
  // cut alone assumes a way back, but every step leads into one or the other. The search would
  // find the robot trapped at its root; it must hold still instead, and the bystander move on.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.step_duration = 0.2;
  instance.prediction_horizon = 3;
  instance.agents.push_back({"squeezed", Vec3(3, 3, 1), Vec3(5, 5, 1)});
  instance.agents.push_back({"bystander", Vec3(1, 1, 1), Vec3(1, 4, 1)});
  MovingObstacle below = walker(Vec2(3, 2.6), Vec3(0, 0.5, 0));
  MovingObstacle above = walker(Vec2(3, 3.4), Vec3(0, -0.5, 0));
  below.id = "below";
  above.id = "above";
  instance.moving_obstacles = {below, above};

  planner::ReplanRequest request;
  request.instance = instance;
  request.options.time_limit = std::chrono::milliseconds(200);
  const auto replanned = planner::replan(request);
  ASSERT_TRUE(replanned.plan.status == PlanStatus::solved ||
              replanned.plan.status == PlanStatus::partial)
      << planner::to_string(replanned.plan.status) << ": " << replanned.plan.message;
  ASSERT_EQ(replanned.plan.paths.size(), 2u);
  const auto& squeezed = replanned.plan.paths[0];
  ASSERT_GE(squeezed.size(), 2u);
  EXPECT_EQ(squeezed[1], instance.agents[0].start);  // holds through step 0
  int holds = 0;
  for (const auto& cut : replanned.shrunk_obstacles)
    holds += cut.agent == "squeezed" && cut.may_rest;
  EXPECT_EQ(holds, 2);
  const auto& bystander = replanned.plan.paths[1];
  EXPECT_GT((bystander.back() - bystander.front()).norm(), 0.15);  // the others go on
  Instance planned = instance;
  planned.moving_obstacles = replanned.moving_obstacles;
  EXPECT_TRUE(
      planner::validate_solution(planned, replanned.plan.paths, planner::SolutionScope::prefix)
          .ok());
}

TEST(ClearanceDeficit, ADipLetsARobotStepAsideFromAPersonWalkingAtItButNotTowardsThem) {
  // The walker comes straight at the robot, 1 cm inside its clearance (0.25 + 0.2). Winning
  // clearance at once allows only fleeing along the walker's line; a dip of 5 cm lets it step
  // aside at 45 degrees, and still never towards the walker nor past the dip's bound.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  const Vec3 start(3, 3.44, 1);
  instance.agents.push_back({"ahead", start, Vec3(5, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 3), Vec3(0, 0.8, 0)));
  const auto anywhere = [](int, const Vec3&, const Vec3&) { return true; };
  const Vec3 aside = start + 0.2 * Vec3(1, 1, 0).normalized();
  const Vec3 towards(3, 3.34, 1);

  Instance strict = instance;
  planner::fit_moving_obstacles_to_starts(strict, 0.2, anywhere);
  const planner::MovingObstacles fleeing(strict);
  EXPECT_FALSE(fleeing.move_clear(0, start, aside, 0));

  Instance dipping = instance;
  const auto cuts = planner::fit_moving_obstacles_to_starts(
      dipping, 0.2, anywhere, planner::Backing::where_possible, planner::Dip{0.05, 0.1});
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_FALSE(cuts[0].may_rest);
  EXPECT_NEAR(cuts[0].deficit, 0.01 + 0.05, 1e-3);
  const planner::MovingObstacles stepping(dipping);
  EXPECT_TRUE(stepping.move_clear(0, start, aside, 0));
  EXPECT_FALSE(stepping.move_clear(0, start, towards, 0));

  // Deeper than the bound allows a dip for: the cut is what the robot is inside by, as without.
  Instance deep = instance;
  deep.agents[0].start = Vec3(3, 3.32, 1);
  const auto deep_cuts = planner::fit_moving_obstacles_to_starts(
      deep, 0.2, anywhere, planner::Backing::where_possible, planner::Dip{0.05, 0.1});
  ASSERT_EQ(deep_cuts.size(), 1u);
  EXPECT_NEAR(deep_cuts[0].deficit, 0.45 - 0.32, 1e-3);
}

TEST(MovingObstacles, AChangingReachIsCheckedExactlyWithinTheStep) {
  // Against dense sampling: random motions, reaches that grow or shrink during the step.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-1, 1), reach(0, 0.8);
  int clear = 0, blocked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 a0(coordinate(rng), coordinate(rng), 0), a1(coordinate(rng), coordinate(rng), 0);
    const Vec3 b0(coordinate(rng), coordinate(rng), 0), b1(coordinate(rng), coordinate(rng), 0);
    const double r0 = reach(rng), r1 = reach(rng);
    double least = 1e9;
    for (int i = 0; i <= 4000; ++i) {
      const double s = i / 4000.0;
      least = std::min(least,
                       ((a0 + s * (a1 - a0)) - (b0 + s * (b1 - b0))).norm() - (r0 + s * (r1 - r0)));
    }
    if (std::abs(least) < 1e-3) continue;  // too close to call by sampling
    EXPECT_EQ(planner::swept_clear_of_changing_reach(a0, a1, b0, b1, r0, r1), least > 0)
        << "trial " << trial << " least " << least;
    (least > 0 ? clear : blocked)++;
  }
  EXPECT_GT(clear, 500);
  EXPECT_GT(blocked, 500);
}

TEST(ClearanceDeficit, ACutRecoversFromTimeZeroSoKeepingTodaysDistanceIsNotEnough) {
  // The walker stands still 0.4 m from the robot (inside 0.2 + 0.25): the robot may keep 0.4 m
  // only at time 0, and must gain recovery * t during step 0, so sliding round it is refused.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"bumped", Vec3(3, 3.4, 1), Vec3(5, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 3), Vec3::Zero()));
  const auto anywhere = [](int, const Vec3&, const Vec3&) { return true; };
  const auto cuts = planner::fit_moving_obstacles_to_starts(instance, 0.2, anywhere);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_FALSE(cuts[0].may_rest);
  EXPECT_NEAR(cuts[0].deficit, 0.45 - 0.4, 1e-3);
  const planner::MovingObstacles moving(instance);
  const Vec3 start(3, 3.4, 1);
  EXPECT_TRUE(moving.position_clear(0, start));
  const double angle = 0.2 / 0.4;  // an arc of 0.2 m round the walker, same distance
  const Vec3 round(3 + 0.4 * std::sin(angle), 3 + 0.4 * std::cos(angle), 1);
  EXPECT_FALSE(moving.move_clear(0, start, round, 0));
  EXPECT_FALSE(moving.move_clear(0, start, Vec3(3, 3.43, 1), 0));  // gains too little
  EXPECT_TRUE(moving.move_clear(0, start, Vec3(3, 3.6, 1), 0));    // backs away
  // The cut is gone after deficit / recovery = 0.25 s: from then on the whole radius.
  EXPECT_FALSE(moving.move_clear(0, Vec3(3, 3.44, 1), Vec3(3, 3.44, 1), 1));
  EXPECT_TRUE(moving.move_clear(0, Vec3(3, 3.46, 1), Vec3(3, 3.46, 1), 1));
  // The validator, by another method, agrees.
  Instance mover = instance;
  mover.agents[0].goal = Vec3(3, 3.6, 1);
  EXPECT_TRUE(planner::validate_solution(mover, {{start, Vec3(3, 3.6, 1)}}).ok());
  mover.agents[0].goal = round;
  EXPECT_FALSE(planner::validate_solution(mover, {{start, round}}).ok());
}

TEST(PartialPlans, ATimeoutReturnsACollisionFreePrefixWhenAskedTo) {
  // Two robots swapping ends of a dead-end corridor too narrow to pass: no solution exists.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(4, 0.5, 0));
  instance.agents.push_back({"west", Vec3(0.3, 0.25, 0), Vec3(3.7, 0.25, 0)});
  instance.agents.push_back({"east", Vec3(3.7, 0.25, 0), Vec3(0.3, 0.25, 0)});
  planner::PlannerOptions options;
  options.time_limit = std::chrono::milliseconds(100);
  const auto nothing = planner::plan(instance, options);
  EXPECT_EQ(nothing.status, PlanStatus::timeout);
  EXPECT_EQ(nothing.message, "no solution before the deadline");
  EXPECT_TRUE(nothing.paths.empty());
  options.partial_on_timeout = true;
  const auto prefix = planner::plan(instance, options);
  ASSERT_EQ(prefix.status, PlanStatus::partial) << prefix.message;
  ASSERT_EQ(prefix.paths.size(), 2u);
  EXPECT_GT(prefix.paths[0].size(), 1u);
  EXPECT_TRUE(
      planner::validate_solution(instance, prefix.paths, planner::SolutionScope::prefix).ok());
  EXPECT_FALSE(planner::validate_solution(instance, prefix.paths).ok());  // not at the goals
}

TEST(MovingObstacles, RefinementAndReplanningKeepClear) {
  Instance instance = random_arena(12, 91);
  // Along y = 2.6, clear of every start of this instance.
  instance.moving_obstacles.push_back(walker(Vec2(0.3, 2.6), Vec3(0.9, 0.0, 0), 0.05));
  const auto refined = plan_for(instance, true);
  ASSERT_EQ(refined.status, PlanStatus::solved) << refined.message;
  EXPECT_TRUE(planner::validate_solution(instance, refined.paths).ok());

  planner::ReplanRequest request;
  request.instance = instance;
  request.previous = refined.paths;
  request.options.time_limit = std::chrono::milliseconds(200);
  const auto replanned = planner::replan(request);
  ASSERT_EQ(replanned.plan.status, PlanStatus::solved) << replanned.plan.message;
  // Clear of the whole walker (nobody was cut), ending at the goals or at refuges off its line.
  const Instance planned = planner::planned_instance(request, replanned);
  EXPECT_EQ(planned.moving_obstacles.size(), 1u);
  EXPECT_TRUE(replanned.shrunk_obstacles.empty());
  EXPECT_TRUE(planner::validate_solution(planned, replanned.plan.paths).ok());
}

TEST(MovingObstacles, FilesCarryThemAndRejectMovingBoxes) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.agents.push_back({"a", Vec3(1, 1, 1), Vec3(5, 5, 1)});
  instance.moving_obstacles.push_back(walker(Vec2(3, 1), Vec3(0.2, 0.5, 0), 0.1));
  instance.step_duration = 0.1;
  const Instance back = planner::parse_instance(planner::instance_to_json(instance));
  ASSERT_EQ(back.moving_obstacles.size(), 1u);
  EXPECT_EQ(back.moving_obstacles[0].id, "walker");
  EXPECT_EQ(back.moving_obstacles[0].velocity, Vec3(0.2, 0.5, 0));
  EXPECT_DOUBLE_EQ(back.step_duration, 0.1);
  const std::string moving_box = R"({"workspace": {"min": [0,0,0], "max": [6,6,2]},
    "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2, "agents": [],
    "moving_obstacles": [{"id": "cart", "type": "box", "min": [1,1,0], "max": [2,2,1]}]})";
  try {
    planner::parse_instance(moving_box);
    FAIL() << "a moving box was accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("moving_obstacles[0] (cart).type"), std::string::npos)
        << error.what();
  }
}

// Hedges (MovingObstacle::hedge): guesses at where a person may be instead (held still, walking
// back). A plan keeps clear of them when one can; replan() drops them when none can be found in
// its share of the time, and plans for the likely motion alone.
Instance corridor_with_hedge(Vec3 hedge_velocity) {
  // A dead end: the robot at x = 0.5 of a corridor 1.2 m wide, its goal at x = 3.5.
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(4, 1.2, 2));
  instance.agents.push_back({"a", Vec3(0.5, 0.6, 1), Vec3(3.5, 0.6, 1)});
  MovingObstacle hedge = walker(Vec2(1.5, 0.6), hedge_velocity);
  hedge.id = "walker (turning back)";
  hedge.shape = CylinderObstacle{Vec2(1.5, 0.6), 0.5, 0, 2};
  hedge.hedge = true;
  instance.moving_obstacles.push_back(hedge);
  return instance;
}

planner::ReplanRequest hedge_request(const Instance& instance, double share) {
  planner::ReplanRequest request;
  request.instance = instance;
  request.options.time_limit = std::chrono::milliseconds(400);
  request.options.anytime = false;
  request.hedge_share = share;
  return request;
}

TEST(Hedges, AreDroppedWhenNoPlanClearsThem) {
  // Walking back into the dead end faster than the robot flies: no plan clears it.
  const Instance instance = corridor_with_hedge(Vec3(-1.5, 0, 0));
  const planner::ReplanResult kept = planner::replan(hedge_request(instance, 0));
  EXPECT_NE(kept.plan.status, PlanStatus::solved);
  EXPECT_FALSE(kept.hedges_dropped);

  const planner::ReplanRequest request = hedge_request(instance, 0.5);
  const planner::ReplanResult dropped = planner::replan(request);
  ASSERT_EQ(dropped.plan.status, PlanStatus::solved) << dropped.plan.message;
  EXPECT_TRUE(dropped.hedges_dropped);
  EXPECT_TRUE(dropped.moving_obstacles.empty());
  const Instance planned = planner::planned_instance(request, dropped);
  EXPECT_TRUE(planner::validate_solution(planned, dropped.plan.paths).ok());
  EXPECT_FALSE(
      planner::validate_solution(instance, dropped.plan.paths).ok());  // it meets the hedge
}

TEST(Hedges, AreKeptClearOfWhenAPlanCan) {
  // Walking away from the robot, ahead of it: following behind clears it.
  const Instance instance = corridor_with_hedge(Vec3(1.0, 0, 0));
  const planner::ReplanResult result = planner::replan(hedge_request(instance, 0.5));
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  EXPECT_FALSE(result.hedges_dropped);
  ASSERT_EQ(result.moving_obstacles.size(), 1u);
  EXPECT_TRUE(planner::validate_solution(instance, result.plan.paths).ok());
}

TEST(Hedges, RoundTripThroughInstanceFilesAndABadFlagIsNamed) {
  const Instance instance = corridor_with_hedge(Vec3(1.0, 0, 0));
  const Instance back = planner::parse_instance(planner::instance_to_json(instance));
  ASSERT_EQ(back.moving_obstacles.size(), 1u);
  EXPECT_TRUE(back.moving_obstacles[0].hedge);
  auto document = nlohmann::json::parse(planner::instance_to_json(instance));
  document["moving_obstacles"][0]["hedge"] = "yes";
  try {
    planner::parse_instance(document.dump());
    FAIL() << "a hedge of \"yes\" was accepted";
  } catch (const std::exception& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("moving_obstacles[0] (walker (turning back)).hedge: expected true or "
                            "false",
                            0),
              0u)
        << message;
  }
}

}  // namespace
}  // namespace lf::test
