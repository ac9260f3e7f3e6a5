// What a fleet launch is asked to do: the fleet file, people, goal mode, rate, how long, DDS
// domain and port, where the history and the logs go, and how it shows itself. The flags are
// lf-fleet's and lf-bench-fleet's alike, so they are read here, once, for both.
#include "launcher/launch_options.hpp"

#include <filesystem>
#include <optional>

#include "fleet_api/api_limits.hpp"
#include "fleet_api/network_file.hpp"

namespace lf::launcher {
namespace {

void add_fleet_flags(base::CommandLine& cli, LaunchOptions& options) {
  cli.value("--fleet", [&](const base::FlagValue& v) { options.fleet_file = v.text; });
  cli.value("--pedestrians", [&](const base::FlagValue& v) {
    options.pedestrians = static_cast<int>(v.integer(0, 50));
  });
  cli.value("--pedestrian-accel", [&](const base::FlagValue& v) {
    options.pedestrian_accel = v.non_negative();
    if (options.pedestrian_accel > 20) v.fail("expected 0 to 20 m/s^2");
  });
  cli.value("--pedestrian-file", [&](const base::FlagValue& v) {
    if (!std::filesystem::is_regular_file(v.text))
      v.fail(std::string("no file '").append(v.text).append("'"));
    options.pedestrian_file = v.text;
  });
  cli.value("--mode", [&](const base::FlagValue& v) {
    const std::optional<missions::MissionMode> mode = missions::parse_mission_mode(v.text);
    if (!mode) v.fail(missions::bad_mission_mode(v.text));
    options.mode = *mode;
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
}

void add_output_flags(base::CommandLine& cli, LaunchOptions& options) {
  cli.value("--domain", [&](const base::FlagValue& v) {
    options.domain = static_cast<int>(v.integer(0, 232));
  });
  cli.value("--dds-network", [&](const base::FlagValue& v) {
    try {
      static_cast<void>(dds::read_network_file(v.text));
    } catch (const dds::NetworkFileError& error) {
      v.fail(error.what());
    }
    options.dds_network = std::filesystem::absolute(v.text).string();
  });
  cli.value("--port", [&](const base::FlagValue& v) {
    options.port = static_cast<int>(v.integer(1, 65535));
  });
  cli.value("--out", [&](const base::FlagValue& v) { options.out_dir = v.text; });
  cli.value("--db", [&](const base::FlagValue& v) { options.db_file = v.text; });
  cli.on_switch("--live", [&] { options.live = true; });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
  cli.on_switch("--logs", [&] { options.logs = true; });
}

// --FLAG=VALUE as the two arguments FLAG VALUE; anything else is refused naming the flag it
// came with.
void append_flag_and_value(const base::FlagValue& v, std::vector<std::string>& arguments) {
  const auto equals = v.text.find('=');
  if (v.text.rfind("--", 0) != 0 || equals == std::string::npos || equals == 2)
    v.fail(std::string("expected --FLAG=VALUE, got '").append(v.text).append("'"));
  arguments.push_back(v.text.substr(0, equals));
  arguments.push_back(v.text.substr(equals + 1));
}

void add_passed_on_flags(base::CommandLine& cli, LaunchOptions& options) {
  cli.value("--server-flag",
            [&](const base::FlagValue& v) { append_flag_and_value(v, options.server_arguments); });
  cli.value("--sim-flag",
            [&](const base::FlagValue& v) { append_flag_and_value(v, options.sim_arguments); });
  cli.value("--missiond-flag", [&](const base::FlagValue& v) {
    append_flag_and_value(v, options.missiond_arguments);
  });
  cli.value("--agent-flag", [&](const base::FlagValue& v) {
    if (v.text.rfind("--", 0) != 0 || v.text.size() < 3)
      v.fail(std::string("expected --FLAG or --FLAG=VALUE, got '").append(v.text).append("'"));
    const auto equals = v.text.find('=');
    options.agent_arguments.push_back(v.text.substr(0, equals));
    if (equals != std::string::npos) options.agent_arguments.push_back(v.text.substr(equals + 1));
  });
}

}  // namespace

void add_launch_flags(base::CommandLine& cli, LaunchOptions& options) {
  add_fleet_flags(cli, options);
  add_output_flags(cli, options);
  add_passed_on_flags(cli, options);
}

std::string default_fleet_file(const std::filesystem::path& source_dir) {
  const std::string shipped = "examples/arena16.json";
  return std::filesystem::exists(shipped) ? shipped : (source_dir / shipped).string();
}

void check_launch_options(const LaunchOptions& options) {
  if (!options.fleet_file.empty() && !std::filesystem::is_regular_file(options.fleet_file))
    throw base::UsageError(
        std::string("--fleet: no file '").append(options.fleet_file).append("'"));
  if (options.live && options.quiet) throw base::UsageError("--live: not with --quiet");
}

}  // namespace lf::launcher
