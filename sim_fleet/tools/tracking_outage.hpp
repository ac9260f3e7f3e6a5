// Scripted motion-capture outages for lf-sim: a robot's poses stop at one time and, optionally,
// come back at another ("--lose-tracking cf02:1.5:3"), e.g. to exercise the agents' failsafe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "sim_fleet/fleet_simulator.hpp"

namespace lf::sim {

struct TrackingOutage {
  std::string robot;
  fleet::TimeNs from = 0;              // since the start of the run
  std::optional<fleet::TimeNs> until;  // empty: for the rest of the run
};

// "ROBOT:FROM_S" or "ROBOT:FROM_S:UNTIL_S" (seconds since the start, UNTIL > FROM); throws
// std::invalid_argument saying what is wrong.
TrackingOutage parse_tracking_outage(const std::string& text);

// Applies the outages to a simulator as its time passes: untracked from `from`, tracked again at
// `until`. An outage of a robot the fleet does not have is an error at construction.
class OutageSchedule {
 public:
  OutageSchedule(std::vector<TrackingOutage> outages, const FleetSimulator& simulator);

  // Sets the tracking of every robot as the outages say at the simulator's time now.
  void apply(FleetSimulator& simulator);

 private:
  std::vector<TrackingOutage> outages_;
  fleet::TimeNs start_;
  std::vector<bool> lost_;  // per outage: whether it is in effect
};

}  // namespace lf::sim
