// What lf-fleet prints once the fleet has stopped: how long it ran and why it stopped, goals and
// replans (the server's counts over the run), lf-sim's ground truth, each process's exit and log,
// and the lfctl command that reads the mission history.
#include "launcher/launch_summary.hpp"

#include <iomanip>
#include <sstream>

#include "launcher/fleet_status_board.hpp"
#include "launcher/log_tail.hpp"

namespace lf::launcher {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kLastLines = 5;  // of a log, under its process's line

// `value` at `key` of lf-sim's summary with `decimals`, or "-".
std::string sim_number(const json& summary, const char* key, int decimals) {
  if (!summary.is_object() || !summary.contains(key) || !summary[key].is_number()) return "-";
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << summary[key].get<double>();
  return text.str();
}

std::string outcome_text(const ProcessOutcome& process) {
  std::string text = process.exit_code
                         ? std::string("exit ").append(std::to_string(*process.exit_code))
                         : std::string("not reaped");
  if (process.killed) text.append(", killed (SIGKILL) after its grace");
  if (process.died_early) text.append(", exited before it was told to stop");
  return text;
}

}  // namespace

std::string shown(const fs::path& path) {
  const fs::path relative = fs::proximate(path);
  return relative.empty() || relative.string().rfind("..", 0) == 0 ? path.string()
                                                                   : relative.string();
}

std::string history_command(const FleetLaunch& launch) {
  const std::string lfctl =
      launch.binaries.lfctl ? shown(*launch.binaries.lfctl) : std::string("lfctl");
  return lfctl + " history goals --db " + shown(launch.db_file) + " --limit 20";
}

std::string process_lines(const FleetLaunch& launch, const LaunchResult& result) {
  std::ostringstream out;
  for (const ProcessOutcome& process : result.processes) {
    const bool clean = process.exit_code == 0 && !process.killed && !process.died_early;
    out << process.name << ": " << outcome_text(process) << ", log " << shown(process.log) << "\n";
    if (clean && !launch.options.logs) continue;
    for (const std::string& line : last_lines(process.log, kLastLines)) out << "  " << line << "\n";
  }
  return out.str();
}

std::string launch_summary_text(const FleetLaunch& launch, const LaunchResult& result) {
  std::ostringstream out;
  const LiveStatus& live = result.live;
  out << "ran " << clock_text(result.measured_s) << " with " << launch.fleet.agents.size()
      << " robots (" << missions::to_string(launch.options.mode) << " goals), stopped by "
      << result.stopped_by << "\n";
  out << "goals: " << live.goals_reached << " reached (" << std::fixed << std::setprecision(1)
      << live.goals_per_minute() << " per minute), " << live.goals_failed << " failed\n";
  out << "planner: " << result.planner.replans << " replans, " << result.planner.deadline_misses
      << " deadline misses\n";
  if (result.sim_summary.is_object())
    out << "ground truth (lf-sim): closest robots "
        << sim_number(result.sim_summary, "min_robot_distance_m", 3) << " m, "
        << sim_number(result.sim_summary, "collision_events", 0) << " collisions\n";
  out << process_lines(launch, result);
  if (!result.failure.empty()) out << "failure: " << result.failure << "\n";
  out << "mission history: " << history_command(launch) << "\n";
  return out.str();
}

}  // namespace lf::launcher
