#include "sim_fleet/trajectory_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <variant>

namespace lf::sim {
namespace {

using nlohmann::json;

// Micrometres: far below every tolerance of the validator, and it keeps the file small.
double rounded(double value) {
  return std::round(value * 1e6) / 1e6;
}

json point_json(const Eigen::Vector3d& p) {
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

json planar_json(const Eigen::Vector3d& p) {
  return json::array({rounded(p.x()), rounded(p.y())});
}

json exact_point(const Eigen::Vector3d& p) {
  return json::array({p.x(), p.y(), p.z()});
}

// The obstacle forms of docs/instance-format.md, written here so lf_sim needs no planner I/O.
json obstacle_json(const world::Obstacle& obstacle) {
  if (const auto* sphere = std::get_if<world::SphereObstacle>(&obstacle)) {
    return {
        {"type", "sphere"}, {"center", exact_point(sphere->center)}, {"radius", sphere->radius}};
  }
  if (const auto* cylinder = std::get_if<world::CylinderObstacle>(&obstacle)) {
    return {{"type", "cylinder"},
            {"center", json::array({cylinder->center.x(), cylinder->center.y()})},
            {"radius", cylinder->radius},
            {"z", json::array({cylinder->z_min, cylinder->z_max})}};
  }
  const auto& box = std::get<world::BoxObstacle>(obstacle);
  return {{"type", "box"}, {"min", exact_point(box.min)}, {"max", exact_point(box.max)}};
}

Eigen::Vector3d centre_of(const MovingShape& shape) {
  if (const auto* sphere = std::get_if<world::SphereObstacle>(&shape)) return sphere->center;
  const auto& cylinder = std::get<world::CylinderObstacle>(shape);
  return {cylinder.center.x(), cylinder.center.y(), 0.0};
}

// The instance format requires positive parameters; an environment without them gets these.
double positive_or(double value, double fallback) {
  return value > 0.0 ? value : fallback;
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(fleet::TimeNs start, fleet::TimeNs period,
                                       const scenario::Scenario& environment,
                                       std::vector<RecordedRobot> robots,
                                       std::vector<ScriptedObstacleSpec> moving_obstacles)
    : start_(start),
      period_(period),
      next_sample_(start),
      environment_(environment),
      robots_(std::move(robots)),
      moving_specs_(std::move(moving_obstacles)),
      robot_paths_(robots_.size()),
      moving_paths_(moving_specs_.size()) {
  if (period <= 0) throw std::invalid_argument("trajectory recorder: period must be positive");
  environment_.agents.clear();
}

void TrajectoryRecorder::record(fleet::TimeNs now, std::span<const Eigen::Vector3d> robot_positions,
                                std::span<const MovingShape> moving_obstacles) {
  if (robot_positions.size() != robots_.size() || moving_obstacles.size() != moving_specs_.size()) {
    throw std::invalid_argument("trajectory recorder: recorded counts differ from the configured");
  }
  times_.push_back(now);
  for (std::size_t i = 0; i < robots_.size(); ++i) robot_paths_[i].push_back(robot_positions[i]);
  for (std::size_t k = 0; k < moving_specs_.size(); ++k) {
    moving_paths_[k].push_back(centre_of(moving_obstacles[k]));
  }
  while (next_sample_ <= now) next_sample_ += period_;
}

json TrajectoryRecorder::instance_json() const {
  double largest_radius = 0.0;
  for (const RecordedRobot& robot : robots_)
    largest_radius = std::max(largest_radius, robot.radius);
  json instance;
  instance["workspace"] = {{"min", exact_point(environment_.workspace.min)},
                           {"max", exact_point(environment_.workspace.max)}};
  instance["obstacles"] = json::array();
  for (const world::Obstacle& obstacle : environment_.obstacles) {
    instance["obstacles"].push_back(obstacle_json(obstacle));
  }
  instance["agent_radius"] = positive_or(environment_.agent_radius, largest_radius);
  instance["target_radius"] = positive_or(environment_.target_radius, 0.1);
  instance["travel_distance"] = positive_or(environment_.travel_distance, 0.2);
  instance["agents"] = json::array();
  for (const RecordedRobot& robot : robots_) {
    instance["agents"].push_back(
        {{"id", robot.id}, {"start", exact_point(robot.start)}, {"goal", exact_point(robot.goal)}});
  }
  return instance;
}

json TrajectoryRecorder::scripted_obstacles_json() const {
  json obstacles = json::array();
  for (std::size_t k = 0; k < moving_specs_.size(); ++k) {
    const ScriptedObstacleSpec& spec = moving_specs_[k];
    const bool sphere = spec.kind == MovingShapeKind::sphere;
    json positions = json::array();
    for (const Eigen::Vector3d& p : moving_paths_[k]) {
      positions.push_back(sphere ? point_json(p) : planar_json(p));
    }
    json entry = {
        {"id", spec.id}, {"type", sphere ? "sphere" : "cylinder"}, {"radius", spec.radius}};
    if (!sphere) entry["z"] = json::array({spec.z_min, spec.z_max});
    entry["positions"] = std::move(positions);
    obstacles.push_back(std::move(entry));
  }
  return obstacles;
}

json TrajectoryRecorder::to_json() const {
  json document;
  document["status"] = "solved";
  document["agents"] = robots_.size();
  document["makespan"] = times_.empty() ? 0 : times_.size() - 1;
  document["sample_period_ms"] = static_cast<double>(period_) * 1e-6;
  document["start_time_ns"] = start_;
  json times = json::array();
  for (const fleet::TimeNs t : times_) times.push_back(static_cast<double>(t - start_) * 1e-6);
  document["times_ms"] = std::move(times);
  document["paths"] = json::array();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    json path = json::array();
    for (const Eigen::Vector3d& p : robot_paths_[i]) path.push_back(point_json(p));
    document["paths"].push_back({{"id", robots_[i].id}, {"path", std::move(path)}});
  }
  document["instance"] = instance_json();
  document["scripted_obstacles"] = scripted_obstacles_json();
  return document;
}

}  // namespace lf::sim
