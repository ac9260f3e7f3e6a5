// The load test's view of the running fleet through lf-server's API: get_state polls and the
// goal and server event streams, summed up as the live numbers of the status board.
#include "bench/fleet_monitor.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

namespace lf::bench {
namespace {

using nlohmann::json;

double number_or(const json& object, const char* key, double fallback) {
  const auto found = object.find(key);
  return found != object.end() && found->is_number() ? found->get<double>() : fallback;
}

long long count_of(const json& object, const char* key) {
  return static_cast<long long>(number_or(object, key, 0));
}

}  // namespace

PlannerCounters planner_counters(const json& state_result) {
  const json stats =
      state_result.value("planner", json::object()).value("statistics", json::object());
  PlannerCounters counters;
  counters.replans = count_of(stats, "replans");
  counters.solved = count_of(stats, "solved");
  counters.partial = count_of(stats, "partial");
  counters.failed = count_of(stats, "failed");
  counters.kept = count_of(stats, "kept");
  counters.held = count_of(stats, "held");
  counters.deadline_misses = count_of(stats, "deadline_misses");
  counters.hedges_dropped = count_of(stats, "hedges_dropped");
  counters.achieved_rate_hz = number_or(stats, "achieved_rate_hz", 0);
  counters.last_solve_ms = number_or(stats, "last_solve_ms", 0);
  return counters;
}

FleetMonitor::FleetMonitor(unsigned short port, double agent_radius,
                           std::chrono::milliseconds patience)
    : client_(std::make_unique<clients::LineClient>("127.0.0.1", port, patience,
                                                    std::chrono::seconds(10))),
      collision_distance_m_(2 * agent_radius - 0.1) {
  if (!client_->connected())
    throw std::runtime_error(
        std::string("cannot reach lf-server on 127.0.0.1:").append(std::to_string(port)));
  const json reply = client_->request(
      {{"type", "subscribe"},
       {"streams", json::array({{{"stream", "goal_events"}}, {{"stream", "server_events"}}})}});
  if (!reply.is_object() || reply.value("ok", false) != true)
    throw std::runtime_error(
        std::string("lf-server refused the subscription: ").append(reply.dump()));
}

int FleetMonitor::robots_seen(const json& state_result) {
  int seen = 0;
  for (const json& robot : state_result.value("robots", json::array()))
    if (robot.contains("position") && !robot["position"].is_null()) ++seen;
  return seen;
}

std::optional<json> FleetMonitor::poll() {
  const json reply = client_->request({{"type", "get_state"}});
  drain_events();
  if (!reply.is_object() || reply.value("ok", false) != true) return std::nullopt;
  last_state_ = reply["result"];
  update(last_state_);
  return last_state_;
}

void FleetMonitor::start_measurement(const json& state_result) {
  measurement_start_ = std::chrono::steady_clock::now();
  baseline_ = planner_counters(state_result);
  client_->events().clear();
  status_ = LiveStatus{};
}

void FleetMonitor::drain_events() {
  auto& events = client_->events();
  const bool measuring = measurement_start_ != std::chrono::steady_clock::time_point{};
  for (const json& event : events) {
    if (!measuring || event.value("type", "") != "event") continue;
    const json data = event.value("data", json::object());
    if (event.value("stream", "") == "goal_events") {
      // docs/api.md names the new state "to"; lf-server sends it as "state".
      const json to = data.contains("to") ? data["to"] : data.value("state", json());
      if (to == "reached") ++status_.goals_reached;
      if (to == "failed") ++status_.goals_failed;
    } else if (data.value("kind", "") == "collision") {
      ++status_.collisions_reported;
    }
  }
  events.clear();
}

void FleetMonitor::update(const json& state) {
  status_.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - measurement_start_).count();
  const json robots = state.value("robots", json::array());
  status_.robots = static_cast<int>(robots.size());
  status_.robots_seen = robots_seen(state);
  status_.robots_lost = 0;
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::string> ids;
  double tracking_sum = 0;
  int tracked = 0;
  status_.tracking_max_m = 0;
  for (const json& robot : robots) {
    if (robot.value("lost", false)) ++status_.robots_lost;
    const json position = robot.value("position", json());
    if (robot.value("lost", false) || !position.is_array() || position.size() != 3) continue;
    positions.emplace_back(position[0].get<double>(), position[1].get<double>(),
                           position[2].get<double>());
    ids.push_back(robot.value("robot", ""));
    const double error = number_or(robot, "tracking_error", -1);
    if (error < 0) continue;
    tracking_sum += error;
    ++tracked;
    status_.tracking_max_m = std::max(status_.tracking_max_m, error);
  }
  status_.tracking_mean_m = tracked > 0 ? tracking_sum / tracked : 0;
  status_.tracking_max_so_far_m = std::max(status_.tracking_max_so_far_m, status_.tracking_max_m);
  std::set<std::pair<std::string, std::string>> close;
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      const double distance = (positions[i] - positions[j]).norm();
      status_.min_distance_m = std::min(status_.min_distance_m, distance);
      if (distance < collision_distance_m_) close.emplace(ids[i], ids[j]);
    }
  // A contact counts once, when the pair comes closer than the threshold.
  for (const auto& pair : close)
    if (close_pairs_.count(pair) == 0) ++status_.estimated_collisions;
  close_pairs_ = std::move(close);
  const json obstacles = state.value("obstacles", json::array());
  status_.obstacles = static_cast<int>(obstacles.size());
  status_.pedestrians =
      static_cast<int>(std::count_if(obstacles.begin(), obstacles.end(), [](const json& obstacle) {
        return obstacle.contains("velocity") && !obstacle["velocity"].is_null();
      }));
  const PlannerCounters now = planner_counters(state);
  status_.planner = now;
  status_.planner.replans -= baseline_.replans;
  status_.planner.solved -= baseline_.solved;
  status_.planner.partial -= baseline_.partial;
  status_.planner.failed -= baseline_.failed;
  status_.planner.kept -= baseline_.kept;
  status_.planner.held -= baseline_.held;
  status_.planner.deadline_misses -= baseline_.deadline_misses;
  status_.planner.hedges_dropped -= baseline_.hedges_dropped;
}

}  // namespace lf::bench
