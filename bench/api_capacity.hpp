// The API at capacity (lf-bench-api --capacity; issue 31, item 5): get_state and set_goals as fast
// as closed-loop clients can send them, for 1, 50 and 500 clients; 10000 connections opened and
// closed; and healthy clients measured alone and beside slow clients (subscribed, never reading)
// and silent ones (connected, never sending). The server and its fleet are lf-bench-api's.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::bench {

// One phase's outcome: replies and their latencies, and what the planner did meanwhile.
struct CapacityPhase {
  std::string name;
  int clients = 0;
  double seconds = 0;
  std::vector<double> latencies_ms{};  // one per reply
  int answered = 0;                    // replies that were ok (not refused as rate_limited)
  int errors = 0;
  std::string first_error{};
  double planner_hz = 0;
  double deadline_misses = 0;
  std::string note{};  // what else the phase measured
};

struct CapacityFleet {
  unsigned short port = 0;
  const planner::Instance* instance = nullptr;
  const std::vector<std::vector<planner::Vec3>>* goal_pool = nullptr;  // per robot
  // The planner's replans and deadline misses so far (get_state over a client of its own).
  std::function<std::pair<double, double>()> planner_counts;
  double phase_seconds = 10;
};

// How many phases run_capacity() runs.
inline constexpr int kCapacityPhases = 10;

// Every phase in turn, each reporting its progress on stderr.
std::vector<CapacityPhase> run_capacity(const CapacityFleet& fleet);

// The Markdown table of the phases (after the benchmark's header).
std::string capacity_table(const std::vector<CapacityPhase>& phases);

}  // namespace lf::bench
