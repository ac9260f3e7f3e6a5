// lf-bench-fleet's command line: the launch (the launcher's flags: fleet, pedestrians, goal mode,
// rate, duration, ports, outputs, live board), the benchmark's own (a generated arena, lf-sim's
// faults, lf-server's margins) or the combination of finished runs into one results table and plot.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/fleet_faults.hpp"
#include "launcher/launch_options.hpp"

namespace lf::bench {

inline constexpr const char* kFleetBenchUsage =
    "usage: lf-bench-fleet [--fleet FILE | --robots N] [--pedestrians P] [--pedestrian-accel A]\n"
    "                      [--pedestrian-speed V] [--pose-latency-ms MS] [--pose-loss F]\n"
    "                      [--lose-tracking ROBOT:FROM_S[:UNTIL_S] ...]\n"
    "                      [--mode async|sync|follow] [--pedestrian-file FILE] [--target ID]\n"
    "                      [--follow-radius R] [--follow-settle-s S]\n"
    "                      [--rate-hz R] [--duration-s S] [--seed N] [--domain D] [--port P]\n"
    "                      [--out DIR] [--db FILE] [--live] [--quiet] [--logs] "
    "[--record-problems]\n"
    "                      [--robot-margin M] [--commit-ahead S] [--server-flag FLAG=VALUE ...]\n"
    "                      [--agent-flag FLAG[=VALUE] ...] [--sim-flag FLAG=VALUE ...]\n"
    "                      [--missiond-flag FLAG=VALUE ...]\n"
    "       lf-bench-fleet --combine NAME=DIR [--combine NAME=DIR ...] [--out-md FILE]\n"
    "                      [--out-json FILE] [--out-svg FILE] [--out-tracking-svg FILE]\n"
    "  launches lf-server, lf-agent, lf-sim (real time) and lf-missiond as lf-fleet does and "
    "measures\n  the loop\n"
    "  --fleet        instance file of the fleet (default examples/arena16.json)\n"
    "  --robots       instead: a generated arena (6 x 6 x 2 m, 5 poles) with N multirotors\n"
    "  --write-fleet FILE  only write the --robots arena (for --seed) to FILE, as a fleet file\n"
    "  --pedestrians  people lf-sim walks through the arena and reports to the server (default 4)\n"
    "  --pedestrian-accel A  m/s^2 they slow down to turn and speed up at (default 1.5; 0: they\n"
    "                 turn back at full speed at once, which people cannot)\n"
    "  --pedestrian-speed V  m/s the people walk at (lf-sim's default 0.8)\n"
    "  --pose-latency-ms MS  motion-capture latency (lf-sim --latency-ms; its default 10)\n"
    "  --pose-loss F  share of pose samples lf-sim drops, each on its own, 0 <= F < 1 (default 0)\n"
    "  --lose-tracking ROBOT:FROM_S[:UNTIL_S]  lf-sim loses the robot's motion capture from "
    "FROM_S\n"
    "                 to UNTIL_S (or the end), seconds since lf-sim started, which is before\n"
    "                 the measuring window opens (report.json: sim_started_before_window_s)\n"
    "  --mode         lifelong goals: async (each robot on its own), sync (in rounds) or follow\n"
    "                 (a formation around a moving target); default async\n"
    "  --pedestrian-file FILE  scripted people or moving obstacles (lf-sim --pedestrians FILE,\n"
    "                 docs/fleet-sim.md), reported to the server as the random ones are\n"
    "  --target ID    follow: the obstacle of --pedestrian-file the robots follow (lf-missiond\n"
    "                 --target); the report measures each robot against its slot round it\n"
    "  --follow-radius R  follow: the formation's radius (lf-missiond's default 1.0 m)\n"
    "  --follow-settle-s S  follow: seconds after the window opens before the slots are\n"
    "                 measured (default 10): the time to get into formation\n"
    "  --rate-hz      the server's replanning rate (default 10)\n"
    "  --duration-s   measured run time after the robots appear (default 600; 0: until Ctrl-C)\n"
    "  --seed         seeds lf-missiond, lf-sim and a generated arena (default 1)\n"
    "  --domain       DDS domain id (default 42); --port: the server's TCP port (default 7742)\n"
    "  --out          output directory (default out/bench-fleet): report.json, report.md,\n"
    "                 plot.svg, recording.json, the processes' logs\n"
    "  --db           the server's SQLite history (default DIR/missions.db, replaced each run)\n"
    "  --live         a status board refreshed in place; default a progress line every 10 s\n"
    "  --quiet        no progress, only errors and the final summary\n"
    "  --logs         follow the processes' logs (under the board with --live)\n"
    "  --robot-margin M  lf-server --robot-margin: metres added to the fleet's radius for "
    "planning\n"
    "  --commit-ahead S  lf-server --commit-ahead: seconds a new plan keeps the current one\n"
    "                 after the planner's deadline\n"
    "  --server-flag FLAG=VALUE  passes FLAG VALUE on to lf-server (repeatable), e.g.\n"
    "                 --server-flag --moving-margin=0.1 (lf-server --help lists its flags)\n"
    "  --agent-flag FLAG[=VALUE]  passes FLAG (and VALUE) on to lf-agent (repeatable)\n"
    "  --sim-flag FLAG=VALUE, --missiond-flag FLAG=VALUE  the same for lf-sim and lf-missiond,\n"
    "                 e.g. --missiond-flag --goal-disc=3,3,1,2\n"
    "  --record-problems  the server writes each replan that does not end solved to\n"
    "                 DIR/problems/problem-<plan id>.json (lf-server --record-problems)\n"
    "  --combine      a finished run's DIR/report.json under NAME: one row each in --out-md\n"
    "                 and --out-json, and the sync/async scatter of time waited against distance\n"
    "                 of every run with per-goal records in --out-svg, and the tracking error\n"
    "                 distributions of every run in --out-tracking-svg\n"
    "exit: 0 run completed (targets missed or not), 2 bad usage, 3 a process failed";

struct FleetBenchOptions {
  // What the launcher starts and shows; the parser sets the benchmark's defaults (4 people,
  // 600 s, out/bench-fleet).
  launcher::LaunchOptions launch;
  std::optional<int> robots;  // generate an arena of this many multirotors (no --fleet then)
  std::string write_fleet;    // set: write the --robots arena to this file and run nothing
  SimFaults sim_faults;       // what lf-sim injects besides (none by default)
  bool record_problems = false;
  std::optional<double> robot_margin;    // none: the server's default
  std::optional<double> commit_ahead_s;  // none: the server's default
  // Follow mode: the obstacle followed and measured against (lf-missiond --target; empty:
  // none), the formation's radius (none: lf-missiond's default) and the time to get into it.
  std::string target;
  std::optional<double> follow_radius;
  double follow_settle_s = 10;
  std::vector<std::string> arguments;  // the command line, for the report

  // Combine mode: (name, run directory) pairs and the outputs.
  std::vector<std::pair<std::string, std::string>> combine;
  std::string out_md, out_json, out_svg, out_tracking_svg;
};

// Nothing for --help; throws base::UsageError naming the flag for bad input.
std::optional<FleetBenchOptions> parse_fleet_bench_options(int argc, const char* const* argv);

}  // namespace lf::bench
