// lf-bench-fleet: the whole LF loop under load (lf-server, lf-agent, lf-sim and lf-missiond, as
// the launcher starts them) for a set time, with its report; or --combine finished runs into one
// table.
// Exit: 0 the run completed (targets held or not), 2 bad usage, 3 a process or file failed.
#include <filesystem>
#include <iostream>
#include <string>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "bench/arena_instances.hpp"
#include "bench/bench_env.hpp"
#include "bench/fleet_combine.hpp"
#include "bench/fleet_history.hpp"
#include "bench/fleet_options.hpp"
#include "bench/fleet_plot.hpp"
#include "bench/fleet_report.hpp"
#include "bench/markdown_table.hpp"
#include "launcher/launch_summary.hpp"
#include "planner/io/instance_json.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lf::bench;

constexpr const char* kTool = "lf-bench-fleet";

void write_outputs(const FleetRunSetup& setup, const FleetRunResult& result,
                   const FleetProvenance& provenance) {
  std::optional<FleetHistory> history;
  std::string history_error;
  if (result.window_start_ms > 0) {
    try {
      history =
          read_fleet_history(setup.launch.db_file, result.window_start_ms, result.window_end_ms);
    } catch (const std::exception& error) {
      history_error = error.what();
    }
  }
  const nlohmann::ordered_json report =
      fleet_report_json(setup, result, history, history_error, provenance);
  const fs::path& out_dir = setup.launch.out_dir;
  lf::planner::write_text_file(out_dir / "report.json", report.dump(2));
  lf::planner::write_text_file(out_dir / "report.md", fleet_report_markdown(report));
  lf::planner::write_text_file(
      out_dir / "plot.svg",
      fleet_plot_svg(result.sim_summary, result.sim_started_before_window_s,
                     history ? history->plans : std::vector<PlanTiming>{}, result.window_start_ms,
                     result.measured_s, setup.launch.options.rate_hz,
                     std::string("lf-bench-fleet: ")
                         .append(std::to_string(setup.launch.fleet.agents.size()))
                         .append(" robots, ")
                         .append(lf::missions::to_string(setup.launch.options.mode))
                         .append(", ")
                         .append(shortest_number(setup.launch.options.rate_hz))
                         .append(" Hz")));
  std::cout << fleet_summary_text(report)
            << "report: " << lf::launcher::shown(out_dir / "report.md")
            << " (and report.json, plot.svg, recording.json, logs)\n";
  std::cout << "mission history: " << lf::launcher::history_command(setup.launch) << "\n";
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<FleetBenchOptions>(
      kTool, kFleetBenchUsage, [&] { return parse_fleet_bench_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  const FleetBenchOptions& options = std::get<FleetBenchOptions>(parsed);
  const FleetProvenance provenance{machine_description(), utc_timestamp(),
                                   git_commit(LF_BENCH_SOURCE_DIR), shell_command(argc, argv)};
  if (!options.combine.empty()) {
    combine_fleet_reports(options, provenance);
    return lf::base::kToolDone;
  }
  if (!options.write_fleet.empty()) {
    ArenaSpec arena;
    arena.agents = *options.robots;
    lf::planner::write_instance_file(generate_fleet_arena(arena, options.launch.seed),
                                     options.write_fleet);
    return lf::base::kToolDone;
  }
  FleetRunSetup setup;
  try {
    setup = prepare_fleet_run(options);
  } catch (const lf::base::UsageError& error) {  // a flag only the fleet can check
    return lf::base::report_usage_error(kTool, error.what());
  }
  const FleetRunResult result = run_fleet(setup, stop, options.launch.live ? std::cout : std::cerr);
  write_outputs(setup, result, provenance);
  if (!result.completed()) {
    lf::base::report_line(kTool, result.failure);
    return lf::base::kToolFailure;
  }
  return lf::base::kToolDone;
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main(kTool, [&] { return run(argc, argv); });
}
