// One run of the fleet load test: prepares the output directory and fleet, starts lf-server,
// lf-agent, lf-sim and lf-missiond, waits for the robots, measures for the duration (or until a
// stop signal) while showing progress, and stops everything in order.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/stop_signals.hpp"
#include "bench/fleet_binaries.hpp"
#include "bench/fleet_monitor.hpp"
#include "bench/fleet_options.hpp"
#include "bench/fleet_proc_sampler.hpp"
#include "bench/fleet_process_set.hpp"
#include "planner/instance.hpp"
#include "storage/records.hpp"

namespace lf::bench {

struct FleetRunSetup {
  FleetBenchOptions options;
  std::filesystem::path out_dir, fleet_file, db_file;
  planner::Instance fleet;
  FleetBinaries binaries;
};

struct FleetRunResult {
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
};

// Checks the tools, creates the output directory, writes the fleet file (DIR/fleet.json, a
// generated arena for --robots) and removes a previous run's default database. Throws
// std::runtime_error, or base::UsageError for a --lose-tracking robot the fleet does not have.
FleetRunSetup prepare_fleet_run(const FleetBenchOptions& options);
// Runs it; progress goes to `display` (a board with --live, else a line every 10 s; nothing
// with --quiet). Never throws once processes are started: failures end up in the result.
FleetRunResult run_fleet(const FleetRunSetup& setup, base::StopSignals& stop,
                         std::ostream& display);

}  // namespace lf::bench
