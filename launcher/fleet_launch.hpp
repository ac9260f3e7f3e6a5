// One launch of the fleet: prepares the output directory and fleet, starts lf-server, lf-agent,
// lf-sim and lf-missiond in process groups of their own, waits for the robots, runs for the
// duration (or until a stop signal) while showing the board or progress and the logs, and stops
// everything in order: lf-missiond, lf-sim, lf-agent, lf-server.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/stop_signals.hpp"
#include "launcher/fleet_binaries.hpp"
#include "launcher/fleet_monitor.hpp"
#include "launcher/fleet_proc_sampler.hpp"
#include "launcher/fleet_process_set.hpp"
#include "launcher/launch_options.hpp"
#include "planner/instance.hpp"
#include "storage/records.hpp"

namespace lf::launcher {

struct FleetLaunch {
  LaunchOptions options;
  std::string tool;  // the program launching (lf-fleet, lf-bench-fleet): names its lines
  std::filesystem::path out_dir, fleet_file, db_file;
  planner::Instance fleet;
  FleetBinaries binaries;
};

struct LaunchResult {
  std::string stopped_by;  // duration | signal | failure
  std::string failure;     // what failed, naming the process and its log; empty otherwise
  double measured_s = 0;   // from the first goals to the end
  storage::TimeMs window_start_ms = 0, window_end_ms = 0;
  double sim_started_before_window_s = 0;  // aligns lf-sim's series with the window
  LiveStatus live;                         // the monitor's numbers at the end
  PlannerCounters planner;                 // over the window
  int pedestrians_seen_max = 0;
  std::vector<ProcessUsage> usage;
  std::vector<ProcessOutcome> processes;
  std::string goal_source;                       // the program that gives the goals (lf-missiond)
  nlohmann::json sim_summary, missiond_summary;  // null when not written

  bool completed() const { return stopped_by != "failure"; }
  // Completed, and every process exited 0 when told to stop.
  bool stopped_cleanly() const;
};

// Checks the tools, creates the output directory, reads the fleet file and removes a previous
// run's logs, summaries and default database (DIR/missions.db; a given --db is kept and added
// to). Throws std::runtime_error naming what is missing.
FleetLaunch prepare_fleet_launch(const LaunchOptions& options, const std::string& tool);
// Runs it; progress goes to `display` (a board with --live, else a line every 10 s; nothing
// with --quiet). Never throws once processes are started: failures end up in the result.
LaunchResult run_fleet_launch(const FleetLaunch& launch, base::StopSignals& stop,
                              std::ostream& display);

}  // namespace lf::launcher
