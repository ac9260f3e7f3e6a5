// A stand-in fleet for server benchmarks: robots that follow their DDS plans exactly (linear
// between waypoints on the plan's clock) and publish their states, without controllers or physics.
#pragma once

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fleet_api/fleet_dds.hpp"
#include "planner/instance.hpp"

namespace lf::bench {

class KinematicFleet {
 public:
  KinematicFleet(const dds::DomainConfig& domain, const planner::Instance& fleet);
  // Publishes every robot's state at `rate_hz` until `stop` is set.
  void run(double rate_hz, const std::atomic<bool>& stop);

 private:
  struct Robot {
    fleet::RobotState state;
    std::optional<fleet::PlanMessage> plan;
  };
  void take_plans();
  void advance(Robot& robot, fleet::TimeNs now) const;

  dds::Participant participant_;
  dds::Reader<fleet::PlanMessage> plans_;
  dds::RobotStateWriter states_;
  std::map<std::string, Robot> robots_;
};

}  // namespace lf::bench
