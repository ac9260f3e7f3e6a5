#include "planner/pibt.hpp"

#include <algorithm>
#include <cmath>

#include "planner/geometry.hpp"

namespace lf::planner {

namespace {
int cell_count(double extent, double size) {
  return std::max(1, static_cast<int>(std::floor(extent / size)) + 1);
}
}  // namespace

Pibt::Pibt(const Workspace& workspace, double agent_radius, double travel_distance, int agents)
    : workspace_(workspace),
      min_distance2_(std::pow(2 * agent_radius + 1e-7, 2)),
      // Two agents can only collide during a step if they start within 2r + 2d.
      cell_size_(2 * agent_radius + 2 * travel_distance),
      agents_(agents),
      decided_(agents, false),
      cell_of_(agents, 0) {
  const Vec3 extent = workspace.max - workspace.min;
  for (int axis = 0; axis < 3; ++axis) cells_[axis] = cell_count(extent[axis], cell_size_);
  cell_start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
  cell_agents_.resize(agents);
}

void Pibt::index_positions() {
  // Counting sort of agents by cell: O(n + cells), no hashing.
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (int i = 0; i < agents_; ++i) {
    const Vec3 scaled = ((*from_)[i] - workspace_.min) / cell_size_;
    std::array<int, 3> c{};
    for (int axis = 0; axis < 3; ++axis) {
      c[axis] = std::clamp(static_cast<int>(std::floor(scaled[axis])), 0, cells_[axis] - 1);
    }
    cell_of_[i] = static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < agents_; ++i) cell_agents_[fill[cell_of_[i]]++] = i;
}

template <class Visit>
void Pibt::for_each_near(int agent, Visit&& visit) const {
  const std::uint32_t cell = cell_of_[agent];
  const int cx = static_cast<int>(cell % cells_[0]);
  const int cy = static_cast<int>(cell / cells_[0] % cells_[1]);
  const int cz = static_cast<int>(cell / cells_[0] / cells_[1]);
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, cells_[2] - 1); ++z) {
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, cells_[1] - 1); ++y) {
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cells_[0] - 1); ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          if (cell_agents_[k] != agent) visit(cell_agents_[k]);
        }
      }
    }
  }
}

bool Pibt::conflicts_with_decided(int agent, const Vec3& target) const {
  const Vec3& start = (*from_)[agent];
  bool conflict = false;
  for_each_near(agent, [&](int other) {
    if (conflict || !decided_[other]) return;
    conflict =
        swept_squared_distance(start, target, (*from_)[other], (*to_)[other]) < min_distance2_;
  });
  return conflict;
}

void Pibt::decide(int agent, const Vec3& target) {
  decided_[agent] = true;
  (*to_)[agent] = target;
  decision_log_.push_back(agent);
}

void Pibt::undo_to(std::size_t mark) {
  while (decision_log_.size() > mark) {
    decided_[decision_log_.back()] = false;
    decision_log_.pop_back();
  }
}

// Undecided agents that would be hit while they stay put inherit the agent's priority and must
// move; if any cannot, the agent's move is withdrawn with everything decided on its behalf.
bool Pibt::make_room_for(int agent) {
  const Vec3& start = (*from_)[agent];
  const Vec3& target = (*to_)[agent];
  std::vector<int> blocked;
  for_each_near(agent, [&](int other) {
    if (decided_[other]) return;
    const Vec3& there = (*from_)[other];
    if (swept_squared_distance(start, target, there, there) < min_distance2_) {
      blocked.push_back(other);
    }
  });
  for (int other : blocked) {
    if (!decided_[other] && !plan_agent(other)) return false;
  }
  return true;
}

bool Pibt::plan_agent(int agent) {
  if (budget_ == 0) return false;  // bounds the backtracking in dense crowds
  --budget_;
  for (const Candidate& candidate : (*candidates_)(agent)) {
    if (conflicts_with_decided(agent, candidate.position)) continue;
    const std::size_t mark = decision_log_.size();
    decide(agent, candidate.position);
    if (make_room_for(agent)) return true;
    undo_to(mark);
  }
  return false;
}

bool Pibt::generate(const std::vector<Vec3>& from, const CandidateSource& candidates,
                    const std::vector<int>& order, const std::vector<Constraint>& constraints,
                    std::vector<Vec3>& to) {
  from_ = &from;
  candidates_ = &candidates;
  to_ = &to;
  to.resize(agents_);
  std::fill(decided_.begin(), decided_.end(), false);
  decision_log_.clear();
  budget_ = 16 * static_cast<std::size_t>(agents_) + 64;
  index_positions();

  for (const auto& constraint : constraints) {
    if (conflicts_with_decided(constraint.agent, constraint.position)) return false;
    decide(constraint.agent, constraint.position);
  }
  for (const auto& constraint : constraints) {
    if (!make_room_for(constraint.agent)) return false;
  }
  for (int agent : order) {
    if (!decided_[agent] && !plan_agent(agent)) return false;
  }
  return true;
}

}  // namespace lf::planner
