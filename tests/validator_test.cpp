// Behaviour of the independent validator: correct solutions pass, and every kind of instance or
// solution violation is caught and names the agent or field it concerns.
#include "planner/validator/validator.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "tests/support/straight_paths.hpp"
#include "world/segment_distance.hpp"

namespace lf::planner {
namespace {

constexpr double kRadius = 0.2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 10 m cube and two agents each moving 3 m along +x, on parallel lines 4 m apart.
Instance two_agent_instance() {
  Instance instance;
  instance.workspace = {Vec3(0, 0, 0), Vec3(10, 10, 10)};
  instance.agent_radius = kRadius;
  instance.target_radius = 0.1;
  instance.travel_distance = 1.0;
  instance.agents = {{"a", Vec3(1, 1, 1), Vec3(4, 1, 1)}, {"b", Vec3(1, 5, 1), Vec3(4, 5, 1)}};
  return instance;
}

using test::straight_path;
using test::straight_solution;

bool mentions(const Violation& violation, const std::string& text) {
  return violation.what.find(text) != std::string::npos;
}

// True when some violation is about `agent` and its sentence contains every fragment.
bool has_violation(const ValidationReport& report, const std::string& agent,
                   std::initializer_list<std::string> fragments) {
  return std::any_of(report.violations.begin(), report.violations.end(), [&](const Violation& v) {
    return v.agent == agent &&
           std::all_of(fragments.begin(), fragments.end(),
                       [&](const std::string& fragment) { return mentions(v, fragment); });
  });
}

// Agent "a" steps to y = 0.19, within agent_radius of the wall y = 0, then on to its goal; every
// step is shorter than travel_distance.
Path wall_hugging_path(double z) {
  return {Vec3(1, 1, z), Vec3(1.5, 0.19, z), Vec3(2.3, 0.5, z), Vec3(3.1, 0.9, z), Vec3(4, 1, z)};
}

// An OctoMap at 0.1 m resolution with a wall of occupied voxels filling x in [2, 2.1] for
// y, z in [0, 2]. Voxel centres sit at odd multiples of 0.05.
std::shared_ptr<const octomap::OcTree> wall_map() {
  auto map = std::make_shared<octomap::OcTree>(0.1);
  for (double y = 0.05; y < 2; y += 0.1) {
    for (double z = 0.05; z < 2; z += 0.1) map->updateNode(octomap::point3d(2.05, y, z), true);
  }
  return map;
}

Instance map_instance(std::shared_ptr<const octomap::OcTree> map) {
  Instance instance = two_agent_instance();
  instance.octomap = std::move(map);
  return instance;
}

// ---- Correct solutions -------------------------------------------------------------------------

TEST(ValidateSolution, AcceptsCorrectHandMadeSolutionAmongObstacles) {
  Instance instance = two_agent_instance();
  instance.obstacles = {SphereObstacle{Vec3(2.5, 3, 1), 0.5},
                        CylinderObstacle{Vec2(6, 6), 0.3, 0, 10},
                        BoxObstacle{Vec3(2, 7, 0), Vec3(3, 8, 2)}};
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_EQ(report.summary(), "valid");
}

TEST(ValidateSolution, AcceptsEndWithinTargetRadius) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 4);
  paths[0].back() += Vec3(0, 0.09, 0);
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(report.ok()) << report.summary();
}

TEST(ValidateSolution, AcceptsAgentsPassingSideBySideAtExactlyTwoRadii) {
  Instance instance = two_agent_instance();
  instance.agents[1].start = Vec3(1, 1 + 2 * kRadius, 1);
  instance.agents[1].goal = Vec3(4, 1 + 2 * kRadius, 1);
  EXPECT_TRUE(validate_solution(instance, straight_solution(instance, 3)).ok());
}

TEST(ValidateSolution, AcceptsSegmentPassingJustOutsideAgentRadius) {
  Instance instance = two_agent_instance();
  // Agent a's line y = 1 passes the sphere's surface at exactly agent_radius.
  instance.obstacles = {SphereObstacle{Vec3(2.5, 1.5 + kRadius, 1), 0.5}};
  EXPECT_TRUE(validate_solution(instance, straight_solution(instance, 3)).ok());
}

// ---- Per-agent violations ----------------------------------------------------------------------

TEST(ValidateSolution, RejectsWrongStart) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[1].front() += Vec3(0, 0, 1e-6);
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "start"})) << report.summary();
  EXPECT_EQ(report.violations.size(), 1u) << report.summary();
}

TEST(ValidateSolution, RejectsMissedGoal) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[0].back() += Vec3(0, 0.11, 0);
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "goal", "target_radius"})) << report.summary();
}

TEST(ValidateSolution, RejectsStepLongerThanTravelDistance) {
  const Instance instance = two_agent_instance();
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 2));
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "step 0 -> 1", "travel_distance"}))
      << report.summary();
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "step 1 -> 2", "travel_distance"}));
}

// Agent a's straight path (1, 1, 1) -> (2, 1, 1) -> (3, 1, 1) -> (4, 1, 1) passes an obstacle
// placed just off the middle of its second segment, whose endpoints are both clear of it.
void expect_grazing_caught(const Obstacle& obstacle, const std::string& kind) {
  Instance instance = two_agent_instance();
  instance.obstacles = {obstacle};
  const Vec3 from(2, 1, 1);
  const Vec3 to(3, 1, 1);
  const StaticGeometry geometry(instance);
  ASSERT_TRUE(geometry.point_clear(from, kRadius));
  ASSERT_TRUE(geometry.point_clear(to, kRadius));
  ASSERT_FALSE(geometry.segment_clear(from, to, kRadius));
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "step 1 -> 2", "obstacles[0] (" + kind}))
      << report.summary();
  ASSERT_EQ(report.violations.size(), 1u) << report.summary();
  EXPECT_EQ(report.violations.front().step, 1);
}

TEST(ValidateSolution, RejectsSegmentGrazingSphereWithClearEndpoints) {
  // Surface 0.15 m from the segment's middle; the ends are ~0.37 m away.
  expect_grazing_caught(SphereObstacle{Vec3(2.5, 1.45, 1), 0.3}, "sphere");
}

TEST(ValidateSolution, RejectsSegmentGrazingCylinderWithClearEndpoints) {
  expect_grazing_caught(CylinderObstacle{Vec2(2.5, 0.55), 0.3, 0, 10}, "cylinder");
}

TEST(ValidateSolution, RejectsSegmentGrazingCylinderEndCapWithClearEndpoints) {
  // A short cylinder under the path: only its top cap comes within r of the segment's middle.
  expect_grazing_caught(CylinderObstacle{Vec2(2.5, 1), 0.1, 0, 0.85}, "cylinder");
}

TEST(ValidateSolution, RejectsSegmentGrazingBoxWithClearEndpoints) {
  expect_grazing_caught(BoxObstacle{Vec3(2.4, 1.15, 0), Vec3(2.6, 2, 2)}, "box");
}

TEST(ValidateSolution, RejectsSegmentGrazingBoxEdgeDiagonally) {
  // A diagonal segment whose closest approach, 0.141 m, is to the box's vertical edge at (2.5, 2);
  // its endpoints are 0.3 m from the box.
  Instance instance = two_agent_instance();
  instance.obstacles = {BoxObstacle{Vec3(2.5, 2, 0), Vec3(3.5, 3, 2)}};
  const StaticGeometry geometry(instance);
  const Vec3 from(2.2, 2.1, 1);
  const Vec3 to(2.6, 1.7, 1);
  EXPECT_TRUE(geometry.point_clear(from, kRadius));
  EXPECT_TRUE(geometry.point_clear(to, kRadius));
  EXPECT_FALSE(geometry.segment_clear(from, to, kRadius));
  // Shifted 0.141 m further away the closest approach is 0.283 m.
  const Vec3 away(-0.1, -0.1, 0);
  EXPECT_TRUE(geometry.segment_clear(from + away, to + away, kRadius));
}

TEST(ValidateSolution, RejectsLeavingTheWorkspace) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 4);
  paths[0] = wall_hugging_path(1);
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "point 1", "workspace", "y = 0.19"}))
      << report.summary();
  ASSERT_EQ(report.violations.size(), 1u) << report.summary();
  EXPECT_EQ(report.violations.front().step, 1);
}

Instance planar_instance() {
  Instance instance = two_agent_instance();
  instance.workspace = {Vec3(0, 0, 1), Vec3(10, 10, 1)};
  return instance;
}

TEST(ValidateSolution, AcceptsPlanarSolution) {
  const Instance instance = planar_instance();
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  EXPECT_TRUE(report.ok()) << report.summary();
}

TEST(ValidateSolution, RejectsPlanarZDrift) {
  const Instance instance = planar_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[1][2].z() += 1e-6;
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "point 2", "plane"})) << report.summary();
}

TEST(ValidateSolution, PlanarWorkspaceBoundsOnlyXAndY) {
  Instance instance = planar_instance();
  // A cylinder ending below the plane is no obstacle, and z is not shrunk by agent_radius.
  instance.obstacles = {CylinderObstacle{Vec2(2.5, 1), 0.5, -5, 0.5}};
  std::vector<Path> paths = straight_solution(instance, 4);
  const ValidationReport valid = validate_solution(instance, paths);
  EXPECT_TRUE(valid.ok()) << valid.summary();
  paths[0] = wall_hugging_path(1);
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "a", {"point 1", "y = 0.19"})) << report.summary();
  EXPECT_EQ(report.violations.size(), 1u) << report.summary();
}

TEST(ValidateSolution, RejectsHeadOnSwapCaughtOnlyByContinuousCheck) {
  Instance instance = two_agent_instance();
  instance.agents = {{"left", Vec3(1, 1, 1), Vec3(2, 1, 1)},
                     {"right", Vec3(2, 1, 1), Vec3(1, 1, 1)}};
  // One step each: endpoints are 1 m apart, but both pass x = 1.5 at the same moment.
  const std::vector<Path> paths = straight_solution(instance, 1);
  const ValidationReport report = validate_solution(instance, paths);
  ASSERT_EQ(report.violations.size(), 1u) << report.summary();
  EXPECT_TRUE(has_violation(report, "left", {"agent left", "agent right", "0 m apart", "step 0"}))
      << report.summary();
}

TEST(ValidateSolution, ReportsEachCollidingPairOnceWithItsStepCount) {
  Instance instance = two_agent_instance();
  instance.agents[1].start = Vec3(1, 1.3, 1);
  instance.agents[1].goal = Vec3(4, 1.3, 1);  // instance itself is invalid: starts 0.3 m apart
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  ASSERT_EQ(report.violations.size(), 1u) << report.summary();
  EXPECT_TRUE(has_violation(report, "a", {"agent b", "step 0 -> 1", "2 more steps"}));
}

TEST(ValidateSolution, RejectsUnequalPathLengths) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[1].push_back(paths[1].back());
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "5 points", "equal length"}))
      << report.summary();
}

TEST(ValidateSolution, RejectsNonFinitePoint) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[0][2].y() = kNaN;
  const ValidationReport report = validate_solution(instance, paths);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "point 2", "not finite"})) << report.summary();
  EXPECT_EQ(report.violations.front().step, 2);
}

TEST(ValidateSolution, RejectsWrongNumberOfPaths) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths.pop_back();
  const ValidationReport report = validate_solution(instance, paths);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_TRUE(mentions(report.violations[0], "1 paths for 2 agents"));
}

TEST(ValidateSolution, RejectsEmptyPath) {
  const Instance instance = two_agent_instance();
  std::vector<Path> paths = straight_solution(instance, 3);
  paths[1].clear();
  EXPECT_TRUE(has_violation(validate_solution(instance, paths), "b", {"agent b", "empty"}));
}

TEST(ValidateSolution, RefusesToJudgeWithInvalidParameters) {
  Instance instance = two_agent_instance();
  instance.agent_radius = kNaN;
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 3));
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(has_violation(report, "", {"agent_radius must be a positive finite number"}));
}

TEST(ValidateSolution, AcceptsSixtyFourParallelAgentsAmongPolesAndAMap) {
  Instance instance;
  instance.workspace = {Vec3(0, 0, 0), Vec3(40, 40, 4)};
  instance.agent_radius = kRadius;
  instance.target_radius = 0.1;
  instance.travel_distance = 0.5;
  // Rows 0.6 m apart; thin poles between rows and a map wall underneath keep the exact checks busy.
  for (int i = 0; i < 64; ++i) {
    const double y = 0.5 + 0.6 * i;
    instance.agents.push_back(
        {std::string("r").append(std::to_string(i)), Vec3(1, y, 3), Vec3(39, y, 3)});
  }
  for (int i = 0; i < 5; ++i)
    instance.obstacles.push_back(CylinderObstacle{Vec2(10 + 5 * i, 0.8 + 6 * i), 0.09, 0, 4});
  instance.octomap = wall_map();
  const ValidationReport report = validate_solution(instance, straight_solution(instance, 100));
  EXPECT_TRUE(report.ok()) << report.summary();
}

// ---- Report ------------------------------------------------------------------------------------

TEST(ValidationReport, SummaryShowsFiveViolationsAndCountsTheRest) {
  ValidationReport report;
  for (int i = 0; i < 8; ++i) report.violations.push_back({"a", i, "problem " + std::to_string(i)});
  EXPECT_EQ(report.summary(),
            "problem 0\nproblem 1\nproblem 2\nproblem 3\nproblem 4\n... and 3 more");
  report.violations.resize(2);
  EXPECT_EQ(report.summary(), "problem 0\nproblem 1");
}

// ---- StaticGeometry ----------------------------------------------------------------------------

TEST(StaticGeometry, ZeroLengthSegmentIsASphere) {
  Instance instance = two_agent_instance();
  instance.obstacles = {BoxObstacle{Vec3(0, 0, 0), Vec3(1, 1, 1)}};
  const StaticGeometry geometry(instance);
  EXPECT_TRUE(geometry.point_clear(Vec3(1.21, 0.5, 0.5), kRadius));
  EXPECT_FALSE(geometry.point_clear(Vec3(1.19, 0.5, 0.5), kRadius));
  // Diagonal off the corner: 0.2 / sqrt(3) per axis is exactly r away, 0.1 per axis is closer.
  EXPECT_TRUE(geometry.point_clear(Vec3::Constant(1 + 0.2 / std::sqrt(3.0)), kRadius));
  EXPECT_FALSE(geometry.point_clear(Vec3::Constant(1.1), kRadius));
}

TEST(StaticGeometry, ClearanceToleranceIsOneMicrometre) {
  Instance instance = two_agent_instance();
  instance.obstacles = {SphereObstacle{Vec3(0, 0, 0), 1}};
  const StaticGeometry geometry(instance);
  EXPECT_TRUE(geometry.segment_clear(Vec3(-1, 1.2 - 5e-7, 0), Vec3(1, 1.2 - 5e-7, 0), kRadius));
  EXPECT_FALSE(geometry.segment_clear(Vec3(-1, 1.2 - 2e-6, 0), Vec3(1, 1.2 - 2e-6, 0), kRadius));
}

TEST(StaticGeometry, NonFiniteInputIsNeverClear) {
  const StaticGeometry geometry(two_agent_instance());
  EXPECT_FALSE(geometry.point_clear(Vec3(kNaN, 1, 1), kRadius));
}

TEST(StaticGeometry, CapsuleThroughOctoMapWallCollidesAndOneBesideItDoesNot) {
  const StaticGeometry geometry(map_instance(wall_map()));
  EXPECT_FALSE(geometry.segment_clear(Vec3(1.5, 1, 1), Vec3(2.6, 1, 1), kRadius));
  // Parallel to the wall, 0.3 m clear of its face x = 2.1 once the radius is added.
  EXPECT_TRUE(geometry.segment_clear(Vec3(2.6, 0.5, 1), Vec3(2.6, 1.5, 1), kRadius));
  // Touching the face from beside it: 0.15 m from the face.
  EXPECT_FALSE(geometry.segment_clear(Vec3(2.25, 0.5, 1), Vec3(2.25, 1.5, 1), kRadius));
  // Passing over the top edge at z = 2 with 0.3 m to spare, and unknown space is free.
  EXPECT_TRUE(geometry.segment_clear(Vec3(1.5, 1, 2.5), Vec3(2.6, 1, 2.5), kRadius));
  EXPECT_TRUE(geometry.segment_clear(Vec3(5, 5, 5), Vec3(6, 6, 6), kRadius));
}

TEST(StaticGeometry, OctoMapClearanceIsExactNearAVoxelFace) {
  const StaticGeometry geometry(map_instance(wall_map()));
  // The face is at x = 2.1: a swept sphere centred at 2.1 + r +- 1e-5 just misses or just hits.
  for (const Vec3& direction : {Vec3(0, 1, 0), Vec3(0, 1, 1).normalized(), Vec3(0, 0, 1)}) {
    const Vec3 middle(2.1 + kRadius, 1, 1);
    EXPECT_TRUE(geometry.segment_clear(middle - 0.4 * direction + Vec3(1e-5, 0, 0),
                                       middle + 0.4 * direction + Vec3(1e-5, 0, 0), kRadius));
    EXPECT_FALSE(geometry.segment_clear(middle - 0.4 * direction - Vec3(1e-5, 0, 0),
                                        middle + 0.4 * direction - Vec3(1e-5, 0, 0), kRadius));
  }
  EXPECT_TRUE(geometry.point_clear(Vec3(2.1 + kRadius + 1e-5, 1, 1), kRadius));
  EXPECT_FALSE(geometry.point_clear(Vec3(2.1 + kRadius - 1e-5, 1, 1), kRadius));
}

TEST(StaticGeometry, OctoMapClearanceMatchesTheEquivalentBoxToASubMicrometre) {
  // The wall's voxels fill exactly this box, so both must agree on every swept sphere, even one
  // whose clearance is 1e-7 m either side of the tolerance boundary (FCL alone misses those).
  const Obstacle wall = BoxObstacle{Vec3(2, 0, 0), Vec3(2.1, 2, 2)};
  const StaticGeometry geometry(map_instance(wall_map()));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const Vec3 a(2.05 + 0.5 * unit(random), 1 + 0.8 * unit(random), 1 + 0.8 * unit(random));
    const Vec3 b = i % 4 == 0 ? a : Vec3(a + 0.5 * Vec3(unit(random), unit(random), unit(random)));
    const double distance = world::validation::segment_distance(wall, a, b);
    if (distance < 0.05) continue;
    // Clear exactly when distance >= radius - 1e-6.
    EXPECT_TRUE(geometry.segment_clear(a, b, distance + 1e-6 - 1e-7)) << i;
    EXPECT_FALSE(geometry.segment_clear(a, b, distance + 1e-6 + 1e-7)) << i;
  }
}

TEST(StaticGeometry, PrunedOctoMapLeavesKeepTheirFullSize) {
  // A 0.8 m cube of occupied voxels, aligned to the octree, prunes into one coarse leaf.
  auto map = std::make_shared<octomap::OcTree>(0.1);
  for (double x = 0.05; x < 0.8; x += 0.1)
    for (double y = 0.05; y < 0.8; y += 0.1)
      for (double z = 0.05; z < 0.8; z += 0.1) map->updateNode(octomap::point3d(x, y, z), true);
  map->prune();
  ASSERT_LT(map->getNumLeafNodes(), 8u * 8u * 8u);
  const StaticGeometry geometry(map_instance(map));
  EXPECT_FALSE(geometry.point_clear(Vec3(0.4, 0.4, 0.4), kRadius));
  EXPECT_FALSE(geometry.point_clear(Vec3(0.95, 0.4, 0.4), kRadius));
  EXPECT_TRUE(geometry.point_clear(Vec3(1.05, 0.4, 0.4), kRadius));
}

TEST(StaticGeometry, OctoMapOccupancyFollowsTheTreeThreshold) {
  auto map = std::make_shared<octomap::OcTree>(0.1);
  map->setOccupancyThres(0.7);
  map->updateNode(octomap::point3d(2.05, 1.05, 1.05), octomap::logodds(0.6));  // below: free
  map->updateNode(octomap::point3d(4.05, 1.05, 1.05), octomap::logodds(0.8));  // above: occupied
  map->updateNode(octomap::point3d(6.05, 1.05, 1.05), false);                  // a miss: free
  const StaticGeometry geometry(map_instance(map));
  EXPECT_TRUE(geometry.point_clear(Vec3(2.05, 1.05, 1.05), kRadius));
  EXPECT_FALSE(geometry.point_clear(Vec3(4.05, 1.05, 1.05), kRadius));
  EXPECT_TRUE(geometry.point_clear(Vec3(6.05, 1.05, 1.05), kRadius));
}

TEST(StaticGeometry, OctoMapLeafExactlyAtHalfProbabilityIsOccupied) {
  // OctoMap counts log-odds >= threshold as occupied; with the default 0.5 threshold a leaf at
  // log-odds 0 is occupied, and its parent (also 0) must not be pruned as free.
  auto map = std::make_shared<octomap::OcTree>(0.1);
  map->updateNode(octomap::point3d(2.05, 1.05, 1.05), 0.0f);
  ASSERT_TRUE(map->isNodeOccupied(map->search(2.05, 1.05, 1.05)));
  const StaticGeometry geometry(map_instance(map));
  EXPECT_FALSE(geometry.point_clear(Vec3(2.05, 1.05, 1.05), kRadius));
}

TEST(ValidateSolution, RejectsSegmentThroughOctoMapWallAndAcceptsOneClearOfIt) {
  Instance instance = map_instance(wall_map());
  instance.agents = {{"a", Vec3(1.5, 1, 1), Vec3(2.5, 1, 1)}};
  const ValidationReport through = validate_solution(
      instance, {straight_path(instance.agents[0].start, instance.agents[0].goal, 1)});
  EXPECT_TRUE(has_violation(through, "a", {"agent a", "step 0 -> 1", "OctoMap"}))
      << through.summary();
  // 0.3 m clear of the wall's face: x = 2.1 + 0.2 + 0.3.
  instance.agents = {{"a", Vec3(2.6, 0.5, 1), Vec3(2.6, 1.5, 1)}};
  const ValidationReport clear = validate_solution(
      instance, {straight_path(instance.agents[0].start, instance.agents[0].goal, 1)});
  EXPECT_TRUE(clear.ok()) << clear.summary();
}

// ---- validate_instance -------------------------------------------------------------------------

TEST(ValidateInstance, AcceptsValidInstance) {
  Instance instance = two_agent_instance();
  instance.obstacles = {CylinderObstacle{Vec2(2.5, 3), 0.5, 0, 10}};
  instance.octomap = wall_map();
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(report.ok()) << report.summary();
}

TEST(ValidateInstance, RejectsNonPositiveOrNonFiniteParameters) {
  Instance instance = two_agent_instance();
  instance.agent_radius = 0;
  instance.target_radius = std::numeric_limits<double>::infinity();
  instance.travel_distance = kNaN;
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "", {"agent_radius must be a positive finite number"}));
  EXPECT_TRUE(has_violation(report, "", {"target_radius must be a positive finite number"}));
  EXPECT_TRUE(has_violation(report, "", {"travel_distance must be a positive finite number"}));
}

TEST(ValidateInstance, RejectsInvertedWorkspace) {
  Instance instance = two_agent_instance();
  instance.workspace.min.y() = 11;
  EXPECT_TRUE(has_violation(validate_instance(instance), "", {"workspace.min.y"}));
}

TEST(ValidateInstance, RejectsMalformedObstacle) {
  Instance instance = two_agent_instance();
  instance.obstacles = {SphereObstacle{Vec3(5, 5, 5), 1},
                        BoxObstacle{Vec3(3, 3, 3), Vec3(2, 4, 4)}};
  EXPECT_TRUE(has_violation(validate_instance(instance), "", {"obstacles[1] (box)", "min.x"}));
}

TEST(ValidateInstance, RejectsNonFiniteStartOrGoal) {
  Instance instance = two_agent_instance();
  instance.agents[0].start.x() = kNaN;
  instance.agents[1].goal.z() = std::numeric_limits<double>::infinity();
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "start", "not finite"})) << report.summary();
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "goal", "not finite"})) << report.summary();
}

TEST(ValidateInstance, RejectsStartOrGoalOutsideWorkspace) {
  Instance instance = two_agent_instance();
  instance.agents[0].start.x() = 0.1;  // the sphere crosses x = 0
  instance.agents[1].goal.y() = 10.5;
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "start", "outside the workspace", "x = 0.1"}))
      << report.summary();
  EXPECT_TRUE(has_violation(report, "b", {"agent b", "goal", "outside the workspace"}));
}

TEST(ValidateInstance, RejectsPlanarStartOffThePlane) {
  Instance instance = planar_instance();
  instance.agents[1].start.z() = 1.5;
  EXPECT_TRUE(has_violation(validate_instance(instance), "b", {"agent b", "start", "plane"}));
}

TEST(ValidateInstance, RejectsStartOrGoalWithinAgentRadiusOfAnObstacle) {
  Instance instance = two_agent_instance();
  instance.agents[0].id = "cf03";
  instance.obstacles = {SphereObstacle{Vec3(1, 1.75, 1), 0.5}};  // 0.25 m: clear of start
  instance.agents[0].start = Vec3(1, 1.1, 1);                    // 0.15 m from the sphere
  instance.octomap = wall_map();
  instance.agents[1].goal = Vec3(2.2, 1.9, 1);  // 0.1 m from the wall's face at x = 2.1
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(
      report, "cf03",
      {"agent cf03: start", "0.15 m from obstacles[0] (sphere), closer than agent_radius 0.2"}))
      << report.summary();
  EXPECT_TRUE(has_violation(report, "b", {"agent b: goal", "OctoMap"})) << report.summary();
  EXPECT_EQ(report.violations.size(), 2u) << report.summary();
}

TEST(ValidateInstance, RejectsStartsOrGoalsCloserThanTwoRadii) {
  Instance instance = two_agent_instance();
  instance.agents[1].start = Vec3(1.39, 1, 1);
  instance.agents[1].goal = Vec3(4, 1.35, 1);
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "a", {"agent a and agent b", "starts", "0.39 m"}))
      << report.summary();
  EXPECT_TRUE(has_violation(report, "a", {"agent a and agent b", "goals", "0.35 m"}));
}

TEST(ValidateInstance, RejectsEmptyOrDuplicateIds) {
  Instance instance = two_agent_instance();
  instance.agents.push_back({"a", Vec3(8, 8, 8), Vec3(7, 7, 7)});
  instance.agents.push_back({"", Vec3(8, 2, 8), Vec3(7, 2, 7)});
  const ValidationReport report = validate_instance(instance);
  EXPECT_TRUE(has_violation(report, "a", {"agent a", "agents[0]", "agents[2]"}))
      << report.summary();
  EXPECT_TRUE(has_violation(report, "", {"agents[3]: id is empty"})) << report.summary();
  EXPECT_EQ(report.violations.size(), 2u) << report.summary();
}

}  // namespace
}  // namespace lf::planner
