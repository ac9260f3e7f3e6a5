// Clearance against moving obstacles along the plan's time axis: each is predicted at constant
// velocity over a bounded horizon, its radius inflated by the prediction's uncertainty. Beyond the
// horizon nothing is predicted (the loop will have replanned long before): holding obstacles there
// instead would wall off any goal where a prediction happens to end.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

class MovingObstacles {
 public:
  explicit MovingObstacles(const Instance& instance);

  bool empty() const { return obstacles_.empty(); }
  // Steps within the prediction horizon; from this step on nothing is predicted.
  int horizon_steps() const { return horizon_steps_; }
  // The agent's sphere moving from p to q during step k (from k to k + 1) keeps clear of every
  // moving obstacle, taking each at its largest radius of the step (less the agent's deficit).
  bool move_clear(int agent, const Vec3& p, const Vec3& q, int step) const;
  // The agent at p now (time 0, no motion) is clear of every moving obstacle.
  bool position_clear(int agent, const Vec3& p) const;
  // Resting at p from step k on stays clear until the horizon (or until step `until`).
  bool rest_clear(int agent, const Vec3& p, int step, int until = INT32_MAX) const;

 private:
  struct Predicted {
    Vec3 start;     // centre at step 0
    Vec3 velocity;  // per second
    double radius;
    MovingObstacle model;         // for its growth and deficit recovery
    std::vector<double> deficit;  // by agent index; empty when there is none
    bool vertical_cylinder;
    double z_min, z_max;
  };
  double seconds(int step) const;
  bool clear_of(const Predicted& obstacle, int agent, const Vec3& p, const Vec3& q, int step) const;

  std::vector<Predicted> obstacles_;
  double agent_radius_;
  double step_duration_;
  double horizon_;
  int horizon_steps_;
};

}  // namespace lf::planner
