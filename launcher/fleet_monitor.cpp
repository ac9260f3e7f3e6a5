// The launcher's view of the running fleet through lf-server's API, as a FleetClient: get_state
// polls and the goal and server event streams, summed up as the live numbers of the status board.
#include "launcher/fleet_monitor.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "clients/fleet_errors.hpp"

namespace lf::launcher {
namespace {

using nlohmann::json;

double number_or(const json& object, const char* key, double fallback) {
  const auto found = object.find(key);
  return found != object.end() && found->is_number() ? found->get<double>() : fallback;
}

long long count_of(const json& object, const char* key) {
  return static_cast<long long>(number_or(object, key, 0));
}

clients::ClientOptions client_options(unsigned short port, std::chrono::milliseconds patience) {
  clients::ClientOptions options;
  options.port = port;
  options.client_name = "lf-fleet";
  options.reply_timeout = std::chrono::seconds(10);
  options.connect_patience = patience;
  options.reconnect = false;  // a server that went away has failed: the process set says so
  return options;
}

// The counters since `baseline`, with the rate and last solve time as they are now.
PlannerCounters counters_since(const PlannerCounters& now, const PlannerCounters& baseline) {
  PlannerCounters since = now;
  since.replans -= baseline.replans;
  since.solved -= baseline.solved;
  since.partial -= baseline.partial;
  since.failed -= baseline.failed;
  since.kept -= baseline.kept;
  since.held -= baseline.held;
  since.deadline_misses -= baseline.deadline_misses;
  since.hedges_dropped -= baseline.hedges_dropped;
  return since;
}

}  // namespace

PlannerCounters planner_counters(const json& statistics) {
  PlannerCounters counters;
  counters.replans = count_of(statistics, "replans");
  counters.solved = count_of(statistics, "solved");
  counters.partial = count_of(statistics, "partial");
  counters.failed = count_of(statistics, "failed");
  counters.kept = count_of(statistics, "kept");
  counters.held = count_of(statistics, "held");
  counters.deadline_misses = count_of(statistics, "deadline_misses");
  counters.hedges_dropped = count_of(statistics, "hedges_dropped");
  counters.achieved_rate_hz = number_or(statistics, "achieved_rate_hz", 0);
  counters.last_solve_ms = number_or(statistics, "last_solve_ms", 0);
  return counters;
}

FleetMonitor::FleetMonitor(unsigned short port, double agent_radius,
                           std::chrono::milliseconds patience)
    : client_(std::make_unique<clients::FleetClient>(client_options(port, patience))),
      collision_distance_m_(2 * agent_radius - 0.1) {
  client_->on_goal_event([this](const clients::GoalEvent& event) {
    if (!counts_.measuring) return;
    if (event.to == "reached") ++counts_.reached;
    if (event.to == "failed") ++counts_.failed;
  });
  client_->on_server_event([this](const clients::ServerEvent& event) {
    if (counts_.measuring && event.kind == "collision") ++counts_.collisions;
  });
}

int FleetMonitor::robots_seen(const clients::FleetSnapshot& state) {
  return static_cast<int>(
      std::count_if(state.robots.begin(), state.robots.end(),
                    [](const clients::RobotSnapshot& robot) { return robot.seen; }));
}

std::optional<clients::FleetSnapshot> FleetMonitor::poll() {
  std::optional<clients::FleetSnapshot> state;
  try {
    state = client_->get_state();
  } catch (const clients::ConnectionLost&) {
    return std::nullopt;  // no answer this time
  } catch (const clients::ApiFailure&) {
    return std::nullopt;
  }
  update(*state);
  return state;
}

void FleetMonitor::start_measurement(const clients::FleetSnapshot& state) {
  measurement_start_ = std::chrono::steady_clock::now();
  baseline_ = planner_counters(state.planner.statistics);
  counts_.measuring = false;
  counts_.reached = counts_.failed = counts_.collisions = 0;
  counts_.measuring = true;
  status_ = LiveStatus{};
}

void FleetMonitor::update(const clients::FleetSnapshot& state) {
  status_.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - measurement_start_).count();
  status_.goals_reached = counts_.reached;
  status_.goals_failed = counts_.failed;
  status_.collisions_reported = counts_.collisions;
  status_.robots = static_cast<int>(state.robots.size());
  status_.robots_seen = robots_seen(state);
  status_.robots_lost = 0;
  std::vector<const clients::RobotSnapshot*> flying;
  double tracking_sum = 0;
  status_.tracking_max_m = 0;
  for (const clients::RobotSnapshot& robot : state.robots) {
    if (robot.lost) ++status_.robots_lost;
    if (robot.lost || !robot.seen) continue;
    flying.push_back(&robot);
    tracking_sum += robot.tracking_error;
    status_.tracking_max_m = std::max(status_.tracking_max_m, robot.tracking_error);
  }
  status_.tracking_mean_m = flying.empty() ? 0 : tracking_sum / static_cast<double>(flying.size());
  status_.tracking_max_so_far_m = std::max(status_.tracking_max_so_far_m, status_.tracking_max_m);
  std::set<std::pair<std::string, std::string>> close;
  for (std::size_t i = 0; i < flying.size(); ++i)
    for (std::size_t j = i + 1; j < flying.size(); ++j) {
      const double distance = (flying[i]->position - flying[j]->position).norm();
      status_.min_distance_m = std::min(status_.min_distance_m, distance);
      if (distance < collision_distance_m_) close.emplace(flying[i]->id, flying[j]->id);
    }
  // A contact counts once, when the pair comes closer than the threshold.
  for (const auto& pair : close)
    if (close_pairs_.count(pair) == 0) ++status_.estimated_collisions;
  close_pairs_ = std::move(close);
  const json& obstacles = state.obstacles;
  status_.obstacles = obstacles.is_array() ? static_cast<int>(obstacles.size()) : 0;
  status_.pedestrians =
      obstacles.is_array()
          ? static_cast<int>(std::count_if(obstacles.begin(), obstacles.end(),
                                           [](const json& obstacle) {
                                             return obstacle.contains("velocity") &&
                                                    !obstacle["velocity"].is_null();
                                           }))
          : 0;
  status_.planner = counters_since(planner_counters(state.planner.statistics), baseline_);
}

}  // namespace lf::launcher
