// The closed-loop benchmark's filtered executor: every robot is a double integrator that tracks
// the dispatched plan with a PD command at 100 Hz, through the real per-robot safety filter
// (control_agents/safety_filter.hpp) against the other robots, the people and the static world,
// as every control agent does, with a first-order response lag and a random disturbance.
// Maths: p'' = a + w, a' = (u - a) / tau, u = filter(kd (sat(v_ref + kp / kd (p_ref - p)) - v)),
// which is the PD kp (p_ref - p) + kd (v_ref - v) until the speed limit sat() cuts in; the
// reference runs linearly from the waypoint departed to the one commanded over the tick; w is a
// first-order Gauss-Markov (Ornstein-Uhlenbeck) acceleration per axis. The speed limit is the
// fleet's, and never above the fastest at which two robots meeting head-on still see each other
// within the filter's range early enough to brake apart (the barriers of Wang, Ames and
// Egerstedt, IEEE T-RO 2017, hold only from a safe start).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bench/tracking_executor.hpp"
#include "control_agents/safety_filter.hpp"
#include "control_agents/safety_scene.hpp"
#include "control_agents/tools/static_surroundings.hpp"
#include "planner/instance.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::bench {

struct FilteredExecutorOptions {
  double substep_rate_hz = 100;  // the control agents' loop rate
  // 1/s^2 and 1/s: a critically damped PD at 2 rad/s. The agents' LQR is softer (about 1 rad/s
  // horizontally) but has the feed-forward of a smoothed reference, which this one has not.
  double position_gain = 4;
  double velocity_gain = 4;
  // s: the realised acceleration follows the filtered command as 1 - exp(-t / lag), as lf-sim's
  // multirotor attitude does (the filter itself allows for 0.1 s towards people).
  double response_lag = 0.07;
  // s: how long a disturbance persists (a gust, a thrust or drag error). Its standard deviation
  // is position_gain x TrackingNoise::sigma, so that held still it moves a tracked robot off its
  // reference by the kinematic executor's tracking noise; clipped at TrackingNoise::clip_sigmas.
  double disturbance_correlation = 0.5;
  // m/s the tracking command may ask for: the fleet's plan speed (travel_distance 0.2 m per
  // lf-server step of 0.2 s), at which the agents and their filter are flown and measured; the
  // loop's plans ask for d per period (4 m/s at 20 Hz). Never above head_on_speed_limit.
  double max_speed = 1.0;
};

// The largest speed v at which two robots of radius r closing head-on at 2 v, each braking alone
// at the filter's braking after its response lag, stop before their clearance 2r once they come
// within the filter's range of each other: 2 v lag + (2 v)^2 / (2 braking) = range - 2 r.
double head_on_speed_limit(const control::SafetyOptions& safety, double radius);

// The agents' filter options for the kind: ground robots' in a planar workspace, else
// multirotors'.
control::SafetyOptions safety_options_for(bool planar);
// The speed limit the executor applies: options.max_speed, at most the head-on limit of that
// filter.
double tracking_speed_limit(const FilteredExecutorOptions& options, bool planar, double radius);

// What the safety filter did over a run, per robot and sub-step.
struct FilterActivity {
  long long steps = 0;  // robot sub-steps filtered
  long long adjusted = 0;
  long long own_motion = 0;
  long long braking = 0;
  double tracking_error_squared_sum = 0;  // |p - p_ref|^2 at each sub-step's end, summed
  double max_speed = 0;                   // m/s
  double tracking_rms() const;
};

class FilteredExecutor {
 public:
  // The robots start at rest at `starts`; `ids` name them as the arena does. Planar workspaces
  // get the ground robots' filter options, others the multirotors'.
  FilteredExecutor(const planner::Instance& arena, std::vector<std::string> ids,
                   const std::vector<planner::Vec3>& starts, const TrackingNoise& noise,
                   std::uint64_t seed, const FilteredExecutorOptions& options = {});

  // Sub-steps per tick of arena.step_duration, and how long each lasts.
  int substeps_per_tick() const { return substeps_; }
  double substep_seconds() const { return substep_seconds_; }

  // Sets each robot's reference for the coming tick (from its plan's waypoint of the step
  // reached to the next one; its position now without a plan) and advances the plan.
  void begin_tick(DispatchedPlan& plan);
  // One sub-step of every robot, each filtered against the others and the pedestrians as they
  // are `elapsed` seconds into their walks: commanded and departed are the reference at its end
  // and start, executed and velocities the robots' true state at its end.
  ExecutedStep substep(const std::vector<sim::ScriptedObstacle>& pedestrians, double elapsed);

  const std::vector<planner::Vec3>& positions() const { return positions_; }
  const std::vector<planner::Vec3>& velocities() const { return velocities_; }
  const FilterActivity& activity() const { return activity_; }
  const control::SafetyOptions& safety_options() const { return safety_options_; }
  double max_speed() const { return max_speed_; }

 private:
  planner::Vec3 reference_at(std::size_t robot, double fraction) const;
  planner::Vec3 tracking_command(std::size_t robot) const;
  void gather_scene_inputs(const std::vector<sim::ScriptedObstacle>& pedestrians, double elapsed);
  planner::Vec3 filtered_command(std::size_t robot);
  planner::Vec3 next_disturbance(std::size_t robot);
  void integrate(std::size_t robot, const planner::Vec3& command);
  void count(control::SafetyMode mode);

  FilteredExecutorOptions options_;
  TrackingNoise noise_;
  double radius_;
  bool planar_;
  double max_speed_;
  int substeps_;
  double substep_seconds_;
  std::vector<std::string> ids_;
  control::SafetyOptions safety_options_;
  std::vector<control::SafetyFilter> filters_;  // one per robot: each keeps its robot's state
  control::SafetyScene scene_;
  control::StaticSurroundings statics_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gaussian_{0.0, 1.0};

  // Each robot's true state, the acceleration it realises, and its disturbance.
  std::vector<planner::Vec3> positions_, velocities_, accelerations_, disturbances_;
  // The tick's reference: from departed_ to commanded_ at reference_velocity_.
  std::vector<planner::Vec3> departed_, commanded_, reference_velocity_;
  int substep_ = 0;  // within the tick

  // The scene's inputs at the sub-step, shared by every robot's filter.
  std::vector<control::NeighbourState> neighbours_;
  std::vector<fleet::ObstacleState> people_;
  std::vector<control::SafetyObject> static_objects_;
  FilterActivity activity_;
};

}  // namespace lf::bench
