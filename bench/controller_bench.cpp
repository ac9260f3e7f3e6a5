// lf-bench-controller: the cost of one control-agent step per robot (pose update plus
// ControlAgent::step) for a fleet of point-mass robots following plans, as median and p99
// nanoseconds over several repetitions, without the safety filter and with it (the scene of 15
// neighbours, 4 people and the walls built and filtered every step); the targets are at most
// 2 us and 5 us per robot.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "base/command_line.hpp"
#include "bench/bench_env.hpp"
#include "bench/bench_flag_values.hpp"
#include "bench/markdown_table.hpp"
#include "control_agents/control_agent.hpp"
#include "control_agents/flatness_map.hpp"
#include "control_agents/safety_scene.hpp"

namespace lf::bench {
namespace {

using Clock = std::chrono::steady_clock;
using fleet::TimeNs;

constexpr double kTargetNs = 2000;
constexpr double kFilteredTargetNs = 5000;
constexpr int kNeighbours = 15;
constexpr int kPeople = 4;
constexpr double kReplanPeriod = 2.0;  // s between new plans for each robot (not timed)
constexpr int kWarmupIterations = 100;

struct ControllerBenchOptions {
  int robots = 64;
  int iterations = 3000;  // control steps per repetition
  int repetitions = 5;
  double rate_hz = 100;
  std::string kind = "both";  // multirotor, ground or both
  std::string out_md;
};

constexpr const char* kUsage =
    "usage: lf-bench-controller [--robots N] [--iterations I] [--repetitions R] [--rate HZ]\n"
    "                           [--kind multirotor|ground|both] [--out-md FILE]\n"
    "  Times on_pose + step of every robot's ControlAgent, I steps per repetition after a\n"
    "  warm-up, and prints median and p99 ns per robot and step; exit status 2 on usage errors.";

// Nothing for --help; throws base::UsageError naming the flag.
std::optional<ControllerBenchOptions> parse_options(int argc, const char* const* argv) {
  ControllerBenchOptions options;
  base::CommandLine cli(kUsage);
  const auto positive_int_flag = [&cli](const char* flag, int& target) {
    cli.value(flag, [&target, problem = std::string(flag).append(" needs a positive integer")](
                        const base::FlagValue& v) { target = positive_int(v, problem); });
  };
  positive_int_flag("--robots", options.robots);
  positive_int_flag("--iterations", options.iterations);
  positive_int_flag("--repetitions", options.repetitions);
  cli.value("--rate", [&](const base::FlagValue& v) {
    options.rate_hz = positive_number(v, "--rate needs (0, 1000]");
    if (options.rate_hz > 1000) throw base::UsageError("--rate needs (0, 1000]");
  });
  cli.value("--kind", [&](const base::FlagValue& v) {
    if (v.text != "multirotor" && v.text != "ground" && v.text != "both")
      throw base::UsageError("--kind must be multirotor, ground or both");
    options.kind = v.text;
  });
  cli.value("--out-md", [&](const base::FlagValue& v) { options.out_md = v.text; });
  if (!cli.parse(argc, argv)) return std::nullopt;
  return options;
}

// The robot under control: multirotor a = (T/m) R e_z - g e_z, or an ideal ground robot.
struct PointMass {
  fleet::RobotKind kind;
  double mass;
  Eigen::Vector3d position;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0;

  void apply(const fleet::Command& command, double dt) {
    if (kind == fleet::RobotKind::ground) {
      velocity << command.velocity.velocity, 0;
      yaw += command.velocity.yaw_rate * dt;
    } else {
      velocity += control::acceleration_from_attitude(command.attitude, yaw, mass) * dt;
      yaw += command.attitude.yaw_rate * dt;
    }
    position += velocity * dt;
  }
};

struct FleetUnderTest {
  std::vector<std::string> names;
  std::vector<control::ControlAgent> agents;
  std::vector<PointMass> robots;
  std::vector<std::uint64_t> plan_ids;
};

FleetUnderTest make_fleet(fleet::RobotKind kind, int count, double rate_hz, bool filtered) {
  control::AgentParameters parameters;
  parameters.kind = kind;
  parameters.loop_rate_hz = rate_hz;
  if (kind == fleet::RobotKind::ground) parameters.safety = control::ground_safety_options();
  parameters.safety.enabled = filtered;
  FleetUnderTest fleet_under_test;
  for (int i = 0; i < count; ++i) {
    const std::string name = std::string("r").append(std::to_string(i));
    fleet_under_test.names.push_back(name);
    fleet_under_test.agents.emplace_back(name, parameters);
    const double height = kind == fleet::RobotKind::ground ? 0 : 1;
    fleet_under_test.robots.push_back(
        {kind, parameters.mass, Eigen::Vector3d(0.5 * (i % 8), 0.5 * (i / 8), height)});
    fleet_under_test.plan_ids.push_back(0);
  }
  return fleet_under_test;
}

// A straight plan from where the robot is to a random point within 1 m, 0.2 s per step.
fleet::PlanMessage random_plan(const std::string& robot, std::uint64_t id, TimeNs t0,
                               const PointMass& from, std::mt19937& random) {
  std::uniform_real_distribution<double> offset(-1, 1);
  Eigen::Vector3d goal = from.position + Eigen::Vector3d(offset(random), offset(random), 0);
  if (from.kind == fleet::RobotKind::multirotor) goal.z() = 1 + 0.3 * offset(random);
  fleet::PlanMessage plan{robot, id, t0, 0.2, {}};
  for (int k = 0; k <= 8; ++k)
    plan.waypoints.push_back(from.position + (goal - from.position) * k / 8.0);
  return plan;
}

fleet::Pose measure(const std::string& robot, const PointMass& plant, TimeNs stamp,
                    std::mt19937& random) {
  std::normal_distribution<double> noise(0, 0.001);
  return {robot, stamp,
          plant.position + Eigen::Vector3d(noise(random), noise(random), noise(random)),
          Eigen::Quaterniond(Eigen::AngleAxisd(plant.yaw, Eigen::Vector3d::UnitZ()))};
}

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double fraction) {
  const auto rank =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

// What robot i's filter sees: its kNeighbours nearest robots, kPeople people walking past within
// 2 m of it at 1.2 m/s, and the walls of the 4 x 4 m square the fleet stands in (not timed).
struct Surroundings {
  std::vector<control::NeighbourState> neighbours;
  std::vector<fleet::ObstacleState> people;
  std::vector<control::SafetyObject> walls;
};

void surroundings_of(const FleetUnderTest& f, std::size_t i, TimeNs now, std::mt19937& random,
                     Surroundings& out) {
  const Eigen::Vector3d& p = f.robots[i].position;
  std::vector<std::size_t> order;
  for (std::size_t j = 0; j < f.robots.size(); ++j)
    if (j != i) order.push_back(j);
  const std::size_t count = std::min<std::size_t>(kNeighbours, order.size());
  std::partial_sort(
      order.begin(), order.begin() + count, order.end(), [&](std::size_t a, std::size_t b) {
        return (f.robots[a].position - p).squaredNorm() < (f.robots[b].position - p).squaredNorm();
      });
  out.neighbours.clear();
  for (std::size_t k = 0; k < count; ++k) {
    const PointMass& other = f.robots[order[k]];
    out.neighbours.push_back({f.names[order[k]], now, other.position, other.velocity, 0.2, 0, 4});
  }
  std::uniform_real_distribution<double> around(-2, 2), heading(0, 2 * 3.14159265358979);
  out.people.clear();
  for (int k = 0; k < kPeople; ++k) {
    fleet::ObstacleState person;
    person.id = std::string("person").append(std::to_string(k));
    person.shape = fleet::ObstacleShape::cylinder;
    person.stamp = now - 50'000'000;
    person.center = p + Eigen::Vector3d(around(random), around(random), 0);
    const double angle = heading(random);
    person.velocity = Eigen::Vector3d(1.2 * std::cos(angle), 1.2 * std::sin(angle), 0);
    person.radius = 0.25;
    person.z_max = 1.8;
    out.people.push_back(person);
  }
  out.walls.clear();
  for (const Eigen::Vector3d& wall :
       {Eigen::Vector3d(-0.5, p.y(), p.z()), Eigen::Vector3d(3.5, p.y(), p.z()),
        Eigen::Vector3d(p.x(), -0.5, p.z()), Eigen::Vector3d(p.x(), 3.5, p.z())})
    out.walls.push_back(
        {control::SafetyObjectKind::surface, wall, Eigen::Vector3d::Zero(), 0.2, 0, true});
}

struct Row {
  std::string kind;
  bool filtered = false;
  std::string repetition;  // "1".."R" or "all"
  int robots = 0;
  std::size_t samples = 0;
  double median_ns = 0;
  double p99_ns = 0;
};

Row summarise(const std::string& kind, bool filtered, const std::string& repetition, int robots,
              std::vector<double> durations_ns) {
  std::sort(durations_ns.begin(), durations_ns.end());
  return {kind,
          filtered,
          repetition,
          robots,
          durations_ns.size(),
          percentile(durations_ns, 0.5),
          percentile(durations_ns, 0.99)};
}

// One repetition: iterations lock-step control periods; only on_pose + step are timed, and with
// the filter the scene's build.
std::vector<double> run_repetition(fleet::RobotKind kind, bool filtered,
                                   const ControllerBenchOptions& command, unsigned seed) {
  FleetUnderTest fleet_under_test = make_fleet(kind, command.robots, command.rate_hz, filtered);
  control::SafetyScene scene;
  Surroundings around;
  std::mt19937 random(seed);
  const TimeNs period = fleet::nanoseconds(1 / command.rate_hz);
  const int replan_every =
      std::max(1, static_cast<int>(std::lround(kReplanPeriod * command.rate_hz)));
  std::vector<double> durations_ns;
  durations_ns.reserve(static_cast<std::size_t>(command.iterations) * command.robots);
  TimeNs now = 1'000'000'000;
  for (int iteration = -kWarmupIterations; iteration < command.iterations; ++iteration) {
    for (std::size_t i = 0; i < fleet_under_test.agents.size(); ++i) {
      control::ControlAgent& agent = fleet_under_test.agents[i];
      PointMass& plant = fleet_under_test.robots[i];
      if ((iteration + kWarmupIterations) % replan_every == static_cast<int>(i) % replan_every)
        agent.on_plan(random_plan(fleet_under_test.names[i], ++fleet_under_test.plan_ids[i], now,
                                  plant, random));
      const fleet::Pose pose = measure(fleet_under_test.names[i], plant, now, random);
      if (filtered) surroundings_of(fleet_under_test, i, now, random, around);
      const Clock::time_point start = Clock::now();
      agent.on_pose(pose);
      std::span<const control::SafetyObject> objects;
      if (filtered)
        objects = scene.build(fleet_under_test.names[i], pose.position, 0.2, now, around.neighbours,
                              around.people, around.walls);
      const fleet::Command output = agent.step(now, objects);
      const Clock::time_point stop = Clock::now();
      if (iteration >= 0)
        durations_ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
      plant.apply(output, fleet::seconds(period));
    }
    now += period;
  }
  return durations_ns;
}

// The cost of the two clock reads alone, to read the table against.
double clock_overhead_ns() {
  std::vector<double> durations(100000);
  for (double& duration : durations) {
    const Clock::time_point start = Clock::now();
    const Clock::time_point stop = Clock::now();
    duration = std::chrono::duration<double, std::nano>(stop - start).count();
  }
  std::sort(durations.begin(), durations.end());
  return percentile(durations, 0.5);
}

std::vector<fleet::RobotKind> selected_kinds(const std::string& kind) {
  if (kind == "multirotor") return {fleet::RobotKind::multirotor};
  if (kind == "ground") return {fleet::RobotKind::ground};
  return {fleet::RobotKind::multirotor, fleet::RobotKind::ground};
}

std::string kind_name(fleet::RobotKind kind) {
  return world::to_string(kind);
}

std::string render_table(const std::vector<Row>& rows) {
  const std::vector<TableColumn<Row>> columns{
      {"kind", [](const Row& r) { return r.kind; }, true},
      {"safety filter",
       [](const Row& r) {
         return std::string(r.filtered ? "on: 15 robots, 4 people, 4 walls" : "off");
       }},
      {"repetition", [](const Row& r) { return r.repetition; }},
      {"robots", [](const Row& r) { return std::to_string(r.robots); }},
      {"steps timed", [](const Row& r) { return std::to_string(r.samples); }},
      {"median ns/robot", [](const Row& r) { return fixed_decimals(r.median_ns, 0); }},
      {"p99 ns/robot", [](const Row& r) { return fixed_decimals(r.p99_ns, 0); }},
      {"target p99", [](const Row& r) { return std::string(r.filtered ? "5 us" : "2 us"); }},
      {"met",
       [](const Row& r) {
         return std::string(r.p99_ns <= (r.filtered ? kFilteredTargetNs : kTargetNs) ? "yes"
                                                                                     : "no");
       }},
  };
  return render_markdown_table(columns, rows);
}

std::string report(const ControllerBenchOptions& command, const std::vector<Row>& rows,
                   double overhead_ns, int argc, char** argv) {
  std::string text = "# LF controller benchmark\n\n";
  text.append("Machine: ").append(machine_description());
  text.append(" | Date (UTC): ").append(utc_timestamp());
  text.append(" | Commit: ").append(git_commit(LF_BENCH_SOURCE_DIR));
  text.append(" | Command: `").append(shell_command(argc, argv)).append("`\n\n");
  text.append(
          "One step per robot = `ControlAgent::on_pose` (Kalman update) + `ControlAgent::step` ")
      .append("(prediction, reference, disturbance observer, LQR, flatness map or velocity ")
      .append("command), single-threaded, ")
      .append(std::to_string(command.robots))
      .append(" robots in lock step at ")
      .append(shortest_number(command.rate_hz))
      .append(" Hz, ")
      .append(std::to_string(command.iterations))
      .append(" steps per repetition after ")
      .append(std::to_string(kWarmupIterations))
      .append(" warm-up steps; a new plan every ")
      .append(shortest_number(kReplanPeriod))
      .append(" s per robot (not timed). With the safety filter on, each step also builds the ")
      .append("scene (`SafetyScene::build`: the robot's 15 nearest robots, 4 people walking ")
      .append("within 2 m of it and 4 walls, chosen untimed) and filters the command through ")
      .append("its barriers. Targets: at most 2 us per robot without the filter, 5 us with.\n\n");
  text.append(render_table(rows));
  text.append(
          "\nPercentiles are nearest-rank over every timed step; \"all\" pools the repetitions. ")
      .append("Times include two steady_clock reads (median ")
      .append(fixed_decimals(overhead_ns, 0))
      .append(" ns together).\n");
  return text;
}

}  // namespace
}  // namespace lf::bench

int main(int argc, char** argv) {
  using namespace lf::bench;
  auto parsed = lf::base::options_or_exit<ControllerBenchOptions>(
      "lf-bench-controller", kUsage, [&] { return parse_options(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const ControllerBenchOptions& command = std::get<ControllerBenchOptions>(parsed);
  std::vector<Row> rows;
  for (const lf::fleet::RobotKind kind : selected_kinds(command.kind)) {
    for (const bool filtered : {false, true}) {
      std::vector<double> pooled;
      for (int repetition = 1; repetition <= command.repetitions; ++repetition) {
        const std::vector<double> durations =
            run_repetition(kind, filtered, command, static_cast<unsigned>(repetition));
        rows.push_back(summarise(kind_name(kind), filtered, std::to_string(repetition),
                                 command.robots, durations));
        pooled.insert(pooled.end(), durations.begin(), durations.end());
        std::cerr << kind_name(kind) << (filtered ? " filtered" : "") << " repetition "
                  << repetition << "/" << command.repetitions << " done\n";
      }
      rows.push_back(
          summarise(kind_name(kind), filtered, "all", command.robots, std::move(pooled)));
    }
  }
  const std::string text = report(command, rows, clock_overhead_ns(), argc, argv);
  std::cout << text;
  if (!command.out_md.empty()) {
    std::ofstream out(command.out_md);
    out << text;
    if (!out) {
      std::cerr << "cannot write " << command.out_md << "\n";
      return 1;
    }
  }
  return 0;
}
