// Clearance against moving obstacles along the plan's time axis: each is predicted at constant
// velocity over a bounded horizon (or until it stops), its radius inflated by the prediction's
// uncertainty. Beyond the horizon nothing is predicted (the loop will have replanned long before):
// holding obstacles there instead would wall off any goal where a prediction happens to end.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

// Where a moving obstacle is predicted: centre at time 0 and velocity (z dropped for cylinders).
struct PredictedMotion {
  Vec3 start = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double radius = 0;  // of its shape, before growth and cuts
  bool vertical_cylinder = false;
  double z_min = 0, z_max = 0;
  double stop = std::numeric_limits<double>::infinity();  // s: still from then on

  Vec3 centre_at(double t) const { return start + velocity * std::min(t, stop); }
};
PredictedMotion predicted_motion(const MovingObstacle& moving);
// Seconds ahead at which its prediction ends: its own horizon within the instance's (or within
// `horizon` seconds).
double prediction_end(const Instance& instance, const MovingObstacle& moving);
double prediction_end(double horizon, const MovingObstacle& moving);

// An agent of radius `agent_radius` moving linearly from p to q during [t0, t1] (seconds ahead)
// keeps clear of `moving` with the agent's `deficit` applied. Exact while both the distance and
// the predicted radius change during the interval (the radius is piecewise linear in time: it
// grows with uncertainty and a deficit recovers; the centre is piecewise linear too, still after
// its stop), so a plan may be asked to win clearance back within one step.
bool clear_during(const MovingObstacle& moving, const PredictedMotion& motion, double agent_radius,
                  double deficit, const Vec3& p, const Vec3& q, double t0, double t1);

class MovingObstacles {
 public:
  explicit MovingObstacles(const Instance& instance);

  bool empty() const { return obstacles_.empty(); }
  // Steps within the prediction horizon; from this step on nothing is predicted.
  int horizon_steps() const { return horizon_steps_; }
  // How many steps a look-ahead needs to cover: at least `min_steps`, and at least `seconds` of
  // plan time (with short steps a fixed count of steps would look only a moment ahead).
  int look_ahead_steps(int min_steps, double seconds) const {
    if (step_duration_ <= 0) return min_steps;
    return std::max(min_steps, static_cast<int>(std::ceil(seconds / step_duration_)));
  }
  // The agent's sphere moving from p to q during step k (from k to k + 1) keeps clear of every
  // moving obstacle (its radius as predicted at each instant of the step, less the agent's
  // deficit).
  bool move_clear(int agent, const Vec3& p, const Vec3& q, int step) const;
  // The agent at p now (time 0, no motion) is clear of every moving obstacle.
  bool position_clear(int agent, const Vec3& p) const;
  // Resting at p from step k on stays clear until the horizon (or until step `until`).
  bool rest_clear(int agent, const Vec3& p, int step, int until = INT32_MAX) const;
  // How many steps from step k on resting at p stays clear (at most until - k): where a moving
  // obstacle arrives later is the better place to wait when none is safe.
  int steps_clear_resting(int agent, const Vec3& p, int step, int until) const;
  // The moving obstacles (indices) that head for the agent at p during step k and reach it
  // resting there before step `until`: those it would have to get out of the way of.
  std::vector<int> walking_at(int agent, const Vec3& p, int step, int until) const;
  // How stepping from p to q during step k meets `walkers` (walking_at(agent, p, k, ...)):
  // `closer` when it takes the agent nearer to one (less room for the flight that must follow),
  // `sideways` when it takes it at least `min_gain` farther from each one's line (the way out of
  // someone's path), else `unaffected` (also when there are none).
  enum class Approach { sideways, unaffected, closer };  // in the order PIBT tries them
  Approach approach(const std::vector<int>& walkers, const Vec3& p, const Vec3& q, int step,
                    double min_gain) const;
  Approach approach(int agent, const Vec3& p, const Vec3& q, int step, int until,
                    double min_gain) const {
    return approach(walking_at(agent, p, step, until), p, q, step, min_gain);
  }

 private:
  struct Predicted {
    PredictedMotion motion;
    MovingObstacle model;         // for its growth and deficit recovery
    std::vector<double> deficit;  // by agent index; empty when there is none
    double until = 0;             // s: its own horizon within the instance's
  };
  double seconds(int step) const { return step * step_duration_; }
  // Moving from p to q during [t0, t1], clipped to the obstacle's horizon.
  bool clear_of(const Predicted& obstacle, int agent, const Vec3& p, const Vec3& q, double t0,
                double t1) const;

  std::vector<Predicted> obstacles_;
  // The agent's radius; an index beyond the instance's agents (a probe) has the default one.
  double radius_of(int agent) const {
    return agent >= 0 && agent < static_cast<int>(radii_.size()) ? radii_[agent] : default_radius_;
  }
  std::vector<double> radii_;  // per agent
  double default_radius_ = 0;
  double step_duration_;
  int horizon_steps_;
};

}  // namespace lf::planner
