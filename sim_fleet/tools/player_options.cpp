#include "sim_fleet/tools/player_options.hpp"

#include <exception>
#include <vector>

#include "base/command_line.hpp"
#include "base/fleet_clock.hpp"
#include "fleet_api/domain_flags.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::sim {
namespace {

constexpr double kLockstepT0 = 1.0;     // s of simulated time
constexpr double kRealtimeDelay = 2.0;  // s after the player starts

struct Settings {
  std::vector<std::string> files;
  std::optional<double> t0_s;
  std::optional<double> start_delay_s;
  std::optional<double> dt;
};

void add_flags(base::CommandLine& cli, PlayerOptions& options, Settings& settings) {
  cli.positional([&](const base::FlagValue& v) {
    if (settings.files.size() == 2) v.fail("expected only INSTANCE.json and SOLUTION.json");
    settings.files.push_back(v.text);
  });
  dds::add_domain_flags(cli, options.domain);
  cli.on_switch("--lockstep", [&] { options.lockstep = true; });
  cli.value("--t0-s", [&](const base::FlagValue& v) {
    settings.t0_s = v.non_negative();
    if (*settings.t0_s > 9e9) v.fail("too large for the fleet clock");
  });
  cli.value("--start-delay-s",
            [&](const base::FlagValue& v) { settings.start_delay_s = v.non_negative(); });
  cli.value("--dt", [&](const base::FlagValue& v) { settings.dt = v.positive(); });
  cli.value("--plan-id", [&](const base::FlagValue& v) {
    options.timing.plan_id = static_cast<std::uint64_t>(v.integer(1, INT64_MAX));
  });
  cli.value("--duration-s", [&](const base::FlagValue& v) { options.duration_s = v.positive(); });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
}

template <class Read>
auto read_file(const std::string& file, Read read) {
  try {
    return read(file);
  } catch (const std::exception& error) {
    throw base::UsageError(error.what());
  }
}

fleet::TimeNs start_time(const PlayerOptions& options, const Settings& settings) {
  if (options.lockstep) {
    if (settings.start_delay_s) throw base::UsageError("--start-delay-s: not with --lockstep");
    return fleet::nanoseconds(settings.t0_s.value_or(kLockstepT0));
  }
  if (settings.t0_s && settings.start_delay_s) {
    throw base::UsageError("--t0-s and --start-delay-s: give one of them, not both");
  }
  if (settings.t0_s) return fleet::nanoseconds(*settings.t0_s);
  return base::fleet_clock_now() +
         fleet::nanoseconds(settings.start_delay_s.value_or(kRealtimeDelay));
}

}  // namespace

std::optional<PlayerOptions> parse_player_options(int argc, const char* const* argv) {
  PlayerOptions options;
  Settings settings;
  base::CommandLine cli(kPlayerUsage);
  add_flags(cli, options, settings);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (settings.files.size() != 2)
    throw base::UsageError("expected INSTANCE.json and SOLUTION.json");
  options.instance_file = settings.files[0];
  options.solution_file = settings.files[1];
  options.instance = read_file(options.instance_file, scenario::read_scenario_file);
  options.solution = read_file(options.solution_file, planner::read_solution_file);
  options.timing.dt = settings.dt.value_or(options.instance.step_duration);
  options.timing.t0 = start_time(options, settings);
  return options;
}

}  // namespace lf::sim
