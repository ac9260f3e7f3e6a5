#include "sim_fleet/tools/sim_options.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <set>

#include "base/command_line.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/domain_flags.hpp"
#include "scenario/pedestrian_file.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::sim {
namespace {

fleet::TimeNs milliseconds_value(const base::FlagValue& value, bool positive) {
  const double ms = positive ? value.positive() : value.non_negative();
  if (ms > 1e7) value.fail("at most 1e7 ms");
  return fleet::nanoseconds(ms * 1e-3);
}

void add_motion_capture_flags(base::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--pose-rate-hz", [&](const base::FlagValue& v) {
    options.motion_capture.rate_hz = v.positive();
    if (options.motion_capture.rate_hz > 1000) v.fail("at most 1000 Hz (the physics rate)");
  });
  cli.value("--pose-noise-m", [&](const base::FlagValue& v) {
    options.motion_capture.position_std = v.non_negative();
  });
  cli.value("--orientation-noise-rad", [&](const base::FlagValue& v) {
    options.motion_capture.orientation_std = v.non_negative();
  });
  cli.value("--latency-ms", [&](const base::FlagValue& v) {
    options.motion_capture.latency = milliseconds_value(v, false);
  });
  cli.value("--pose-loss", [&](const base::FlagValue& v) {
    options.pose_loss = v.number();
    // 1 would drop every pose: that is --lose-tracking, which says so.
    if (!(options.pose_loss >= 0 && options.pose_loss < 1)) {
      v.fail(
          std::string("expected a fraction from 0 to below 1, got '").append(v.text).append("'"));
    }
  });
  cli.value("--lose-tracking", [&](const base::FlagValue& v) {
    try {
      options.outages.push_back(parse_tracking_outage(v.text));
    } catch (const std::invalid_argument& error) {
      v.fail(error.what());
    }
  });
}

void add_disturbance_flags(base::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--wind", [&](const base::FlagValue& v) { options.wind.mean = v.vector3(); });
  cli.value("--gust-std", [&](const base::FlagValue& v) {
    options.wind.gust_std = v.non_negative();
    options.wind.vertical_gust_std = options.wind.gust_std / 2;
  });
  cli.value("--mass-mismatch", [&](const base::FlagValue& v) {
    options.mass_mismatch = v.number();
    if (options.mass_mismatch <= -1 || options.mass_mismatch > 10)
      v.fail("expected > -1 and <= 10");
  });
  cli.value("--seed", [&](const base::FlagValue& v) {
    options.seed = static_cast<std::uint64_t>(v.integer(0, INT64_MAX));
  });
}

void add_run_flags(base::CommandLine& cli, SimNodeOptions& options) {
  dds::add_domain_flags(cli, options.domain);
  cli.on_switch("--lockstep", [&] { options.lockstep = true; });
  cli.value("--duration-s", [&](const base::FlagValue& v) {
    options.duration_s = v.positive();
    if (*options.duration_s > 1e6) v.fail("at most 1e6 s");
  });
  cli.value("--end-after-plans-s", [&](const base::FlagValue& v) {
    options.end_after_plans_s = v.non_negative();
    if (*options.end_after_plans_s > 1e6) v.fail("at most 1e6 s");
  });
  cli.on_switch("--wait-for-plans", [&] { options.wait_for_plans = true; });
  cli.value("--step-timeout-ms",
            [&](const base::FlagValue& v) { options.step_timeout_s = v.positive() * 1e-3; });
  cli.value("--startup-timeout-s",
            [&](const base::FlagValue& v) { options.startup_timeout_s = v.positive(); });
  cli.value("--settle-s", [&](const base::FlagValue& v) { options.settle_s = v.non_negative(); });
}

constexpr std::int64_t kMaxRandomPedestrians = 1000;
constexpr double kMaxReportRateHz = 100;  // lf-server lets a connection send 200 requests a second

// The pedestrian and report flags as given, checked together once the instance is read.
struct PedestrianFlags {
  bool random = false;                   // --random-pedestrians given (0 is allowed: none)
  std::vector<std::string> random_only;  // flags that need --random-pedestrians
  std::vector<std::string> report_only;  // flags that need --report-obstacles
  std::optional<std::string> token;
  double rate_hz = 10;
};

ReportTarget parse_report_target(const base::FlagValue& v) {
  const std::size_t colon = v.text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    v.fail(std::string("expected HOST:PORT, got '").append(v.text).append("'"));
  }
  ReportTarget target;
  target.host = v.text.substr(0, colon);
  if (target.host == "localhost") target.host = "127.0.0.1";
  in_addr address{};
  if (::inet_pton(AF_INET, target.host.c_str(), &address) != 1) {
    v.fail(std::string("expected an IPv4 address or localhost as HOST, got '")
               .append(target.host)
               .append("'"));
  }
  target.port = static_cast<unsigned short>(
      base::FlagValue{v.flag, v.text.substr(colon + 1)}.integer(1, 65535));
  return target;
}

void add_pedestrian_flags(base::CommandLine& cli, SimNodeOptions& options, PedestrianFlags& given) {
  cli.value("--pedestrians", [&](const base::FlagValue& v) { options.pedestrians_file = v.text; });
  cli.value("--random-pedestrians", [&](const base::FlagValue& v) {
    options.random_pedestrians.count =
        static_cast<std::size_t>(v.integer(0, kMaxRandomPedestrians));
    given.random = true;
  });
  cli.value("--pedestrian-speed", [&](const base::FlagValue& v) {
    options.random_pedestrians.speed = v.non_negative();
    if (options.random_pedestrians.speed > scenario::kMaxPedestrianSpeed) v.fail("at most 10 m/s");
    given.random_only.push_back(v.flag);
  });
  cli.value("--pedestrian-accel", [&](const base::FlagValue& v) {
    options.random_pedestrians.max_acceleration = v.non_negative();
    if (options.random_pedestrians.max_acceleration > scenario::kMaxPedestrianAcceleration)
      v.fail("at most 20 m/s^2");
    given.random_only.push_back(v.flag);
  });
  cli.value("--pedestrian-radius", [&](const base::FlagValue& v) {
    options.random_pedestrians.radius = v.positive();
    if (options.random_pedestrians.radius > scenario::kMaxPedestrianRadius) v.fail("at most 10 m");
    given.random_only.push_back(v.flag);
  });
}

void add_report_flags(base::CommandLine& cli, SimNodeOptions& options, PedestrianFlags& given) {
  cli.value("--report-obstacles",
            [&](const base::FlagValue& v) { options.report = parse_report_target(v); });
  cli.value("--report-token", [&](const base::FlagValue& v) {
    if (v.text.empty() || v.text.size() > api::kMaxTokenLength) v.fail("expected 1 to 256 bytes");
    given.token = v.text;
    given.report_only.push_back(v.flag);
  });
  cli.value("--report-rate-hz", [&](const base::FlagValue& v) {
    given.rate_hz = v.positive();
    if (given.rate_hz > kMaxReportRateHz) v.fail("at most 100 Hz");
    given.report_only.push_back(v.flag);
  });
  cli.value("--report-ttl-ms", [&](const base::FlagValue& v) {
    options.perception.ttl_ms = v.integer(1, api::kMaxObstacleTtlMs);
    given.report_only.push_back(v.flag);
  });
  cli.value("--report-position-noise-m", [&](const base::FlagValue& v) {
    options.perception.position_noise_m = v.non_negative();
    if (options.perception.position_noise_m > 10) v.fail("at most 10 m");
    given.report_only.push_back(v.flag);
  });
}

void read_pedestrians(SimNodeOptions& options) {
  if (options.pedestrians_file) {
    try {
      options.pedestrians =
          scenario::read_pedestrians_file(*options.pedestrians_file, options.instance.workspace);
    } catch (const std::invalid_argument& error) {
      throw base::UsageError(std::string("--pedestrians ").append(error.what()));
    }
  }
  if (options.random_pedestrians.count == 0) return;
  options.random_pedestrians.seed = options.seed;
  std::vector<ScriptedObstacleSpec> drawn;
  try {
    drawn = random_pedestrians(options.instance, options.random_pedestrians);
  } catch (const std::invalid_argument& error) {
    throw base::UsageError(std::string("--random-pedestrians: ").append(error.what()));
  }
  std::set<std::string> taken;
  for (const ScriptedObstacleSpec& spec : options.pedestrians) taken.insert(spec.id);
  for (ScriptedObstacleSpec& spec : drawn) {
    if (taken.contains(spec.id)) {
      throw base::UsageError(std::string("--random-pedestrians: id '")
                                 .append(spec.id)
                                 .append("' is taken by a pedestrian of --pedestrians ")
                                 .append(*options.pedestrians_file));
    }
    options.pedestrians.push_back(std::move(spec));
  }
}

void check_pedestrian_flags(SimNodeOptions& options, const PedestrianFlags& given) {
  if (!given.random && !given.random_only.empty()) {
    throw base::UsageError(
        std::string(given.random_only.front()).append(": only with --random-pedestrians"));
  }
  if (!options.report) {
    if (!given.report_only.empty()) {
      throw base::UsageError(
          std::string(given.report_only.front()).append(": only with --report-obstacles"));
    }
    return;
  }
  if (options.pedestrians.empty()) {
    throw base::UsageError(
        "--report-obstacles: no pedestrians to report (give --pedestrians FILE or "
        "--random-pedestrians N)");
  }
  options.report->token = given.token;
  options.report->rate_hz = given.rate_hz;
  options.perception.seed = options.seed;
  if (static_cast<double>(options.perception.ttl_ms) < 1e3 / given.rate_hz) {
    throw base::UsageError(std::string("--report-ttl-ms: ")
                               .append(std::to_string(options.perception.ttl_ms))
                               .append(" ms is shorter than the report period: the obstacles would "
                                       "expire between reports"));
  }
}

void add_output_flags(base::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--record", [&](const base::FlagValue& v) { options.record_file = v.text; });
  cli.value("--record-period-ms", [&](const base::FlagValue& v) {
    options.record_period = static_cast<fleet::TimeNs>(v.integer(1, 60'000)) * 1'000'000;
  });
  cli.value("--summary-format", [&](const base::FlagValue& v) {
    if (v.text == "json") {
      options.summary_format = SummaryFormat::json;
    } else if (v.text == "markdown") {
      options.summary_format = SummaryFormat::markdown;
    } else {
      v.fail(std::string("expected json or markdown, got '").append(v.text).append("'"));
    }
  });
  cli.value("--summary-out", [&](const base::FlagValue& v) { options.summary_file = v.text; });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
}

// Fails now rather than after the run: appending creates the file and leaves a present one alone.
void check_writable(const std::optional<std::string>& file, const char* flag) {
  if (file && !std::ofstream(*file, std::ios::app)) {
    throw base::UsageError(std::string(flag).append(": cannot write '").append(*file).append("'"));
  }
}

void read_instance(SimNodeOptions& options) {
  if (options.instance_file.empty()) throw base::UsageError("INSTANCE.json: missing");
  try {
    options.instance = scenario::read_scenario_file(options.instance_file);
  } catch (const std::exception& error) {
    throw base::UsageError(error.what());
  }
  if (options.instance.agents.empty()) {
    throw base::UsageError(
        std::string(options.instance_file).append(": the instance has no agents"));
  }
}

}  // namespace

std::optional<SimNodeOptions> parse_sim_options(int argc, const char* const* argv) {
  SimNodeOptions options;
  PedestrianFlags pedestrian_flags;
  base::CommandLine cli(kSimUsage);
  add_motion_capture_flags(cli, options);
  add_disturbance_flags(cli, options);
  add_run_flags(cli, options);
  add_pedestrian_flags(cli, options, pedestrian_flags);
  add_report_flags(cli, options, pedestrian_flags);
  add_output_flags(cli, options);
  cli.value("--instance", [&](const base::FlagValue& v) { options.instance_file = v.text; });
  cli.positional([&](const base::FlagValue& v) {
    if (!options.instance_file.empty()) v.fail("only one instance file");
    options.instance_file = v.text;
  });
  if (!cli.parse(argc, argv)) return std::nullopt;
  read_instance(options);
  read_pedestrians(options);
  check_pedestrian_flags(options, pedestrian_flags);
  check_writable(options.record_file, "--record");
  check_writable(options.summary_file, "--summary-out");
  for (const TrackingOutage& outage : options.outages) {
    const auto& agents = options.instance.agents;
    if (std::none_of(agents.begin(), agents.end(), [&](const scenario::Scenario::Agent& agent) {
          return agent.id == outage.robot;
        })) {
      throw base::UsageError(std::string("--lose-tracking: robot '")
                                 .append(outage.robot)
                                 .append("' is not an agent of the instance"));
    }
  }
  if (options.wait_for_plans && !options.lockstep) {
    throw base::UsageError("--wait-for-plans: only with --lockstep");
  }
  return options;
}

FleetConfig make_fleet_config(const SimNodeOptions& options, fleet::TimeNs start_time) {
  FleetConfig config = fleet_config_for(options.instance);
  config.motion_capture = options.motion_capture;
  config.wind = options.wind;
  config.mass_mismatch = options.mass_mismatch;
  config.seed = options.seed;
  config.record_period = options.record_period;
  config.start_time = start_time;
  config.scripted_obstacles = options.pedestrians;
  return config;
}

}  // namespace lf::sim
