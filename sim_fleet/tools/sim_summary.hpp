// lf-sim's end-of-run report: closest approaches, collisions, envelope breaches, pedestrian
// contacts by fault, tracking error against the plans, goals reached, pedestrians, obstacle
// reports, what the agents reported and the lock-step bookkeeping, as JSON or Markdown.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "sim_fleet/fleet_simulator.hpp"
#include "sim_fleet/tools/agent_status_board.hpp"
#include "sim_fleet/tools/obstacle_reporter.hpp"
#include "sim_fleet/tools/sim_options.hpp"
#include "sim_fleet/tools/tracking_monitor.hpp"

namespace lf::sim {

struct SimRunStats {
  std::size_t ticks = 0;            // pose batches published
  std::size_t poses = 0;            // poses published, retransmissions not counted
  std::size_t poses_dropped = 0;    // --pose-loss: samples lost instead of published
  std::size_t retransmissions = 0;  // lock-step: poses sent again while waiting for commands
  std::size_t commands_applied = 0;
  std::size_t commands_refused = 0;  // unknown robot, wrong kind or not finite
  std::size_t command_timeouts = 0;  // lock-step: (robot, tick) pairs given up on
  std::set<std::string> timed_out_robots;
  double startup_wall_s = 0;  // lock-step: wall time until the first tick was answered
  double wall_s = 0;
  bool stopped_by_signal = false;
  std::optional<ReportCounts> obstacle_reports;  // with --report-obstacles
};

// See docs/fleet-sim.md for the fields.
nlohmann::json summary_json(const FleetSimulator& simulator, const TrackingMonitor& tracking,
                            const AgentStatusBoard& agents, const SimRunStats& stats,
                            const SimNodeOptions& options);

// The main numbers of summary_json as a Markdown table.
std::string summary_markdown(const nlohmann::json& summary);

}  // namespace lf::sim
