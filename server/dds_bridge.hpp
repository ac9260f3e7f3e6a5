// The server's side of the DDS loop: plans out to the control agents (one PlanMessage per robot),
// robot states in from them into the fleet model, and the heartbeat with the live obstacles out
// (HeartbeatPublisher). One participant for all three.
#pragma once

#include <functional>
#include <memory>
#include <thread>

#include "fleet_api/fleet_dds.hpp"
#include "server/fleet_model.hpp"
#include "server/heartbeat_publisher.hpp"
#include "server/planning_loop.hpp"
#include "server/rate_limited_log.hpp"

namespace lf::server {

class DdsBridge {
 public:
  // `on_state` runs on the bridge's thread after the model took each state (for telemetry and
  // subscribers); it must not block. Heartbeats start at once.
  DdsBridge(const dds::DomainConfig& domain, FleetModel& fleet,
            std::function<void(const fleet::RobotState&, FleetModel::Arrival)> on_state,
            HeartbeatSettings heartbeat);
  ~DdsBridge();
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  // Writes each robot's path with the plan's id and t0 (unix ms on the wire as ns).
  void dispatch(const FleetPlan& plan);

 private:
  void listen(std::stop_token stop);

  FleetModel& fleet_;
  std::function<void(const fleet::RobotState&, FleetModel::Arrival)> on_state_;
  dds::Participant participant_;
  dds::PlanWriter plans_;
  dds::Reader<fleet::RobotState> states_;
  HeartbeatPublisher heartbeat_;
  RateLimitedLog refused_{"lf-server: robot state refused"};  // the listener's only
  std::jthread listener_;
};

}  // namespace lf::server
