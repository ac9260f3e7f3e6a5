// lf-bench-api: the TCP/JSON API under load. The real server (in this process) replans a fleet
// that follows its plans over DDS (a child process), while clients hammer get_state and set_goals.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "base/command_line.hpp"
#include "bench/api_capacity.hpp"
#include "bench/arena_instances.hpp"
#include "bench/bench_env.hpp"
#include "bench/bench_report.hpp"
#include "bench/kinematic_fleet.hpp"
#include "bench/roadmap_reachability.hpp"
#include "clients/line_client.hpp"
#include "clients/missiond/goal_sampler.hpp"
#include "clients/missiond/mission_region.hpp"
#include "planner/io/instance_scenario.hpp"
#include "planner/step_dynamics.hpp"
#include "server/fleet_server.hpp"

namespace lf::bench {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Settings {
  int robots = 32;
  int clients = 50;
  double duration_s = 20;
  double requests_per_client_hz = 40;
  double planner_hz = 10;
  int domain = 151;
  bool capacity = false;
  double state_snapshot_ms = 10;
  std::string out_md;
};

constexpr const char* kUsage =
    "usage: lf-bench-api [--robots N] [--clients C] [--duration-s T] [--client-rate-hz R]\n"
    "                    [--planner-hz H] [--domain D] [--capacity] [--state-snapshot-ms M]\n"
    "                    [--out-md FILE]\n"
    "  Half the clients send get_state, half set_goals (lifelong random goals), each paced at\n"
    "  R requests per second, for T seconds, while the server replans N robots at H Hz.\n"
    "  --capacity: instead, phases of T seconds: get_state and set_goals from 1, 50 and 500\n"
    "  closed-loop clients, 10000 connections opened and closed, and 50 paced clients alone\n"
    "  and beside 20 slow (subscribed, never reading) and 200 silent ones.\n"
    "  --state-snapshot-ms: the server's get_state snapshot period (default 10; 0: none, every\n"
    "  request builds its own), for comparing the two.";

// Nothing for --help; throws base::UsageError naming the flag.
std::optional<Settings> parse(int argc, const char* const* argv) {
  Settings s;
  base::CommandLine cli(kUsage);
  constexpr std::int64_t kMaxCount = std::numeric_limits<int>::max();
  const auto count = [&](const char* flag, int& into) {
    cli.value(flag, [&into](const base::FlagValue& v) {
      into = static_cast<int>(v.integer(1, kMaxCount));
    });
  };
  const auto rate = [&](const char* flag, double& into) {
    cli.value(flag, [&into](const base::FlagValue& v) { into = v.positive(); });
  };
  count("--robots", s.robots);
  count("--clients", s.clients);
  count("--domain", s.domain);
  rate("--duration-s", s.duration_s);
  rate("--client-rate-hz", s.requests_per_client_hz);
  rate("--planner-hz", s.planner_hz);
  cli.value("--out-md", [&s](const base::FlagValue& v) { s.out_md = v.text; });
  cli.on_switch("--capacity", [&s] { s.capacity = true; });
  cli.value("--state-snapshot-ms", [&s](const base::FlagValue& v) {
    s.state_snapshot_ms = static_cast<double>(v.integer(0, 1000));
  });
  if (!cli.parse(argc, argv)) return std::nullopt;
  return s;
}

using clients::LineClient;

struct ClientResult {
  std::vector<double> latencies_ms;
  int errors = 0;
  std::map<std::string, int> error_codes;
  std::string first_error;
};

// Goals per robot that keep clear of every other robot's goals in every round, and of their
// starts: the clients advance the robots' rounds independently, so any goal of one robot may meet
// any goal of another at the server, which refuses goals closer than 2r. lf-missiond's sampler,
// asked for goals reachable from the first start (random poles can wall off pockets).
std::vector<std::vector<planner::Vec3>> goal_pool(const planner::Instance& instance, int rounds) {
  missions::SamplerOptions options;
  options.reachable = roadmap_reachable_from(instance, instance.agents.front().start);
  const scenario::Scenario fleet = planner::to_scenario(instance);
  missions::GoalSampler sampler(fleet, missions::default_region(fleet), 7, options);
  const std::size_t n = instance.agents.size();
  std::vector<std::vector<planner::Vec3>> pool(n);
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<planner::Vec3> others;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        others.push_back(instance.agents[j].start);
        others.insert(others.end(), pool[j].begin(), pool[j].end());
      }
      const planner::Vec3 last = pool[i].empty() ? instance.agents[i].start : pool[i].back();
      pool[i].push_back(sampler.sample(last, others).value_or(last));
    }
  }
  return pool;
}

json goal_request(const std::string& robot, const planner::Vec3& p) {
  return {{"type", "set_goals"},
          {"goals", {{{"robot", robot}, {"position", {p.x(), p.y(), p.z()}}}}}};
}

ClientResult run_client(unsigned short port, bool setter, int index, const Settings& settings,
                        const planner::Instance& instance,
                        const std::vector<std::vector<planner::Vec3>>& pool,
                        Clock::time_point end) {
  ClientResult result;
  LineClient client("127.0.0.1", port);
  if (!client.connected()) {
    ++result.errors;
    return result;
  }
  const auto period = std::chrono::duration<double>(1.0 / settings.requests_per_client_hz);
  auto next = Clock::now();
  std::mt19937_64 rng(static_cast<std::uint64_t>(index));
  std::vector<std::size_t> round(instance.agents.size(), 0);
  while (Clock::now() < end) {
    json message = {{"type", "get_state"}};
    if (setter) {
      const auto robot = static_cast<std::size_t>(rng() % instance.agents.size());
      const auto& goals = pool[robot];
      message = goal_request(instance.agents[robot].id, goals[round[robot]++ % goals.size()]);
    }
    const auto sent = Clock::now();
    const json parsed = client.request(std::move(message));
    result.latencies_ms.push_back(
        std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    if (parsed.is_null()) {
      ++result.errors;
      ++result.error_codes["no reply"];
      break;
    }
    if (!parsed.is_object() || parsed.value("ok", false) != true) {
      ++result.errors;
      if (result.first_error.empty()) result.first_error = parsed.dump().substr(0, 300);
      ++result.error_codes[parsed.is_object() && parsed.contains("error")
                               ? parsed["error"]["code"].get<std::string>()
                               : "bad reply"];
    }
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  return result;
}

std::string fixed(double value, int decimals = 1) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// The capacity phases (bench/api_capacity.hpp) against the running server, and their table.
int run_capacity_phases(const Settings& settings, const planner::Instance& instance,
                        const std::vector<std::vector<planner::Vec3>>& pool, unsigned short port,
                        LineClient& probe, int argc, char** argv) {
  std::mutex probe_mutex;
  CapacityFleet fleet{
      port, &instance, &pool,
      [&] {
        const std::lock_guard lock(probe_mutex);
        const json state = probe.request({{"type", "get_state"}});
        const auto& stats = state["result"]["planner"]["statistics"];
        return std::pair{stats["replans"].get<double>(), stats["deadline_misses"].get<double>()};
      },
      settings.duration_s};
  const std::vector<CapacityPhase> phases = run_capacity(fleet);
  std::ostringstream text;
  text << "# LF API at capacity\n\nMachine: " << machine_description()
       << " | Date (UTC): " << utc_timestamp() << " | Commit: " << git_commit(LF_BENCH_SOURCE_DIR)
       << " | Command: `" << shell_command(argc, argv) << "`\n\n"
       << "The server replans " << settings.robots << " robots (the arena, 5 poles) at "
       << settings.planner_hz
       << " Hz while the robots follow their plans over DDS (a child process) and report at 50 Hz. "
          "Closed-loop clients send their next request as soon as the reply is in; all of them "
          "run in this process beside the server, on the same cores. Each phase lasts "
       << settings.duration_s << " s (the connection churn as long as it takes).\n\n"
       << capacity_table(phases);
  std::cout << text.str();
  if (!settings.out_md.empty()) std::ofstream(settings.out_md) << text.str();
  int errors = 0;
  for (const CapacityPhase& phase : phases) errors += phase.errors;
  return errors > 0 ? 3 : 0;
}

// Forks the fleet's robots (before this process has any thread): they follow their plans over
// DDS and report at 50 Hz for the run's length and a margin; the parent kills them at the end.
pid_t start_fleet(const Settings& settings, const planner::Instance& instance) {
  const pid_t fleet = ::fork();
  if (fleet != 0) return fleet;
  std::atomic<bool> stop{false};
  std::thread timer([&] {
    // The capacity run's phases (bench/api_capacity.hpp) each take the duration and a few
    // seconds to set up; the fleet outlives them all.
    const double lifetime_s = settings.capacity ? kCapacityPhases * (settings.duration_s + 5) + 120
                                                : settings.duration_s + 10;
    std::this_thread::sleep_for(std::chrono::duration<double>(lifetime_s));
    stop = true;
  });
  KinematicFleet robots(
      dds::DomainConfig{.domain_id = static_cast<dds_domainid_t>(settings.domain)}, instance);
  robots.run(50, stop);
  timer.join();
  std::_Exit(0);
}

// lf-server in this process, on its own thread, with its database in a temporary folder.
class BenchServer {
 public:
  BenchServer(const Settings& settings, const planner::Instance& instance)
      : directory_(std::filesystem::temp_directory_path() /
                   ("lf_bench_api_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(directory_);
    server::ServerOptions options;
    options.fleet = instance;
    options.port = 0;
    options.database = directory_ / "missions.db";
    options.dds.domain_id = static_cast<dds_domainid_t>(settings.domain);
    options.planner.rate_hz = settings.planner_hz;
    options.state_snapshot_period =
        std::chrono::milliseconds(static_cast<long>(settings.state_snapshot_ms));
    server_ = std::make_unique<server::FleetServer>(std::move(options));
    thread_ = std::thread([this] { server_->run(); });
  }
  ~BenchServer() {
    server_->stop();
    thread_.join();
    server_.reset();
    std::filesystem::remove_all(directory_);
  }
  unsigned short port() const { return server_->port(); }

 private:
  std::filesystem::path directory_;
  std::unique_ptr<server::FleetServer> server_;
  std::thread thread_;
};

// Waits (at most 10 s) until every robot has reported.
void wait_for_robots(LineClient& probe, int robots) {
  for (int tries = 0; tries < 100; ++tries) {
    const json state = probe.request({{"type", "get_state"}});
    int seen = 0;
    for (const auto& robot : state["result"]["robots"]) seen += !robot["position"].is_null();
    if (seen == robots) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// The paced run's table from its clients' results and the planner's statistics around it.
std::string paced_table(const Settings& settings, const std::vector<ClientResult>& results,
                        const json& before, const json& after, int argc, char** argv, int& errors) {
  std::vector<double> get_state, set_goals;
  std::map<std::string, int> codes;
  for (int c = 0; c < settings.clients; ++c) {
    auto& into = c % 2 == 1 ? set_goals : get_state;
    into.insert(into.end(), results[c].latencies_ms.begin(), results[c].latencies_ms.end());
    errors += results[c].errors;
    for (const auto& [code, count] : results[c].error_codes) codes[code] += count;
    if (!results[c].first_error.empty())
      std::cerr << "lf-bench-api: error: " << results[c].first_error << "\n";
  }
  const auto& stats_before = before["result"]["planner"]["statistics"];
  const auto& stats_after = after["result"]["planner"]["statistics"];
  const double replans =
      stats_after["replans"].get<double>() - stats_before["replans"].get<double>();
  const double misses =
      stats_after["deadline_misses"].get<double>() - stats_before["deadline_misses"].get<double>();
  std::ostringstream table;
  table << "# LF API benchmark\n\nMachine: " << machine_description()
        << " | Date (UTC): " << utc_timestamp() << " | Commit: " << git_commit(LF_BENCH_SOURCE_DIR)
        << " | Command: `" << shell_command(argc, argv) << "`\n\n"
        << settings.clients
        << " clients (half get_state, half set_goals with lifelong random goals), each paced at "
        << settings.requests_per_client_hz << " requests/s, for " << settings.duration_s
        << " s; the server replans " << settings.robots << " robots (the arena, 5 poles) at "
        << settings.planner_hz
        << " Hz, the robots follow their plans exactly over DDS (a child process) and report at 50 "
           "Hz.\n\n"
        << "| request | requests | requests/s | p50 ms | p99 ms | max ms "
           "|\n|---|---:|---:|---:|---:|---:|\n";
  for (const auto& [name, samples] :
       {std::pair{"get_state", get_state}, std::pair{"set_goals", set_goals}}) {
    table << "| " << name << " | " << samples.size() << " | "
          << fixed(samples.size() / settings.duration_s) << " | "
          << fixed(percentile(samples, 0.5).value_or(0), 2) << " | "
          << fixed(percentile(samples, 0.99).value_or(0), 2) << " | "
          << fixed(percentile(samples, 1).value_or(0), 2) << " |\n";
  }
  table << "\nPlanner meanwhile: " << replans << " replans in " << settings.duration_s
        << " s = " << fixed(replans / settings.duration_s, 2) << " Hz achieved of "
        << settings.planner_hz << " Hz requested; " << misses
        << " replans longer than the period; last status "
        << stats_after["last_status"].get<std::string>() << ".\n\nErrors: " << errors;
  for (const auto& [code, count] : codes) table << " (" << code << ": " << count << ")";
  table << "\n";
  return table.str();
}

// The paced clients (half get_state, half set_goals) against the running server.
int run_paced(const Settings& settings, const planner::Instance& instance,
              const std::vector<std::vector<planner::Vec3>>& pool, unsigned short port,
              LineClient& probe, int argc, char** argv) {
  std::cerr << "lf-bench-api: " << settings.clients << " clients for " << settings.duration_s
            << " s against " << settings.robots << " robots at " << settings.planner_hz << " Hz\n";
  const json before = probe.request({{"type", "get_state"}});
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(settings.duration_s));
  std::vector<ClientResult> results(settings.clients);
  std::vector<std::thread> clients;
  for (int c = 0; c < settings.clients; ++c) {
    clients.emplace_back(
        [&, c] { results[c] = run_client(port, c % 2 == 1, c, settings, instance, pool, end); });
  }
  for (auto& client : clients) client.join();
  const json after = probe.request({{"type", "get_state"}});
  int errors = 0;
  const std::string table = paced_table(settings, results, before, after, argc, argv, errors);
  std::cout << table;
  if (!settings.out_md.empty()) std::ofstream(settings.out_md) << table;
  return errors > 0 ? 3 : 0;
}

int run(const Settings& settings, int argc, char** argv) {
  ArenaSpec spec;
  spec.agents = settings.robots;
  const GeneratedInstance generated = generate_arena(spec, 11);
  if (!generated.instance) {
    std::cerr << "lf-bench-api: " << generated.error << "\n";
    return 2;
  }
  planner::Instance instance = *generated.instance;
  // A fleet file's default: plans its robots can fly (docs/instance-format.md).
  instance.max_acceleration = planner::default_max_acceleration(instance.workspace.planar());
  const auto pool = goal_pool(instance, 8);
  const pid_t fleet = start_fleet(settings, instance);
  int status = 0;
  {
    BenchServer server(settings, instance);
    LineClient probe("127.0.0.1", server.port());
    wait_for_robots(probe, settings.robots);
    status = settings.capacity
                 ? run_capacity_phases(settings, instance, pool, server.port(), probe, argc, argv)
                 : run_paced(settings, instance, pool, server.port(), probe, argc, argv);
  }
  ::kill(fleet, SIGKILL);
  ::waitpid(fleet, nullptr, 0);
  return status;
}

}  // namespace
}  // namespace lf::bench

int main(int argc, char** argv) {
  auto parsed = lf::base::options_or_exit<lf::bench::Settings>(
      "lf-bench-api", lf::bench::kUsage, [&] { return lf::bench::parse(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  return lf::bench::run(std::get<lf::bench::Settings>(parsed), argc, argv);
}
