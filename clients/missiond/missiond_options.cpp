#include "clients/missiond/missiond_options.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>

#include "base/command_line.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::missions {
namespace {

// What the flags say before the fleet file is read (the region and robots are checked against it).
struct Flags {
  std::optional<Region> region;
  std::optional<Vec3> disc_centre;  // --goal-disc's x, y, z (its radius is in options)
  bool server_given = false;
};

void parse_server(const base::FlagValue& v, MissiondOptions& options) {
  const auto colon = v.text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == v.text.size())
    v.fail(std::string("expected HOST:PORT, got '").append(v.text).append("'"));
  options.host = v.text.substr(0, colon);
  options.port = static_cast<unsigned short>(
      base::FlagValue{v.flag, v.text.substr(colon + 1)}.integer(1, 65535));
}

MissionMode parse_mode(const base::FlagValue& v) {
  if (const std::optional<MissionMode> mode = parse_mission_mode(v.text)) return *mode;
  v.fail(bad_mission_mode(v.text));
}

Region parse_region(const base::FlagValue& v) {
  const std::vector<std::string> items = v.list();
  if (items.size() != 6)
    v.fail(std::string("expected xmin,ymin,zmin,xmax,ymax,zmax, got '").append(v.text).append("'"));
  double numbers[6];
  for (int i = 0; i < 6; ++i) numbers[i] = base::FlagValue{v.flag, items[i]}.number();
  Region region{Vec3(numbers[0], numbers[1], numbers[2]), Vec3(numbers[3], numbers[4], numbers[5])};
  for (int axis = 0; axis < 3; ++axis)
    if (region.max[axis] < region.min[axis])
      v.fail(
          std::string("max must not be less than min (axis ").append(1, "xyz"[axis]).append(")"));
  return region;
}

void parse_goal_disc(const base::FlagValue& v, MissiondOptions& options, Flags& flags) {
  const std::vector<std::string> items = v.list();
  if (items.size() != 4) v.fail(std::string("expected X,Y,Z,R, got '").append(v.text).append("'"));
  double numbers[4];
  for (int i = 0; i < 4; ++i) numbers[i] = base::FlagValue{v.flag, items[i]}.number();
  if (!(numbers[3] > 0)) v.fail("the radius R must be positive");
  options.goal_disc = Disc{numbers[0], numbers[1], numbers[3]};
  flags.disc_centre = Vec3(numbers[0], numbers[1], numbers[2]);
}

void add_connection_flags(base::CommandLine& cli, MissiondOptions& options, Flags& flags) {
  cli.value("--server", [&](const base::FlagValue& v) {
    parse_server(v, options);
    flags.server_given = true;
  });
  cli.value("--fleet", [&](const base::FlagValue& v) { options.fleet_file = v.text; });
  cli.value("--token", [&](const base::FlagValue& v) {
    if (v.text.empty()) v.fail("expected a token, got ''");
    options.token = v.text;
  });
  cli.value("--patience-s", [&](const base::FlagValue& v) {
    options.patience_s = v.positive();
    if (options.patience_s > 86400) v.fail("at most 86400 s");
  });
}

void add_mission_flags(base::CommandLine& cli, MissiondOptions& options, Flags& flags) {
  cli.value("--mode", [&](const base::FlagValue& v) { options.mode = parse_mode(v); });
  cli.value("--robots", [&](const base::FlagValue& v) {
    options.robots = v.list();
    const std::set<std::string> unique(options.robots.begin(), options.robots.end());
    if (unique.size() != options.robots.size()) v.fail("a robot is named twice");
  });
  cli.value("--region", [&](const base::FlagValue& v) { flags.region = parse_region(v); });
  cli.value("--seed", [&](const base::FlagValue& v) {
    options.seed = static_cast<std::uint64_t>(v.integer(0, INT64_MAX));
  });
  cli.value("--target-speed", [&](const base::FlagValue& v) {
    options.target_speed = v.non_negative();
    if (options.target_speed > 100) v.fail("at most 100 m/s");
  });
  cli.value("--follow-radius",
            [&](const base::FlagValue& v) { options.follow_radius = v.positive(); });
  cli.value("--target", [&](const base::FlagValue& v) {
    if (v.text.empty()) v.fail("expected an obstacle id, got ''");
    options.target = v.text;
  });
  cli.value("--target-lead-s", [&](const base::FlagValue& v) {
    options.target_lead_s = v.non_negative();
    if (options.target_lead_s > 10) v.fail("at most 10 s");
  });
  cli.value("--goal-disc", [&](const base::FlagValue& v) { parse_goal_disc(v, options, flags); });
}

void add_run_flags(base::CommandLine& cli, MissiondOptions& options) {
  cli.value("--duration-s", [&](const base::FlagValue& v) {
    options.duration_s = v.positive();
    if (*options.duration_s > 1e7) v.fail("at most 1e7 s");
  });
  cli.value("--goals", [&](const base::FlagValue& v) { options.goals = v.integer(1, INT64_MAX); });
  cli.value("--report-every-s", [&](const base::FlagValue& v) {
    options.report_every_s = v.positive();
    if (options.report_every_s > 86400) v.fail("at most 86400 s");
  });
  cli.value("--summary-out", [&](const base::FlagValue& v) { options.summary_file = v.text; });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
}

void read_fleet(MissiondOptions& options) {
  if (options.fleet_file.empty())
    throw base::UsageError("--fleet: missing (the server's fleet file)");
  try {
    options.fleet = scenario::read_scenario_file(options.fleet_file);
  } catch (const std::exception& error) {
    throw base::UsageError(std::string("--fleet: ").append(error.what()));
  }
  if (options.fleet.agents.empty())
    throw base::UsageError(
        std::string("--fleet: ").append(options.fleet_file).append(" has no agents"));
}

void check_robots(MissiondOptions& options) {
  const auto& agents = options.fleet.agents;
  if (options.robots.empty()) {
    for (const auto& agent : agents) options.robots.push_back(agent.id);
    return;
  }
  for (const std::string& robot : options.robots) {
    if (std::none_of(agents.begin(), agents.end(),
                     [&](const scenario::Scenario::Agent& agent) { return agent.id == robot; }))
      throw base::UsageError(std::string("--robots: '")
                                 .append(robot)
                                 .append("' is not a robot of ")
                                 .append(options.fleet_file));
  }
}

void check_region(MissiondOptions& options, const Flags& flags) {
  if (options.goal_disc) {
    if (flags.region) throw base::UsageError("--goal-disc: give --region or --goal-disc, not both");
    if (options.mode == MissionMode::follow)
      throw base::UsageError("--goal-disc: not with --mode follow (its goals are the slots)");
    const auto region = disc_region(*options.goal_disc, flags.disc_centre->z(), options.fleet);
    if (!region)
      throw base::UsageError(
          "--goal-disc: the disc does not lie inside the fleet's workspace shrunk by the robot "
          "radius (the only goals the server accepts)");
    options.region = *region;
    return;
  }
  if (!flags.region) {
    options.region = default_region(options.fleet);
    return;
  }
  const auto clipped = clip_region(*flags.region, options.fleet);
  if (!clipped)
    throw base::UsageError(
        "--region: does not overlap the fleet's workspace shrunk by the robot radius (the only "
        "goals the server accepts)");
  options.region = *clipped;
}

// The formation must fit: its slots 2r + margin apart, the circle inside the region.
void check_follow(const MissiondOptions& options) {
  if (options.mode != MissionMode::follow) {
    if (!options.target.empty()) throw base::UsageError("--target: only with --mode follow");
    return;
  }
  const double count = static_cast<double>(options.robots.size());
  const double spacing = 2 * options.fleet.agent_radius + 0.1;
  if (count > 1 && 2 * options.follow_radius * std::sin(std::numbers::pi / count) < spacing)
    throw base::UsageError(std::string("--follow-radius: too small for ")
                               .append(std::to_string(options.robots.size()))
                               .append(" robots (neighbouring slots closer than 2r + 0.1 m)"));
  const Vec3 extent = options.region.extent();
  if (2 * options.follow_radius > std::min(extent.x(), extent.y()))
    throw base::UsageError("--follow-radius: the formation circle does not fit in the region");
}

void check_writable(const std::optional<std::string>& file) {
  if (file && !std::ofstream(*file, std::ios::app))
    throw base::UsageError(std::string("--summary-out: cannot write '").append(*file).append("'"));
}

}  // namespace

std::optional<MissiondOptions> parse_missiond_options(int argc, const char* const* argv) {
  MissiondOptions options;
  Flags flags;
  base::CommandLine cli(kMissiondUsage);
  add_connection_flags(cli, options, flags);
  add_mission_flags(cli, options, flags);
  add_run_flags(cli, options);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (!flags.server_given) throw base::UsageError("--server: missing (HOST:PORT of lf-server)");
  read_fleet(options);
  check_robots(options);
  check_region(options, flags);
  check_follow(options);
  check_writable(options.summary_file);
  return options;
}

}  // namespace lf::missions
