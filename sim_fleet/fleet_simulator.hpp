// The simulated fleet: robots, wind, motion capture, scripted obstacles, collision monitor and
// recorder, advanced together in fixed physics steps on a time the owner supplies (no threads).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/collision_monitor.hpp"
#include "sim_fleet/fleet_config.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/scripted_obstacle.hpp"
#include "sim_fleet/simulated_robot.hpp"
#include "sim_fleet/trajectory_recorder.hpp"
#include "sim_fleet/wind.hpp"

namespace lf::sim {

// Lock-step: the owner calls advance(dt) as fast as it likes; everything is a function of the
// config, the seed and the commands, so a run replays exactly. Real time: the owner calls
// advance_to(clock now) with start_time on the same clock; the simulation then trails the clock
// by less than one physics step. Either way poses_due() hands out the motion-capture samples.
class FleetSimulator {
 public:
  // Throws std::invalid_argument for an invalid config (see validate()).
  explicit FleetSimulator(FleetConfig config);

  // Holds the command for its robot from now on (zero-order hold). False, and ignored, for an
  // unknown robot, a kind that is not the robot's or a non-finite value. The command's stamp is not
  // used: it may come from another clock; its age is measured from when it arrived here.
  bool set_command(const fleet::Command& command);

  // Runs physics steps until `t` (fleet clock); the part of the interval shorter than a step is
  // kept for the next call. A time in the past does nothing.
  void advance_to(fleet::TimeNs t);
  void advance(fleet::TimeNs dt) { advance_to(requested_ + dt); }
  fleet::TimeNs now() const { return now_; }  // the time of the last physics step

  // The motion-capture samples whose latency has passed, oldest first; each is returned once.
  std::vector<fleet::Pose> poses_due();
  // Motion capture loses (false) or regains (true) a robot; false for an unknown robot.
  bool set_tracked(const std::string& robot, bool tracked);

  std::vector<TrueState> true_states() const;
  std::optional<TrueState> true_state(const std::string& robot) const;

  // The scripted obstacles now, as a perception system sees them (for publishing).
  std::vector<MovingObstacleSighting> moving_obstacles() const;
  const std::vector<MovingShape>& moving_obstacle_shapes() const { return moving_shapes_; }

  const CollisionMonitor& monitor() const { return monitor_; }
  const MonitorSummary& summary() const { return monitor_.summary(); }
  const TrajectoryRecorder& recorder() const { return recorder_; }
  // The recorder's JSON plus "collisions" (collision_report_json) and "seed".
  nlohmann::json recording_json() const;

  const FleetConfig& config() const { return config_; }

 private:
  void step();
  void update_moving_obstacles();
  void observe();
  std::vector<fleet::Pose> tracked_true_poses() const;
  std::optional<std::size_t> index_of(const std::string& robot) const;
  double elapsed_seconds() const;

  FleetConfig config_;
  double step_seconds_;
  fleet::TimeNs now_;
  fleet::TimeNs requested_;
  std::vector<SimulatedRobot> robots_;
  std::vector<bool> tracked_;
  std::vector<std::size_t> wind_of_robot_;  // index into winds_
  std::vector<WindGust> winds_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<ScriptedObstacle> scripted_;
  MotionCapture motion_capture_;
  CollisionMonitor monitor_;
  TrajectoryRecorder recorder_;
  // Per-step buffers, kept to spare the hot loop its allocations.
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector3d> velocities_;  // true, for the monitor's contacts
  std::vector<MovingShape> moving_shapes_;
};

}  // namespace lf::sim
