// The planner's fast geometry against ground truth: the distance transform against brute force,
// the field's lower bounds against exact distances, and accepted motions against the validator.
#include "planner/clearance_field.hpp"

#include <gtest/gtest.h>

#include <random>

#include "planner/distance_transform.hpp"
#include "planner/geometry.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {
namespace {

using planner::ClearanceField;

TEST(DistanceTransform, MatchesBruteForceOnARandomGrid) {
  const std::array<int, 3> size{9, 7, 5};
  std::mt19937 rng(3);
  std::vector<std::array<int, 3>> sources;
  std::vector<float> grid(9 * 7 * 5, std::numeric_limits<float>::infinity());
  for (int k = 0; k < 6; ++k) {
    const std::array<int, 3> s{int(rng() % 9), int(rng() % 7), int(rng() % 5)};
    sources.push_back(s);
    grid[(s[2] * 7 + s[1]) * 9 + s[0]] = 0;
  }
  planner::squared_distance_transform(grid, size);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) {
        int best = INT32_MAX;
        for (const auto& s : sources) {
          const int dx = x - s[0], dy = y - s[1], dz = z - s[2];
          best = std::min(best, dx * dx + dy * dy + dz * dz);
        }
        ASSERT_EQ(grid[(z * 7 + y) * 9 + x], float(best)) << x << "," << y << "," << z;
      }
}

TEST(DistanceTransform, LeavesAGridWithoutSourcesInfinite) {
  std::vector<float> grid(12, std::numeric_limits<float>::infinity());
  planner::squared_distance_transform(grid, {3, 2, 2});
  for (float value : grid) EXPECT_TRUE(std::isinf(value));
}

Instance mixed_obstacles() {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  instance.obstacles.push_back(CylinderObstacle{Vec2(1.5, 1.5), 0.3, 0, 2});
  instance.obstacles.push_back(planner::SphereObstacle{Vec3(4, 2, 1), 0.4});
  instance.obstacles.push_back(BoxObstacle{Vec3(2, 4, 0), Vec3(3, 4.3, 1.2)});
  instance.octomap = wall_with_door_map(2.5, 3.5);
  return instance;
}

TEST(ClearanceField, LowerBoundNeverExceedsTheExactDistance) {
  const Instance instance = mixed_obstacles();
  const ClearanceField field(instance, 0.6);
  const planner::StaticGeometry truth(instance);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0, 6), z(0, 2);
  int informative = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(x(rng), x(rng), z(rng));
    const double bound = field.clearance_lower_bound(p);
    // No obstacle may lie within the bound (the validator allows 1e-6 of contact).
    if (bound > 2e-6) {
      ASSERT_TRUE(truth.point_clear(p, bound - 2e-6)) << p.transpose();
    }
    informative += bound > 0.1;
  }
  EXPECT_GT(informative, 10000);  // the bound must also be useful, not just safe
}

TEST(ClearanceField, AcceptedMotionsPassTheIndependentValidator) {
  const Instance instance = mixed_obstacles();
  const ClearanceField field(instance, 0.6);
  const planner::StaticGeometry truth(instance);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(0.2, 5.8), z(0.2, 1.8), step(-0.2, 0.2);
  int accepted = 0, rejected_but_clear = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a(x(rng), x(rng), z(rng));
    if (!field.position_valid(a)) continue;
    const Vec3 b = a + Vec3(step(rng), step(rng), step(rng));
    const bool clear = truth.segment_clear(a, b, instance.agent_radius);
    if (field.motion_valid(a, b)) {
      ++accepted;
      ASSERT_TRUE(clear) << a.transpose() << " -> " << b.transpose();
    } else if (clear && field.inside_workspace(b) &&
               truth.point_clear(b, instance.agent_radius + field.endpoint_margin() + 1e-6)) {
      ++rejected_but_clear;
    }
  }
  EXPECT_GT(accepted, 5000);
  // Conservative only at grazing contact: almost nothing clear (with margin) is turned away.
  EXPECT_LT(rejected_but_clear, accepted / 100);
}

TEST(ClearanceField, PlanarFieldIgnoresHeightAndKeepsAgentsInThePlane) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(4, 4, 0));
  instance.obstacles.push_back(BoxObstacle{Vec3(1, 1, -1), Vec3(2, 2, 1)});
  const ClearanceField field(instance);
  EXPECT_TRUE(field.position_valid(Vec3(0.5, 0.5, 0)));
  EXPECT_FALSE(field.position_valid(Vec3(0.5, 0.5, 0.1)));  // off the plane
  EXPECT_FALSE(field.position_valid(Vec3(1.1, 0.9, 0)));    // closer than r to the box
  EXPECT_FALSE(field.motion_valid(Vec3(0.5, 1.5, 0), Vec3(2.5, 1.5, 0)));
}

TEST(SweptDistance, CatchesAHeadOnSwapBetweenSamples) {
  // Endpoints 1 m apart, but the agents pass through each other halfway.
  EXPECT_NEAR(
      planner::swept_squared_distance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)),
      0.0, 1e-12);
  // Parallel motion keeps its offset.
  EXPECT_NEAR(planner::swept_squared_distance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0.5, 0),
                                              Vec3(1, 0.5, 0)),
              0.25, 1e-12);
}

}  // namespace
}  // namespace lf::test
