// lf-bench-fleet's command line: the launch (the launcher's flags: fleet, pedestrians, goal mode,
// rate, duration, ports, outputs, live board), the benchmark's own (a generated arena, lf-sim's
// faults, lf-server's margins) or the combination of finished runs into one results table and plot.
#include "bench/fleet_options.hpp"

#include <filesystem>

#include "base/command_line.hpp"

namespace lf::bench {
namespace {

// The follow mode's flags: the target lf-missiond follows and the report measures against.
void add_follow_flags(base::CommandLine& cli, FleetBenchOptions& options) {
  cli.value("--target", [&](const base::FlagValue& v) {
    if (v.text.empty()) v.fail("expected an obstacle id, got ''");
    options.target = v.text;
  });
  cli.value("--follow-radius",
            [&](const base::FlagValue& v) { options.follow_radius = v.positive(); });
  cli.value("--follow-settle-s", [&](const base::FlagValue& v) {
    options.follow_settle_s = v.non_negative();
    if (options.follow_settle_s > 1e6) v.fail("at most 1e6 s");
  });
}

// The benchmark's own run flags; the launch's are the launcher's (add_launch_flags).
void add_run_flags(base::CommandLine& cli, FleetBenchOptions& options) {
  cli.value("--robots", [&](const base::FlagValue& v) {
    options.robots = static_cast<int>(v.integer(1, 200));
  });
  cli.value("--write-fleet", [&](const base::FlagValue& v) { options.write_fleet = v.text; });
  cli.on_switch("--record-problems", [&] { options.record_problems = true; });
  cli.value("--robot-margin", [&](const base::FlagValue& v) {
    options.robot_margin = v.number();
    if (!(*options.robot_margin >= 0 && *options.robot_margin <= 1)) v.fail("expected 0 to 1 m");
  });
  cli.value("--commit-ahead", [&](const base::FlagValue& v) {
    options.commit_ahead_s = v.number();
    if (!(*options.commit_ahead_s >= 0 && *options.commit_ahead_s <= 2))
      v.fail("expected 0 to 2 s");
  });
}

void add_combine_flags(base::CommandLine& cli, FleetBenchOptions& options) {
  cli.value("--combine", [&](const base::FlagValue& v) {
    const auto equals = v.text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == v.text.size())
      v.fail(std::string("expected NAME=DIR, got '").append(v.text).append("'"));
    options.combine.emplace_back(v.text.substr(0, equals), v.text.substr(equals + 1));
  });
  cli.value("--out-md", [&](const base::FlagValue& v) { options.out_md = v.text; });
  cli.value("--out-json", [&](const base::FlagValue& v) { options.out_json = v.text; });
  cli.value("--out-svg", [&](const base::FlagValue& v) { options.out_svg = v.text; });
  cli.value("--out-tracking-svg",
            [&](const base::FlagValue& v) { options.out_tracking_svg = v.text; });
}

bool any_combine_output(const FleetBenchOptions& options) {
  return !options.out_md.empty() || !options.out_json.empty() || !options.out_svg.empty() ||
         !options.out_tracking_svg.empty();
}

// The follow flags belong together: a target only in follow mode and from a pedestrian file.
void check_follow(const FleetBenchOptions& options) {
  if (options.launch.mode != missions::MissionMode::follow) {
    if (!options.target.empty()) throw base::UsageError("--target: only with --mode follow");
    if (options.follow_radius) throw base::UsageError("--follow-radius: only with --mode follow");
    return;
  }
  if (!options.target.empty() && options.launch.pedestrian_file.empty())
    throw base::UsageError("--target: give the --pedestrian-file that moves it");
}

void check_run(FleetBenchOptions& options) {
  if (!options.write_fleet.empty() && !options.robots)
    throw base::UsageError("--write-fleet: give --robots N");
  if (any_combine_output(options))
    throw base::UsageError(
        "--out-md, --out-json, --out-svg, --out-tracking-svg: only with --combine");
  check_follow(options);
  launcher::LaunchOptions& launch = options.launch;
  if (options.robots && !launch.fleet_file.empty())
    throw base::UsageError("--robots: give --fleet or --robots, not both");
  if (!options.robots && launch.fleet_file.empty())
    launch.fleet_file = launcher::default_fleet_file(LF_BENCH_SOURCE_DIR);
  launcher::check_launch_options(launch);
  check_sim_faults(options.sim_faults, launch.pedestrians);
}

void check_combine(const FleetBenchOptions& options) {
  if (!any_combine_output(options))
    throw base::UsageError(
        "--combine: give at least one of --out-md, --out-json, --out-svg, --out-tracking-svg");
  for (const auto& [name, dir] : options.combine)
    if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "report.json"))
      throw base::UsageError(std::string("--combine: no report.json in '").append(dir).append("'"));
}

}  // namespace

std::optional<FleetBenchOptions> parse_fleet_bench_options(int argc, const char* const* argv) {
  FleetBenchOptions options;
  options.launch.pedestrians = 4;
  options.launch.duration_s = 600;
  options.launch.out_dir = "out/bench-fleet";
  options.arguments.assign(argv, argv + argc);
  base::CommandLine cli(kFleetBenchUsage);
  launcher::add_launch_flags(cli, options.launch);
  add_run_flags(cli, options);
  add_follow_flags(cli, options);
  add_sim_fault_flags(cli, options.sim_faults);
  add_combine_flags(cli, options);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (options.combine.empty())
    check_run(options);
  else
    check_combine(options);
  return options;
}

}  // namespace lf::bench
