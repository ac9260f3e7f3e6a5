// The launcher's view of the running fleet through lf-server's API, as a FleetClient: get_state
// polls and the goal and server event streams, summed up as the live numbers of the status board.
#pragma once

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "clients/fleet_client.hpp"

namespace lf::launcher {

// The planner's counters of get_state (docs/api.md, planner.statistics).
struct PlannerCounters {
  long long replans = 0, solved = 0, partial = 0, failed = 0, kept = 0, held = 0;
  long long deadline_misses = 0;
  long long hedges_dropped = 0;
  double achieved_rate_hz = 0;
  double last_solve_ms = 0;
};
PlannerCounters planner_counters(const nlohmann::json& statistics);

struct LiveStatus {
  double elapsed_s = 0;  // since the measurement started
  int robots = 0, robots_seen = 0, robots_lost = 0;
  long long goals_reached = 0;  // goal_events into "reached" since the measurement started
  long long goals_failed = 0;
  PlannerCounters planner;  // since the measurement started (achieved rate and last solve: now)
  // From the agents' estimates in get_state, not ground truth (lf-sim reports that at the end):
  double min_distance_m = std::numeric_limits<double>::infinity();  // closest two robots so far
  // Pairs of robots that came closer than lf-sim's collision threshold 2r - 0.1 m (each contact
  // once, at the poll that first sees it).
  long long estimated_collisions = 0;
  double tracking_mean_m = 0, tracking_max_m = 0;  // over robots, now
  double tracking_max_so_far_m = 0;
  long long collisions_reported = 0;  // server_events of kind "collision" (from the simulator)
  int pedestrians = 0;                // moving obstacles live on the server now
  int obstacles = 0;

  double goals_per_minute() const {
    return elapsed_s > 0 ? static_cast<double>(goals_reached) * 60.0 / elapsed_s : 0;
  }
};

class FleetMonitor {
 public:
  // Connects (retrying for `patience`) and subscribes to goal_events and server_events. Throws
  // clients::ConnectionLost when the server cannot be reached, ApiFailure when it refuses.
  FleetMonitor(unsigned short port, double agent_radius, std::chrono::milliseconds patience);

  // One get_state; empty (and no update) when the server did not answer.
  std::optional<clients::FleetSnapshot> poll();
  // How many robots have reported a state in `state`.
  static int robots_seen(const clients::FleetSnapshot& state);
  // Zeroes the counters: the measurement starts with the next poll.
  void start_measurement(const clients::FleetSnapshot& state);
  const LiveStatus& status() const { return status_; }

 private:
  // Counted by the client's reader thread, read by the launcher's.
  struct EventCounts {
    std::atomic<bool> measuring{false};
    std::atomic<long long> reached{0}, failed{0}, collisions{0};
  };
  void update(const clients::FleetSnapshot& state);

  EventCounts counts_;  // declared before the client, so that it outlives the reader thread
  std::unique_ptr<clients::FleetClient> client_;
  double collision_distance_m_;
  std::chrono::steady_clock::time_point measurement_start_{};
  PlannerCounters baseline_;
  LiveStatus status_;
  std::set<std::pair<std::string, std::string>> close_pairs_;  // closer than the threshold now
};

}  // namespace lf::launcher
