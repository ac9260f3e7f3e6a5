#include "planner/trajectory_table.hpp"

#include <algorithm>
#include <cmath>

#include "planner/geometry.hpp"
#include "world/plan_reference.hpp"

namespace lf::planner {

using world::pieces_clear;
using world::ReferencePiece;

TrajectoryTable::TrajectoryTable(const Instance& instance, std::vector<Path> paths)
    : instance_(instance),
      moving_(instance),
      min_distance2_(std::pow(2 * instance.agent_radius + 1e-7, 2)),
      dynamics_(StepDynamics::of(instance)),
      // A step of either agent is at most d, so colliding pairs start within 2r + 2d.
      cell_size_(2 * instance.agent_radius + 2 * instance.travel_distance),
      paths_(std::move(paths)),
      present_(paths_.size(), 1) {
  for (const AgentTask& agent : instance.agents)
    before_start_.push_back(
        dynamics_.previous_of(agent.start, agent.velocity, instance.step_duration));
  update_horizon();
}

void TrajectoryTable::remove(int agent) {
  present_[agent] = 0;
  stale_ = true;
  update_horizon();
}

void TrajectoryTable::insert(int agent, Path path) {
  paths_[agent] = std::move(path);
  present_[agent] = 1;
  stale_ = true;
  update_horizon();
}

void TrajectoryTable::update_horizon() {
  horizon_ = 0;
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    if (present_[i]) horizon_ = std::max(horizon_, static_cast<int>(paths_[i].size()) - 1);
  }
}

const Vec3& TrajectoryTable::position(int agent, int t) const {
  const Path& path = paths_[agent];
  return path[std::min<std::size_t>(t, path.size() - 1)];
}

void TrajectoryTable::rebuild() {
  const int steps = horizon() + 1;
  while (static_cast<int>(grids_.size()) < steps)
    grids_.emplace_back(instance_.workspace, cell_size_);
  scratch_.resize(paths_.size());
  for (int t = 0; t < steps; ++t) {
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      if (present_[i]) scratch_[i] = position(static_cast<int>(i), t);
    }
    grids_[t].build(scratch_, [&](std::size_t i) { return present_[i] != 0; });
  }
  stale_ = false;
}

bool TrajectoryTable::move_free(int agent, const Vec3& previous, const Vec3& from, const Vec3& to,
                                int t) {
  if (!moving_.empty() && !moving_.move_clear(agent, from, to, t)) return false;
  return clear_of_agents(previous, from, to, t);
}

bool TrajectoryTable::clear_of_agents(const Vec3& previous, const Vec3& from, const Vec3& to,
                                      int t) {
  if (stale_) rebuild();
  const int step = std::min(t, horizon_);  // beyond the horizon everyone rests
  bool free = true;
  grids_[step].for_each_near(from, [&](std::uint32_t other) {
    if (!free) return;
    const int j = static_cast<int>(other);
    const Vec3& there = position(j, t);
    const Vec3& next = position(j, t + 1);
    free = swept_squared_distance(from, to, there, next) >= min_distance2_;
    if (free && dynamics_.limited()) {
      const ReferencePiece mine{previous, from, to};
      const ReferencePiece theirs{previous_position(j, t), there, next};
      free = t == 0 ? pieces_clear(mine.later_half(), theirs.later_half(), min_distance2_)
                    : pieces_clear(mine, theirs, min_distance2_);
    }
  });
  return free;
}

bool TrajectoryTable::rest_free(int agent, const Vec3& previous, const Vec3& p, int t) {
  if (!moving_.empty() && !moving_.rest_clear(agent, p, t)) return false;
  // At least one check: past the horizon everyone rests, and resting must still keep apart.
  for (int step = t;; ++step) {
    if (!clear_of_agents(step == t ? previous : p, p, p, step)) return false;
    if (step >= horizon_) return true;
  }
}

}  // namespace lf::planner
