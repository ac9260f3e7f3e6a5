// The closed-loop benchmark's kinematic executor: each tick every robot moves to the next
// waypoint of the dispatched plan, missing it by clipped Gaussian tracking noise.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "planner/instance.hpp"

namespace lf::bench {

// The plan the robots follow and the step they have reached along it.
class DispatchedPlan {
 public:
  bool empty() const { return paths_.empty(); }
  // The robots start the new plan at its step 0.
  void dispatch(std::vector<planner::Path> paths);
  // Robot i's next waypoint: the following step, or the last point once the plan has ended.
  const planner::Vec3& next_waypoint(std::size_t robot) const;
  // Robot i's waypoint of the step reached, the one it sets out from towards next_waypoint.
  const planner::Vec3& current_waypoint(std::size_t robot) const;
  void advance() { ++step_; }
  // The plan from the step the robots have reached: the previous plan for the next replan.
  std::vector<planner::Path> remaining() const;
  int step() const { return step_; }

 private:
  std::vector<planner::Path> paths_;
  int step_ = 0;
};

struct TrackingNoise {
  double sigma = 0.02;     // metres, per axis
  double clip_sigmas = 3;  // each axis's error is clipped to this many sigma
  bool vertical = true;    // z noise too (off in planar workspaces)
};

// One tick of execution: where the robots were told to go and where they ended up, the waypoint
// each set out from (its own position when it holds one without a plan), and their velocities at
// the end of the move, by which the ground truth judges a contact's fault. An executor that
// models them (filtered_executor.hpp) gives its own; the kinematic one gives the plan's motion
// over the tick, (commanded - departed) / tick, which the tracking noise does not touch: the
// difference of its positions would move a resting robot at sqrt(2) sigma per tick, noise drawn
// afresh each tick, far above any at-fault threshold.
struct ExecutedStep {
  std::vector<planner::Vec3> commanded;
  std::vector<planner::Vec3> executed;
  std::vector<planner::Vec3> departed;
  std::vector<planner::Vec3> velocities;
};

class TrackingExecutor {
 public:
  // `tick_seconds`: one plan step (Instance::step_duration); throws std::invalid_argument unless
  // it is positive and finite.
  TrackingExecutor(const TrackingNoise& noise, double tick_seconds, std::uint64_t seed);

  // Each robot is commanded to its next waypoint (to hold its position without a plan) and
  // misses it by the noise; advances the plan by one step.
  ExecutedStep execute(DispatchedPlan& plan, const std::vector<planner::Vec3>& positions);

 private:
  planner::Vec3 tracking_error();

  TrackingNoise noise_;
  double tick_seconds_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gaussian_;
};

}  // namespace lf::bench
