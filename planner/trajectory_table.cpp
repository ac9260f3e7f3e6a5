#include "planner/trajectory_table.hpp"

#include <algorithm>
#include <cmath>

#include "planner/geometry.hpp"
#include "world/plan_reference.hpp"

namespace lf::planner {

using world::pieces_clear;
using world::ReferencePiece;

TrajectoryTable::TrajectoryTable(const Instance& instance, const AgentClasses& classes,
                                 std::vector<Path> paths)
    : instance_(instance),
      classes_(classes),
      moving_(instance),
      // A step of an agent is at most its d_i, so colliding pairs start within the bodies'
      // contact reach + d_i + d_j.
      cell_size_(classes.contact_reach() + 2 * classes.max_step()),
      paths_(std::move(paths)),
      present_(paths_.size(), 1) {
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const AgentTask& agent = instance.agents[i];
    before_start_.push_back(
        classes.dynamics(i).previous_of(agent.start, agent.velocity, instance.step_duration));
  }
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
  return clear_of_agents(agent, previous, from, to, t);
}

bool TrajectoryTable::clear_of_agents(int agent, const Vec3& previous, const Vec3& from,
                                      const Vec3& to, int t) {
  if (stale_) rebuild();
  const int step = std::min(t, horizon_);  // beyond the horizon everyone rests
  bool free = true;
  grids_[step].for_each_near(from, [&](std::uint32_t other) {
    if (!free) return;
    const int j = static_cast<int>(other);
    const Vec3& there = position(j, t);
    const Vec3& next = position(j, t + 1);
    const RobotBody& mine = classes_.body(agent);
    const RobotBody& theirs = classes_.body(j);
    free = moves_apart(mine, from, to, theirs, there, next);
    if (free && classes_.limited()) {
      const ReferencePiece my_piece{previous, from, to};
      const ReferencePiece their_piece{previous_position(j, t), there, next};
      free = t == 0 ? pieces_apart(mine, my_piece.later_half(), theirs, their_piece.later_half())
                    : pieces_apart(mine, my_piece, theirs, their_piece);
    }
  });
  return free;
}

bool TrajectoryTable::rest_free(int agent, const Vec3& previous, const Vec3& p, int t) {
  if (!moving_.empty() && !moving_.rest_clear(agent, p, t)) return false;
  // At least one check: past the horizon everyone rests, and resting must still keep apart.
  for (int step = t;; ++step) {
    if (!clear_of_agents(agent, step == t ? previous : p, p, p, step)) return false;
    if (step >= horizon_) return true;
  }
}

}  // namespace lf::planner
