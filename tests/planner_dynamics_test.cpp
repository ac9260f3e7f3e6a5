// Plans a robot can fly (issue 27): the flown curve and its exact distances against brute force,
// the step bound, and acceleration-aware plans of random arenas, planar fleets and moving starts
// checked by the independent validator, which must also refuse plans that break the bound.
#include <gtest/gtest.h>

#include <random>

#include "planner/lacam.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/planning_context.hpp"
#include "planner/replan.hpp"
#include "planner/step_dynamics.hpp"
#include "planner/validator/validator.hpp"
#include "tests/support/instances.hpp"
#include "world/plan_reference.hpp"

namespace lf::test {
namespace {

using planner::PlanResult;
using planner::PlanStatus;
using planner::StepDynamics;
using world::ReferencePiece;

Vec3 random_point(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), u(rng)};
}

double brute_force_squared(const ReferencePiece& a, const ReferencePiece& b) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 200000; ++i) {
    const double u = i / 200000.0;
    best = std::min(best, (a.position(u) - b.position(u)).squaredNorm());
  }
  return best;
}

TEST(PlanReference, PieceDistanceMatchesBruteForce) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const ReferencePiece a{random_point(rng, 1), random_point(rng, 1), random_point(rng, 1)};
    ReferencePiece b{random_point(rng, 1), random_point(rng, 1), random_point(rng, 1)};
    if (trial % 3 == 0) b = {a.before + Vec3(0.4, 0, 0), a.at + Vec3(0.4, 0, 0), b.after};
    const double exact = world::piece_squared_distance(a, b);
    const double sampled = brute_force_squared(a, b);
    EXPECT_LE(exact, sampled + 1e-12) << trial;
    EXPECT_NEAR(std::sqrt(exact), std::sqrt(sampled), 1e-4) << trial;
    for (const double gap : {0.1, 0.4, 0.8}) {
      EXPECT_EQ(world::pieces_clear(a, b, gap * gap),
                sampled >= gap * gap + 1e-6 || exact >= gap * gap)
          << trial << " gap " << gap;
    }
  }
}

TEST(PlanReference, CurveIsContinuousInVelocityAndAcceleratesBySecondDifference) {
  const std::vector<Vec3> w{{0, 0, 0}, {0.2, 0, 0}, {0.35, 0.1, 0}, {0.4, 0.3, 0}};
  for (std::size_t k = 1; k + 2 < w.size(); ++k) {
    const ReferencePiece left{w[k - 1], w[k], w[k + 1]};
    const ReferencePiece right{w[k], w[k + 1], w[k + 2]};
    EXPECT_LT((left.position(1) - right.position(0)).norm(), 1e-12);
    EXPECT_LT((left.velocity(1) - right.velocity(0)).norm(), 1e-12);
    const double h = 1e-5;
    const Vec3 numeric =
        (left.position(0.5 + h) - 2 * left.position(0.5) + left.position(0.5 - h)) / (h * h);
    EXPECT_LT((numeric - left.second_difference()).norm(), 1e-3);
    EXPECT_LE((left.position(0.5) - w[k]).norm(), left.deviation_bound() + 1e-12);
  }
}

TEST(StepDynamics, BrakingAndArrivalAgree) {
  StepDynamics dynamics{.step_length = 0.2, .max_change = 0.06};
  for (double distance = 0.01; distance < 1.5; distance += 0.01) {
    const double step = dynamics.arrival_step(distance);
    EXPECT_LE(step, 0.2 + 1e-12);
    EXPECT_LE(step + dynamics.stopping_distance(step), distance + 1e-9) << distance;
    if (step < 0.2 - 1e-9) {
      const double longer = step + 1e-4;
      EXPECT_GT(longer + dynamics.stopping_distance(longer), distance - 1e-9) << distance;
    }
  }
  const Vec3 previous(0, 0, 0), here(0.2, 0, 0);
  const Vec3 turned = dynamics.steer(previous, here, Vec3(0.2, 0.2, 0));
  EXPECT_TRUE(dynamics.feasible(previous, here, turned));
  EXPECT_NEAR((turned - 2 * here + previous).norm(), 0.06, 1e-12);
  EXPECT_FALSE(dynamics.feasible(previous, here, here));  // no stop at once from 1 m/s
}

Instance with_acceleration(Instance instance, double a) {
  instance.max_acceleration = a;
  instance.step_duration = 0.2;
  return instance;
}

PlanResult plan_fast(const Instance& instance, std::uint64_t seed) {
  planner::PlannerOptions options;
  options.seed = seed;
  options.time_limit = std::chrono::milliseconds(5000);
  return planner::plan(instance, options);
}

void expect_flyable(const Instance& instance, const PlanResult& result) {
  ASSERT_EQ(result.status, PlanStatus::solved) << result.message;
  const auto report = planner::validate_solution(instance, result.paths);
  ASSERT_TRUE(report.ok()) << report.summary();
  const StepDynamics dynamics = StepDynamics::of(instance);
  for (std::size_t i = 0; i < result.paths.size(); ++i) {
    const auto& path = result.paths[i];
    Vec3 previous = dynamics.previous_of(path.front(), instance.agents[i].velocity, 0.2);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      ASSERT_TRUE(dynamics.feasible(previous, path[k], path[k + 1])) << i << " step " << k;
      previous = path[k];
    }
    EXPECT_TRUE(dynamics.stoppable(previous, path.back()));
  }
}

class AcceleratedArena : public ::testing::TestWithParam<int> {};

TEST_P(AcceleratedArena, MultirotorPlansKeepTheBoundAndPassTheValidator) {
  const int seed = GetParam();
  const Instance instance = with_acceleration(random_arena(8 + 8 * (seed % 3), seed), 3.0);
  const PlanResult result = plan_fast(instance, seed);
  if (result.status == PlanStatus::invalid) GTEST_SKIP() << result.message;
  expect_flyable(instance, result);
}

TEST_P(AcceleratedArena, GroundPlansKeepTheBoundAndPassTheValidator) {
  const int seed = GetParam();
  const Instance instance = with_acceleration(random_planar(6 + 4 * (seed % 3), seed), 1.5);
  expect_flyable(instance, plan_fast(instance, seed));
}

INSTANTIATE_TEST_SUITE_P(Seeds, AcceleratedArena, ::testing::Range(0, 8));

TEST(AcceleratedPlans, ARobotMovingAtTheStartCannotTurnBackAtOnce) {
  Instance instance = with_acceleration(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0)), 1.5);
  instance.agents.push_back({"a", Vec3(3, 3, 0), Vec3(1, 3, 0)});
  instance.agents.back().velocity = Vec3(1, 0, 0);  // heading away from its goal
  const PlanResult result = plan_fast(instance, 1);
  expect_flyable(instance, result);
  // It first goes on the way it was going, then turns.
  EXPECT_GT(result.paths[0][1].x(), 3.0);
  EXPECT_GT(result.paths[0][2].x(), result.paths[0][1].x() - 1e-9);
}

TEST(AcceleratedPlans, TheValidatorRefusesAKinematicPlanThatStopsAtOnce) {
  Instance instance = with_acceleration(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0)), 1.5);
  instance.agents.push_back({"a", Vec3(1, 3, 0), Vec3(1.4, 3, 0)});
  const std::vector<planner::Path> paths{{Vec3(1, 3, 0), Vec3(1.2, 3, 0), Vec3(1.4, 3, 0)}};
  const auto report = planner::validate_solution(instance, paths);
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.summary().find("agent a: at waypoint 0 the velocity changes by 1 m/s"),
            std::string::npos)
      << report.summary();
}

TEST(AcceleratedPlans, TheValidatorFindsAContactOnlyTheFlownCurvesMake) {
  // Two robots whose waypoints keep 0.404 m apart at every synchronous instant, while the curves
  // they fly come within 0.3997 m (found by a random search over three-step paths).
  Instance instance = with_acceleration(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0)), 100);
  instance.travel_distance = 0.201;  // the rounded points' steps are 0.2 m to within 1e-5
  const planner::Path a{
      {2.0, 2.0, 0}, {2.19852, 1.97570, 0}, {2.01566, 1.89467, 0}, {1.82094, 1.84905, 0}};
  const planner::Path b{
      {2.02781, 2.61932, 0}, {2.06990, 2.42380, 0}, {2.19365, 2.26668, 0}, {2.23601, 2.07121, 0}};
  instance.agents.push_back({"a", a.front(), a.back()});
  instance.agents.push_back({"b", b.front(), b.back()});
  Instance kinematic = instance;
  kinematic.max_acceleration = 0;
  ASSERT_TRUE(planner::validate_solution(kinematic, {a, b}).ok())
      << planner::validate_solution(kinematic, {a, b}).summary();
  const auto report = planner::validate_solution(instance, {a, b});
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.summary().find("agent a and agent b come 0.399"), std::string::npos)
      << report.summary();
  EXPECT_NE(report.summary().find("on their flown curves"), std::string::npos);
}

TEST(AcceleratedPlans, APrefixEndsWithEveryRobotBrakingToRest) {
  // Three robots side by side at 1 m/s, with no time to plan: the prefix brakes them to rest.
  Instance instance = with_acceleration(empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0)), 1.5);
  for (int i = 0; i < 3; ++i) {
    instance.agents.push_back({agent_name(i), Vec3(2, 1 + i, 0), Vec3(5, 1 + i, 0)});
    instance.agents.back().velocity = Vec3(1, 0, 0);
  }
  planner::PlanningContext context(instance, {});
  ASSERT_FALSE(context.prepare_agents(planner::Clock::now() + std::chrono::seconds(5)));
  planner::Lacam search(instance, *context.successors, 1, 0.05);
  ASSERT_FALSE(search.solve(planner::Clock::now()));  // no time: nothing beyond the root
  const auto prefix = search.best_prefix();
  ASSERT_GE(prefix.size(), 3u);  // 1 m/s takes three steps to brake at 1.5 m/s^2
  std::vector<planner::Path> paths(instance.agents.size());
  for (const auto& config : prefix)
    for (std::size_t i = 0; i < config.size(); ++i) paths[i].push_back(config[i]);
  const auto report = planner::validate_solution(instance, paths, planner::SolutionScope::prefix);
  EXPECT_TRUE(report.ok()) << report.summary();
  const StepDynamics dynamics = StepDynamics::of(instance);
  for (const auto& path : paths)
    EXPECT_TRUE(dynamics.stoppable(path[path.size() - 2], path.back()));
}

TEST(AcceleratedPlans, AReplanJoinsTheKeptPlanAtItsVelocity) {
  const Instance instance = with_acceleration(random_arena(12, 9), 3.0);
  const PlanResult first = plan_fast(instance, 2);
  expect_flyable(instance, first);
  planner::ReplanRequest request;
  request.instance = instance;
  request.previous = first.paths;
  request.options.time_limit = std::chrono::milliseconds(2000);
  request.options.max_refine_iterations = 20;  // the join is the point, not the refinement
  constexpr std::size_t kStep = 4;
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    request.instance.agents[i].start = first.paths[i][std::min(kStep, first.paths[i].size() - 1)];
  const planner::ReplanResult result = planner::replan(request);
  ASSERT_EQ(result.plan.status, PlanStatus::solved) << result.plan.message;
  ASSERT_TRUE(result.reused);
  ASSERT_EQ(result.start_velocities.size(), instance.agents.size());
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const auto& path = first.paths[i];
    const std::size_t k = std::min<std::size_t>(result.reused_from_step, path.size() - 1);
    const Vec3 expected = k == 0 ? Vec3::Zero() : Vec3((path[k] - path[k - 1]) / 0.2);
    EXPECT_LT((result.start_velocities[i] - expected).norm(), 1e-9) << i;
  }
  const auto report =
      planner::validate_solution(planner::planned_instance(request, result), result.plan.paths);
  EXPECT_TRUE(report.ok()) << report.summary();
}

}  // namespace
}  // namespace lf::test
