#include "sim_fleet/tools/sim_options.hpp"

#include <algorithm>
#include <exception>
#include <fstream>

#include "control_agents/tools/command_line.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::sim {
namespace {

using control::FlagValue;
using control::UsageError;

fleet::TimeNs milliseconds_value(const FlagValue& value, bool positive) {
  const double ms = positive ? value.positive() : value.non_negative();
  if (ms > 1e7) value.fail("at most 1e7 ms");
  return fleet::nanoseconds(ms * 1e-3);
}

void add_motion_capture_flags(control::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--pose-rate-hz", [&](const FlagValue& v) {
    options.motion_capture.rate_hz = v.positive();
    if (options.motion_capture.rate_hz > 1000) v.fail("at most 1000 Hz (the physics rate)");
  });
  cli.value("--pose-noise-m",
            [&](const FlagValue& v) { options.motion_capture.position_std = v.non_negative(); });
  cli.value("--orientation-noise-rad",
            [&](const FlagValue& v) { options.motion_capture.orientation_std = v.non_negative(); });
  cli.value("--latency-ms", [&](const FlagValue& v) {
    options.motion_capture.latency = milliseconds_value(v, false);
  });
  cli.value("--lose-tracking", [&](const FlagValue& v) {
    try {
      options.outages.push_back(parse_tracking_outage(v.text));
    } catch (const std::invalid_argument& error) {
      v.fail(error.what());
    }
  });
}

void add_disturbance_flags(control::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--wind", [&](const FlagValue& v) { options.wind.mean = v.vector3(); });
  cli.value("--gust-std", [&](const FlagValue& v) {
    options.wind.gust_std = v.non_negative();
    options.wind.vertical_gust_std = options.wind.gust_std / 2;
  });
  cli.value("--mass-mismatch", [&](const FlagValue& v) {
    options.mass_mismatch = v.number();
    if (options.mass_mismatch <= -1 || options.mass_mismatch > 10)
      v.fail("expected > -1 and <= 10");
  });
  cli.value("--seed", [&](const FlagValue& v) {
    options.seed = static_cast<std::uint64_t>(v.integer(0, INT64_MAX));
  });
}

void add_run_flags(control::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--domain", [&](const FlagValue& v) {
    options.domain.domain_id = static_cast<dds_domainid_t>(v.integer(0, dds::kMaxDomainId));
  });
  cli.value("--max-participant-index", [&](const FlagValue& v) {
    options.domain.max_participant_index =
        static_cast<int>(v.integer(0, dds::kMaxParticipantIndexLimit));
  });
  cli.on_switch("--lockstep", [&] { options.lockstep = true; });
  cli.value("--duration-s", [&](const FlagValue& v) {
    options.duration_s = v.positive();
    if (*options.duration_s > 1e6) v.fail("at most 1e6 s");
  });
  cli.value("--end-after-plans-s", [&](const FlagValue& v) {
    options.end_after_plans_s = v.non_negative();
    if (*options.end_after_plans_s > 1e6) v.fail("at most 1e6 s");
  });
  cli.on_switch("--wait-for-plans", [&] { options.wait_for_plans = true; });
  cli.value("--step-timeout-ms",
            [&](const FlagValue& v) { options.step_timeout_s = v.positive() * 1e-3; });
  cli.value("--startup-timeout-s",
            [&](const FlagValue& v) { options.startup_timeout_s = v.positive(); });
  cli.value("--settle-s", [&](const FlagValue& v) { options.settle_s = v.non_negative(); });
}

void add_output_flags(control::CommandLine& cli, SimNodeOptions& options) {
  cli.value("--record", [&](const FlagValue& v) { options.record_file = v.text; });
  cli.value("--record-period-ms", [&](const FlagValue& v) {
    options.record_period = static_cast<fleet::TimeNs>(v.integer(1, 60'000)) * 1'000'000;
  });
  cli.value("--summary-format", [&](const FlagValue& v) {
    if (v.text == "json") {
      options.summary_format = SummaryFormat::json;
    } else if (v.text == "markdown") {
      options.summary_format = SummaryFormat::markdown;
    } else {
      v.fail(std::string("expected json or markdown, got '").append(v.text).append("'"));
    }
  });
  cli.value("--summary-out", [&](const FlagValue& v) { options.summary_file = v.text; });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
}

// Fails now rather than after the run: appending creates the file and leaves a present one alone.
void check_writable(const std::optional<std::string>& file, const char* flag) {
  if (file && !std::ofstream(*file, std::ios::app)) {
    throw UsageError(std::string(flag).append(": cannot write '").append(*file).append("'"));
  }
}

void read_instance(SimNodeOptions& options) {
  if (options.instance_file.empty()) throw UsageError("INSTANCE.json: missing");
  try {
    options.instance = planner::read_instance_file(options.instance_file);
  } catch (const std::exception& error) {
    throw UsageError(error.what());
  }
  if (options.instance.agents.empty()) {
    throw UsageError(std::string(options.instance_file).append(": the instance has no agents"));
  }
}

}  // namespace

std::optional<SimNodeOptions> parse_sim_options(int argc, const char* const* argv) {
  SimNodeOptions options;
  control::CommandLine cli(kSimUsage);
  add_motion_capture_flags(cli, options);
  add_disturbance_flags(cli, options);
  add_run_flags(cli, options);
  add_output_flags(cli, options);
  cli.value("--instance", [&](const FlagValue& v) { options.instance_file = v.text; });
  cli.positional([&](const FlagValue& v) {
    if (!options.instance_file.empty()) v.fail("only one instance file");
    options.instance_file = v.text;
  });
  if (!cli.parse(argc, argv)) return std::nullopt;
  read_instance(options);
  check_writable(options.record_file, "--record");
  check_writable(options.summary_file, "--summary-out");
  for (const TrackingOutage& outage : options.outages) {
    const auto& agents = options.instance.agents;
    if (std::none_of(agents.begin(), agents.end(),
                     [&](const planner::AgentTask& agent) { return agent.id == outage.robot; })) {
      throw UsageError(std::string("--lose-tracking: robot '")
                           .append(outage.robot)
                           .append("' is not an agent of the instance"));
    }
  }
  if (options.wait_for_plans && !options.lockstep) {
    throw UsageError("--wait-for-plans: only with --lockstep");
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
  return config;
}

}  // namespace lf::sim
