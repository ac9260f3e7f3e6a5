// lf-sim's DDS side: flies the simulated fleet, publishes lf/pose, applies lf/command, listens to
// lf/plan and lf/robot_state for its report, and reports its pedestrians to lf-server over TCP.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/stop_signals.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "sim_fleet/fleet_simulator.hpp"
#include "sim_fleet/obstacle_perception.hpp"
#include "sim_fleet/pose_loss.hpp"
#include "sim_fleet/tools/agent_status_board.hpp"
#include "sim_fleet/tools/command_barrier.hpp"
#include "sim_fleet/tools/obstacle_reporter.hpp"
#include "sim_fleet/tools/sim_options.hpp"
#include "sim_fleet/tools/sim_summary.hpp"
#include "sim_fleet/tools/tracking_monitor.hpp"
#include "sim_fleet/tools/tracking_outage.hpp"

namespace lf::sim {

// Lock-step protocol (docs/fleet-sim.md): advance to the next motion-capture delivery, publish
// the batch of poses (stamp t), wait until every robot in it has a command stamped >= t (sending
// the poses again every 20 ms of wall time, giving up after the step timeout), apply, repeat.
// Poses lost to --pose-loss are left out of the batch before it is published, so nobody owes a
// command for them and the wait cannot hang on one.
// With --report-obstacles, every 1 / rate of simulated time the pedestrians' shapes and
// velocities at the simulated time go to the reporter's thread (ObstacleReporter).
class SimNode {
 public:
  // Real time starts the simulation at the fleet clock's now, lock-step at 0. Throws
  // std::invalid_argument for a bad fleet or outage, std::runtime_error when DDS fails.
  explicit SimNode(const SimNodeOptions& options);

  // Until --duration-s of simulated time or a stop signal. Throws std::runtime_error when the
  // first lock-step tick is not answered within the startup timeout.
  void run(base::StopSignals& stop);

  nlohmann::json summary() const;
  const FleetSimulator& simulator() const { return simulator_; }

 private:
  void run_realtime(base::StopSignals& stop);
  void run_lockstep(base::StopSignals& stop);
  std::vector<fleet::Pose> next_batch();
  bool await_commands(const std::vector<fleet::Pose>& batch, base::StopSignals& stop, bool startup);
  std::vector<fleet::Pose> owed_poses(const std::vector<fleet::Pose>& batch) const;
  bool await_plans(base::StopSignals& stop);
  [[noreturn]] void startup_failed() const;
  bool plans_followed() const;
  void take_inputs();
  void apply(const fleet::Command& command);
  void publish(const std::vector<fleet::Pose>& poses);
  void observe_if_due();
  void report_if_due();
  bool finished() const;
  void log(const std::string& line) const;

  SimNodeOptions options_;
  FleetSimulator simulator_;
  OutageSchedule outages_;
  PoseLoss pose_loss_;
  TrackingMonitor tracking_;
  AgentStatusBoard agents_;
  CommandBarrier barrier_;
  std::unordered_map<std::string, fleet::TimeNs> applied_;  // newest command stamp applied
  fleet::TimeNs next_observation_;
  ObstaclePerception perception_;
  std::unique_ptr<ObstacleReporter> reporter_;  // with --report-obstacles
  fleet::TimeNs next_report_;
  fleet::TimeNs end_;
  dds::Participant participant_;
  dds::PoseWriter poses_;
  dds::CommandReader commands_;
  dds::PlanReader plans_;
  dds::RobotStateReader states_;
  SimRunStats stats_;
};

}  // namespace lf::sim
