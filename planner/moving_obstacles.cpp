#include "planner/moving_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry.hpp"

namespace lf::planner {

MovingObstacles::MovingObstacles(const Instance& instance)
    : agent_radius_(instance.agent_radius),
      step_duration_(instance.step_duration),
      horizon_(std::max(0.0, instance.prediction_horizon)),
      horizon_steps_(instance.step_duration > 0
                         ? static_cast<int>(std::ceil(horizon_ / instance.step_duration))
                         : 0) {
  for (const auto& moving : instance.moving_obstacles) {
    Predicted predicted{};
    predicted.velocity = moving.velocity;
    predicted.model = moving;
    if (!moving.deficits.empty()) {
      for (const AgentTask& agent : instance.agents)
        predicted.deficit.push_back(moving.deficit_of(agent.id));
    }
    if (const auto* sphere = std::get_if<SphereObstacle>(&moving.shape)) {
      predicted.start = sphere->center;
      predicted.radius = sphere->radius;
    } else {
      const auto& cylinder = std::get<CylinderObstacle>(moving.shape);
      predicted.start = Vec3(cylinder.center.x(), cylinder.center.y(), 0);
      predicted.velocity.z() = 0;
      predicted.radius = cylinder.radius;
      predicted.vertical_cylinder = true;
      predicted.z_min = cylinder.z_min;
      predicted.z_max = cylinder.z_max;
    }
    obstacles_.push_back(predicted);
  }
}

double MovingObstacles::seconds(int step) const {
  return std::min(step * step_duration_, horizon_);
}

bool MovingObstacles::clear_of(const Predicted& obstacle, int agent, const Vec3& p, const Vec3& q,
                               int step) const {
  // The obstacle's centre moves linearly during the step, as the agent does, so their closest
  // approach is the same quadratic as between two agents.
  const double t0 = seconds(step), t1 = seconds(step + 1);
  const Vec3 c0 = obstacle.start + obstacle.velocity * t0;
  const Vec3 c1 = obstacle.start + obstacle.velocity * t1;
  const double deficit = obstacle.deficit.empty() ? 0.0 : obstacle.deficit[agent];
  const double reach =
      agent_radius_ + obstacle.model.predicted_radius(obstacle.radius, t1, deficit);
  if (!obstacle.vertical_cylinder) return swept_squared_distance(p, q, c0, c1) >= reach * reach;
  // Cylinders: horizontal closest approach, unless the agent stays above or below it.
  const double low = std::min(p.z(), q.z()), high = std::max(p.z(), q.z());
  if (high < obstacle.z_min - agent_radius_ || low > obstacle.z_max + agent_radius_) return true;
  auto flat = [](const Vec3& v) { return Vec3(v.x(), v.y(), 0); };
  return swept_squared_distance(flat(p), flat(q), flat(c0), flat(c1)) >= reach * reach;
}

bool MovingObstacles::move_clear(int agent, const Vec3& p, const Vec3& q, int step) const {
  if (step >= horizon_steps_) return true;  // beyond the prediction
  for (const auto& obstacle : obstacles_) {
    if (!clear_of(obstacle, agent, p, q, step)) return false;
  }
  return true;
}

bool MovingObstacles::position_clear(int agent, const Vec3& p) const {
  if (horizon_steps_ == 0) return true;
  for (const auto& obstacle : obstacles_) {
    const double deficit = obstacle.deficit.empty() ? 0.0 : obstacle.deficit[agent];
    const double reach =
        agent_radius_ + obstacle.model.predicted_radius(obstacle.radius, 0, deficit);
    if (obstacle.vertical_cylinder) {
      if (p.z() < obstacle.z_min - agent_radius_ || p.z() > obstacle.z_max + agent_radius_)
        continue;
      if ((p - obstacle.start).head<2>().norm() < reach) return false;
    } else if ((p - obstacle.start).norm() < reach) {
      return false;
    }
  }
  return true;
}

bool MovingObstacles::rest_clear(int agent, const Vec3& p, int step, int until) const {
  for (int k = step; k < std::min(horizon_steps_, until); ++k) {
    if (!move_clear(agent, p, p, k)) return false;
  }
  return true;
}

}  // namespace lf::planner
