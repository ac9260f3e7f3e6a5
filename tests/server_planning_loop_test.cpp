// The server's replanning loop without the network: plans that keep the current one until they
// can take over, robots off their plans, holds and kept plans, refuges, the triggers (periodic,
// event, one-shot) and the emergency stop.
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
#include "tests/support/fleet_model_records.hpp"
#include "tests/support/instances.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

using server::FleetModel;
using server::GoalState;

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

// A person walking along y = 3 towards a00 at (3, 3), 2 m away.
server::ReportedObstacle person_towards_a00() {
  server::ReportedObstacle person;
  person.id = "person";
  person.shape = planner::CylinderObstacle{planner::Vec2(1, 3), 0.25, 0, 1.8};
  person.velocity = Vec3(0.8, 0, 0);
  return person;
}

TEST(PlanningLoop, ARobotWhoseGoalAPersonWillCrossWaitsClearOfThemAndTheStatusSaysSo) {
  LoopFixture f;
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(3, 3, 1)), now);
  f.fleet.on_robot_state(state_at("a01", Vec3(1, 5, 1)), now);
  f.fleet.set_goals({{"a00", Vec3(3, 3, 1)}, {"a01", Vec3(2, 5, 1)}}, now);
  f.fleet.upsert_obstacles({person_towards_a00()}, now);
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

// One-shot plans to the goals themselves: a goal a person will cross gets no refuge, where the
// robot would wait for good since nothing replans it. The plan ends at the goal, and the goal set
// counts as planned; the agents' safety filter keeps the robot clear of the person meanwhile.
TEST(PlanningLoop, OneShotPlansTheGoalsThemselvesEvenWhereAPersonWillCross) {
  LoopFixture f;
  f.loop.set_settings(settings_at(10, server::PlanTrigger::one_shot));
  const auto now = wall_now_ms();
  f.fleet.on_robot_state(state_at("a00", Vec3(3, 3, 1)), now);
  f.fleet.set_goals({{"a00", Vec3(3, 3, 1)}}, now);
  f.fleet.upsert_obstacles({person_towards_a00()}, now);
  const server::FleetPlan plan = f.loop.replan_once();
  ASSERT_EQ(plan.origin, "solved") << plan.message;
  EXPECT_TRUE(plan.refuges.empty());
  EXPECT_LE((plan.paths[0].back() - Vec3(3, 3, 1)).norm(), f.base.target_radius);
  EXPECT_TRUE(f.loop.goal_set_planned());

  // Periodic replanning sends it to a refuge instead (ARobotWhoseGoalAPersonWillCross...).
  f.loop.set_settings(settings_at(10));
  EXPECT_EQ(f.loop.replan_once().refuges, (std::vector<std::string>{"a00"}));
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
