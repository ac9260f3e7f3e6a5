#include "bench/loop_recording.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "planner/io/instance_json.hpp"

namespace lf::bench {
namespace {

// Micrometres: far below every tolerance, and it keeps the file small.
double rounded(double value) {
  return std::round(value * 1e6) / 1e6;
}

nlohmann::json point_json(const planner::Vec3& p) {
  return {rounded(p.x()), rounded(p.y()), rounded(p.z())};
}

}  // namespace

void LoopRecorder::started(const planner::Instance& arena,
                           const std::vector<sim::ScriptedObstacle>& pedestrians) {
  instance_json_ = planner::instance_to_json(arena);
  robots_.clear();
  for (const auto& agent : arena.agents) robots_.push_back({agent.id, {}, {}});
  pedestrians_.clear();
  for (const sim::ScriptedObstacle& pedestrian : pedestrians) {
    const sim::ScriptedObstacleSpec& spec = pedestrian.spec();
    pedestrians_.push_back({spec.id, spec.radius, spec.z_min, spec.z_max, {}});
  }
}

void LoopRecorder::ticked(int tick, const std::vector<planner::Vec3>& positions,
                          const std::vector<sim::ScriptedObstacle>& pedestrians,
                          const std::vector<planner::Vec3>& goals,
                          const std::vector<int>& new_goals) {
  for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].positions.push_back(positions[i]);
  if (tick == 0)
    for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].goals.push_back({0, goals[i]});
  for (const int robot : new_goals) robots_[robot].goals.push_back({tick, goals[robot]});
  const double elapsed = tick * config_.period_s();
  for (std::size_t p = 0; p < pedestrians_.size(); ++p)
    pedestrians_[p].positions.push_back(pedestrians[p].centre_at(elapsed).head<2>());
}

std::string LoopRecorder::to_json() const {
  const double r = config_.arena.agent_radius;
  nlohmann::json document;
  document["instance"] = nlohmann::json::parse(instance_json_);
  document["tick_s"] = config_.period_s();
  document["collision_criterion"] = {
      {"robot_robot_min_centre_distance_m", 2 * r - config_.collision.robot_robot_slack},
      {"robot_obstacle_min_clearance_m", r - config_.collision.obstacle_slack},
      {"robot_pedestrian_min_clearance_m", r - config_.collision.moving_obstacle_slack},
      {"counted", "once per onset, ended release_margin above the threshold (lf-sim's monitor)"},
      {"robot_pairs_checked_on",
       config_.executor == LoopExecutor::filtered
           ? "the executor's sub-steps (not recorded) and the straight moves between them"
           : "ticks and the synchronous straight moves between them"}};
  document["executor"] = executor_name(config_.executor);
  document["robots"] = nlohmann::json::array();
  document["goals"] = nlohmann::json::array();
  for (const RobotTrack& robot : robots_) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& p : robot.positions) path.push_back(point_json(p));
    document["robots"].push_back({{"id", robot.id}, {"path", std::move(path)}});
    nlohmann::json assigned = nlohmann::json::array();
    for (const auto& [tick, goal] : robot.goals)
      assigned.push_back({{"tick", tick}, {"goal", point_json(goal)}});
    document["goals"].push_back({{"id", robot.id}, {"assigned", std::move(assigned)}});
  }
  document["pedestrians"] = nlohmann::json::array();
  for (const PedestrianTrack& pedestrian : pedestrians_) {
    nlohmann::json positions = nlohmann::json::array();
    for (const auto& p : pedestrian.positions)
      positions.push_back({rounded(p.x()), rounded(p.y())});
    document["pedestrians"].push_back({{"id", pedestrian.id},
                                       {"radius", pedestrian.radius},
                                       {"z", {pedestrian.z_min, pedestrian.z_max}},
                                       {"positions", std::move(positions)}});
  }
  return document.dump() + "\n";
}

}  // namespace lf::bench
