// lf-fleet: starts the whole LF fleet (lf-server, lf-agent, lf-sim and lf-missiond) as real
// processes, shows its live board or progress and the logs, and on Ctrl-C (or after
// --duration-s) stops it in order with a short summary (launcher/README.md).
// Exit: 0 every process stopped cleanly, 2 bad usage, 3 a process failed or did not stop cleanly.
#include <iostream>
#include <string>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "launcher/fleet_launch.hpp"
#include "launcher/launch_summary.hpp"

namespace {

using namespace lf::launcher;

constexpr const char* kTool = "lf-fleet";

constexpr const char* kUsage =
    "usage: lf-fleet [--fleet FILE] [--pedestrians P] [--pedestrian-accel A]\n"
    "                [--pedestrian-file FILE] [--mode async|sync|follow] [--rate-hz R]\n"
    "                [--duration-s S] [--seed N] [--domain D] [--dds-network FILE] [--port P]\n"
    "                [--out DIR] [--db FILE]\n"
    "                [--live] [--quiet] [--logs] [--server-flag FLAG=VALUE ...]\n"
    "                [--agent-flag FLAG[=VALUE] ...] [--sim-flag FLAG=VALUE ...]\n"
    "                [--missiond-flag FLAG=VALUE ...]\n"
    "  starts lf-server, lf-agent, lf-sim (real time) and lf-missiond and runs the fleet until\n"
    "  Ctrl-C (or --duration-s), then stops them in order: lf-missiond, lf-sim, lf-agent, "
    "lf-server\n"
    "  --fleet        instance file of the fleet (default examples/arena16.json)\n"
    "  --pedestrians  people lf-sim walks through the arena and reports to the server (default 0)\n"
    "  --pedestrian-accel A  m/s^2 they slow down to turn and speed up at (default 1.5)\n"
    "  --pedestrian-file FILE  scripted people or moving obstacles (lf-sim --pedestrians FILE,\n"
    "                 docs/fleet-sim.md), reported to the server as the random ones are\n"
    "  --mode         lf-missiond's lifelong goals: async (each robot on its own), sync (in\n"
    "                 rounds) or follow (a formation around a moving target); default async\n"
    "  --rate-hz      the server's replanning rate (default 10)\n"
    "  --duration-s   how long to run once every robot is up (default 0: until Ctrl-C)\n"
    "  --seed         seeds lf-missiond and lf-sim (default 1)\n"
    "  --domain       DDS domain id (default 42); --port: the server's TCP port (default 7742)\n"
    "  --dds-network FILE  the DDS network every process gets (docs/deployment.md); default\n"
    "                 CYCLONEDDS_URI when set, else loopback\n"
    "  --out          the processes' logs and summaries (default out/fleet)\n"
    "  --db           the server's SQLite history (default DIR/missions.db, replaced each run)\n"
    "  --live         a status board redrawn in place; default a progress line every 10 s\n"
    "  --quiet        no progress, only errors and the summary\n"
    "  --logs         follow the logs (under the board with --live) and print each log's last\n"
    "                 lines on stop\n"
    "  --server-flag FLAG=VALUE  passes FLAG VALUE on to lf-server (repeatable)\n"
    "  --agent-flag FLAG[=VALUE]  passes FLAG (and VALUE) on to lf-agent (repeatable)\n"
    "  --sim-flag FLAG=VALUE, --missiond-flag FLAG=VALUE  the same for lf-sim and lf-missiond,\n"
    "                 e.g. --missiond-flag --target=walker (lf-missiond --help)\n"
    "exit: 0 every process stopped cleanly, 2 bad usage, 3 a process failed or did not stop "
    "cleanly";

std::optional<LaunchOptions> parse_options(int argc, const char* const* argv) {
  LaunchOptions options;
  lf::base::CommandLine cli(kUsage);
  add_launch_flags(cli, options);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (options.fleet_file.empty()) options.fleet_file = default_fleet_file(LF_SOURCE_DIR);
  check_launch_options(options);
  return options;
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<LaunchOptions>(kTool, kUsage,
                                                         [&] { return parse_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  const LaunchOptions& options = std::get<LaunchOptions>(parsed);
  const FleetLaunch launch = prepare_fleet_launch(options, kTool);
  const LaunchResult result = run_fleet_launch(launch, stop, options.live ? std::cout : std::cerr);
  std::cout << launch_summary_text(launch, result) << std::flush;
  if (!result.completed()) {
    lf::base::report_line(kTool, result.failure);
    return lf::base::kToolFailure;
  }
  if (!result.stopped_cleanly()) {
    lf::base::report_line(kTool, "not every process stopped cleanly (see above)");
    return lf::base::kToolFailure;
  }
  return lf::base::kToolDone;
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main(kTool, [&] { return run(argc, argv); });
}
