#include "planner/moving_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry.hpp"

namespace lf::planner {

double prediction_end(const Instance& instance, const MovingObstacle& moving) {
  return prediction_end(instance.prediction_horizon, moving);
}

double prediction_end(double horizon, const MovingObstacle& moving) {
  return std::max(0.0, std::min(horizon, moving.horizon));
}

PredictedMotion predicted_motion(const MovingObstacle& moving) {
  PredictedMotion motion;
  motion.velocity = moving.velocity;
  motion.stop = std::max(0.0, moving.stops_after);
  if (const auto* sphere = std::get_if<SphereObstacle>(&moving.shape)) {
    motion.start = sphere->center;
    motion.radius = sphere->radius;
    return motion;
  }
  const auto& cylinder = std::get<CylinderObstacle>(moving.shape);
  motion.start = Vec3(cylinder.center.x(), cylinder.center.y(), 0);
  motion.velocity.z() = 0;
  motion.radius = cylinder.radius;
  motion.vertical_cylinder = true;
  motion.z_min = cylinder.z_min;
  motion.z_max = cylinder.z_max;
  return motion;
}

namespace {

Vec3 flat(const Vec3& v) {
  return {v.x(), v.y(), 0};
}

// One piece of the interval on which the reach is linear in time.
bool clear_on_piece(const MovingObstacle& moving, const PredictedMotion& motion,
                    double agent_radius, double deficit, const Vec3& p, const Vec3& q, double t0,
                    double t1) {
  const Vec3 c0 = motion.centre_at(t0);
  const Vec3 c1 = motion.centre_at(t1);
  const double reach0 = agent_radius + moving.predicted_radius(motion.radius, t0, deficit);
  const double reach1 = agent_radius + moving.predicted_radius(motion.radius, t1, deficit);
  if (!motion.vertical_cylinder) return swept_clear_of_changing_reach(p, q, c0, c1, reach0, reach1);
  return swept_clear_of_changing_reach(flat(p), flat(q), c0, c1, reach0, reach1);
}

// The interval split where the centre stops, so that on each piece it moves linearly.
bool clear_between_stops(const MovingObstacle& moving, const PredictedMotion& motion,
                         double agent_radius, double deficit, const Vec3& p, const Vec3& q,
                         double t0, double t1) {
  const double stop = motion.stop;
  if (stop <= t0 || stop >= t1 || t1 <= t0)
    return clear_on_piece(moving, motion, agent_radius, deficit, p, q, t0, t1);
  const Vec3 at_stop = p + (q - p) * ((stop - t0) / (t1 - t0));
  return clear_on_piece(moving, motion, agent_radius, deficit, p, at_stop, t0, stop) &&
         clear_on_piece(moving, motion, agent_radius, deficit, at_stop, q, stop, t1);
}

}  // namespace

bool clear_during(const MovingObstacle& moving, const PredictedMotion& motion, double agent_radius,
                  double deficit, const Vec3& p, const Vec3& q, double t0, double t1) {
  if (motion.vertical_cylinder) {
    // Clear while the agent stays wholly above or below it.
    const double low = std::min(p.z(), q.z()), high = std::max(p.z(), q.z());
    if (high < motion.z_min - agent_radius || low > motion.z_max + agent_radius) return true;
  }
  // The cut stops recovering (the radius's kink) at deficit / recovery seconds.
  const double recovery = std::max(0.0, moving.deficit_recovery);
  const double kink = deficit > 0 && recovery > 0 ? deficit / recovery : t0;
  if (kink <= t0 || kink >= t1 || t1 <= t0)
    return clear_between_stops(moving, motion, agent_radius, deficit, p, q, t0, t1);
  const Vec3 at_kink = p + (q - p) * ((kink - t0) / (t1 - t0));
  return clear_between_stops(moving, motion, agent_radius, deficit, p, at_kink, t0, kink) &&
         clear_between_stops(moving, motion, agent_radius, deficit, at_kink, q, kink, t1);
}

MovingObstacles::MovingObstacles(const Instance& instance)
    : default_radius_(instance.agent_radius),
      step_duration_(instance.step_duration),
      horizon_steps_(instance.step_duration > 0
                         ? static_cast<int>(std::ceil(std::max(0.0, instance.prediction_horizon) /
                                                      instance.step_duration))
                         : 0) {
  for (std::size_t i = 0; i < instance.agents.size(); ++i) radii_.push_back(instance.radius_of(i));
  for (const auto& moving : instance.moving_obstacles) {
    Predicted predicted{predicted_motion(moving), moving, {}, prediction_end(instance, moving)};
    if (!moving.deficits.empty()) {
      for (const AgentTask& agent : instance.agents)
        predicted.deficit.push_back(moving.deficit_of(agent.id));
    }
    obstacles_.push_back(std::move(predicted));
  }
}

bool MovingObstacles::clear_of(const Predicted& obstacle, int agent, const Vec3& p, const Vec3& q,
                               double t0, double t1) const {
  if (t0 >= obstacle.until) return true;
  const double deficit = obstacle.deficit.empty() ? 0.0 : obstacle.deficit[agent];
  if (t1 <= obstacle.until)
    return clear_during(obstacle.model, obstacle.motion, radius_of(agent), deficit, p, q, t0, t1);
  // Only the part of the motion before the prediction ends.
  const Vec3 at_end = p + (q - p) * ((obstacle.until - t0) / (t1 - t0));
  return clear_during(obstacle.model, obstacle.motion, radius_of(agent), deficit, p, at_end, t0,
                      obstacle.until);
}

bool MovingObstacles::move_clear(int agent, const Vec3& p, const Vec3& q, int step) const {
  if (step >= horizon_steps_) return true;  // beyond the prediction
  for (const auto& obstacle : obstacles_) {
    if (!clear_of(obstacle, agent, p, q, seconds(step), seconds(step + 1))) return false;
  }
  return true;
}

bool MovingObstacles::position_clear(int agent, const Vec3& p) const {
  if (horizon_steps_ == 0) return true;
  for (const auto& obstacle : obstacles_) {
    if (obstacle.until <= 0) continue;
    const double deficit = obstacle.deficit.empty() ? 0.0 : obstacle.deficit[agent];
    const PredictedMotion& motion = obstacle.motion;
    const double radius = radius_of(agent);
    const double reach = radius + obstacle.model.predicted_radius(motion.radius, 0, deficit);
    if (motion.vertical_cylinder) {
      if (p.z() < motion.z_min - radius || p.z() > motion.z_max + radius) continue;
      if ((p - motion.start).head<2>().norm() < reach) return false;
    } else if ((p - motion.start).norm() < reach) {
      return false;
    }
  }
  return true;
}

bool MovingObstacles::rest_clear(int agent, const Vec3& p, int step, int until) const {
  // Resting is one motion (p to p) over the whole interval: a single exact check per obstacle.
  const int last = std::min(horizon_steps_, until);
  if (step >= last) return true;
  for (const auto& obstacle : obstacles_) {
    if (!clear_of(obstacle, agent, p, p, seconds(step), seconds(last))) return false;
  }
  return true;
}

int MovingObstacles::steps_clear_resting(int agent, const Vec3& p, int step, int until) const {
  const int last = std::min(horizon_steps_, until);
  if (step >= last || rest_clear(agent, p, step, last)) return std::max(0, until - step);
  // Clear for [step, low), hit within [step, high): resting longer only meets more.
  int low = step, high = last;
  while (high - low > 1) {
    const int middle = low + (high - low) / 2;
    if (rest_clear(agent, p, step, middle)) {
      low = middle;
    } else {
      high = middle;
    }
  }
  return low - step;
}

namespace {

// Horizontal for a vertical cylinder: its height does not close.
Vec3 flat(const PredictedMotion& motion, const Vec3& v) {
  return motion.vertical_cylinder ? Vec3(v.x(), v.y(), 0) : v;
}

}  // namespace

std::vector<int> MovingObstacles::walking_at(int agent, const Vec3& p, int step, int until) const {
  std::vector<int> walkers;
  const int last = std::min(horizon_steps_, until);
  if (step >= last) return walkers;
  const double t = seconds(step);
  for (std::size_t m = 0; m < obstacles_.size(); ++m) {
    const PredictedMotion& motion = obstacles_[m].motion;
    const Vec3 next = motion.centre_at(seconds(step + 1));
    const bool heading_for_it =
        flat(motion, p - next).norm() < flat(motion, p - motion.centre_at(t)).norm();
    if (heading_for_it && !clear_of(obstacles_[m], agent, p, p, t, seconds(last)))
      walkers.push_back(static_cast<int>(m));
  }
  return walkers;
}

MovingObstacles::Approach MovingObstacles::approach(const std::vector<int>& walkers, const Vec3& p,
                                                    const Vec3& q, int step,
                                                    double min_gain) const {
  bool all_sideways = !walkers.empty();
  for (int m : walkers) {
    const PredictedMotion& motion = obstacles_[m].motion;
    const Vec3 next = motion.centre_at(seconds(step + 1));
    if (flat(motion, q - next).norm() < flat(motion, p - next).norm()) return Approach::closer;
    const Vec3 along = flat(motion, next - motion.centre_at(seconds(step))).normalized();
    const auto off_line = [&](const Vec3& x) {
      const Vec3 d = flat(motion, x - next);
      return (d - d.dot(along) * along).norm();
    };
    all_sideways = all_sideways && off_line(q) >= off_line(p) + min_gain;
  }
  return all_sideways ? Approach::sideways : Approach::unaffected;
}

}  // namespace lf::planner
