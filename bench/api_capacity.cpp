#include "bench/api_capacity.hpp"

#include <dirent.h>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "bench/bench_report.hpp"
#include "clients/line_client.hpp"

namespace lf::bench {
namespace {

using Clock = std::chrono::steady_clock;
using clients::LineClient;
using nlohmann::json;

// One client's share of a phase.
struct Share {
  std::vector<double> latencies_ms;
  int answered = 0;
  int errors = 0;
  int rate_limited = 0;
  std::string first_error;
};

// `body` ({"type": ...}) as a request line with id `id`: the id spliced in front, so that a
// saturating client does not serialize JSON per request.
std::string with_id(const std::string& body, std::int64_t id) {
  return "{\"id\":" + std::to_string(id) + "," + body.substr(1) + "\n";
}

std::string set_goals_body(const std::string& robot, const planner::Vec3& p) {
  return json{{"type", "set_goals"},
              {"goals", {{{"robot", robot}, {"position", {p.x(), p.y(), p.z()}}}}}}
      .dump();
}

// The bodies one client sends: get_state, or set_goals over the goal pool in a seeded order.
std::vector<std::string> bodies_for(const CapacityFleet& fleet, bool setter, int index) {
  if (!setter) return {R"({"type":"get_state"})"};
  std::vector<std::string> bodies;
  std::mt19937_64 rng(static_cast<std::uint64_t>(index) + 1);
  const auto& agents = fleet.instance->agents;
  std::vector<std::size_t> round(agents.size(), 0);
  for (int i = 0; i < 256; ++i) {
    const auto robot = static_cast<std::size_t>(rng() % agents.size());
    const auto& goals = (*fleet.goal_pool)[robot];
    bodies.push_back(set_goals_body(agents[robot].id, goals[round[robot]++ % goals.size()]));
  }
  return bodies;
}

// Requests one after another (closed loop: the next when the reply is in), or one every
// `period` when it is positive, from `start` to `end`.
void run_client(const CapacityFleet& fleet, bool setter, int index, Clock::duration period,
                Clock::time_point start, Clock::time_point end, Share& share) {
  LineClient client("127.0.0.1", fleet.port, std::chrono::seconds(5));
  if (!client.connected()) {
    ++share.errors;
    share.first_error = client.connect_error();
    return;
  }
  const std::vector<std::string> bodies = bodies_for(fleet, setter, index);
  std::this_thread::sleep_until(start);
  auto next = start;
  for (std::int64_t id = 1; Clock::now() < end; ++id) {
    const auto sent = Clock::now();
    if (!client.send_raw(with_id(bodies[static_cast<std::size_t>(id) % bodies.size()], id))) {
      ++share.errors;
      break;
    }
    const auto reply = client.read_line();
    share.latencies_ms.push_back(
        std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    if (!reply) {
      ++share.errors;
      if (share.first_error.empty()) share.first_error = "no reply";
      break;
    }
    const std::string ok = "{\"id\":" + std::to_string(id) + ",\"ok\":true";
    if (reply->compare(0, ok.size(), ok) == 0) {
      ++share.answered;
    } else {
      const bool limited = reply->find("\"rate_limited\"") != std::string::npos;
      (limited ? share.rate_limited : share.errors) += 1;
      if (!limited && share.first_error.empty()) share.first_error = reply->substr(0, 300);
    }
    if (period.count() > 0) {
      next += period;
      std::this_thread::sleep_until(next);
    }
  }
}

// `clients` clients for the phase's length; `setters` of them send set_goals.
CapacityPhase run_phase(const CapacityFleet& fleet, const std::string& name, int clients,
                        bool setters, Clock::duration period = {}) {
  std::cerr << "lf-bench-api: " << name << ", " << clients << " clients\n";
  CapacityPhase phase{.name = name, .clients = clients, .seconds = fleet.phase_seconds};
  std::vector<Share> shares(static_cast<std::size_t>(clients));
  const auto start =
      Clock::now() + std::chrono::seconds(2) + std::chrono::milliseconds(4 * clients);
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(fleet.phase_seconds));
  std::this_thread::sleep_until(start - std::chrono::milliseconds(200));
  const auto before = fleet.planner_counts();
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c)
    threads.emplace_back([&, c] {
      run_client(fleet, setters, c, period, start, end, shares[static_cast<std::size_t>(c)]);
    });
  for (auto& thread : threads) thread.join();
  const auto after = fleet.planner_counts();
  int limited = 0;
  for (Share& share : shares) {
    phase.latencies_ms.insert(phase.latencies_ms.end(), share.latencies_ms.begin(),
                              share.latencies_ms.end());
    phase.errors += share.errors;
    phase.answered += share.answered;
    limited += share.rate_limited;
    if (phase.first_error.empty()) phase.first_error = share.first_error;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  phase.planner_hz = (after.first - before.first) / seconds;
  phase.deadline_misses = after.second - before.second;
  if (limited > 0) phase.note = std::to_string(limited) + " refused as rate_limited";
  return phase;
}

std::size_t open_descriptors() {
  std::size_t count = 0;
  if (DIR* dir = ::opendir("/proc/self/fd")) {
    while (::readdir(dir) != nullptr) ++count;
    ::closedir(dir);
  }
  return count;
}

// 10000 connections, 8 at a time: each says hello, reads the reply and closes.
CapacityPhase churn_connections(const CapacityFleet& fleet) {
  constexpr int kConnections = 10000, kThreads = 8;
  std::cerr << "lf-bench-api: " << kConnections << " connections opened and closed\n";
  CapacityPhase phase{.name = "connect, hello, close", .clients = kThreads};
  const std::size_t descriptors_before = open_descriptors();
  const auto before = fleet.planner_counts();
  std::vector<Share> shares(kThreads);
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      Share& share = shares[static_cast<std::size_t>(t)];
      for (int i = t; i < kConnections; i += kThreads) {
        const auto opened = Clock::now();
        LineClient client("127.0.0.1", fleet.port, std::chrono::seconds(2));
        const bool ok = client.connected() &&
                        client.send_raw(with_id(R"({"type":"hello","protocol":1})", 1)) &&
                        client.read_line().value_or("").rfind("{\"id\":1,\"ok\":true", 0) == 0;
        share.latencies_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - opened).count());
        (ok ? share.answered : share.errors) += 1;
      }
    });
  for (auto& thread : threads) thread.join();
  phase.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const auto after = fleet.planner_counts();
  for (Share& share : shares) {
    phase.latencies_ms.insert(phase.latencies_ms.end(), share.latencies_ms.begin(),
                              share.latencies_ms.end());
    phase.errors += share.errors;
    phase.answered += share.answered;
  }
  phase.planner_hz = (after.first - before.first) / phase.seconds;
  phase.deadline_misses = after.second - before.second;
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the server closes its ends
  const long left = static_cast<long>(open_descriptors()) - static_cast<long>(descriptors_before);
  phase.note = "descriptors afterwards: " + std::string(left >= 0 ? "+" : "") +
               std::to_string(left) + " against before";
  return phase;
}

// Clients that subscribe to every stream and never read, and clients that connect and never send.
struct Idlers {
  std::vector<std::unique_ptr<LineClient>> slow, silent;
};

Idlers start_idlers(const CapacityFleet& fleet, int slow, int silent) {
  Idlers idlers;
  const std::string subscribe =
      with_id(R"({"type":"subscribe","streams":[{"stream":"robot_states","rate_hz":100},)"
              R"({"stream":"plans"},{"stream":"goal_events"},{"stream":"server_events"}]})",
              1);
  for (int i = 0; i < slow; ++i) {
    idlers.slow.push_back(
        std::make_unique<LineClient>("127.0.0.1", fleet.port, std::chrono::seconds(2)));
    idlers.slow.back()->send_raw(subscribe);
  }
  for (int i = 0; i < silent; ++i)
    idlers.silent.push_back(
        std::make_unique<LineClient>("127.0.0.1", fleet.port, std::chrono::seconds(2)));
  return idlers;
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

std::vector<CapacityPhase> run_capacity(const CapacityFleet& fleet) {
  std::vector<CapacityPhase> phases;
  for (const bool setters : {false, true})
    for (const int clients : {1, 50, 500})
      phases.push_back(run_phase(
          fleet, setters ? "set_goals, closed loop" : "get_state, closed loop", clients, setters));
  phases.push_back(churn_connections(fleet));
  // The target's load: 20000 get_state/s offered by 125 clients at 160/s each (under the
  // per-connection limit of 200/s), its latency measured.
  phases.push_back(run_phase(fleet, "get_state at 160/s each (20000/s offered)", 125, false,
                             std::chrono::microseconds(6250)));
  const auto paced = std::chrono::milliseconds(25);
  phases.push_back(run_phase(fleet, "get_state at 40/s each, alone", 50, false, paced));
  {
    Idlers idlers = start_idlers(fleet, 20, 200);
    CapacityPhase beside =
        run_phase(fleet, "get_state at 40/s each, beside 20 slow and 200 silent", 50, false, paced);
    beside.note = std::to_string(idlers.slow.size()) + " slow and " +
                  std::to_string(idlers.silent.size()) + " silent clients connected";
    phases.push_back(std::move(beside));
  }
  return phases;
}

std::string capacity_table(const std::vector<CapacityPhase>& phases) {
  std::ostringstream table;
  table << "| phase | clients | replies | answered/s | p50 ms | p99 ms | max ms | errors | planner "
           "Hz "
           "| deadline misses | note |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const CapacityPhase& p : phases) {
    table << "| " << p.name << " | " << p.clients << " | " << p.latencies_ms.size() << " | "
          << fixed(p.answered / p.seconds, 0) << " | "
          << fixed(percentile(p.latencies_ms, 0.5).value_or(0), 2) << " | "
          << fixed(percentile(p.latencies_ms, 0.99).value_or(0), 2) << " | "
          << fixed(percentile(p.latencies_ms, 1).value_or(0), 2) << " | " << p.errors << " | "
          << fixed(p.planner_hz, 2) << " | " << p.deadline_misses << " | " << p.note
          << (p.first_error.empty() ? "" : " (first error: " + p.first_error.substr(0, 120) + ")")
          << " |\n";
  }
  return table.str();
}

}  // namespace lf::bench
