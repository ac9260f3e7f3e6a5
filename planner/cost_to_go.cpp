#include "planner/cost_to_go.hpp"

namespace lf::planner {

CostToGo::CostToGo(const Roadmap& roadmap, const ClearanceField& field, const Vec3& goal)
    : roadmap_(roadmap),
      goal_(goal),
      radius_(kNeighbourhoodSteps * roadmap.spacing()),
      cost_(roadmap.size(), kUnreachable),
      settled_(roadmap.size(), false) {
  // The goal joins the roadmap through every vertex it sees nearby; widen the look if none.
  for (double reach = radius_; reach <= 4 * radius_ && !anchored_; reach *= 2) {
    roadmap.index().for_each_within(goal, reach, [&](std::uint32_t v, double dist2) {
      if (!field.motion_valid(goal, roadmap.vertex(v), true)) return;
      const auto cost = static_cast<float>(std::sqrt(dist2));
      if (cost < cost_[v]) {
        cost_[v] = cost;
        frontier_.push({cost, v});
        anchored_ = true;
      }
    });
  }
}

bool CostToGo::reachable_from(const Vec3& p, const ClearanceField& field) {
  // Through a vertex in sight of p: one seen only through an obstacle proves nothing.
  for (double reach = radius_; reach <= 4 * radius_; reach *= 2) {
    bool found = false;
    roadmap_.index().for_each_within(p, reach, [&](std::uint32_t v, double) {
      if (!found && at(v) != kUnreachable && field.motion_valid(p, roadmap_.vertex(v), true)) {
        found = true;
      }
    });
    if (found) return true;
  }
  return (p - goal_).norm() <= radius_ && field.motion_valid(p, goal_, true);
}

float CostToGo::at(std::uint32_t vertex) {
  while (!settled_[vertex] && !frontier_.empty()) {
    const Entry top = frontier_.top();
    frontier_.pop();
    if (settled_[top.vertex]) continue;
    settled_[top.vertex] = true;
    for (auto e = roadmap_.edges_begin(top.vertex); e != roadmap_.edges_end(top.vertex); ++e) {
      const float cost = top.cost + e->length;
      if (!settled_[e->to] && cost < cost_[e->to]) {
        cost_[e->to] = cost;
        frontier_.push({cost, e->to});
      }
    }
  }
  // Exhausted without settling: the vertex is in another component.
  return settled_[vertex] ? cost_[vertex] : kUnreachable;
}

}  // namespace lf::planner
