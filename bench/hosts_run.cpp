// One run of the benchmark across hosts (see the header).
#include "bench/hosts_run.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "bench/arena_instances.hpp"
#include "bench/bench_report.hpp"
#include "bench/fleet_history.hpp"
#include "clients/fleet_client.hpp"
#include "launcher/fleet_proc_stat.hpp"
#include "planner/io/instance_json.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/netns_lan.hpp"

namespace lf::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::ChildProcess;
using namespace std::chrono_literals;

std::int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The calling thread in another network namespace while this lives (setns(2) is per thread), so
// that the benchmark reaches the server's API on the server's host.
class InNamespace {
 public:
  explicit InNamespace(const std::string& name) : home_(::open("/proc/self/ns/net", O_RDONLY)) {
    const int target = ::open(("/run/netns/" + name).c_str(), O_RDONLY);
    const bool entered = home_ >= 0 && target >= 0 && ::setns(target, CLONE_NEWNET) == 0;
    const int error = errno;
    if (target >= 0) ::close(target);
    if (!entered) {
      if (home_ >= 0) ::close(home_);
      throw std::runtime_error("cannot enter network namespace " + name + ": " +
                               std::strerror(error));
    }
  }
  InNamespace(const InNamespace&) = delete;
  InNamespace& operator=(const InNamespace&) = delete;
  ~InNamespace() {
    ::setns(home_, CLONE_NEWNET);
    ::close(home_);
  }

 private:
  int home_;
};

std::optional<std::uint64_t> cpu_ticks(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  return launcher::parse_cpu_ticks(text);
}

// The paper's 6x6x2 m arena with its 5 poles for 16 robots, its floor grown with the fleet so that
// each robot has as much room and as many poles around it: what grows is the fleet, not how
// crowded it is.
ArenaSpec arena_for(int robots) {
  ArenaSpec arena;
  const double scale = std::sqrt(std::max(1.0, robots / 16.0));
  arena.size = {arena.size.x() * scale, arena.size.y() * scale, arena.size.z()};
  arena.poles = static_cast<int>(std::lround(arena.poles * scale * scale));
  arena.agents = robots;
  return arena;
}

class AcrossHosts {
 public:
  AcrossHosts(const HostsRunOptions& options, HostsRunResult& result)
      : options_(options), result_(result) {}

  void run() {
    make_lan();
    start_server_and_sim();
    const InNamespace on_server_host(lan_.namespace_of("server"));
    clients::ClientOptions client;
    client.host = lan_.address("server");
    client.port = static_cast<unsigned short>(options_.port);
    client.client_name = "lf-bench-hosts";
    client.connect_patience = 20s;
    clients::FleetClient api(client);
    start_agents(api);
    start_missions();
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.warmup_s));
    measure_window(api);
    count_topics();
    stop_sim();
  }

 private:
  std::string host_name(int agent_host) const { return "agents" + std::to_string(agent_host); }

  void make_lan() {
    if (const auto why = lan_.unavailable()) throw std::runtime_error(*why);
    hosts_ = {"server", "mocap", "monitor"};
    for (int k = 1; k <= options_.agent_hosts; ++k) hosts_.push_back(host_name(k));
    nlohmann::json peers = nlohmann::json::array();
    for (const std::string& host : hosts_) {
      if (lan_.add_host(host).empty()) throw std::runtime_error(lan_.error());
      peers.push_back(lan_.address(host));
    }
    // A previous run's files (a history with its write-ahead log) would be taken for this one's.
    fs::remove_all(options_.out_dir);
    fs::create_directories(options_.out_dir);
    std::ofstream(network_file()) << nlohmann::json{
        {"interfaces", {"lf0"}},
        {"peers", peers},
        {"multicast", false}}.dump(2);
    const planner::Instance fleet = generate_fleet_arena(arena_for(options_.robots), options_.seed);
    for (const auto& agent : fleet.agents) robots_.push_back(agent.id);
    planner::write_instance_file(fleet, fleet_file().string());
  }

  fs::path network_file() const { return options_.out_dir / "network.json"; }
  fs::path fleet_file() const { return options_.out_dir / "fleet.json"; }
  std::string server_address() const {
    return lan_.address("server") + ":" + std::to_string(options_.port);
  }

  // `program` on the fleet's DDS network.
  std::vector<std::string> on_dds(std::vector<std::string> program) const {
    program.insert(program.end(), {"--domain", std::to_string(options_.domain), "--dds-network",
                                   network_file().string()});
    return program;
  }

  ChildProcess& start(const std::string& name, const std::string& host,
                      std::vector<std::string> program) {
    auto process = std::make_unique<ChildProcess>(lan_.on(host, std::move(program)),
                                                  options_.out_dir / (name + ".log"));
    if (!process->started()) throw std::runtime_error("cannot start " + name);
    processes_.emplace_back(name, std::move(process));
    return *processes_.back().second;
  }

  void start_server_and_sim() {
    start("lf-server", "server",
          on_dds({options_.binaries.server.string(), "--fleet", fleet_file().string(), "--listen",
                  server_address(), "--db", (options_.out_dir / "missions.db").string(),
                  "--rate-hz", std::to_string(options_.rate_hz)}));
    sim_ = &start("lf-sim", "mocap",
                  on_dds({options_.binaries.sim.string(), fleet_file().string(), "--seed",
                          std::to_string(options_.seed), "--summary-out",
                          (options_.out_dir / "sim.json").string(), "--quiet"}));
  }

  std::vector<std::string> robots_of(int agent_host) const {
    const std::size_t n = robots_.size(), k = static_cast<std::size_t>(options_.agent_hosts);
    const std::size_t from = n * (agent_host - 1) / k, to = n * agent_host / k;
    return {robots_.begin() + static_cast<long>(from), robots_.begin() + static_cast<long>(to)};
  }

  // Starts each agent host's lf-agent in turn and waits until the server holds a state of each of
  // its robots newer than the start.
  void start_agents(clients::FleetClient& api) {
    for (int k = 1; k <= options_.agent_hosts; ++k) {
      std::string list;
      for (const std::string& robot : robots_of(k)) list += (list.empty() ? "" : ",") + robot;
      const std::int64_t started_ms = unix_ms();
      start("lf-agent@" + host_name(k), host_name(k),
            on_dds({options_.binaries.agent.string(), "--fleet", fleet_file().string(), "--robots",
                    list, "--quiet"}));
      result_.discovery_s.push_back(time_until_seen(api, robots_of(k), started_ms));
    }
  }

  // Seconds from started_ms to the latest of the robots' first states the server holds (polled
  // every 10 ms); -1 after 30 s.
  static double time_until_seen(clients::FleetClient& api, const std::vector<std::string>& robots,
                                std::int64_t started_ms) {
    std::map<std::string, std::int64_t> first_seen;
    const auto by = Clock::now() + 30s;
    while (first_seen.size() < robots.size() && Clock::now() < by) {
      const clients::FleetSnapshot snapshot = api.get_state(robots);
      for (const auto& robot : snapshot.robots)
        if (robot.seen && robot.last_seen_ms && *robot.last_seen_ms >= started_ms)
          first_seen.emplace(robot.id, *robot.last_seen_ms);
      std::this_thread::sleep_for(10ms);
    }
    if (first_seen.size() < robots.size()) return -1;
    std::int64_t latest = started_ms;
    for (const auto& [robot, ms] : first_seen) latest = std::max(latest, ms);
    return static_cast<double>(latest - started_ms) / 1000.0;
  }

  void start_missions() {
    start("lf-missiond", "server",
          {options_.binaries.missiond.string(), "--server", server_address(), "--fleet",
           fleet_file().string(), "--seed", std::to_string(options_.seed), "--summary-out",
           (options_.out_dir / "missiond.json").string(), "--quiet"});
  }

  struct Reading {
    std::map<std::string, test::LinkCounters> links;
    std::map<std::string, std::uint64_t> ticks;
    nlohmann::json statistics;
    std::int64_t unix_ms = 0;
  };

  Reading read_counters(clients::FleetClient& api) const {
    Reading reading;
    for (const std::string& host : hosts_)
      if (const auto counters = lan_.counters(host, "lf0")) reading.links[host] = *counters;
    for (const auto& [name, process] : processes_)
      if (const auto ticks = cpu_ticks(process->pid())) reading.ticks[name] = *ticks;
    reading.statistics = api.get_state({}).planner.statistics;
    reading.unix_ms = unix_ms();
    return reading;
  }

  void measure_window(clients::FleetClient& api) {
    const Reading first = read_counters(api);
    const auto start = Clock::now();
    while (seconds_since(start) < options_.window_s) {
      const clients::FleetSnapshot snapshot = api.get_state({});
      int lost = 0;
      for (const auto& robot : snapshot.robots) {
        lost += robot.lost ? 1 : 0;
        if (robot.last_seen_ms)
          result_.state_age_ms.push_back(
              static_cast<double>(snapshot.time_ms - *robot.last_seen_ms));
      }
      result_.most_lost_at_once = std::max(result_.most_lost_at_once, lost);
      std::this_thread::sleep_for(100ms);
    }
    const Reading last = read_counters(api);
    result_.window_s = static_cast<double>(last.unix_ms - first.unix_ms) / 1000.0;
    record_window(first, last);
  }

  void record_window(const Reading& first, const Reading& last) {
    const double s = result_.window_s;
    for (const auto& [host, after] : last.links) {
      const auto before = first.links.find(host);
      if (before == first.links.end()) continue;
      const test::LinkCounters& b = before->second;
      result_.hosts.push_back(
          {host, (after.tx_bytes - b.tx_bytes) / s, (after.rx_bytes - b.rx_bytes) / s,
           (after.tx_packets - b.tx_packets) / s, (after.rx_packets - b.rx_packets) / s});
    }
    const double ticks_per_s = static_cast<double>(::sysconf(_SC_CLK_TCK));
    for (const auto& [name, after] : last.ticks)
      if (const auto before = first.ticks.find(name); before != first.ticks.end())
        result_.cpu.push_back(
            {name, 100.0 * static_cast<double>(after - before->second) / ticks_per_s / s});
    const auto count = [](const nlohmann::json& statistics, const char* key) {
      return statistics.value(key, 0LL);
    };
    result_.replans = count(last.statistics, "replans") - count(first.statistics, "replans");
    result_.deadline_misses =
        count(last.statistics, "deadline_misses") - count(first.statistics, "deadline_misses");
    const FleetHistory history =
        read_fleet_history(options_.out_dir / "missions.db", first.unix_ms, last.unix_ms);
    std::vector<double> solve_ms;
    for (const PlanTiming& plan : history.plans) {
      solve_ms.push_back(plan.solve_ms);
      result_.solved += plan.status == "solved" ? 1 : 0;
    }
    result_.solve_p50_ms = median(solve_ms).value_or(0);
    result_.solve_p99_ms = percentile(solve_ms, 0.99).value_or(0);
    result_.goals_reached = history.goals_reached;
    result_.recorded = static_cast<long long>(history.plans.size());
  }

  void count_topics() {
    const fs::path out = options_.out_dir / "topics.json";
    ChildProcess& monitor =
        start("monitor", "monitor",
              on_dds({options_.binaries.monitor.string(), "--monitor-s",
                      std::to_string(options_.monitor_s), "--monitor-out", out.string()}));
    const auto seconds = std::chrono::duration<double>(options_.monitor_s + 30);
    if (monitor.wait_exit(std::chrono::duration_cast<std::chrono::milliseconds>(seconds)) != 0) {
      result_.error = "the topic monitor failed: " + monitor.log();
      return;
    }
    result_.topics = topic_traffic_from_json(nlohmann::json::parse(test::read_file(out)));
  }

  void stop_sim() {
    ::kill(sim_->pid(), SIGINT);
    if (sim_->wait_exit(60s) != 0) {
      result_.error = "lf-sim did not finish: " + sim_->log();
      return;
    }
    const nlohmann::json summary =
        nlohmann::json::parse(test::read_file(options_.out_dir / "sim.json"), nullptr, false);
    if (summary.is_object()) result_.collision_events = summary.value("collision_events", -1LL);
  }

  const HostsRunOptions& options_;
  HostsRunResult& result_;
  test::NetnsLan lan_;
  std::vector<std::string> hosts_;
  std::vector<std::string> robots_;
  // Declared after lan_: stopped before the namespaces go.
  std::vector<std::pair<std::string, std::unique_ptr<ChildProcess>>> processes_;
  ChildProcess* sim_ = nullptr;
};

}  // namespace

HostsRunResult run_across_hosts(const HostsRunOptions& options) {
  HostsRunResult result;
  result.robots = options.robots;
  result.agent_hosts = options.agent_hosts;
  result.seed = options.seed;
  try {
    AcrossHosts(options, result).run();
  } catch (const std::exception& error) {
    result.error = error.what();
  }
  return result;
}

}  // namespace lf::bench
