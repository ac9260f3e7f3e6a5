#include "control_agents/tools/agent_options.hpp"

#include <algorithm>
#include <exception>

#include "base/command_line.hpp"
#include "fleet_api/domain_flags.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::control {
namespace {

constexpr double kCrazyflieMass = 0.034;      // kg, sim_fleet's default nominal mass
constexpr double kCrazyflieDrag = 0.01;       // N/(m/s), sim_fleet's default linear drag
constexpr double kCatchUpSpeedFactor = 1.25;  // the robots' top speed over the plans'

fleet::RobotKind kind_named(const base::FlagValue& value) {
  if (value.text == "multirotor") return fleet::RobotKind::multirotor;
  if (value.text == "ground") return fleet::RobotKind::ground;
  value.fail(std::string("expected multirotor or ground, got '").append(value.text).append("'"));
}

std::shared_ptr<const scenario::Scenario> read_fleet(const base::FlagValue& value) {
  auto instance = std::make_shared<scenario::Scenario>();
  try {
    *instance = scenario::read_scenario_file(value.text);
  } catch (const std::exception& error) {
    value.fail(error.what());
  }
  if (instance->agents.empty()) value.fail("the instance has no agents");
  return instance;
}

// The instance's agents, each of its own kind, radius and top speed (a mixed fleet's differ):
// unset, ground robots when its workspace is planar, else multirotors, of its agent_radius and
// travel_distance per step. The top speed is a little above the plans', so that a robot can make
// up a small lag but never races far beyond what the planner flies.
std::vector<TeamRobot> robots_of_instance(const scenario::Scenario& instance) {
  const fleet::RobotKind kind =
      instance.workspace.planar() ? fleet::RobotKind::ground : fleet::RobotKind::multirotor;
  std::vector<TeamRobot> robots;
  for (const scenario::Scenario::Agent& agent : instance.agents) {
    TeamRobot robot{agent.id, agent.kind.value_or(kind)};
    robot.radius = agent.radius.value_or(instance.agent_radius);
    if (agent.max_speed)
      robot.max_speed = kCatchUpSpeedFactor * *agent.max_speed;
    else if (instance.step_duration > 0)
      robot.max_speed = kCatchUpSpeedFactor * instance.travel_distance / instance.step_duration;
    robots.push_back(std::move(robot));
  }
  return robots;
}

// Every setting given on the command line, before it is applied to the parameters.
struct Settings {
  std::vector<std::string> ids;
  std::optional<fleet::RobotKind> kind;
  std::shared_ptr<const scenario::Scenario> fleet;
  std::optional<double> radius;
  std::optional<double> person_acceleration;
  bool safety_filter = true;
  bool people_turn_at_once = true;
  std::optional<double> mass;
  std::optional<double> position_weight;
  std::optional<double> height_weight;
  std::optional<double> observer_bandwidth;
};

void add_flags(base::CommandLine& cli, AgentNodeOptions& options, Settings& settings) {
  dds::add_domain_flags(cli, options.domain);
  cli.value("--robots", [&](const base::FlagValue& v) { settings.ids = v.list(); });
  cli.value("--kind", [&](const base::FlagValue& v) { settings.kind = kind_named(v); });
  cli.value("--fleet", [&](const base::FlagValue& v) { settings.fleet = read_fleet(v); });
  cli.value("--radius", [&](const base::FlagValue& v) {
    settings.radius = v.positive();
    if (*settings.radius > 10) v.fail("at most 10 m");
  });
  cli.on_switch("--no-safety-filter", [&] { settings.safety_filter = false; });
  cli.on_switch("--people-turn-gradually", [&] { settings.people_turn_at_once = false; });
  cli.value("--person-acceleration", [&](const base::FlagValue& v) {
    settings.person_acceleration = v.non_negative();
    if (*settings.person_acceleration > 100) v.fail("at most 100 m/s^2");
  });
  cli.value("--server-timeout-s", [&](const base::FlagValue& v) {
    options.team.server_timeout = v.positive();
    if (options.team.server_timeout > 3600) v.fail("at most 3600 s");
  });
  cli.value("--land-after-s", [&](const base::FlagValue& v) {
    const double s = v.non_negative();
    if (s > 86400) v.fail("at most 86400 s");
    options.multirotor.failsafe.land_after = s;
  });
  cli.value("--rate-hz", [&](const base::FlagValue& v) {
    options.rate_hz = v.positive();
    if (options.rate_hz > 1000) v.fail("at most 1000 Hz");
  });
  cli.on_switch("--lockstep", [&] { options.lockstep = true; });
  cli.value("--duration-s", [&](const base::FlagValue& v) { options.duration_s = v.positive(); });
  cli.value("--mass", [&](const base::FlagValue& v) { settings.mass = v.positive(); });
  cli.value("--position-weight",
            [&](const base::FlagValue& v) { settings.position_weight = v.positive(); });
  cli.value("--height-weight",
            [&](const base::FlagValue& v) { settings.height_weight = v.positive(); });
  cli.value("--observer-bandwidth",
            [&](const base::FlagValue& v) { settings.observer_bandwidth = v.positive(); });
  cli.value("--state-rate-hz",
            [&](const base::FlagValue& v) { options.team.state_rate_hz = v.positive(); });
  cli.on_switch("--quiet", [&] { options.quiet = true; });
}

std::vector<TeamRobot> chosen_robots(const Settings& settings) {
  if (settings.fleet) {
    if (settings.kind) throw base::UsageError("--kind: the kinds come from --fleet's instance");
    if (settings.radius)
      throw base::UsageError("--radius: the radius comes from --fleet's instance");
    std::vector<TeamRobot> fleet = robots_of_instance(*settings.fleet);
    if (settings.ids.empty()) return fleet;
    // Some of the fleet's robots (an agent on board, or one per group), with the fleet's world.
    std::vector<TeamRobot> chosen;
    for (const std::string& id : settings.ids) {
      const auto found = std::find_if(fleet.begin(), fleet.end(),
                                      [&](const TeamRobot& robot) { return robot.id == id; });
      if (found == fleet.end())
        throw base::UsageError(
            std::string("--robots: '").append(id).append("' is not in --fleet's instance"));
      chosen.push_back(*found);
    }
    return chosen;
  }
  if (settings.ids.empty()) throw base::UsageError("--robots or --fleet: one of them is required");
  std::vector<TeamRobot> robots;
  for (const std::string& id : settings.ids) {
    if (id.size() > 32)
      throw base::UsageError(
          std::string("--robots: id '").append(id).append("' is longer than 32 characters"));
    robots.push_back({id, settings.kind.value_or(fleet::RobotKind::multirotor)});
  }
  return robots;
}

void apply(const Settings& settings, AgentParameters& parameters, double rate_hz) {
  parameters.loop_rate_hz = rate_hz;
  if (settings.mass) parameters.mass = *settings.mass;
  if (settings.position_weight) parameters.q(0, 0) = parameters.q(1, 1) = *settings.position_weight;
  if (settings.height_weight) parameters.q(2, 2) = *settings.height_weight;
  if (settings.observer_bandwidth) parameters.disturbance.bandwidth = *settings.observer_bandwidth;
  // With --fleet, each robot's own radius and top speed are its TeamRobot's (robots_of_instance).
  if (settings.fleet) parameters.radius = settings.fleet->agent_radius;
  if (settings.radius) parameters.radius = *settings.radius;
  if (settings.person_acceleration)
    parameters.safety.person_acceleration = *settings.person_acceleration;
  parameters.safety.enabled = settings.safety_filter;
  parameters.safety.person_turns_at_once = settings.people_turn_at_once;
}

}  // namespace

// Tuned on examples/arena16.json and examples/planar8.json in lf-sim (docs/fleet-sim.md): the
// library's defaults are soft for the simulated Crazyflie and for the ground robots' acceleration
// limit. A multirotor flies against the simulated Crazyflie's linear drag, as a real one's rotor
// drag would be identified; the disturbance observer learns the rest (wind, mass errors). No
// minimum blend of plan switches: lf-server commits each new plan to the current one until it takes
// over, so consecutive plans agree where the robots are, and a fixed blend only delays the new
// plan's turns (docs/fleet-sim.md).
AgentParameters default_tool_parameters(fleet::RobotKind kind) {
  AgentParameters parameters;
  parameters.kind = kind;
  parameters.mass = kCrazyflieMass;
  if (kind == fleet::RobotKind::multirotor) {
    parameters.drag_linear = kCrazyflieDrag;
    parameters.reference.switch_blend_time = 0;
    parameters.q(0, 0) = parameters.q(1, 1) = 20;
    parameters.q(2, 2) = 20;
    parameters.disturbance.bandwidth = 3;
  } else {
    parameters.reference.switch_blend_time = 0;
    parameters.q(0, 0) = parameters.q(1, 1) = 5;
    parameters.safety = ground_safety_options();
  }
  return parameters;
}

std::optional<AgentNodeOptions> parse_agent_options(int argc, const char* const* argv) {
  AgentNodeOptions options;
  options.multirotor = default_tool_parameters(fleet::RobotKind::multirotor);
  options.ground = default_tool_parameters(fleet::RobotKind::ground);
  Settings settings;
  base::CommandLine cli(kAgentUsage);
  add_flags(cli, options, settings);
  if (!cli.parse(argc, argv)) return std::nullopt;
  options.robots = chosen_robots(settings);
  options.world = settings.fleet;
  apply(settings, options.multirotor, options.rate_hz);
  apply(settings, options.ground, options.rate_hz);
  for (const AgentParameters* parameters : {&options.multirotor, &options.ground}) {
    if (const std::string problem = parameter_problem(*parameters); !problem.empty()) {
      throw base::UsageError(std::string("controller parameters: ").append(problem));
    }
  }
  return options;
}

}  // namespace lf::control
