// lf-agent's DDS side: one participant for all of the process's robots, reading lf/pose, lf/plan,
// lf/heartbeat and other teams' lf/robot_state, and writing lf/command and lf/robot_state, in
// real time or in lock-step.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "base/stop_signals.hpp"
#include "control_agents/tools/agent_options.hpp"
#include "control_agents/tools/agent_team.hpp"
#include "fleet_api/fleet_dds.hpp"

namespace lf::control {

struct AgentRunStats {
  std::size_t steps = 0;     // controller steps and held commands sent (commands written)
  std::size_t poses = 0;     // poses taken for the team's robots and others
  std::size_t rejected = 0;  // samples dropped by the DDS wrapper's validation
  double wall_s = 0;
};

class AgentNode {
 public:
  // Creates the participant and the endpoints; throws std::runtime_error when DDS fails and
  // std::invalid_argument for bad controller parameters.
  explicit AgentNode(const AgentNodeOptions& options);

  // Runs until a stop signal, or until --duration-s of wall-clock time has passed.
  AgentRunStats run(base::StopSignals& stop);

 private:
  void run_realtime(base::StopSignals& stop, std::chrono::steady_clock::time_point end);
  void run_lockstep(base::StopSignals& stop, std::chrono::steady_clock::time_point end);
  void take_plans(fleet::TimeNs now);
  // Other teams' states and the server's heartbeats, for the safety filters and the failsafe.
  void take_surroundings(fleet::TimeNs now);
  void publish();
  void log(const std::string& line) const;

  AgentNodeOptions options_;
  AgentTeam team_;
  dds::Participant participant_;
  dds::PoseReader poses_;
  dds::PlanReader plans_;
  dds::CommandWriter commands_;
  dds::RobotStateWriter states_;
  dds::Reader<fleet::RobotState> others_;
  dds::HeartbeatReader heartbeats_;
  TeamOutput out_;
  AgentRunStats stats_;
};

}  // namespace lf::control
