// Ground-truth trajectories at a fixed rate, written in lf-plan's solution format ("paths": point
// k is the true centre at start + k * period) with the environment and the moving obstacles.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::sim {

struct RecordedRobot {
  std::string id;
  double radius = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  // written into the instance; the start if none
};

class TrajectoryRecorder {
 public:
  // `environment` gives the workspace, static obstacles and the planner parameters written into
  // the recording's instance; its own agents are replaced by `robots`.
  TrajectoryRecorder(fleet::TimeNs start, fleet::TimeNs period,
                     const scenario::Scenario& environment, std::vector<RecordedRobot> robots,
                     std::vector<ScriptedObstacleSpec> moving_obstacles);

  bool due(fleet::TimeNs now) const { return now >= next_sample_; }
  // The true centres of the robots and the moving obstacles' shapes, in the constructor's order.
  void record(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
              std::span<const MovingShape> moving_obstacles);

  std::size_t samples() const { return times_.size(); }
  fleet::TimeNs period() const { return period_; }

  // {"status": "solved", "agents", "makespan", "paths": [{"id", "path": [[x, y, z]...]}] (what
  // parse_solution reads), "sample_period_ms", "start_time_ns", "times_ms", "instance" (what
  // parse_instance reads), "scripted_obstacles": [{"id", "type", "radius", "z" (cylinders),
  // "positions": [[x, y] (cylinders) or [x, y, z] (spheres) per sample]}]}. Micrometre rounding.
  nlohmann::json to_json() const;

 private:
  nlohmann::json instance_json() const;
  nlohmann::json scripted_obstacles_json() const;

  fleet::TimeNs start_;
  fleet::TimeNs period_;
  fleet::TimeNs next_sample_;
  scenario::Scenario environment_;
  std::vector<RecordedRobot> robots_;
  std::vector<ScriptedObstacleSpec> moving_specs_;
  std::vector<fleet::TimeNs> times_;
  std::vector<std::vector<Eigen::Vector3d>> robot_paths_;   // [robot][sample]
  std::vector<std::vector<Eigen::Vector3d>> moving_paths_;  // [obstacle][sample], centres
};

}  // namespace lf::sim
