#include "planner/clearance_deficit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "planner/geometry.hpp"
#include "planner/moving_obstacles.hpp"

namespace lf::planner {

namespace {

// Keeps the checks against rounding on the safe side of a fitted radius.
constexpr double kMargin = 1e-4;

struct Sweep {
  Vec3 from, to;  // the obstacle's centre during step 0 (z = 0 for cylinders)
  double radius;
  const CylinderObstacle* cylinder;  // null for spheres
};

Sweep step_zero_sweep(const MovingObstacle& moving, double t1) {
  const PredictedMotion motion = predicted_motion(moving);
  return {motion.start, motion.centre_at(t1), motion.radius,
          std::get_if<CylinderObstacle>(&moving.shape)};
}

Vec3 flat(const Vec3& v) {
  return {v.x(), v.y(), 0};
}

// Closest approach of the agent's centre moving p -> q to the obstacle's axis or centre during
// step 0; infinite when the agent passes wholly above or below a cylinder.
double closest_approach(const Sweep& sweep, const Vec3& p, const Vec3& q, double agent_radius) {
  if (sweep.cylinder == nullptr)
    return std::sqrt(swept_squared_distance(p, q, sweep.from, sweep.to));
  if (std::max(p.z(), q.z()) < sweep.cylinder->z_min - agent_radius ||
      std::min(p.z(), q.z()) > sweep.cylinder->z_max + agent_radius)
    return std::numeric_limits<double>::infinity();
  return std::sqrt(swept_squared_distance(flat(p), flat(q), sweep.from, sweep.to));
}

double distance_now(const Sweep& sweep, const Vec3& p, double agent_radius) {
  return closest_approach({sweep.from, sweep.from, sweep.radius, sweep.cylinder}, p, p,
                          agent_radius);
}

// Steps of length d (and d/2) away from the obstacle, fanned out in the plane (and up and down
// in 3-D workspaces).
std::vector<Vec3> escape_steps(const Sweep& sweep, const Vec3& p, double d, bool planar) {
  Vec3 away = flat(p) - flat(sweep.from);
  if (away.norm() < 1e-9) away = Vec3::UnitX();
  away.normalize();
  std::vector<Vec3> steps;
  for (const double length : {d, d / 2}) {
    for (int k = 0; k < 12; ++k) {
      const double angle = (k % 2 == 0 ? 1 : -1) * ((k + 1) / 2) * std::numbers::pi / 6;
      const Vec3 along(std::cos(angle) * away.x() - std::sin(angle) * away.y(),
                       std::sin(angle) * away.x() + std::cos(angle) * away.y(), 0);
      steps.push_back(p + length * along);
      if (!planar) {
        steps.push_back(p + length * (along + Vec3::UnitZ()).normalized());
        steps.push_back(p + length * (along - Vec3::UnitZ()).normalized());
      }
    }
  }
  return steps;
}

// When step 0 ends: at the step's length, or the prediction's if shorter (0: nothing predicted).
double step_zero_end(const Instance& instance) {
  return std::min(std::max(0.0, instance.step_duration),
                  std::max(0.0, instance.prediction_horizon));
}

// The cut that lets a robot rest through step 0 `holding` metres inside an obstacle's clearance
// as it will be at t1: the cut recovers during the step, so it starts that much larger.
double holding_cut(double holding, double recovery_speed, double t1) {
  return holding + recovery_speed * t1;
}

}  // namespace

std::vector<ShrunkObstacle> fit_moving_obstacles_to_starts(
    Instance& instance, double recovery_speed,
    const std::function<bool(int agent, const Vec3&, const Vec3&)>& static_motion_valid,
    Backing backing, Dip dip) {
  std::vector<ShrunkObstacle> shrunk;
  const double step_end = step_zero_end(instance);
  if (step_end <= 0) return shrunk;  // nothing is predicted
  for (MovingObstacle& moving : instance.moving_obstacles) {
    if (!(moving.horizon > 0)) continue;  // predicted for no time at all
    const double t1 = std::min(step_end, moving.horizon);
    const Sweep sweep = step_zero_sweep(moving, t1);
    const double reach = moving.predicted_radius(sweep.radius, t1);  // at step 0's end, uncut
    std::vector<MovingObstacle::Deficit> deficits;
    moving.deficits.clear();
    // The cut recovers from time 0, so a robot that backs away must win clearance back within
    // step 0 (checked exactly: the radius changes during the step).
    MovingObstacle recovering = moving;
    recovering.deficits.clear();
    recovering.deficit_recovery = recovery_speed;
    const PredictedMotion motion = predicted_motion(moving);
    for (std::size_t i = 0; i < instance.agents.size(); ++i) {
      const AgentTask& agent = instance.agents[i];
      const double r = instance.radius_of(i);
      const Vec3& p = agent.start;
      const double resting_room = closest_approach(sweep, p, p, r) - r - kMargin;
      if (reach <= resting_room) continue;  // clear even holding still
      // Backing away: the cut makes today's distance (less the dip) the clearance at time 0.
      const double inside = std::max(0.0, sweep.radius - (distance_now(sweep, p, r) - r - kMargin));
      const double cut =
          inside < dip.max_cut ? std::min(inside + std::max(0.0, dip.metres), dip.max_cut) : inside;
      const auto backs_away = [&](const Vec3& q) {
        return static_motion_valid(static_cast<int>(i), p, q) &&
               clear_during(recovering, motion, r, cut, p, q, 0, t1);
      };
      const auto steps =
          escape_steps(sweep, p, instance.step_of(i),
                       instance.workspace.planar() || instance.kind_of(i) == RobotKind::ground);
      if (backing == Backing::where_possible &&
          std::any_of(steps.begin(), steps.end(), backs_away)) {
        if (cut == 0) continue;  // outside the clearance and free to leave: no cut needed
        deficits.push_back({agent.id, cut});
        shrunk.push_back({moving.id, agent.id, cut, false});
      } else {
        const double holding = reach - resting_room;
        deficits.push_back({agent.id, holding_cut(holding, recovery_speed, t1)});
        shrunk.push_back({moving.id, agent.id, holding, true});
      }
    }
    if (deficits.empty()) continue;
    moving.deficits = std::move(deficits);
    moving.deficit_recovery = recovery_speed;
  }
  return shrunk;
}

std::vector<ShrunkObstacle> let_agents_hold(Instance& instance, double recovery_speed,
                                            const std::vector<int>& agents) {
  std::vector<ShrunkObstacle> shrunk;
  const double step_end = step_zero_end(instance);
  if (step_end <= 0 || agents.empty()) return shrunk;
  for (MovingObstacle& moving : instance.moving_obstacles) {
    if (!(moving.horizon > 0)) continue;
    const double t1 = std::min(step_end, moving.horizon);
    const Sweep sweep = step_zero_sweep(moving, t1);
    const double reach = moving.predicted_radius(sweep.radius, t1);
    for (const int index : agents) {
      const AgentTask& agent = instance.agents.at(static_cast<std::size_t>(index));
      const double r = instance.radius_of(static_cast<std::size_t>(index));
      const double resting_room =
          closest_approach(sweep, agent.start, agent.start, r) - r - kMargin;
      if (reach <= resting_room) continue;
      const double holding = reach - resting_room;
      const double cut = holding_cut(holding, recovery_speed, t1);
      const auto existing =
          std::find_if(moving.deficits.begin(), moving.deficits.end(),
                       [&](const MovingObstacle::Deficit& d) { return d.agent == agent.id; });
      if (existing == moving.deficits.end()) {
        moving.deficits.push_back({agent.id, cut});
      } else if (existing->metres < cut) {
        existing->metres = cut;
      } else {
        continue;
      }
      moving.deficit_recovery = recovery_speed;
      shrunk.push_back({moving.id, agent.id, holding, true});
    }
  }
  return shrunk;
}

}  // namespace lf::planner
