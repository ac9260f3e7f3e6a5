// One run of the fleet load test over the launcher: the benchmark's fleet (a file, or a generated
// arena for --robots), its lf-sim faults and recording, its lf-server flags and its lf-missiond
// target as the launch's arguments; the launcher starts, shows and stops the processes.
#include "bench/fleet_bench_run.hpp"

#include <filesystem>
#include <stdexcept>

#include "bench/arena_instances.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::bench {
namespace {

namespace fs = std::filesystem;

// Inserts `arguments` before the ones given on the command line (--server-flag, --sim-flag,
// --missiond-flag), which come last and so may repeat them.
void put_first(std::vector<std::string>& launch_arguments,
               const std::vector<std::string>& arguments) {
  launch_arguments.insert(launch_arguments.begin(), arguments.begin(), arguments.end());
}

// The benchmark's flags as the programs' arguments: lf-server's margins and problems, lf-sim's
// recording and faults, lf-missiond's target and formation radius.
launcher::LaunchOptions launch_options(const FleetBenchOptions& options, const fs::path& out_dir) {
  launcher::LaunchOptions launch = options.launch;
  std::vector<std::string> server;
  if (options.robot_margin)
    server.insert(server.end(), {"--robot-margin", std::to_string(*options.robot_margin)});
  if (options.commit_ahead_s)
    server.insert(server.end(), {"--commit-ahead", std::to_string(*options.commit_ahead_s)});
  put_first(launch.server_arguments, server);
  if (options.record_problems)
    launch.server_arguments.insert(launch.server_arguments.end(),
                                   {"--record-problems", (out_dir / "problems").string()});
  std::vector<std::string> sim = {"--record", (out_dir / "recording.json").string()};
  const std::vector<std::string> faults = sim_fault_arguments(options.sim_faults);
  sim.insert(sim.end(), faults.begin(), faults.end());
  put_first(launch.sim_arguments, sim);
  std::vector<std::string> missiond;
  if (!options.target.empty()) missiond.insert(missiond.end(), {"--target", options.target});
  if (options.follow_radius)
    missiond.insert(missiond.end(), {"--follow-radius", std::to_string(*options.follow_radius)});
  put_first(launch.missiond_arguments, missiond);
  return launch;
}

}  // namespace

FleetRunSetup prepare_fleet_run(const FleetBenchOptions& options) {
  FleetRunSetup setup;
  setup.options = options;
  const fs::path out_dir = fs::absolute(options.launch.out_dir);
  fs::create_directories(out_dir);
  launcher::LaunchOptions launch = launch_options(options, out_dir);
  if (options.robots) {
    launch.fleet_file = (out_dir / "fleet.json").string();
    ArenaSpec arena;
    arena.agents = *options.robots;
    planner::write_instance_file(generate_fleet_arena(arena, launch.seed), launch.fleet_file);
  }
  fs::remove(out_dir / "recording.json");
  setup.launch = launcher::prepare_fleet_launch(launch, "lf-bench-fleet");
  check_sim_fault_robots(options.sim_faults, setup.launch.fleet);
  return setup;
}

FleetRunResult run_fleet(const FleetRunSetup& setup, base::StopSignals& stop,
                         std::ostream& display) {
  return launcher::run_fleet_launch(setup.launch, stop, display);
}

}  // namespace lf::bench
