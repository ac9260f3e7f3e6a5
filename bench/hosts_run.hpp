// One run of the benchmark across hosts: a fleet of `robots` on a LAN of network namespaces
// (tests/support/netns_lan.hpp), lf-server on its host, lf-sim (robots and motion capture) on
// another, the agents on `agent_hosts` hosts of their own (one lf-agent per host, for its share
// of the robots), lf-missiond beside the server. It measures each agent host's discovery time, the
// planner and the goals over a window, each host's link counters and each process's CPU, and
// then what every topic carries (bench/topic_monitor.hpp) from a monitor host.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/topic_monitor.hpp"

namespace lf::bench {

struct HostsBinaries {
  std::filesystem::path server, agent, sim, missiond;
  std::filesystem::path monitor;  // this benchmark, run with --monitor-s on the monitor host
};

struct HostsRunOptions {
  int robots = 16;
  int agent_hosts = 4;
  std::uint64_t seed = 1;
  double rate_hz = 10;
  double warmup_s = 5;    // after the last agent host is seen, before the window
  double window_s = 20;   // planner, goals, links and CPU
  double monitor_s = 10;  // topics, after the window
  int domain = 101;
  int port = 7790;
  std::filesystem::path out_dir;  // the run's fleet, network file, logs and history
  HostsBinaries binaries;
};

// Per second over the window.
struct HostTraffic {
  std::string host;
  double tx_bytes = 0, rx_bytes = 0, tx_packets = 0, rx_packets = 0;
};

struct ProcessCpu {
  std::string process;  // lf-server, lf-sim, lf-missiond, lf-agent@agents1, ...
  double percent = 0;   // of one core, over the window
};

struct HostsRunResult {
  int robots = 0;
  int agent_hosts = 0;
  std::uint64_t seed = 0;
  std::string error;  // why the run stopped short; the fields measured so far are kept
  // From an agent host's lf-agent start to the server holding a state of each of its robots, in
  // start order; -1 when not within 30 s.
  std::vector<double> discovery_s;
  double window_s = 0;
  long long replans = 0, deadline_misses = 0;
  // The replans the history holds for the window, and those of them solved in full (the others
  // are partial: a clear prefix on timeout, or kept or held).
  long long recorded = 0, solved = 0;
  double solve_p50_ms = 0, solve_p99_ms = 0;
  long long goals_reached = 0;
  // How long ago the server heard each robot's newest state, at each poll of the window (every
  // 100 ms): what the planner plans from.
  std::vector<double> state_age_ms;
  int most_lost_at_once = 0;
  std::vector<HostTraffic> hosts;
  std::vector<ProcessCpu> cpu;
  TopicTraffic topics;
  long long collision_events = -1;  // lf-sim's ground truth; -1 when it wrote none
};

// Needs root; throws std::runtime_error when the LAN cannot be made (the reason).
HostsRunResult run_across_hosts(const HostsRunOptions& options);

nlohmann::json to_json(const HostsRunResult& result);
HostsRunResult hosts_run_from_json(const nlohmann::json& json);

}  // namespace lf::bench
