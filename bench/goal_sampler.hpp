// New random goals for the closed-loop benchmark's lifelong tasks: uniform in the workspace shrunk
// by r, clear of the static obstacles and of every other robot's goal, and reachable.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "planner/instance.hpp"
#include "planner/validator/validator.hpp"

namespace lf::bench {

struct GoalRules {
  double obstacle_margin = 0.02;  // goals keep r + this from static obstacles
  double goal_margin = 0.02;      // and 2r + this from the other robots' goals
  int max_tries = 10000;          // candidates per goal before giving up
};

class GoalSampler {
 public:
  // `arena`: workspace, static obstacles and r (its agents and moving obstacles are ignored);
  // `reference`: a point of the free space the robots live in (a generated start). Random poles
  // can wall off pockets; a goal in one could never be reached, so goals must connect to it.
  GoalSampler(const planner::Instance& arena, const planner::Vec3& reference,
              const GoalRules& rules, std::uint64_t seed);
  ~GoalSampler();
  GoalSampler(const GoalSampler&) = delete;
  GoalSampler& operator=(const GoalSampler&) = delete;

  // A new goal for `robot`, apart from the goals of all the others; empty when none was found.
  std::optional<planner::Vec3> sample(const std::vector<planner::Vec3>& goals, std::size_t robot);
  // Candidates rejected only because they were cut off from the reference.
  int unreachable_candidates() const { return unreachable_candidates_; }

 private:
  struct Reachability;

  planner::Vec3 uniform_candidate();
  bool apart_from_other_goals(const planner::Vec3& candidate,
                              const std::vector<planner::Vec3>& goals, std::size_t robot) const;

  planner::Instance arena_;
  GoalRules rules_;
  planner::StaticGeometry geometry_;
  std::unique_ptr<Reachability> reachability_;
  std::mt19937_64 rng_;
  int unreachable_candidates_ = 0;
};

}  // namespace lf::bench
