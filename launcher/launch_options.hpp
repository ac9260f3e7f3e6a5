// What a fleet launch is asked to do: the fleet file, people, goal mode, rate, how long, DDS
// domain and port, where the history and the logs go, and how it shows itself. The flags are
// lf-fleet's and lf-bench-fleet's alike, so they are read here, once, for both.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/command_line.hpp"
#include "clients/missiond/mission_mode.hpp"

namespace lf::launcher {

struct LaunchOptions {
  std::string fleet_file;  // empty: default_fleet_file()
  int pedestrians = 0;
  double pedestrian_accel = 1.5;  // m/s^2, lf-sim --pedestrian-accel
  std::string pedestrian_file;    // scripted people or obstacles, lf-sim --pedestrians; empty: none
  missions::MissionMode mode = missions::MissionMode::async;  // lf-missiond --mode
  double rate_hz = 10;
  double duration_s = 0;  // 0: until SIGINT/SIGTERM
  std::uint64_t seed = 1;
  int domain = 42;
  // The DDS network file every process gets (--dds-network, fleet_api/network_file.hpp); empty:
  // theirs by default (CYCLONEDDS_URI when set, which they inherit, else loopback).
  std::string dds_network;
  int port = 7742;
  std::string out_dir = "out/fleet";
  std::string db_file;  // empty: out_dir/missions.db, replaced each run
  bool live = false;    // the board redrawn in place; else a progress line every 10 s
  bool quiet = false;   // neither, only errors and the summary
  bool logs = false;    // the processes' logs followed (and their last lines on stop)
  // More arguments of each program, in order, after the launcher's own.
  std::vector<std::string> server_arguments, agent_arguments, sim_arguments, missiond_arguments;

  // lf-server --goal-mode: synchronous for sync goals, asynchronous for async and follow.
  const char* server_goal_mode() const {
    return mode == missions::MissionMode::sync ? "synchronous" : "asynchronous";
  }
};

// The flags above (--pedestrian-file FILE for pedestrian_file, and --server-flag FLAG=VALUE,
// --agent-flag FLAG[=VALUE], --sim-flag FLAG=VALUE, --missiond-flag FLAG=VALUE, which append to
// the extra arguments); a bad value throws base::UsageError naming the flag.
void add_launch_flags(base::CommandLine& cli, LaunchOptions& options);

// The shipped arena, examples/arena16.json, from the working directory or else `source_dir`.
std::string default_fleet_file(const std::filesystem::path& source_dir);

// Throws base::UsageError naming the flag: a --fleet that is not a file, --live with --quiet.
void check_launch_options(const LaunchOptions& options);

}  // namespace lf::launcher
