// Mixed fleets in one plan: robots of different radii, speeds and kinds planned together, judged
// by sampling the flown plan against the bodies (world/robot_body.hpp), independently of the
// planner's own checks.
#include <gtest/gtest.h>

#include "planner/io/instance_json.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/step_dynamics.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"
#include "world/plan_reference.hpp"

namespace lf::test {
namespace {

using planner::PlanResult;
using planner::PlanStatus;
using world::ReferencePiece;

// Where agent i's flown reference is at time k + u steps (kinematic plans: the straight steps).
Vec3 flown_at(const Instance& instance, const planner::Path& path, std::size_t i, int k, double u,
              bool limited) {
  const auto at = [&](int j) { return path[std::clamp<int>(j, 0, path.size() - 1)]; };
  if (!limited) return at(k) + u * (at(k + 1) - at(k));
  // From waypoint k to k + 1 the curve runs over the later half of piece k, then the earlier half
  // of piece k + 1.
  const Vec3 before_start = path[0] - instance.agents[i].velocity * instance.step_duration;
  const auto waypoint = [&](int j) { return j < 0 ? before_start : at(j); };
  if (u < 0.5) {
    return ReferencePiece{waypoint(k - 1), waypoint(k), waypoint(k + 1)}.position(0.5 + u);
  }
  return ReferencePiece{waypoint(k), waypoint(k + 1), waypoint(k + 2)}.position(u - 0.5);
}

// Every pair's bodies apart at 200 samples per step; each step within the agent's own d_i; ground
// robots in their plane. Returns the closest call's slack (metres beyond touching).
double judge(const Instance& instance, const PlanResult& result) {
  const bool limited = planner::StepDynamics::of(instance, 0).limited();
  const std::size_t n = instance.agents.size();
  double slack = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(result.paths.front().size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& path = result.paths[i];
    for (int k = 0; k + 1 < steps; ++k) {
      EXPECT_LE((path[k + 1] - path[k]).norm(), instance.step_of(i) + 1e-9)
          << instance.agents[i].id << " step " << k;
      if (instance.kind_of(i) == planner::RobotKind::ground) {
        EXPECT_EQ(path[k].z(), instance.agents[i].start.z()) << instance.agents[i].id;
      }
    }
  }
  for (int k = 0; k + 1 < steps; ++k) {
    for (int s = 0; s < 200; ++s) {
      const double u = s / 200.0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a = flown_at(instance, result.paths[i], i, k, u, limited);
        for (std::size_t j = 0; j < i; ++j) {
          const Vec3 b = flown_at(instance, result.paths[j], j, k, u, limited);
          double lo = -1, hi = 1;  // bisect the margin by which this pair is apart
          for (int it = 0; it < 30; ++it) {
            const double mid = 0.5 * (lo + hi);
            (world::bodies_apart(instance.body_of(i), a, instance.body_of(j), b, mid) ? lo : hi) =
                mid;
          }
          slack = std::min(slack, lo);
        }
      }
    }
  }
  return slack;
}

PlanResult plan_file(const std::string& name, double seconds = 5) {
  const Instance instance =
      planner::read_instance_file(std::string(LF_SOURCE_DIR) + "/examples/" + name);
  planner::PlannerOptions options;
  options.time_limit = std::chrono::milliseconds(static_cast<int>(seconds * 1000));
  return planner::plan(instance, options);
}

TEST(MixedFleet, TheExampleArenaIsSolvedWithEveryBodyApart) {
  const Instance instance =
      planner::read_instance_file(std::string(LF_SOURCE_DIR) + "/examples/mixed_arena.json");
  const PlanResult result = plan_file("mixed_arena.json");
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  EXPECT_GE(judge(instance, result), -1e-6);
}

// A small multirotor flies straight over a ground robot that drives under its line; both
// kinematic. A large one at the same height would have to go around.
Instance overflight(double flyer_z, double flyer_radius) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 3, 2), 0.1, 0.2);
  instance.max_acceleration = 0;
  AgentTask flyer{"cf01", Vec3(0.5, 1.5, flyer_z), Vec3(5.5, 1.5, flyer_z)};
  flyer.radius = flyer_radius;
  AgentTask rover{"ugv1", Vec3(3, 0.4, 0.2), Vec3(3, 2.6, 0.2)};
  rover.kind = planner::RobotKind::ground;
  rover.radius = 0.3;
  rover.height = 0.5;
  instance.agents = {flyer, rover};
  return instance;
}

TEST(MixedFleet, AMultirotorMayPassOverAGroundRobotOnlyAboveItsHeightPlusItsRadius) {
  for (const double z : {0.7, 0.45, 1.5}) {
    const Instance instance = overflight(z, 0.1);
    planner::PlannerOptions options;
    options.time_limit = std::chrono::seconds(3);
    const PlanResult result = planner::plan(instance, options);
    ASSERT_EQ(result.status, PlanStatus::solved) << "z " << z << ": " << result.message;
    EXPECT_GE(judge(instance, result), -1e-6) << "z " << z;
  }
}

TEST(MixedFleet, StartsThatOverlapAtTheirOwnRadiiAreNamed) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2), 0.1, 0.2);
  AgentTask big{"big1", Vec3(2, 2, 1), Vec3(4, 4, 1)};
  big.radius = 0.3;
  // 0.35 m apart: clear for two small robots (0.2), not for a large and a small one (0.4).
  instance.agents = {big, {"cf02", Vec3(2.35, 2, 1), Vec3(5, 1, 1)}};
  const PlanResult result = planner::plan(instance, {});
  EXPECT_EQ(result.status, PlanStatus::invalid);
  EXPECT_NE(result.message.find("big1 and cf02: starts overlap"), std::string::npos)
      << result.message;
  instance.agents[1].start.x() = 2.45;
  EXPECT_EQ(planner::plan(instance, {}).status, PlanStatus::solved);
}

TEST(MixedFleet, AnAgentThatCannotFitOrIsOfTheWrongKindIsNamed) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0), 0.1, 0.2);
  AgentTask flyer{"cf01", Vec3(2, 2, 0), Vec3(4, 4, 0)};
  flyer.kind = planner::RobotKind::multirotor;
  instance.agents = {flyer};
  EXPECT_EQ(planner::plan(instance, {}).message,
            "agent cf01: kind: a planar workspace holds ground robots only");
  instance.agents[0].kind.reset();
  instance.agents[0].radius = 3.5;
  EXPECT_NE(planner::plan(instance, {}).message.find("agent cf01: radius 3.5"), std::string::npos);
}

// Ground robots' measured starts are a little off their plane (motion capture): still planned,
// in a planar workspace as in a 3-D one (where replan() projects them onto the goal's plane).
TEST(MixedFleet, AGroundRobotMeasuredOffItsPlaneIsStillPlanned) {
  Instance planar = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0), 0.2, 0.2);
  planar.agents = {{"ugv1", Vec3(1, 1, 0.003), Vec3(5, 5, 0)}};
  Instance room = overflight(1.0, 0.1);
  room.agents[1].start.z() = 0.203;
  for (const Instance& instance : {planar, room}) {
    planner::ReplanRequest request;
    request.instance = instance;
    request.options.time_limit = std::chrono::seconds(2);
    request.options.anytime = false;
    const planner::ReplanResult replanned = planner::replan(request);
    ASSERT_EQ(replanned.plan.status, PlanStatus::solved) << replanned.plan.message;
    const std::size_t rover = instance.agents.size() - 1;
    EXPECT_EQ(replanned.plan.paths[rover].front().z(), instance.agents[rover].goal.z());
  }
  EXPECT_NE(planner::plan(room, {}).message.find("ugv1: a ground robot's start must lie in the "
                                                 "plane of its goal"),
            std::string::npos);
}

// A table top (a slab from 0.45 to 0.6 m with no legs) across the middle of the room, with gaps
// at both ends: a ground robot 0.5 m tall must drive round it, one 0.3 m tall may pass under.
TEST(MixedFleet, AGroundRobotsWholeBodyKeepsClearOfATableTopItWouldDriveUnder) {
  for (const double height : {0.5, 0.3}) {
    Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 4, 2), 0.2, 0.2);
    instance.max_acceleration = 0;
    instance.obstacles.push_back(planner::BoxObstacle{Vec3(2.5, 0.8, 0.45), Vec3(3.5, 3.2, 0.6)});
    AgentTask rover{"ugv1", Vec3(1, 2, 0.2), Vec3(5, 2, 0.2)};
    rover.kind = planner::RobotKind::ground;
    rover.height = height;
    instance.agents = {rover};
    ASSERT_TRUE(planner::validate_instance(instance).ok());
    const PlanResult result = planner::plan(instance, {});
    ASSERT_EQ(result.status, PlanStatus::solved) << "height " << height << ": " << result.message;
    EXPECT_TRUE(planner::validate_solution(instance, result.paths).ok()) << "height " << height;
    bool under = false;  // some point of the path within the table's footprint widened by r
    for (const Vec3& p : result.paths[0])
      under = under || (p.x() > 2.3 && p.x() < 3.7 && p.y() > 0.6 && p.y() < 3.4);
    EXPECT_EQ(under, height < 0.45) << "height " << height;
    // The straight line under the table, judged by the validator: refused for the tall robot.
    std::vector<planner::Path> straight{{}};
    for (double x = 1; x < 5; x += 0.2) straight[0].push_back(Vec3(x, 2, 0.2));
    straight[0].push_back(Vec3(5, 2, 0.2));
    EXPECT_EQ(planner::validate_solution(instance, straight).ok(), height < 0.45)
        << "height " << height;
  }
}

Instance example_arena() {
  return planner::read_instance_file(std::string(LF_SOURCE_DIR) + "/examples/mixed_arena.json");
}

// Judged twice: by sampling the bodies here and by the independent validator.
void expect_sound(const Instance& instance, const std::vector<planner::Path>& paths,
                  const std::string& what) {
  PlanResult result;
  result.paths = paths;
  EXPECT_GE(judge(instance, result), -1e-6) << what;
  const auto report = planner::validate_solution(instance, paths);
  EXPECT_TRUE(report.ok()) << what << ": " << report.summary();
}

// Anytime refinement (large neighbourhood search, smoothing) keeps each robot's own limits.
TEST(MixedFleet, AnytimeRefinementImprovesAndKeepsEveryBodyApart) {
  const Instance instance = example_arena();
  planner::PlannerOptions options;
  options.anytime = true;
  options.max_refine_iterations = 400;
  const PlanResult result = planner::plan(instance, options);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  EXPECT_LE(planner::sum_of_costs(result.paths), result.initial_sum_of_costs);
  expect_sound(instance, result.paths, "refined");
}

// The feedback loop on a mixed fleet: a large and a small robot drifted to 0.35 m apart (their
// bodies need 0.4) are repaired apart, a person walks through, and the next replan reuses the
// plan; every plan keeps each body's own clearance from the person too.
TEST(MixedFleet, ReplansRepairReuseAndKeepClearOfAPersonAtEachRobotsOwnRadius) {
  Instance instance = example_arena();
  instance.agents[2].start = instance.agents[0].start + Vec3(0.35, 0, 0);  // sm1 beside mr1
  instance.agents[2].start.z() = instance.agents[0].start.z();
  planner::MovingObstacle person;
  person.id = "person1";
  person.shape = planner::CylinderObstacle{planner::Vec2(4, 6), 0.25, 0, 1.8};
  person.velocity = Vec3(0, -0.6, 0);
  instance.moving_obstacles.push_back(person);
  instance.step_duration = 0.2;
  planner::ReplanRequest request;
  request.instance = instance;
  request.options.time_limit = std::chrono::milliseconds(500);
  const planner::ReplanResult first = planner::replan(request);
  ASSERT_EQ(first.plan.status, PlanStatus::solved) << first.plan.message;
  EXPECT_FALSE(first.repairs.empty());
  const Instance planned = planner::planned_instance(request, first);
  EXPECT_TRUE(world::bodies_apart(planned.body_of(0), planned.agents[0].start, planned.body_of(2),
                                  planned.agents[2].start));
  expect_sound(planned, first.plan.paths, "first replan");

  // A step later, the robots where the plan took them: the plan is reused.
  request.previous = first.plan.paths;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    request.instance.agents[i].start = first.plan.paths[i][1];
    request.instance.agents[i].velocity = Vec3::Zero();
  }
  request.instance.moving_obstacles[0].shape =
      planner::CylinderObstacle{planner::Vec2(4, 6 - 0.6 * 0.2), 0.25, 0, 1.8};
  request.instance.max_acceleration = 0;  // the velocities are not carried here
  request.instance.multirotor_max_acceleration.reset();
  request.instance.ground_max_acceleration.reset();
  const planner::ReplanResult second = planner::replan(request);
  ASSERT_EQ(second.plan.status, PlanStatus::solved) << second.plan.message;
  EXPECT_TRUE(second.reused);
  expect_sound(planner::planned_instance(request, second), second.plan.paths, "second replan");
}

}  // namespace
}  // namespace lf::test
