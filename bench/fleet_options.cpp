// lf-bench-fleet's command line: the run (fleet, pedestrians, goal mode, rate, duration, ports,
// outputs, live board, lf-sim's faults) or the combination of finished runs into one results table
// and plot.
#include "bench/fleet_options.hpp"

#include <filesystem>

#include "base/command_line.hpp"
#include "fleet_api/api_limits.hpp"

namespace lf::bench {
namespace {

// --FLAG=VALUE, split; anything else is refused naming the flag it came with.
std::pair<std::string, std::string> flag_and_value(const base::FlagValue& v) {
  const auto equals = v.text.find('=');
  if (v.text.rfind("--", 0) != 0 || equals == std::string::npos || equals == 2)
    v.fail(std::string("expected --FLAG=VALUE, got '").append(v.text).append("'"));
  return {v.text.substr(0, equals), v.text.substr(equals + 1)};
}

void add_follow_flags(base::CommandLine& cli, FleetBenchOptions& options) {
  cli.value("--pedestrian-file", [&](const base::FlagValue& v) {
    if (!std::filesystem::is_regular_file(v.text))
      v.fail(std::string("no file '").append(v.text).append("'"));
    options.pedestrian_file = v.text;
  });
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

void add_run_flags(base::CommandLine& cli, FleetBenchOptions& options) {
  cli.value("--fleet", [&](const base::FlagValue& v) { options.fleet_file = v.text; });
  cli.value("--robots", [&](const base::FlagValue& v) {
    options.robots = static_cast<int>(v.integer(1, 200));
  });
  cli.value("--pedestrians", [&](const base::FlagValue& v) {
    options.pedestrians = static_cast<int>(v.integer(0, 50));
  });
  cli.value("--pedestrian-accel", [&](const base::FlagValue& v) {
    options.pedestrian_accel = v.non_negative();
    if (options.pedestrian_accel > 20) v.fail("expected 0 to 20 m/s^2");
  });
  cli.value("--mode", [&](const base::FlagValue& v) {
    if (v.text != "async" && v.text != "sync" && v.text != "follow")
      v.fail(std::string("expected async, sync or follow, got '").append(v.text).append("'"));
    options.synchronous = v.text == "sync";
    options.follow = v.text == "follow";
  });
  cli.value("--rate-hz", [&](const base::FlagValue& v) {
    options.rate_hz = v.positive();
    if (options.rate_hz < api::kMinPlannerRateHz || options.rate_hz > api::kMaxPlannerRateHz)
      v.fail("expected 0.1 to 50 Hz");  // the rate goes on to lf-server, which takes these
  });
  cli.value("--duration-s", [&](const base::FlagValue& v) {
    options.duration_s = v.non_negative();
    if (options.duration_s > 1e6) v.fail("at most 1e6 s");
  });
  cli.value("--seed", [&](const base::FlagValue& v) {
    options.seed = static_cast<std::uint64_t>(v.integer(0, INT64_MAX));
  });
  cli.value("--domain", [&](const base::FlagValue& v) {
    options.domain = static_cast<int>(v.integer(0, 232));
  });
  cli.value("--port", [&](const base::FlagValue& v) {
    options.port = static_cast<int>(v.integer(1, 65535));
  });
  cli.value("--out", [&](const base::FlagValue& v) { options.out_dir = v.text; });
  cli.value("--db", [&](const base::FlagValue& v) { options.db_file = v.text; });
  cli.on_switch("--live", [&] { options.live = true; });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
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
  cli.value("--server-flag",
            [&](const base::FlagValue& v) { options.server_flags.push_back(flag_and_value(v)); });
  cli.value("--sim-flag",
            [&](const base::FlagValue& v) { options.sim_flags.push_back(flag_and_value(v)); });
  cli.value("--missiond-flag",
            [&](const base::FlagValue& v) { options.missiond_flags.push_back(flag_and_value(v)); });
  cli.value("--agent-flag", [&](const base::FlagValue& v) {
    if (v.text.rfind("--", 0) != 0 || v.text.size() < 3)
      v.fail(std::string("expected --FLAG or --FLAG=VALUE, got '").append(v.text).append("'"));
    const auto equals = v.text.find('=');
    options.agent_flags.push_back(v.text.substr(0, equals));
    if (equals != std::string::npos) options.agent_flags.push_back(v.text.substr(equals + 1));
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
  if (!options.follow) {
    if (!options.target.empty()) throw base::UsageError("--target: only with --mode follow");
    if (options.follow_radius) throw base::UsageError("--follow-radius: only with --mode follow");
    return;
  }
  if (!options.target.empty() && options.pedestrian_file.empty())
    throw base::UsageError("--target: give the --pedestrian-file that moves it");
}

void check_run(FleetBenchOptions& options) {
  if (any_combine_output(options))
    throw base::UsageError(
        "--out-md, --out-json, --out-svg, --out-tracking-svg: only with --combine");
  check_follow(options);
  if (options.robots && !options.fleet_file.empty())
    throw base::UsageError("--robots: give --fleet or --robots, not both");
  if (!options.robots && options.fleet_file.empty()) {
    // The shipped arena, from the working directory or else from the source tree.
    options.fleet_file = "examples/arena16.json";
    const std::filesystem::path shipped =
        std::filesystem::path(LF_BENCH_SOURCE_DIR) / options.fleet_file;
    if (!std::filesystem::exists(options.fleet_file)) options.fleet_file = shipped.string();
  }
  if (!options.fleet_file.empty() && !std::filesystem::is_regular_file(options.fleet_file))
    throw base::UsageError(
        std::string("--fleet: no file '").append(options.fleet_file).append("'"));
  if (options.live && options.quiet) throw base::UsageError("--live: not with --quiet");
  check_sim_faults(options.sim_faults, options.pedestrians);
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
  options.arguments.assign(argv, argv + argc);
  base::CommandLine cli(kFleetBenchUsage);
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
