// What lf-missiond is asked to do: server, fleet file, mission mode and its parameters, when to
// stop and what to report, parsed and checked from its command line (clients/README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clients/missiond/mission_mode.hpp"
#include "clients/missiond/mission_region.hpp"
#include "scenario/scenario.hpp"

namespace lf::missions {

struct MissiondOptions {
  std::string host;
  unsigned short port = 0;
  std::string fleet_file;
  scenario::Scenario fleet;
  std::string token;
  MissionMode mode = MissionMode::async;
  std::vector<std::string> robots;  // default: every agent of the fleet file, in its order
  Region region;                    // default: the workspace shrunk by the robot radius
  std::uint64_t seed = 1;
  std::optional<double> duration_s;   // default: until SIGINT or SIGTERM
  std::optional<std::int64_t> goals;  // stop after this many goals reached
  double report_every_s = 5;
  std::optional<std::string> summary_file;
  double target_speed = 0.3;   // follow: m/s
  double follow_radius = 1.0;  // follow: m
  // follow: the id of a reported obstacle to follow (a robot or person lf-sim reports); empty: a
  // virtual target on a figure-eight. Slots go round where it will be target_lead_s ahead.
  std::string target;
  double target_lead_s = 1.2;
  std::optional<Disc> goal_disc;  // async, sync: goals uniform in this disc (region is its square)
  double patience_s = 30;         // the server may be unreachable this long before exit 3
  bool quiet = false;
};

inline constexpr const char* kMissiondUsage =
    "usage: lf-missiond --server HOST:PORT --fleet FLEET.json [--token T] [--mode "
    "async|sync|follow]\n"
    "                   [--robots id,id,...] [--region xmin,ymin,zmin,xmax,ymax,zmax] [--seed N]\n"
    "                   [--duration-s S] [--goals N] [--report-every-s 5] [--summary-out "
    "FILE.json]\n"
    "                   [--target-speed 0.3] [--follow-radius 1.0] [--target ID]\n"
    "                   [--target-lead-s 1.2] [--goal-disc X,Y,Z,R] [--patience-s 30] [--quiet]\n"
    "  Keeps the fleet busy with random goals (async: a robot's next goal when it arrives; sync:\n"
    "  the team's next goals when all have arrived; follow: a formation circling a moving target)\n"
    "  until SIGINT/SIGTERM, --duration-s or --goals reached, then prints a summary.\n"
    "  Exit: 0 done, 2 bad usage, 3 server unreachable longer than --patience-s or refusing.";

// Empty when --help was asked for; throws base::UsageError naming the flag (or the fleet file).
std::optional<MissiondOptions> parse_missiond_options(int argc, const char* const* argv);

}  // namespace lf::missions
