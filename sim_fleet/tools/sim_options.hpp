// What lf-sim is asked to do: the instance, domain, clock mode, duration, motion capture, wind,
// mass mismatch, outages, lost poses, pedestrians, obstacle reports, lock-step timeouts and
// outputs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet_api/domain_config.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/fleet_config.hpp"
#include "sim_fleet/obstacle_perception.hpp"
#include "sim_fleet/random_pedestrians.hpp"
#include "sim_fleet/scripted_obstacle.hpp"
#include "sim_fleet/tools/obstacle_reporter.hpp"
#include "sim_fleet/tools/tracking_outage.hpp"

namespace lf::sim {

enum class SummaryFormat { json, markdown };

struct SimNodeOptions {
  std::string instance_file;
  scenario::Scenario instance;
  dds::DomainConfig domain;
  bool lockstep = false;
  std::optional<double> duration_s;  // simulated seconds; empty: until SIGINT or SIGTERM
  // Ends this long (simulated) after the last waypoint of the last plan of every robot is due.
  std::optional<double> end_after_plans_s;
  MotionCaptureParams motion_capture;  // 100 Hz, 1 mm, 3 mrad, 10 ms
  WindParams wind;
  double mass_mismatch = 0;
  std::uint64_t seed = 0;
  fleet::TimeNs record_period = 100'000'000;
  std::optional<std::string> record_file;
  std::vector<TrackingOutage> outages;
  double pose_loss = 0;  // share of pose samples dropped, each on its own (PoseLoss), in [0, 1)
  // --pedestrians FILE's, then --random-pedestrians' (drawn with --seed).
  std::optional<std::string> pedestrians_file;
  RandomPedestrianParams random_pedestrians;  // count 0: none
  std::vector<ScriptedObstacleSpec> pedestrians;
  // --report-obstacles: report the pedestrians to lf-server as a perception system would.
  std::optional<ReportTarget> report;
  PerceptionParams perception;    // ttl, position noise; its seed is --seed
  double step_timeout_s = 0.2;    // lock-step: wall-clock wait for one tick's commands
  double startup_timeout_s = 30;  // lock-step: wall-clock wait for the first tick
  bool wait_for_plans = false;    // lock-step: hold the first tick until every agent has a plan
  double settle_s = 1.0;          // tracking window after a plan's last waypoint
  SummaryFormat summary_format = SummaryFormat::json;
  std::optional<std::string> summary_file;  // the JSON summary, whatever the format on stdout
  bool quiet = false;
};

inline constexpr const char* kSimUsage =
    "usage: lf-sim INSTANCE.json [--domain N] [--dds-network FILE] [--dds-identity NAME] "
    "[--max-participant-index N] [--lockstep] [--duration-s S] [--end-after-plans-s "
    "S] "
    "[--pose-rate-hz HZ] "
    "[--pose-noise-m M] [--orientation-noise-rad R] [--latency-ms MS] [--wind X,Y,Z] "
    "[--gust-std M/S] [--mass-mismatch F] [--seed S] [--record FILE] [--record-period-ms MS] "
    "[--lose-tracking ROBOT:FROM_S[:UNTIL_S]]... [--pose-loss F] [--pedestrians FILE] "
    "[--random-pedestrians N] "
    "[--pedestrian-speed M/S] [--pedestrian-accel M/S2] [--pedestrian-radius M] "
    "[--report-obstacles HOST:PORT] "
    "[--report-token T] [--report-rate-hz HZ] [--report-ttl-ms MS] [--report-position-noise-m M] "
    "[--wait-for-plans] [--step-timeout-ms MS] "
    "[--startup-timeout-s S] [--settle-s S] [--summary-format json|markdown] "
    "[--summary-out FILE] [--quiet]";

// Empty when --help was asked for; throws base::UsageError naming the flag, or the instance
// file for an unreadable or malformed instance, or the flag, file and field for a bad pedestrian
// file ("--pedestrians p.json: pedestrians[1].speed: ...").
std::optional<SimNodeOptions> parse_sim_options(int argc, const char* const* argv);

// The fleet of the instance (fleet_config_for) with the options' motion capture, wind, mass
// mismatch, seed, record period and pedestrians, starting at `start_time` on the fleet clock.
FleetConfig make_fleet_config(const SimNodeOptions& options, fleet::TimeNs start_time);

}  // namespace lf::sim
