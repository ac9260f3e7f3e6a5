// An independent checker of instances and solutions against LF's problem definition.
// Shares no geometry code with the planner: primitives analytically, OctoMap through FCL.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

struct Violation {
  std::string agent;  // agent id ("" for instance-wide problems)
  int step = -1;      // path index where it happens, -1 when not tied to a step
  std::string what;   // one human-readable sentence naming field/agent
};

struct ValidationReport {
  std::vector<Violation> violations;
  bool ok() const { return violations.empty(); }
  std::string summary() const;  // first few violations, one per line
};

// Static obstacles (primitives and the optional OctoMap) of one instance, for exact queries.
class StaticGeometry {
 public:
  explicit StaticGeometry(const Instance& instance);
  ~StaticGeometry();
  StaticGeometry(StaticGeometry&&) noexcept;
  StaticGeometry& operator=(StaticGeometry&&) noexcept;

  // True when a sphere of `radius` swept along segment a-b touches no obstacle (distance >=
  // radius).
  bool segment_clear(const Vec3& a, const Vec3& b, double radius) const;
  bool point_clear(const Vec3& p, double radius) const { return segment_clear(p, p, radius); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The static world as each agent's body meets it: the obstacles for multirotors and for the ground
// robots of a planar workspace; for a ground robot in a 3-D workspace their footprints over its
// height (world::ground_footprints), the map's leaves as they are.
class AgentGeometry {
 public:
  explicit AgentGeometry(const Instance& instance);
  const StaticGeometry& of(std::size_t agent) const { return geometries_[index_[agent]]; }

 private:
  std::vector<StaticGeometry> geometries_;  // the world's first
  std::vector<std::size_t> index_;          // per agent
};

// Instance problems that make it unsolvable as given: non-finite or non-positive parameters (an
// agent's own radius and max_speed too), a multirotor in a planar workspace, a ground robot's
// height below its start, a radius too large for the workspace, starts/goals outside the workspace
// shrunk by the agent's radius r_i or within r_i of an obstacle, a ground robot's goal off its
// start's plane, two starts or two goals whose bodies overlap (world::bodies_apart), duplicate
// ids. Each violation names the agent or field.
ValidationReport validate_instance(const Instance& instance);

// Checks paths exactly: one per agent in order, equal lengths, p^0 = start, |p^T - goal| <= r_t,
// steps <= d_i (Instance::step_of), swept clearance >= r_i from obstacles, the body inside W (x, y
// only for ground robots, whose z must stay the plane's, or in 3-D their start's), and every pair
// apart over every synchronous step (world::bodies_swept_apart); with acceleration limits, the
// same along the flown curves (dynamics_checks.hpp).
// A prefix (PlanStatus::partial) is judged by the same rules except that its paths need not end
// at the goals.
enum class SolutionScope { complete, prefix };
ValidationReport validate_solution(const Instance& instance, const std::vector<Path>& paths,
                                   SolutionScope scope = SolutionScope::complete);

}  // namespace lf::planner
