#include "server/dds_bridge.hpp"

#include <chrono>
#include <iostream>

namespace lf::server {

namespace {

TimeMs unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

DdsBridge::DdsBridge(const dds::DomainConfig& domain, FleetModel& fleet,
                     std::function<void(const fleet::RobotState&, FleetModel::Arrival)> on_state,
                     HeartbeatSettings heartbeat)
    : fleet_(fleet),
      on_state_(std::move(on_state)),
      participant_(domain),
      plans_(participant_),
      states_(participant_),
      heartbeat_(participant_, fleet_, std::move(heartbeat)),
      listener_([this](std::stop_token stop) { listen(stop); }) {}

DdsBridge::~DdsBridge() {
  listener_.request_stop();
  if (listener_.joinable()) listener_.join();
}

void DdsBridge::dispatch(const FleetPlan& plan) {
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    fleet::PlanMessage message;
    message.robot = plan.robots[i];
    message.plan_id = plan.plan_id;
    message.t0 = plan.t0_ms * 1'000'000;
    message.dt = plan.dt;
    message.waypoints.assign(plan.paths[i].begin(), plan.paths[i].end());
    if (i < plan.start_velocities.size()) message.start_velocity = plan.start_velocities[i];
    try {
      plans_.write(message);
    } catch (const std::exception& error) {
      std::cerr << "lf-server: plan for robot " << message.robot << " not sent: " << error.what()
                << "\n";
    }
  }
  plans_.flush();  // the fleet's plans go out together when lf-server batches its writes
}

void DdsBridge::listen(std::stop_token stop) {
  while (!stop.stop_requested()) {
    if (!states_.wait_for_data(std::chrono::milliseconds(100))) continue;
    for (const fleet::RobotState& state : states_.take()) {
      const FleetModel::Arrival arrival = fleet_.on_robot_state(state, unix_ms_now());
      if (arrival == FleetModel::Arrival::implausible)
        refused_.write("robot " + state.robot + ": " +
                       fleet_.implausible_because(state).value_or("implausible"));
      else if (arrival == FleetModel::Arrival::unknown_robot)
        refused_.write("robot " + state.robot + ": not one of the fleet's");
      if (on_state_) on_state_(state, arrival);
    }
    for (const std::string& rejected : states_.take_rejections()) refused_.write(rejected);
  }
}

}  // namespace lf::server
