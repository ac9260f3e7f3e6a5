// One run of the fleet load test over the launcher: the benchmark's fleet (a file, or a generated
// arena for --robots), its lf-sim faults and recording, its lf-server flags and its lf-missiond
// target as the launch's arguments; the launcher starts, shows and stops the processes.
#pragma once

#include <iosfwd>

#include "base/stop_signals.hpp"
#include "bench/fleet_options.hpp"
#include "launcher/fleet_launch.hpp"

namespace lf::bench {

struct FleetRunSetup {
  FleetBenchOptions options;
  launcher::FleetLaunch launch;  // what the launcher starts (fleet, files, binaries)
};

using FleetRunResult = launcher::LaunchResult;

// Writes a generated arena to DIR/fleet.json for --robots, removes a previous run's recording
// and prepares the launch. Throws std::runtime_error, or base::UsageError for a --lose-tracking
// robot the fleet does not have.
FleetRunSetup prepare_fleet_run(const FleetBenchOptions& options);
// Runs it (the launcher's run_fleet_launch).
FleetRunResult run_fleet(const FleetRunSetup& setup, base::StopSignals& stop,
                         std::ostream& display);

}  // namespace lf::bench
