// What lf-agent is asked to do: domain, robots, loop rate, clock mode, duration and controller
// settings, parsed from its command line with one clear error naming the flag.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control_agents/agent_parameters.hpp"
#include "control_agents/tools/agent_team.hpp"
#include "fleet_api/domain_config.hpp"
#include "scenario/scenario.hpp"

namespace lf::control {

struct AgentNodeOptions {
  dds::DomainConfig domain;
  std::vector<TeamRobot> robots;
  double rate_hz = 100;  // the control loop: 50-100 Hz is typical
  bool lockstep = false;
  std::optional<double> duration_s;  // wall-clock seconds; empty: until SIGINT or SIGTERM
  AgentParameters multirotor;        // loop rate, mass and tuning applied by parse
  AgentParameters ground;
  TeamOptions team;
  // --fleet's instance: its workspace, obstacles and map are what the safety filters keep clear
  // of, besides robots and the server's obstacles. Empty with --robots.
  std::shared_ptr<const scenario::Scenario> world;
  bool quiet = false;  // no progress lines on stderr
};

inline constexpr const char* kAgentUsage =
    "usage: lf-agent (--robots ID[,ID...] [--kind multirotor|ground] | --fleet INSTANCE.json "
    "[--robots ID[,ID...]]) "
    "[--domain N] [--dds-network FILE] [--dds-identity NAME] [--max-participant-index N] "
    "[--rate-hz HZ] [--lockstep] [--duration-s S] [--mass KG] "
    "[--position-weight Q] [--height-weight Q] [--observer-bandwidth W] "
    "[--state-rate-hz HZ] [--radius M] [--no-safety-filter] [--person-acceleration A] "
    "[--people-turn-gradually] "
    "[--server-timeout-s S] [--land-after-s S] [--quiet]";

// Empty when --help was asked for; throws base::UsageError naming the flag (also for an unreadable
// or invalid --fleet instance).
std::optional<AgentNodeOptions> parse_agent_options(int argc, const char* const* argv);

// The controller settings lf-agent uses by default: AgentParameters for `kind` with the
// simulated fleet's Crazyflie mass (0.034 kg) and the tuning of docs/fleet-sim.md (xy and z
// position weights of Q, disturbance observer bandwidth).
AgentParameters default_tool_parameters(fleet::RobotKind kind);

}  // namespace lf::control
