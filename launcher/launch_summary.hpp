// What lf-fleet prints once the fleet has stopped: how long it ran and why it stopped, goals and
// replans (the server's counts over the run), lf-sim's ground truth, each process's exit and log,
// and the lfctl command that reads the mission history.
#pragma once

#include <filesystem>
#include <string>

#include "launcher/fleet_launch.hpp"

namespace lf::launcher {

// `path` relative to the working directory when it lies under it, for commands to paste.
std::string shown(const std::filesystem::path& path);

// "lfctl history goals --db FILE --limit 20" with lfctl's path when it was found.
std::string history_command(const FleetLaunch& launch);

// One line per process: "lf-sim: exit 0, log out/demo/lf-sim.log"; a process that did not stop
// cleanly (and with --logs every one) is followed by the last lines of its log.
std::string process_lines(const FleetLaunch& launch, const LaunchResult& result);

// The whole summary, each line ended by '\n'.
std::string launch_summary_text(const FleetLaunch& launch, const LaunchResult& result);

}  // namespace lf::launcher
