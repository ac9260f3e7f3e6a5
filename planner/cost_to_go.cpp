#include "planner/cost_to_go.hpp"

namespace lf::planner {

CostToGo::CostToGo(const Roadmap& roadmap, const ClearanceField& field, const Vec3& goal)
    : roadmap_(roadmap),
      goal_(goal),
      radius_(1.5 * roadmap.spacing()),
      cost_(roadmap.size(), kUnreachable),
      settled_(roadmap.size(), false) {
  // The goal joins the roadmap through every vertex it sees nearby; widen the look if none.
  for (double reach = radius_; reach <= 4 * radius_ && !anchored_; reach *= 2) {
    roadmap.index().for_each_within(goal, reach, [&](std::uint32_t v, double dist2) {
      if (!field.motion_valid(goal, roadmap.vertex(v))) return;
      const auto cost = static_cast<float>(std::sqrt(dist2));
      if (cost < cost_[v]) {
        cost_[v] = cost;
        frontier_.push({cost, v});
        anchored_ = true;
      }
    });
  }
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
