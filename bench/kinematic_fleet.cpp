#include "bench/kinematic_fleet.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace lf::bench {

namespace {

fleet::TimeNs unix_ns_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

KinematicFleet::KinematicFleet(const dds::DomainConfig& domain, const planner::Instance& fleet)
    : participant_(domain), plans_(participant_), states_(participant_) {
  for (const auto& agent : fleet.agents) {
    Robot robot;
    robot.state.robot = agent.id;
    robot.state.kind =
        fleet.workspace.planar() ? fleet::RobotKind::ground : fleet::RobotKind::multirotor;
    robot.state.position = agent.start;
    robots_.emplace(agent.id, std::move(robot));
  }
}

void KinematicFleet::take_plans() {
  for (fleet::PlanMessage& plan : plans_.take()) {
    auto found = robots_.find(plan.robot);
    if (found == robots_.end() || plan.waypoints.empty()) continue;
    if (found->second.plan && found->second.plan->plan_id >= plan.plan_id) continue;
    found->second.plan = std::move(plan);
  }
}

// Waypoint k is due at t0 + k dt; in between the robot moves on the straight segment.
void KinematicFleet::advance(Robot& robot, fleet::TimeNs now) const {
  robot.state.stamp = now;
  if (!robot.plan) return;
  const auto& plan = *robot.plan;
  const double t = std::max(0.0, static_cast<double>(now - plan.t0) * 1e-9 / plan.dt);
  const auto k = static_cast<std::size_t>(std::floor(t));
  const Eigen::Vector3d previous = robot.state.position;
  if (k + 1 >= plan.waypoints.size()) {
    robot.state.position = plan.waypoints.back();
    robot.state.status = fleet::AgentStatus::holding;
  } else {
    const double alpha = t - static_cast<double>(k);
    robot.state.position = (1 - alpha) * plan.waypoints[k] + alpha * plan.waypoints[k + 1];
    robot.state.status = fleet::AgentStatus::tracking;
  }
  robot.state.velocity = (robot.state.position - previous) / plan.dt;
  robot.state.plan_id = plan.plan_id;
}

void KinematicFleet::run(double rate_hz, const std::atomic<bool>& stop) {
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  auto next = std::chrono::steady_clock::now();
  while (!stop.load()) {
    take_plans();
    const fleet::TimeNs now = unix_ns_now();
    for (auto& [id, robot] : robots_) {
      advance(robot, now);
      states_.write(robot.state);
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
}

}  // namespace lf::bench
