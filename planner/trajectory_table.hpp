// The other agents' trajectories, indexed by time step for collision queries from a single-agent
// space-time search (large neighbourhood search: Li et al., "Anytime Multi-Agent Path Finding via
// Large Neighborhood Search", IJCAI 2021). Agents rest at their last point after their path ends.
#pragma once

#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/instance.hpp"
#include "planner/moving_obstacles.hpp"
#include "planner/spatial_grid.hpp"
#include "planner/step_dynamics.hpp"

namespace lf::planner {

class TrajectoryTable {
 public:
  // The agents' bodies and dynamics are the classes' (which must outlive this).
  TrajectoryTable(const Instance& instance, const AgentClasses& classes, std::vector<Path> paths);

  // Take an agent's trajectory out of (or back into) the table.
  void remove(int agent);
  void insert(int agent, Path path);
  const Path& path(int agent) const { return paths_[agent]; }
  // Steps after which every agent in the table rests.
  int horizon() const { return horizon_; }

  // The move from `from` at step t to `to` at step t + 1 keeps apart from every agent in the table
  // and clear of the moving obstacles. With limited dynamics, along the flown curve from
  // `previous` (the position at step t - 1) too (world/plan_reference.hpp).
  bool move_free(int agent, const Vec3& previous, const Vec3& from, const Vec3& to, int t);
  // Resting at p from step t on never comes near an agent in the table, nor meets a
  // moving obstacle; `previous` as for move_free.
  bool rest_free(int agent, const Vec3& previous, const Vec3& p, int t);
  // The position before the agent's first (from its start velocity).
  const Vec3& before_start(int agent) const { return before_start_[agent]; }
  // The position at step t - 1 of a path (before_start at t = 0).
  const Vec3& previous_on(int agent, const Path& path, int t) const {
    return t <= 0 ? before_start_[agent] : path[std::min<std::size_t>(t - 1, path.size() - 1)];
  }

 private:
  const Vec3& position(int agent, int t) const;
  bool clear_of_agents(int agent, const Vec3& previous, const Vec3& from, const Vec3& to, int t);
  const Vec3& previous_position(int agent, int t) const {
    return previous_on(agent, paths_[agent], t);
  }
  void rebuild();
  void update_horizon();

  const Instance& instance_;
  const AgentClasses& classes_;
  MovingObstacles moving_;
  std::vector<Vec3> before_start_;
  double cell_size_;
  std::vector<Path> paths_;
  std::vector<char> present_;
  std::vector<SpatialGrid> grids_;  // one per step, of positions at that step
  std::vector<Vec3> scratch_;
  int horizon_ = 0;
  bool stale_ = true;
};

}  // namespace lf::planner
