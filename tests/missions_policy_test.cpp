// Unit tests of lf_missions, the policies of lf-missiond, without a network: goal sampling
// (region, obstacles, spacing, seeds), asynchronous, synchronous and following missions, the
// goal book's bookkeeping across reconnects, slot assignment and the statistics' arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "bench/roadmap_reachability.hpp"
#include "clients/missiond/async_mission.hpp"
#include "clients/missiond/follow_mission.hpp"
#include "clients/missiond/goal_sampler.hpp"
#include "clients/missiond/mission_mode.hpp"
#include "clients/missiond/mission_region.hpp"
#include "clients/missiond/mission_statistics.hpp"
#include "clients/missiond/slot_assignment.hpp"
#include "clients/missiond/sync_mission.hpp"
#include "planner/io/instance_scenario.hpp"

namespace lf::missions {
namespace {

const std::vector<std::string> kRobots = {"cf01", "cf02", "cf03", "cf04"};

// A 6 x 6 x 2 m arena with a pole of radius 0.5 in the middle, robots of radius 0.2.
scenario::Scenario arena() {
  scenario::Scenario fleet;
  fleet.workspace = {Vec3(0, 0, 0), Vec3(6, 6, 2)};
  fleet.obstacles.push_back(world::CylinderObstacle{world::Vec2(3, 3), 0.5, 0, 2});
  fleet.agent_radius = 0.2;
  fleet.target_radius = 0.1;
  fleet.travel_distance = 0.2;
  for (int i = 0; i < 4; ++i)
    fleet.agents.push_back({kRobots[i], Vec3(0.5 + i, 0.5, 1), Vec3(0.5 + i, 0.5, 1)});
  return fleet;
}

std::vector<RobotObservation> robots_at_starts() {
  std::vector<RobotObservation> robots;
  for (int i = 0; i < 4; ++i) {
    RobotObservation robot;
    robot.id = kRobots[i];
    robot.seen = true;
    robot.position = Vec3(0.5 + i, 0.5, 1);
    robots.push_back(robot);
  }
  return robots;
}

GoalSampler sampler(std::uint64_t seed = 1) {
  const scenario::Scenario fleet = arena();
  return GoalSampler(fleet, default_region(fleet), seed);
}

double clearance_to_pole(const Vec3& p) {
  return std::hypot(p.x() - 3, p.y() - 3) - 0.5;
}

// Accepts every order with increasing goal ids, as the server would.
struct FakeServer {
  std::int64_t next_id = 100;
  std::map<std::string, std::int64_t> goal_of;

  std::vector<GoalAccepted> accept(const std::vector<GoalOrder>& orders) {
    std::vector<GoalAccepted> accepted;
    for (const GoalOrder& order : orders) {
      goal_of[order.robot] = next_id;
      accepted.push_back({order.robot, next_id++});
    }
    return accepted;
  }
  GoalTransition transition(const Mission& mission, const std::string& robot,
                            const std::string& to) {
    const RobotRecord& record = *mission.book().find(robot);
    return {robot, goal_of.at(robot), *record.goal, to, ""};
  }
};

std::set<std::string> robots_of(const std::vector<GoalOrder>& orders) {
  std::set<std::string> robots;
  for (const GoalOrder& order : orders) robots.insert(order.robot);
  return robots;
}

// --- regions and sampling ---

TEST(MissionRegion, DefaultIsTheWorkspaceShrunkByTheRadiusAndClipsToIt) {
  const scenario::Scenario fleet = arena();
  const Region region = default_region(fleet);
  EXPECT_TRUE(region.min.isApprox(Vec3(0.2, 0.2, 0.2)));
  EXPECT_TRUE(region.max.isApprox(Vec3(5.8, 5.8, 1.8)));
  const auto clipped = clip_region({Vec3(-1, 1, 1), Vec3(2, 9, 1)}, fleet);
  ASSERT_TRUE(clipped);
  EXPECT_TRUE(clipped->min.isApprox(Vec3(0.2, 1, 1)));
  EXPECT_TRUE(clipped->max.isApprox(Vec3(2, 5.8, 1)));
  EXPECT_FALSE(clip_region({Vec3(7, 7, 1), Vec3(8, 8, 1)}, fleet));

  scenario::Scenario ground = fleet;
  ground.workspace = {Vec3(0, 0, 0), Vec3(6, 6, 0)};
  const Region plane = default_region(ground);
  EXPECT_EQ(plane.min.z(), 0);
  EXPECT_EQ(plane.max.z(), 0);
  EXPECT_EQ(clip_region({Vec3(1, 1, 5), Vec3(2, 2, 5)}, ground)->min.z(), 0);
}

TEST(GoalSampler, GoalsStayInTheRegionClearOfObstaclesAndOfOccupiedPoints) {
  const scenario::Scenario fleet = arena();
  const Region region{Vec3(1, 1, 0.5), Vec3(5, 5, 1.5)};
  GoalSampler goals(fleet, region, 7);
  const std::vector<Vec3> occupied = {Vec3(2, 2, 1), Vec3(4, 4, 1), Vec3(1.5, 4.5, 1)};
  for (int i = 0; i < 500; ++i) {
    const auto goal = goals.sample(std::nullopt, occupied);
    ASSERT_TRUE(goal);
    EXPECT_TRUE(region.contains(*goal)) << goal->transpose();
    EXPECT_GE(clearance_to_pole(*goal), fleet.agent_radius + 0.05) << goal->transpose();
    for (const Vec3& q : occupied) EXPECT_GE((*goal - q).norm(), 2 * 0.2 + 0.1);
  }
  EXPECT_DOUBLE_EQ(goals.spacing(), 0.5);
  EXPECT_FALSE(goals.goal_valid(Vec3(3, 3.6, 1), {}));  // 0.1 m from the pole
  EXPECT_TRUE(goals.goal_valid(Vec3(3, 3.9, 1), {}));   // 0.4 m from it
  EXPECT_FALSE(goals.goal_valid(Vec3(2.3, 2, 1), occupied));
  EXPECT_FALSE(goals.goal_valid(Vec3(0.5, 0.5, 1), {}));  // outside the region
}

// A mixed fleet: a large multirotor (0.4 m), the small default ones (0.2 m) and a ground robot
// (0.25 m, top at 0.5 m, on the plane z = 0.25).
scenario::Scenario mixed_arena() {
  scenario::Scenario fleet = arena();
  fleet.agents[0].radius = 0.4;
  fleet.agents[3].kind = world::RobotKind::ground;
  fleet.agents[3].radius = 0.25;
  fleet.agents[3].height = 0.5;
  fleet.agents[3].start = fleet.agents[3].goal = Vec3(3.5, 0.5, 0.25);
  return fleet;
}

TEST(GoalSampler, EachRobotOfAMixedFleetGetsGoalsForItsOwnBody) {
  const scenario::Scenario fleet = mixed_arena();
  GoalSampler goals(fleet, default_region(fleet), 7);
  // 0.3 m from the pole: room for a small robot (0.2 + 0.05), not the large one (0.4 + 0.05).
  EXPECT_TRUE(goals.goal_valid("cf02", Vec3(3, 3.8, 1), {}));
  EXPECT_FALSE(goals.goal_valid("cf01", Vec3(3, 3.8, 1), {}));
  EXPECT_FALSE(goals.goal_valid("cf01", Vec3(0.3, 3, 1), {}));  // the wall within its radius
  // Spaced by bodies: large and small need 0.6 + 0.1 m, two small ones 0.4 + 0.1 m.
  const std::vector<Occupant> small_at = {{"cf02", Vec3(2, 2, 1)}};
  EXPECT_FALSE(goals.goal_valid("cf01", Vec3(2.65, 2, 1), small_at));
  EXPECT_TRUE(goals.goal_valid("cf03", Vec3(2.65, 2, 1), small_at));
  // Over the ground robot: clear above its top plus the flyer's radius and the margin only.
  const std::vector<Occupant> rover_at = {{"cf04", Vec3(2, 4.5, 0.25)}};
  EXPECT_FALSE(goals.goal_valid("cf02", Vec3(2, 4.5, 0.75), rover_at));
  EXPECT_TRUE(goals.goal_valid("cf02", Vec3(2, 4.5, 0.85), rover_at));
  // The ground robot's goals are on its plane, below the multirotors' region.
  EXPECT_FALSE(goals.goal_valid("cf04", Vec3(2, 2, 1), {}));
  std::vector<Occupant> occupied = small_at;
  for (int i = 0; i < 200; ++i) {
    const auto large = goals.sample("cf01", std::nullopt, occupied);
    ASSERT_TRUE(large);
    EXPECT_GE(clearance_to_pole(*large), 0.4 + 0.05) << large->transpose();
    EXPECT_GE((*large - Vec3(2, 2, 1)).norm(), 0.4 + 0.2 + 0.1) << large->transpose();
    EXPECT_GE(large->z(), 0.4);
    const auto rover = goals.sample("cf04", std::nullopt, occupied);
    ASSERT_TRUE(rover);
    EXPECT_DOUBLE_EQ(rover->z(), 0.25);
    EXPECT_GE(clearance_to_pole(*rover), 0.25 + 0.05) << rover->transpose();
  }
}

TEST(GoalSampler, TheSameSeedGivesTheSameGoalsAndAnotherSeedOthers) {
  GoalSampler a = sampler(42), b = sampler(42), c = sampler(43);
  bool differs = false;
  for (int i = 0; i < 50; ++i) {
    const auto ga = a.sample(std::nullopt, {}), gb = b.sample(std::nullopt, {});
    const auto gc = c.sample(std::nullopt, {});
    ASSERT_TRUE(ga && gb && gc);
    EXPECT_EQ(*ga, *gb);
    differs |= *ga != *gc;
  }
  EXPECT_TRUE(differs);
}

TEST(GoalSampler, AvoidsGoalsNextToTheRobotAndGivesUpWhenNothingFits) {
  GoalSampler goals = sampler(3);
  const Vec3 from(1, 1, 1);
  for (int i = 0; i < 200; ++i) EXPECT_GE((*goals.sample(from, {}) - from).norm(), 0.4);
  const scenario::Scenario fleet = arena();
  GoalSampler tight(fleet, {Vec3(1, 1, 1), Vec3(1.2, 1.2, 1)}, 1);
  EXPECT_FALSE(tight.sample(std::nullopt, {Vec3(1.1, 1.1, 1)}));
}

// Walls around the corner x, y > 4.5 close off a pocket that no robot outside can reach: the
// benchmarks' reachability test (the planner's roadmap) keeps goals out of it, lf-missiond's
// default does not look.
TEST(GoalSampler, ReachableFromKeepsGoalsOutOfPocketsCutOffFromThePoint) {
  scenario::Scenario fleet = arena();
  fleet.obstacles.push_back(world::BoxObstacle{Vec3(4.3, 4.3, 0), Vec3(4.5, 6, 2)});
  fleet.obstacles.push_back(world::BoxObstacle{Vec3(4.3, 4.3, 0), Vec3(6, 4.5, 2)});
  const auto in_pocket = [](const Vec3& p) { return p.x() > 4.5 && p.y() > 4.5; };
  SamplerOptions reachable;
  reachable.reachable = bench::roadmap_reachable_from(planner::to_instance(fleet), Vec3(1, 1, 1));
  GoalSampler checked(fleet, default_region(fleet), 5, reachable);
  GoalSampler unchecked(fleet, default_region(fleet), 5);
  int unchecked_in_pocket = 0;
  for (int i = 0; i < 400; ++i) {
    const auto goal = checked.sample(std::nullopt, {});
    ASSERT_TRUE(goal);
    EXPECT_FALSE(in_pocket(*goal)) << goal->transpose();
    unchecked_in_pocket += in_pocket(*unchecked.sample(std::nullopt, {}));
  }
  EXPECT_GT(checked.unreachable_candidates(), 0);
  EXPECT_GT(unchecked_in_pocket, 0);
  EXPECT_EQ(unchecked.unreachable_candidates(), 0);
}

// --- mission modes ---

// lf-missiond and the launcher read --mode from this one table and refuse a bad one alike.
TEST(MissionMode, NamesRoundTripAndABadNameListsThemAll) {
  for (const MissionMode mode : {MissionMode::async, MissionMode::sync, MissionMode::follow})
    EXPECT_EQ(parse_mission_mode(to_string(mode)), mode);
  EXPECT_STREQ(to_string(MissionMode::follow), "follow");
  EXPECT_FALSE(parse_mission_mode("Sync"));
  EXPECT_FALSE(parse_mission_mode(""));
  EXPECT_EQ(bad_mission_mode("fast"), "expected async, sync or follow, got 'fast'");
}

// --- asynchronous missions ---

TEST(AsyncMission, GivesEveryRobotAGoalAndANewOneOnlyWhenItArrives) {
  AsyncMission mission(kRobots, {}, sampler());
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  EXPECT_TRUE(mission.orders(0).empty());  // not started
  mission.start(0);
  const auto first = mission.orders(0);
  ASSERT_EQ(robots_of(first).size(), 4u);
  for (std::size_t i = 0; i < first.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((first[i].position - first[j].position).norm(), 0.5);
  mission.accepted(server.accept(first), 0.1);
  EXPECT_EQ(mission.book().in_flight(), 4);
  EXPECT_TRUE(mission.orders(1).empty());

  mission.observe_transition(server.transition(mission, "cf02", "reached"), 5);
  const auto next = mission.orders(5.05);
  ASSERT_EQ(robots_of(next), std::set<std::string>{"cf02"});
  for (const GoalOrder& order : first)  // clear of the others' goals
    if (order.robot != "cf02") {
      EXPECT_GE((next[0].position - order.position).norm(), 0.5);
    }
  mission.accepted(server.accept(next), 5.1);

  const auto& stats = mission.statistics();
  EXPECT_EQ(stats.counts().sent, 5);
  ASSERT_EQ(stats.reached().size(), 1u);
  EXPECT_EQ(stats.reached()[0].robot, "cf02");
  EXPECT_DOUBLE_EQ(stats.reached()[0].duration_s(), 5);
  EXPECT_NEAR(stats.reached()[0].distance_m, (first[1].position - Vec3(1.5, 0.5, 1)).norm(), 1e-9);
  EXPECT_NEAR(mission.book().find("cf02")->waited_s, 0.05, 1e-9);
}

TEST(AsyncMission, AFailedGoalIsReplacedAfterThePause) {
  GoalBookSettings settings;
  settings.retry_pause_s = 2;
  AsyncMission mission(kRobots, settings, sampler());
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  mission.accepted(server.accept(mission.orders(0)), 0);
  mission.observe_transition(server.transition(mission, "cf03", "failed"), 3);
  EXPECT_TRUE(mission.orders(4).empty());
  EXPECT_EQ(robots_of(mission.orders(5)), std::set<std::string>{"cf03"});
  EXPECT_EQ(mission.statistics().counts().failed, 1);
  // Transitions of goals that are no longer the robot's (superseded) change nothing.
  mission.observe_transition({"cf03", 1, Vec3(1, 1, 1), "reached", ""}, 6);
  EXPECT_TRUE(mission.statistics().reached().empty());
}

TEST(AsyncMission, TheCreationEventMayOvertakeTheReply) {
  AsyncMission mission(kRobots, {}, sampler());
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  const auto orders = mission.orders(0);
  mission.observe_transition({"cf01", 7, orders[0].position, "active", ""}, 0.01);
  mission.observe_transition({"cf01", 7, orders[0].position, "reached", ""}, 2);
  ASSERT_EQ(mission.statistics().reached().size(), 1u);
  EXPECT_EQ(mission.statistics().reached()[0].goal_id, 7);
}

// --- reconnects ---

TEST(GoalBook, AfterAReconnectVanishedGoalsAreReachedOrResentAndPendingOrdersAdopted) {
  AsyncMission mission(kRobots, {}, sampler());
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  const auto orders = mission.orders(0);
  mission.accepted(server.accept({orders[0], orders[1], orders[2]}), 0.1);  // cf04's reply lost

  auto robots = robots_at_starts();
  robots[0].position = orders[0].position;     // cf01 arrived while the server was down
  robots[1].goal_id = server.goal_of["cf02"];  // cf02's goal survived the restart
  robots[1].goal = orders[1].position;
  robots[3].goal_id = 555;  // cf04's order was made before the connection dropped
  robots[3].goal = orders[3].position;
  mission.observe_fleet(robots, 20);  // cf03: its goal vanished, it is not there

  EXPECT_EQ(mission.book().find("cf01")->assignment, Assignment::arrived);
  EXPECT_EQ(mission.statistics().reached().size(), 1u);
  EXPECT_EQ(mission.book().find("cf02")->assignment, Assignment::active);
  EXPECT_EQ(mission.book().find("cf04")->goal_id, 555);
  EXPECT_TRUE(mission.book().find("cf03")->resend);
  const auto again = mission.orders(20);
  ASSERT_EQ(robots_of(again), (std::set<std::string>{"cf01", "cf03"}));
  for (const GoalOrder& order : again)
    if (order.robot == "cf03") {
      EXPECT_EQ(order.position, orders[2].position);  // as it was
    }
  mission.accepted(server.accept(again), 20.1);
  EXPECT_EQ(mission.statistics().counts().resent, 1);
  EXPECT_DOUBLE_EQ(mission.book().find("cf03")->assigned_s, 0);  // its clock runs on
}

// --- synchronous missions ---

TEST(SyncMission, WaitsForEveryRobotAndThenGivesAllNewGoalsAtOnce) {
  SyncMission mission(kRobots, {}, sampler());
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  const auto first = mission.orders(0);
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(mission.rounds(), 1);
  mission.accepted(server.accept(first), 0);
  mission.observe_transition(server.transition(mission, "cf01", "reached"), 2);
  mission.observe_transition(server.transition(mission, "cf02", "reached"), 3);
  mission.observe_transition(server.transition(mission, "cf03", "reached"), 4);
  EXPECT_TRUE(mission.orders(4.5).empty());
  mission.observe_transition(server.transition(mission, "cf04", "reached"), 6);
  const auto second = mission.orders(6);
  EXPECT_EQ(robots_of(second).size(), 4u);
  EXPECT_EQ(mission.rounds(), 2);
  for (std::size_t i = 0; i < second.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((second[i].position - second[j].position).norm(), 0.5);
  mission.accepted(server.accept(second), 6);
  for (const GoalOrder& order : second)
    mission.observe_transition(server.transition(mission, order.robot, "reached"), 10);
  // Those that arrived early waited for the last: 4, 3, 2 and 0 seconds.
  const auto& reached = mission.statistics().reached();
  ASSERT_EQ(reached.size(), 8u);
  std::map<std::string, double> waited;
  for (std::size_t i = 4; i < 8; ++i) waited[reached[i].robot] = reached[i].waited_s;
  EXPECT_DOUBLE_EQ(waited["cf01"], 4);
  EXPECT_DOUBLE_EQ(waited["cf02"], 3);
  EXPECT_DOUBLE_EQ(waited["cf03"], 2);
  EXPECT_DOUBLE_EQ(waited["cf04"], 0);
  const Distribution waits = mission.statistics().waits();  // 0, 0, 0, 0, 0, 2, 3, 4
  EXPECT_DOUBLE_EQ(waits.median, 0);
  EXPECT_DOUBLE_EQ(waits.mean, 9.0 / 8);
  EXPECT_DOUBLE_EQ(waits.max, 4);
}

TEST(SyncMission, DoesNotStartARoundWithoutEveryRobotAndRetriesAFailedOneAlone) {
  SyncMission mission(kRobots, {}, sampler());
  FakeServer server;
  auto robots = robots_at_starts();
  robots[2].seen = false;
  mission.observe_fleet(robots, 0);
  mission.start(0);
  EXPECT_TRUE(mission.orders(0).empty());
  mission.observe_position("cf03", Vec3(2.5, 0.5, 1), false);
  mission.accepted(server.accept(mission.orders(1)), 1);
  mission.observe_transition(server.transition(mission, "cf01", "reached"), 2);
  mission.observe_transition(server.transition(mission, "cf02", "failed"), 2);
  EXPECT_TRUE(mission.orders(2.5).empty());  // the pause
  EXPECT_EQ(robots_of(mission.orders(3.5)), std::set<std::string>{"cf02"});
  EXPECT_EQ(mission.rounds(), 1);
}

// --- following ---

TEST(SlotAssignment, CircleSlotsAreEvenlySpacedAndTheAssignmentIsOptimal) {
  const auto slots = circle_slots(Vec3(1, 2, 1), 1.0, 4);
  ASSERT_EQ(slots.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR((slots[k] - Vec3(1, 2, 1)).norm(), 1.0, 1e-12);
    EXPECT_NEAR((slots[k] - slots[(k + 1) % 4]).norm(), std::sqrt(2.0), 1e-12);
  }
  EXPECT_EQ(assign_min_cost({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}), (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(assign_min_cost({{1, 1}, {1, 1}}), (std::vector<int>{0, 1}));  // ties: lower column
  EXPECT_EQ(assign_min_cost({{5, 1, 9}}), (std::vector<int>{1}));
  const std::vector<Vec3> robots = {Vec3(1, 3.1, 1), Vec3(2.1, 2, 1), Vec3(1, 0.9, 1),
                                    Vec3(-0.1, 2, 1)};
  EXPECT_EQ(assign_slots(robots, slots), (std::vector<int>{1, 0, 3, 2}));
}

TEST(TargetPath, StartsAtTheCentreStaysInsideAndMovesAtTheSpeed) {
  const Region region{Vec3(0.2, 0.2, 0.2), Vec3(5.8, 5.8, 1.8)};
  const TargetPath path(region, 1.0, 0.5);
  EXPECT_TRUE(path.at(0).isApprox(Vec3(3, 3, 1)));
  double travelled = 0;
  const double lap = path.length() / 0.5;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = path.at(lap * i / 1000), q = path.at(lap * (i + 1) / 1000);
    travelled += (q - p).norm();
    EXPECT_GE(p.x(), 1.2 - 1e-9);
    EXPECT_LE(p.x(), 4.8 + 1e-9);
    EXPECT_GE(p.y(), 1.2 - 1e-9);
    EXPECT_LE(p.y(), 4.8 + 1e-9);
  }
  EXPECT_NEAR(travelled, path.length(), 1e-3 * path.length());
  EXPECT_GT(path.length(), 4 * 3.6);  // a figure-eight across a 3.6 m box
}

TEST(FollowMission, SlotsCircleTheTargetAndAreResentWhenItMoves) {
  const scenario::Scenario fleet = arena();
  FollowSettings follow;
  follow.radius = 0.8;
  follow.speed = 0.3;
  follow.resend_distance = 0.25;
  // A region without the pole, so that every slot is free.
  const Region region{Vec3(3.6, 0.2, 0.2), Vec3(5.8, 5.8, 1.8)};
  FollowMission mission(kRobots, {}, GoalSampler(fleet, region, 1), follow);
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  const auto first = mission.orders(0);
  ASSERT_EQ(first.size(), 4u);
  const Vec3 target = mission.target_at(0);
  std::map<std::string, int> slot_of;
  const auto slots = mission.slots_around(target);
  for (const GoalOrder& order : first) {
    EXPECT_NEAR((order.position - target).norm(), 0.8, 1e-9);
    for (int k = 0; k < 4; ++k)
      if ((order.position - slots[k]).norm() < 1e-9) slot_of[order.robot] = k;
  }
  EXPECT_EQ(slot_of.size(), 4u);  // one slot each
  mission.accepted(server.accept(first), 0);

  EXPECT_TRUE(mission.orders(0.5).empty());  // moved 0.15 m: not yet
  const auto second = mission.orders(1.0);   // moved about 0.3 m
  ASSERT_EQ(second.size(), 4u);
  const Vec3 moved = mission.target_at(1.0);
  EXPECT_GT((moved - target).norm(), 0.25);
  const auto new_slots = mission.slots_around(moved);
  for (const GoalOrder& order : second)  // each robot keeps its place in the formation
    EXPECT_NEAR((order.position - new_slots[slot_of[order.robot]]).norm(), 0, 1e-9);
  mission.accepted(server.accept(second), 1.0);
  EXPECT_EQ(mission.statistics().counts().superseded, 4);
}

// The paper's box-wearing robot: the target is a reported obstacle, and the slots go round where
// it will be `lead_s` ahead; nothing is sent before it is seen, other obstacles do not count.
TEST(FollowMission, AnObservedTargetIsFollowedWhereItWillBe) {
  const scenario::Scenario fleet = arena();
  FollowSettings follow;
  follow.radius = 0.8;
  follow.resend_distance = 0.25;
  follow.target = "leader";
  follow.lead_s = 0.5;
  const Region region{Vec3(3.6, 0.2, 0.2), Vec3(5.8, 5.8, 1.8)};
  FollowMission mission(kRobots, {}, GoalSampler(fleet, region, 1), follow);
  FakeServer server;
  mission.observe_fleet(robots_at_starts(), 0);
  mission.start(0);
  EXPECT_TRUE(mission.orders(0).empty());  // the target has not been reported
  mission.observe_obstacle("someone", Vec3(4.7, 3, 0), Vec3::Zero());
  EXPECT_TRUE(mission.orders(0.1).empty());
  mission.observe_obstacle("leader", Vec3(4.7, 3, 0), Vec3(0, 0.4, 0));
  const auto first = mission.orders(0.2);
  ASSERT_EQ(first.size(), 4u);
  const Vec3 led(4.7, 3.2, region.centre().z());  // 0.5 s ahead at 0.4 m/s, at the region's z
  for (const GoalOrder& order : first) EXPECT_NEAR((order.position - led).norm(), 0.8, 1e-9);
  mission.accepted(server.accept(first), 0.2);
  mission.observe_obstacle("leader", Vec3(4.7, 3.1, 0), Vec3(0, 0.4, 0));
  EXPECT_TRUE(mission.orders(0.5).empty());  // moved 0.1 m: not yet
  mission.observe_obstacle("leader", Vec3(4.7, 3.3, 0), Vec3(0, 0.4, 0));
  EXPECT_EQ(mission.orders(1.0).size(), 4u);
}

// The navigation study's goals: uniform in a disc (its bounding square, the rest refused).
TEST(MissionRegion, AGoalDiscKeepsGoalsInsideItUniformly) {
  const scenario::Scenario fleet = arena();
  const auto region = disc_region({1.5, 4.5, 1.2}, 1.0, fleet);
  ASSERT_TRUE(region);
  EXPECT_TRUE(region->min.isApprox(Vec3(0.3, 3.3, 1)));
  EXPECT_TRUE(region->max.isApprox(Vec3(2.7, 5.7, 1)));
  EXPECT_FALSE(region->contains(Vec3(0.4, 3.4, 1)));  // a corner of the square
  EXPECT_TRUE(region->contains(Vec3(1.5, 4.5, 1)));
  EXPECT_FALSE(disc_region({1.5, 4.5, 1.4}, 1.0, fleet));  // 0.1 m past the shrunk workspace
  GoalSampler goals(fleet, *region, 3);
  int inner = 0;
  constexpr int kGoals = 2000;
  for (int i = 0; i < kGoals; ++i) {
    const auto goal = goals.sample(std::nullopt, {});
    ASSERT_TRUE(goal);
    const double r = std::hypot(goal->x() - 1.5, goal->y() - 4.5);
    EXPECT_LE(r, 1.2 + 1e-9);
    EXPECT_DOUBLE_EQ(goal->z(), 1);
    inner += r <= 1.2 / std::sqrt(2.0);
  }
  // Uniform over the area: half the goals within R / sqrt(2) (uniform in the radius: 0.71).
  EXPECT_NEAR(static_cast<double>(inner) / kGoals, 0.5, 0.05);
}

// --- statistics ---

TEST(MissionStatistics, GoalsPerMinuteWindowAndMedians) {
  MissionStatistics stats(30);
  stats.start(10);
  EXPECT_EQ(stats.goals_per_minute(10), 0);
  for (int i = 0; i < 6; ++i) {  // reached at 20, 30, ..., 70
    ReachedGoal goal;
    goal.robot = "cf01";
    goal.assigned_s = 10 + 10 * i;
    goal.reached_s = 20 + 10 * i;
    goal.distance_m = i + 1;
    goal.waited_s = i % 2;
    stats.note_reached(goal);
  }
  EXPECT_EQ(stats.counts().reached, 6);
  EXPECT_DOUBLE_EQ(stats.goals_per_minute(70), 6.0);         // 6 in 60 s
  EXPECT_DOUBLE_EQ(stats.recent_goals_per_minute(70), 6.0);  // 50, 60, 70 in 30 s
  EXPECT_DOUBLE_EQ(stats.recent_goals_per_minute(100), 0.0);
  EXPECT_DOUBLE_EQ(stats.recent_goals_per_minute(25), 4.0);  // 1 in the 15 s since start
  EXPECT_DOUBLE_EQ(stats.distances().median, 3.5);
  EXPECT_DOUBLE_EQ(stats.distances().mean, 3.5);
  EXPECT_DOUBLE_EQ(stats.durations().median, 10);
  EXPECT_DOUBLE_EQ(stats.waits().max, 1);
  const Distribution odd = describe({5, 1, 3});
  EXPECT_EQ(odd.count, 3u);
  EXPECT_DOUBLE_EQ(odd.median, 3);
  EXPECT_DOUBLE_EQ(odd.min, 1);
  EXPECT_EQ(describe({}).count, 0u);
}

}  // namespace
}  // namespace lf::missions
