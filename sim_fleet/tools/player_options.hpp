// What lf-play-plan is asked to do: the instance and solution, the domain, the plans' start time
// t0 and step dt on the fleet clock, the plan id and how long to serve them.
#pragma once

#include <optional>
#include <string>

#include "fleet_api/domain_config.hpp"
#include "planner/io/instance_json.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/tools/solution_plans.hpp"

namespace lf::sim {

struct PlayerOptions {
  std::string instance_file;
  std::string solution_file;
  scenario::Scenario instance;
  planner::Solution solution;
  dds::DomainConfig domain;
  bool lockstep = false;
  PlanTiming timing;                 // t0 resolved: lock-step --t0-s, else now + delay
  std::optional<double> duration_s;  // wall-clock seconds; empty: until SIGINT or SIGTERM
  bool quiet = false;
};

inline constexpr const char* kPlayerUsage =
    "usage: lf-play-plan INSTANCE.json SOLUTION.json [--domain N] [--dds-network FILE] "
    "[--dds-identity NAME] [--max-participant-index N] [--lockstep] [--t0-s T] "
    "[--start-delay-s S] [--dt S] [--plan-id N] [--duration-s S] "
    "[--quiet]";

// Empty when --help was asked for; throws base::UsageError naming the flag or file. t0: with
// --lockstep, --t0-s simulated seconds (default 1); in real time --t0-s unix seconds, or else the
// fleet clock's now + --start-delay-s (default 2).
std::optional<PlayerOptions> parse_player_options(int argc, const char* const* argv);

}  // namespace lf::sim
