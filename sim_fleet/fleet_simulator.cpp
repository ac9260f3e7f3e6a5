#include "sim_fleet/fleet_simulator.hpp"

#include <algorithm>
#include <utility>

#include "sim_fleet/collision_report.hpp"
#include "sim_fleet/seed_streams.hpp"

namespace lf::sim {
namespace {

std::vector<MonitoredRobot> monitored_robots(const FleetConfig& config) {
  std::vector<MonitoredRobot> robots;
  for (const RobotSpec& spec : config.robots) {
    const double height = spec.height > 0 ? spec.height : spec.start.z() + spec.radius;
    robots.push_back({spec.id, spec.radius, spec.kind, height});
  }
  return robots;
}

std::vector<std::string> scripted_ids(const FleetConfig& config) {
  std::vector<std::string> ids;
  for (const ScriptedObstacleSpec& spec : config.scripted_obstacles) ids.push_back(spec.id);
  return ids;
}

// The goal written into recordings: the environment's agent of the same id, else the start.
Eigen::Vector3d recorded_goal(const FleetConfig& config, const RobotSpec& spec) {
  for (const scenario::Scenario::Agent& agent : config.environment.agents) {
    if (agent.id == spec.id) return agent.goal;
  }
  return spec.start;
}

std::vector<RecordedRobot> recorded_robots(const FleetConfig& config) {
  std::vector<RecordedRobot> robots;
  for (const RobotSpec& spec : config.robots) {
    robots.push_back({spec.id, spec.radius, spec.start, recorded_goal(config, spec)});
  }
  return robots;
}

}  // namespace

FleetSimulator::FleetSimulator(FleetConfig config)
    : config_((validate(config), std::move(config))),
      step_seconds_(fleet::seconds(config_.physics_step)),
      now_(config_.start_time),
      requested_(config_.start_time),
      motion_capture_(config_.motion_capture, config_.start_time,
                      stream_seed(config_.seed, SeedStream::motion_capture)),
      monitor_(monitored_robots(config_), config_.environment.obstacles, scripted_ids(config_),
               config_.collision),
      recorder_(config_.start_time, config_.record_period, config_.environment,
                recorded_robots(config_), config_.scripted_obstacles) {
  for (std::size_t i = 0; i < config_.robots.size(); ++i) {
    robots_.emplace_back(config_.robots[i], config_);
    index_.emplace(config_.robots[i].id, i);
    if (!config_.wind.shared_field) {
      winds_.emplace_back(config_.wind, stream_seed(config_.seed, SeedStream::robot_wind, i));
    }
    wind_of_robot_.push_back(config_.wind.shared_field ? 0 : i);
  }
  if (config_.wind.shared_field) {
    winds_.emplace_back(config_.wind, stream_seed(config_.seed, SeedStream::shared_wind));
  }
  tracked_.assign(robots_.size(), true);
  for (const ScriptedObstacleSpec& spec : config_.scripted_obstacles) scripted_.emplace_back(spec);
  positions_.resize(robots_.size());
  velocities_.resize(robots_.size());
  update_moving_obstacles();
  observe();
}

std::optional<std::size_t> FleetSimulator::index_of(const std::string& robot) const {
  const auto found = index_.find(robot);
  if (found == index_.end()) return std::nullopt;
  return found->second;
}

bool FleetSimulator::set_command(const fleet::Command& command) {
  const auto robot = index_of(command.robot);
  return robot && robots_[*robot].hold(command, now_);
}

bool FleetSimulator::set_tracked(const std::string& robot, bool tracked) {
  const auto index = index_of(robot);
  if (index) tracked_[*index] = tracked;
  return index.has_value();
}

void FleetSimulator::advance_to(fleet::TimeNs t) {
  while (now_ + config_.physics_step <= t) step();
  requested_ = std::max(requested_, t);
}

void FleetSimulator::step() {
  for (WindGust& wind : winds_) wind.advance(step_seconds_);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    robots_[i].step(step_seconds_, now_, winds_[wind_of_robot_[i]].velocity());
  }
  now_ += config_.physics_step;
  update_moving_obstacles();
  observe();
}

double FleetSimulator::elapsed_seconds() const {
  return fleet::seconds(now_ - config_.start_time);
}

void FleetSimulator::update_moving_obstacles() {
  moving_shapes_.clear();
  for (const ScriptedObstacle& obstacle : scripted_) {
    moving_shapes_.push_back(obstacle.shape_at(elapsed_seconds()));
  }
}

// Everything that looks at the fleet at the new instant: monitor, motion capture, recorder.
void FleetSimulator::observe() {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    positions_[i] = robots_[i].position();
    velocities_[i] = robots_[i].velocity();
  }
  monitor_.observe(now_, positions_, velocities_, moving_shapes_);
  if (motion_capture_.due(now_)) motion_capture_.measure(now_, tracked_true_poses());
  if (recorder_.due(now_)) recorder_.record(now_, positions_, moving_shapes_);
}

std::vector<fleet::Pose> FleetSimulator::tracked_true_poses() const {
  std::vector<fleet::Pose> poses;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!tracked_[i]) continue;
    poses.push_back({robots_[i].spec().id, now_, positions_[i], robots_[i].orientation()});
  }
  return poses;
}

std::vector<fleet::Pose> FleetSimulator::poses_due() {
  return motion_capture_.take_delivered(now_);
}

std::vector<TrueState> FleetSimulator::true_states() const {
  std::vector<TrueState> states;
  for (const SimulatedRobot& robot : robots_) states.push_back(robot.true_state(now_));
  return states;
}

std::optional<TrueState> FleetSimulator::true_state(const std::string& robot) const {
  const auto index = index_of(robot);
  if (!index) return std::nullopt;
  return robots_[*index].true_state(now_);
}

std::vector<MovingObstacleSighting> FleetSimulator::moving_obstacles() const {
  std::vector<MovingObstacleSighting> obstacles;
  for (const ScriptedObstacle& obstacle : scripted_) {
    obstacles.push_back(obstacle.sighting_at(elapsed_seconds()));
  }
  return obstacles;
}

nlohmann::json FleetSimulator::recording_json() const {
  nlohmann::json document = recorder_.to_json();
  document["collisions"] = collision_report_json(monitor_);
  document["seed"] = config_.seed;
  return document;
}

}  // namespace lf::sim
